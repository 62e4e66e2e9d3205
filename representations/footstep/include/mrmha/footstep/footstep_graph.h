#pragma once
// FootstepGraph: the bipedal footstep representation of thesis 2.5.3 as a
// search graph over a scene (world::Scene) for a robot (humanoid::Robot).
//
// State: the pose (x, y, theta) of each foot on a lattice (FootstepParams:
// `resolution` metres, `headings` headings per turn), the surface each stands
// on (its height is the surface's), and which foot moves next. States are
// discovered lazily and registered under a lock (see Threads below).
//
// Successors: for each primitive of the FootstepSet, the moving foot is put at
// stance (+) (dx, +-dy, +-dtheta) (mirrored for the right foot), snapped to
// the lattice; if no surface supports it there, it is moved along the stance
// heading by up to FootstepSet::snap_window in lattice steps (nearest first)
// until one does. The step is valid when it satisfies the controller
// constraints Q (check_step()):
//   * the sole polygon is fully on one horizontal surface (SupportSurfaces);
//   * in the stance foot's frame: |dx| <= max_length, dy (towards the moving
//     foot's side) in [min_width, max_width], |dtheta| <= max_rotation, toe-in
//     (dtheta towards the stance foot) <= max_toe_in; the new
//     surface at most max_step_up above and max_step_down below the stance's;
//   * the soles keep foot_gap apart (never overlap);
//   * the volumes of the robot (BodyVolumes, measured from the robot model at
//     its nominal pose) clear the world: each leg's column above its sole up to
//     the knee, the body above the knees, and the swing volume of the moving
//     foot (the rectangle around its old and new soles from the higher surface
//     up by the swing height). Fast mode: boxes against the FCL world.
// Cost: costs.step + the 3D distance the moving foot travels + costs.up per
// metre climbed / costs.down per metre descended.
//
// Candidates (Graph::costly_edges): candidate k is primitive k; each is
// checked independently, so the parallel planners check one expansion's
// steps concurrently.
//
// Threads: successors()/evaluate_candidate() may run on several threads at
// once, each with its own context (make_context(): a world query context).
// New states are registered under a std::shared_mutex (lookups shared,
// insertions exclusive); state() copies under the shared lock.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/types.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::humanoid {
class Robot;
}

namespace mrmha::footstep {

struct FootstepParams {
  double resolution = 0.005;  // lattice spacing of foot positions, metres (<= tread run - sole length)
  int headings = 16;          // foot headings per full turn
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
  double column_inset = 0.005;     // leg columns are this much narrower than the sole per side (measured: at 0.02 a
                                   // foot whose toe overlaps a pipe by 1-2 cm passed, and its exact mesh hits it)
  Eigen::Vector3d body_min{0.0, 0.0, 0.0};  // body box (everything above the knees) in the stance frame:
  Eigen::Vector3d body_max{0.0, 0.0, 0.0};  // x forward, y left, origin midway between the soles on the higher surface
};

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
};

/// How a start pose was placed.
enum class StartStatus { Ok, Unsupported, InCollision };
struct StartResult {
  StartStatus status = StartStatus::Ok;
  StateId id;           // valid when Ok
  FootstepState state;  // the placed feet (also when not Ok, as far as placed)
  std::string message;  // why not Ok
};

class FootstepGraph final : public Graph {
 public:
  /// Builds the collision world and support surfaces of `scene` and measures
  /// the robot's volumes; `robot` must outlive the graph. Throws
  /// std::invalid_argument for an invalid scene, set or params.
  FootstepGraph(const world::Scene& scene, const humanoid::Robot& robot, FootstepSet steps, FootstepParams params = {});
  ~FootstepGraph() override;

  /// Places the robot standing at (x, y) facing yaw, feet nominal_width apart
  /// on the highest surface within [z - 0.3, z + 0.3], `first` moving first.
  [[nodiscard]] StartResult add_start(double x, double y, double z, double yaw, Foot first = Foot::Left);
  /// Registers an explicit stance (snapped to the lattice); checks it like add_start.
  [[nodiscard]] StartResult add_stance(const FootPose& left, const FootPose& right, Foot next);

  [[nodiscard]] FootstepState state(StateId s) const;
  /// Forgets every registered state (their ids become invalid), so a new plan
  /// starts from an empty registry and planners' side tables stay as small
  /// as that plan. Must not run while a search uses the graph.
  void clear_states();
  [[nodiscard]] std::size_t state_count() const;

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
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] std::size_t state_capacity() const override;
  [[nodiscard]] bool is_valid_state(StateId s) const override;
  [[nodiscard]] double min_edge_cost() const override { return steps_.costs.step; }
  [[nodiscard]] bool costly_edges() const override { return true; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const world::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const world::CollisionWorld& world() const noexcept { return *world_; }
  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return surfaces_; }
  [[nodiscard]] const humanoid::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const FootstepSet& footsteps() const noexcept { return steps_; }
  [[nodiscard]] const FootstepParams& params() const noexcept { return params_; }
  [[nodiscard]] const BodyVolumes& volumes() const noexcept { return volumes_; }
  /// Records every state whose successors are generated (candidate 0 is
  /// evaluated once per expansion), for drawings. Off by default.
  void set_expansion_recording(bool on);
  /// The recorded states since the last call, and clears them.
  [[nodiscard]] std::vector<StateId> take_expanded();

  /// The world query context inside a GraphContext made by make_context().
  [[nodiscard]] static world::WorldQueryContext& world_context(GraphContext& ctx);

  struct Packed {
    std::int32_t lx = 0, ly = 0, rx = 0, ry = 0;
    std::int16_t lth = 0, rth = 0;
    std::uint16_t ls = 0, rs = 0;
    std::uint8_t next = 0;
    friend bool operator==(const Packed&, const Packed&) = default;
  };
  struct PackedHash {
    std::size_t operator()(const Packed& p) const noexcept;
  };

 private:
  [[nodiscard]] FootPose unpack(std::int32_t ix, std::int32_t iy, std::int16_t th, std::uint16_t surface) const;
  [[nodiscard]] StateId intern(const Packed& p);
  [[nodiscard]] StateId intern_shared(const Packed& p) const;  // registers under the lock (logically const)
  [[nodiscard]] std::optional<world::SupportHit> support_of(const FootPose& at, double z_min, double z_max) const;
  [[nodiscard]] bool volumes_clear(const FootPose& a, const FootPose& b, world::WorldQueryContext& ctx,
                                   StepCheck& why) const;

  world::Scene scene_;
  std::unique_ptr<world::CollisionWorld> world_;
  world::SupportSurfaces surfaces_;
  const humanoid::Robot& robot_;
  FootstepSet steps_;
  FootstepParams params_;
  BodyVolumes volumes_;
  std::vector<double> surface_heights_;

  std::atomic<bool> record_{false};
  mutable std::mutex expanded_mutex_;
  mutable std::vector<StateId> expanded_;

  mutable std::shared_mutex registry_mutex_;
  mutable std::vector<Packed> states_;
  mutable std::unordered_map<Packed, std::uint32_t, PackedHash> index_;
};

}  // namespace mrmha::footstep
