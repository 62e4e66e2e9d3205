#pragma once
// FootstepGraph: the bipedal footstep representation of thesis 2.5.3 as a
// search graph over a world (world::World) for a robot (robot::Robot), both
// borrowed: they must outlive the graph. The lattice, the successors, the
// controller constraints Q and the costs in full: docs/footsteps.md.
//
// State: each foot's pose on the lattice (FootstepParams), the surface it
// stands on, and the foot that moves next. Candidate k (Graph::costly_edges)
// is primitive k of the FootstepSet, snapped to the lattice and, off every
// surface, slid along the stance heading by up to snap_window; it is an edge
// when it satisfies Q (check_step()). Cost: costs.step + the moving foot's 3D
// travel + costs.up / costs.down per metre climbed / descended.
// Threads: successors()/evaluate_candidate() may run on several threads, each
// with its own context (make_context()); states are registered in a
// ConcurrentStateRegistry (ids dense, thread-safe).
// Errors: std::invalid_argument for an invalid set or params.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/lazy_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/types.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/world.h"

namespace mrmha::robot {
class Robot;
}

namespace mrmha::footstep {

/// How check_step()/check_stance() test the robot's volumes (leg columns, body box, the sway's body box,
/// swing volume) against the world (world/world.h): Field (the default: World::field(), built once per World
/// and shared) or Fcl (FCL boxes, before issue 17; docs/footsteps.md).
using world::parse_volume_checks;
using world::VolumeChecks;

struct FootstepParams {
  double resolution = 0.005;  // lattice spacing of foot positions, metres (<= tread run - sole length)
  int headings = 16;          // foot headings per full turn
  VolumeChecks volume_checks = VolumeChecks::Field;
};

/// Collision volumes of the robot for the fast checks, measured from the
/// robot model at its nominal pose (FootstepGraph's constructor; docs/footsteps.md).
struct BodyVolumes {
  std::vector<Eigen::Vector2d> sole;   // sole polygon in the sole frame (counter-clockwise)
  Eigen::Vector2d sole_min{0.0, 0.0};  // its bounding rectangle in the sole frame
  Eigen::Vector2d sole_max{0.0, 0.0};
  double nominal_width = 0.2;      // lateral distance between the soles at the nominal pose
  double knee_height = 0.5;        // top of the leg columns above the sole
  double column_clearance = 0.02;  // leg columns start this far above the sole (and the swing box this much narrower)
  double column_inset = 0.005;     // leg columns are this much narrower than the sole per side (docs/footsteps.md)
  double foot_top = 0.1;           // the foot box (the sole's outline + kFootOverhang) from kFootLift up to this
  Eigen::Vector3d body_min{0.0, 0.0, 0.0};  // body box (everything above the knees) in the stance frame:
  Eigen::Vector3d body_max{0.0, 0.0, 0.0};  // x forward, y left, origin midway between the soles on the higher surface
  /// The body's parts: every capsule above the knees as a box in the same frame (its ends' bounds plus its
  /// radius and the 3 cm, cut at the knees). Their union holds the body as the box does (the box is their
  /// bounds), without the room between the forearms, the shoulders and the hips that the one box takes. The
  /// body's sway (below) is checked by the box first and, where the box hits the world, by the parts; a
  /// stance's body by the box alone (docs/footsteps.md, "The body's sway").
  struct Part {
    Eigen::Vector3d min{0.0, 0.0, 0.0};
    Eigen::Vector3d max{0.0, 0.0, 0.0};
  };
  std::vector<Part> body_parts;
};

/// The body's sway: on flat ground check_step() checks the body's parts (BodyVolumes::body_parts) moved from the
/// stance's middle towards the stance sole by d/2 - kSwayInset (d: the distance between the soles;
/// docs/footsteps.md, "The body's sway").
inline constexpr double kSwayInset = 0.04;
/// The foot box (BodyVolumes::foot_top): the sole's outline grown by kFootOverhang per side (Atlas's foot meshes reach
/// 1 mm beyond their sole polygons), from kFootLift above the sole (the validator's sole clearance, which is where it
/// checks a foot at its foothold) up to the foot's top; a foot flush against a step's side hits it.
inline constexpr double kFootOverhang = 0.001;
inline constexpr double kFootLift = 0.002;

enum class StepCheck {
  Ok,
  Unsupported,      // the sole is not fully on one horizontal surface
  TooLong,          // |dx| > max_length
  TooNarrow,        // dy < min_width (includes crossing over)
  TooWide,          // dy > max_width
  TooMuchRotation,  // |dtheta| > max_rotation
  TooMuchToeIn,     // the feet turned towards each other by more than max_toe_in
  TooHigh,          // new surface more than max_step_up above the stance's
  TooLow,           // more than max_step_down below
  FeetOverlap,      // soles closer than foot_gap
  LegCollision,     // a leg column hits the world
  BodyCollision,    // the body box hits the world
  SwingCollision,   // the swing volume hits the world
  Askew,  // a sole on a stair tread turned more than max_rotation from the flight's direction (or its reverse)
};
[[nodiscard]] const char* to_string(StepCheck c) noexcept;

/// A state of the graph as poses.
struct FootstepState {
  FootPose left;
  FootPose right;
  std::size_t left_surface = 0;  // into SupportSurfaces::surfaces()
  std::size_t right_surface = 0;
  Foot next = Foot::Left;  // the foot that moves next
  [[nodiscard]] const FootPose& foot(Foot f) const { return f == Foot::Left ? left : right; }
  /// The circular mean of the feet's headings (the left foot's where they point opposite ways).
  [[nodiscard]] double heading() const {
    const double sn = std::sin(left.yaw) + std::sin(right.yaw);
    const double c = std::cos(left.yaw) + std::cos(right.yaw);
    if (sn * sn + c * c < 1e-18) return wrap_angle(left.yaw);
    return std::atan2(sn, c);
  }
};

/// How a start pose was placed.
enum class StartStatus { Ok, Unsupported, InCollision };
struct StartResult {
  StartStatus status = StartStatus::Ok;
  StateId id;           // valid when Ok
  FootstepState state;  // the placed feet (also when not Ok, as far as placed)
  std::string message;  // why not Ok
};

/// A stance on the lattice, as the registry keeps it.
struct PackedStance {
  std::int32_t lx = 0, ly = 0, rx = 0, ry = 0;
  std::int16_t lth = 0, rth = 0;
  std::uint16_t ls = 0, rs = 0;
  std::uint8_t next = 0;
  friend bool operator==(const PackedStance&, const PackedStance&) = default;
};
struct PackedStanceHash {
  std::size_t operator()(const PackedStance& p) const noexcept;
};

class FootstepGraph final : public LazyGraph<PackedStance, PackedStanceHash> {
 public:
  /// Borrows `world` and `robot` (both must outlive the graph) and measures
  /// the robot's volumes. Throws std::invalid_argument for an invalid set or params.
  FootstepGraph(const world::World& world, const robot::Robot& robot, FootstepSet steps, FootstepParams params = {});
  FootstepGraph(const world::World&&, const robot::Robot&, FootstepSet, FootstepParams = {}) = delete;  // dangling
  ~FootstepGraph() override;

