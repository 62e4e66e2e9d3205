#pragma once
// CrawlGraph: the crawl representation of thesis 2.5.3 as a search graph over
// a scene (world::Scene) for a robot in its crawling posture (posture.h).
//
// State: the pose (x, y, theta) of the COM frame of the posture on a lattice
// (CrawlParams: `resolution` metres, default 0.05; `headings` per turn,
// default 16) and the support surface it is on (world::SupportSurfaces; the
// frame's z is that surface's height). States are discovered lazily and
// registered under a lock (see Threads below).
//
// Successors: for each primitive (dx, dy, dtheta) of CrawlParams::primitives
// (in the COM frame: dx forward, dy left, dtheta counter-clockwise; defaults:
// forward 0.1 and 0.2 m, back 0.1, sideways 0.1 both ways, turns of 22.5
// degrees in place and with a forward move of 0.1, both ways), the target
// position is snapped to the lattice (the move executed is the snapped one:
// at a heading off the axes a 0.1 m forward move may drift sideways by up to
// resolution / sqrt(2)) and the heading moves by dtheta (a whole number of
// lattice headings). A move that snaps onto its own start is no move and is
// dropped. The move is valid when it satisfies the crawl controller's
// constraints (check_move()):
//   * every ground contact of the posture (its hands' and knees' points,
//     posture.h) at the new pose is on one support surface
//     (SupportSurfaces::support_at, all four finding the same surface) within
//     limits.max_rise of the old surface's height: the new z is its height;
//   * the move stays within the controller's limits (limits.max_step of
//     planar travel of the COM, limits.max_turn of heading change);
//   * the posture's body box (posture.h) at the new pose is clear of the world
//     (fast mode: world::CollisionWorld::box_collides);
//   * the swept volume of the move is clear: for a move without turning, the
//     box in the old pose's frame stretched over the move (it contains the
//     swept box exactly); for a turn, the box at CrawlParams::sweep_samples + 1
//     poses along the move (position and heading interpolated linearly),
//     each grown in x and y by delta / 2 with delta = (planar travel + R *
//     |dtheta|) / sweep_samples, R = the box's largest corner radius about the
//     COM: every point of the body travels at most delta between two samples,
//     so each of its positions is within delta / 2 of one of them.
// Cost: costs.move (> 0) + costs.distance (>= 1) x the 3D distance the COM frame's origin travels +
// costs.turn * |dtheta|, so every cost is at least the distance travelled
// (the anchor heuristic's consistency rests on that: heuristics.h).
// Executable by the crawl controller: every move of this graph is (the crawl
// controller tracks COM moves of the rigid posture); moves() records it.
//
// Candidates (Graph::costly_edges): candidate k is primitive k, each checked
// independently, so the parallel planners check one expansion's moves concurrently.
//
// Threads: successors()/evaluate_candidate() may run on several threads at
// once, each with its own context (make_context(): a world query context).
// New states are registered under a std::shared_mutex (lookups shared,
// insertions exclusive); state() copies under the shared lock.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/types.h"
#include "mrmha/engine/graph.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::humanoid {
class Robot;
}

namespace mrmha::crawl {

/// A move of the COM frame in its own frame: dx forward, dy left, dtheta counter-clockwise.
struct CrawlPrimitive {
  double dx = 0.0;
  double dy = 0.0;
  double dtheta = 0.0;
};

/// Forward 0.1 and 0.2, back 0.1, left and right 0.1, turns of +-22.5 degrees
/// in place and with 0.1 forward (22.5 degrees = one heading of 16).
[[nodiscard]] std::vector<CrawlPrimitive> default_crawl_primitives();

struct CrawlCosts {
  double move = 0.1;      // per move (> 0: the planners' positive lower bound on edge costs)
  double turn = 0.3;      // per radian of heading change
  double distance = 1.0;  // per metre the COM frame's origin travels (>= 1: the anchor's proof needs cost >= distance)
};

/// The crawl controller's limits on one move (checked by the graph and by the validator).
struct CrawlLimits {
  double max_step = 0.25;  // planar travel of the COM, metres (0.2 + the lattice snapping)
  double max_turn = 0.40;  // heading change, radians (22.5 degrees = 0.393)
  double max_rise = 0.02;  // height change of the support surface, metres
};

struct CrawlParams {
  double resolution = 0.05;  // lattice spacing of the COM position, metres
  int headings = 16;         // headings per full turn
  std::vector<CrawlPrimitive> primitives = default_crawl_primitives();
  CrawlCosts costs;
  CrawlLimits limits;
  int sweep_samples = 8;  // intervals along a turning move for its swept volume
};

enum class CrawlCheck {
  Ok,
  Unsupported,     // a contact has no support surface under it (within max_rise)
  MixedSupport,    // the contacts are on different support surfaces
  TooFar,          // planar travel > max_step
  TooMuchTurn,     // |dtheta| > max_turn
  TooHigh,         // the surface more than max_rise above or below the old one
  BodyCollision,   // the body box hits the world
  SweepCollision,  // the swept volume of the move hits the world
};
[[nodiscard]] const char* to_string(CrawlCheck c) noexcept;

struct CrawlState {
  CrawlPose pose;
  std::size_t surface = 0;  // into SupportSurfaces::surfaces()
};

/// One move of a plan, as the crawl controller receives it.
struct CrawlMove {
  CrawlState from;
  CrawlState to;
  double cost = 0.0;
  bool controller_executable = true;  // the crawl controller executes every crawl move
};

enum class CrawlStartStatus { Ok, Unsupported, InCollision };
struct CrawlStartResult {
  CrawlStartStatus status = CrawlStartStatus::Ok;
  StateId id;        // valid when Ok
  CrawlState state;  // the snapped pose (also when not Ok)
  std::string message;
};

class CrawlGraph final : public Graph {
 public:
  /// Builds the collision world and support surfaces of `scene`; `robot` must
  /// outlive the graph. Throws std::invalid_argument for an invalid scene,
  /// params (resolution and headings > 0; every primitive moves and turns by a
  /// whole number of headings; the limits admit every primitive after snapping;
  /// costs.move > 0, costs.turn >= 0; sweep_samples >= 1) or a posture without contacts.
  CrawlGraph(const world::Scene& scene, const humanoid::Robot& robot, CrawlPosture posture, CrawlParams params = {});
  ~CrawlGraph() override;

  /// Places the posture at (x, y) facing yaw (snapped to the lattice) on the
  /// highest surface within [z - 0.3, z + 0.3] that holds all its contacts.
  [[nodiscard]] CrawlStartResult add_start(double x, double y, double z, double yaw);

  [[nodiscard]] CrawlState state(StateId s) const;
  /// The states of a path.
  [[nodiscard]] std::vector<CrawlState> states(const std::vector<StateId>& path) const;
  /// The moves of a path, with costs and whether the crawl controller executes them (always).
  [[nodiscard]] std::vector<CrawlMove> moves(const std::vector<StateId>& path) const;
  /// Forgets every registered state (ids become invalid). Not during a search.
  void clear_states();
  [[nodiscard]] std::size_t state_count() const;

  /// The support of the posture at (x, y, yaw): the surface within [z_min,
  /// z_max] under all contacts (nullopt with `why` Unsupported or MixedSupport).
  [[nodiscard]] std::optional<world::SupportHit> support(const CrawlPose& pose, double z_min, double z_max,
                                                         CrawlCheck* why = nullptr) const;
  /// The constraints on a state: support at its own height, body box clear.
  [[nodiscard]] CrawlCheck check_pose(const CrawlPose& pose, world::WorldQueryContext& ctx) const;
  /// The constraints on a move from `from` to `to` (both with their surface heights).
  [[nodiscard]] CrawlCheck check_move(const CrawlPose& from, const CrawlPose& to, world::WorldQueryContext& ctx) const;
  /// The cost of a move.
  [[nodiscard]] double move_cost(const CrawlPose& from, const CrawlPose& to) const;
  /// Whether the crawl controller can execute the move: always (recorded in moves()).
  [[nodiscard]] static bool controller_executable(const CrawlPose& /*from*/, const CrawlPose& /*to*/) { return true; }

  // Graph
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] std::size_t state_capacity() const override;
  [[nodiscard]] bool is_valid_state(StateId s) const override;
  [[nodiscard]] double min_edge_cost() const override { return params_.costs.move; }
  [[nodiscard]] bool costly_edges() const override { return true; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const world::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const world::CollisionWorld& world() const noexcept { return *world_; }
  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return surfaces_; }
  [[nodiscard]] const humanoid::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const CrawlPosture& posture() const noexcept { return posture_; }
  [[nodiscard]] const CrawlParams& params() const noexcept { return params_; }

  /// The world query context inside a GraphContext made by make_context().
  [[nodiscard]] static world::WorldQueryContext& world_context(GraphContext& ctx);

  struct Packed {
    std::int32_t x = 0;
    std::int32_t y = 0;
    std::int16_t th = 0;
    std::uint16_t surface = 0;
    friend bool operator==(const Packed&, const Packed&) = default;
  };
  struct PackedHash {
    std::size_t operator()(const Packed& p) const noexcept;
  };

 private:
  [[nodiscard]] CrawlPose unpack(const Packed& p) const;
  [[nodiscard]] StateId intern(const Packed& p) const;  // registers under the lock (logically const)
  /// Limits, body box and swept volume of a move whose target is supported.
  [[nodiscard]] CrawlCheck check_move_body(const CrawlPose& from, const CrawlPose& to,
                                           world::WorldQueryContext& ctx) const;
  /// Whether the box [lo, hi] given in `frame` hits the world.
  [[nodiscard]] bool box_hits(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              world::WorldQueryContext& ctx) const;

  world::Scene scene_;
  std::unique_ptr<world::CollisionWorld> world_;
  world::SupportSurfaces surfaces_;
  const humanoid::Robot& robot_;
  CrawlPosture posture_;
  CrawlParams params_;
  std::vector<int> turn_steps_;  // dtheta of each primitive in headings
  double corner_radius_ = 0.0;   // largest x-y distance of a body box corner from the COM frame's origin

  mutable std::shared_mutex registry_mutex_;
  mutable std::vector<Packed> states_;
  mutable std::unordered_map<Packed, std::uint32_t, PackedHash> index_;
};

}  // namespace mrmha::crawl