  /// Places the robot standing at (x, y) facing yaw, feet nominal_width apart
  /// on the highest surface within [z - 0.3, z + 0.3], `first` moving first.
  [[nodiscard]] StartResult add_start(double x, double y, double z, double yaw, Foot first = Foot::Left);
  /// add_start with the first moving foot chosen: the left, unless the left-first stance has no valid step and
  /// the right-first one has. Beside a wall the weight shift onto the wall-side sole moves the body into the wall
  /// (the sway of check_step), so every step of the other foot fails there: that foot has to stand while the
  /// wall-side one moves first. Without this the start was a proven no_solution after one expansion
  /// (bench_industrial's seed-1 starts 7, 159, 180, 188, 201 and 212 to goal2). The planners start here.
  [[nodiscard]] StartResult add_start_movable(double x, double y, double z, double yaw);
  /// Whether state s has at least one valid step (its candidates evaluated in order until one is an edge).
  [[nodiscard]] bool has_step(StateId s) const;
  /// Registers an explicit stance (snapped to the lattice); checks it like add_start.
  [[nodiscard]] StartResult add_stance(const FootPose& left, const FootPose& right, Foot next);

  [[nodiscard]] FootstepState state(StateId s) const;

  /// The constraints Q on one step of `moving` from `from` to `to` with the
  /// other foot at `stance` (on stance_surface); `to` must carry its surface's height.
  [[nodiscard]] StepCheck check_step(const FootPose& stance, Foot moving, const FootPose& from, const FootPose& to,
                                     world::WorldQueryContext& ctx) const;
  /// The constraints on a stance (both feet standing): support, gap, widths, volumes.
  [[nodiscard]] StepCheck check_stance(const FootPose& left, const FootPose& right,
                                       world::WorldQueryContext& ctx) const;
  /// The cost of a step of a foot from `from` to `to`.
  [[nodiscard]] double step_cost(const FootPose& from, const FootPose& to) const;

  // Graph
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] double min_edge_cost() const override { return steps_.costs.step; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const world::World& world() const noexcept { return world_; }
  [[nodiscard]] const world::Scene& scene() const noexcept { return world_.scene(); }
  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return world_.surfaces(); }
  /// Whether a sole at `pose` on support surface `surface` (into surfaces()) stands on a stair tread turned more
  /// than max_rotation from the flight's climbing direction and from its reverse (StepCheck::Askew).
  [[nodiscard]] bool askew_on_tread(const FootPose& pose, std::size_t surface) const;
  /// Whether support surface `surface` (into surfaces()) is a stair tread.
  [[nodiscard]] bool on_stairs(std::size_t surface) const;
  [[nodiscard]] const robot::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const FootstepSet& footsteps() const noexcept { return steps_; }
  [[nodiscard]] const FootstepParams& params() const noexcept { return params_; }
  [[nodiscard]] const BodyVolumes& volumes() const noexcept { return volumes_; }

  /// The world query context inside a GraphContext made by make_context().
  [[nodiscard]] static world::WorldQueryContext& world_context(GraphContext& ctx);

 private:
  class Context;
  [[nodiscard]] FootPose unpack(std::int32_t ix, std::int32_t iy, std::int16_t th, std::uint16_t surface) const;
  [[nodiscard]] std::optional<world::SupportHit> support_of(const FootPose& at, double z_min, double z_max) const;
  /// What check_step found about the parts of a step that depend only on the state (the stance and the moving
  /// foot's old pose `from`), per thread (in the GraphContext): the candidates of one state share them, so the
  /// stance's support query, its leg column and the sway's body box run once per state instead of once per
  /// candidate. Keyed by the two poses (exact comparison); -1 unknown, 0 clear, 1 hit.
  struct StanceMemo {
    bool valid = false;
    FootPose stance;
    FootPose from;
    bool support_known = false;
    std::optional<world::SupportHit> support;
    int column = -1;
    int sway = -1;
  };
  /// check_step(); `to_hit`: the support of `to` when the caller has it (the same query), `memo`: see StanceMemo.
  [[nodiscard]] StepCheck check_step_impl(const FootPose& stance, Foot moving, const FootPose& from, const FootPose& to,
                                          const world::SupportHit* to_hit, StanceMemo* memo,
                                          world::WorldQueryContext& ctx) const;
  /// The leg columns of both feet and the body box between them; `a_column`: the known answer for a's column
  /// (-1 unknown, 0 clear, 1 hit), set when unknown.
  [[nodiscard]] bool volumes_clear(const FootPose& a, const FootPose& b, world::WorldQueryContext& ctx, StepCheck& why,
                                   int* a_column = nullptr) const;
  /// Whether the soles at `a` and `b` are closer than foot_gap (polygon distance; a disk test first).
  [[nodiscard]] bool soles_too_close(const FootPose& a, const FootPose& b) const;
  /// Whether the body's parts in `frame` hit the world (BodyVolumes: the box first, then its parts).
  [[nodiscard]] bool body_parts_hit(const Eigen::Isometry3d& frame, world::WorldQueryContext& ctx) const;
  /// Whether the box with corners lo, hi in `frame` hits the world (by params_.volume_checks); an empty box never.
  [[nodiscard]] bool box_hits(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              world::WorldQueryContext& ctx) const;

  const world::World& world_;
  const robot::Robot& robot_;
  FootstepSet steps_;
  FootstepParams params_;
  BodyVolumes volumes_;
  std::vector<double> surface_heights_;
  const world::DistanceField* field_ = nullptr;  // world_.field() when params_.volume_checks is Field
  Eigen::Vector2d sole_centre_{0.0, 0.0};        // the sole's vertex centroid (sole frame) ...
  double sole_radius_ = 0.0;                     // ... and a radius about it holding every vertex
};

}  // namespace mrmha::footstep
