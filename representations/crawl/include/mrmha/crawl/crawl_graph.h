#pragma once
// CrawlGraph: the crawl representation of thesis 2.5.3 as a search graph over
// a world (world::World) for a robot in its crawling posture (posture.h); the
// world and the robot are borrowed and must outlive the graph. The lattice,
// the primitives, the constraints and the costs in full: docs/crawl.md.
// State: the COM frame's pose (x, y, theta) on a lattice (CrawlParams) and the
// support surface it is on (z = its height). Candidate k (Graph::costly_edges)
// is primitive k, snapped to the lattice (a move that snaps onto its start is
// dropped); it is an edge when all contacts are on one surface within
// max_rise, the move is within the limits, and the body box at the new pose
// and the move's swept volume are clear (check_move()). Cost: costs.move +
// costs.distance (>= 1) x the COM's 3D travel + costs.turn per radian, so at
// least the distance travelled (the anchor's proof, heuristics.h).
// Threads: successors()/evaluate_candidate() may run on several threads, each
// with its own context (make_context()); states are registered in a
// ConcurrentStateRegistry (ids dense, thread-safe).
// Errors: std::invalid_argument for invalid params or a posture without contacts.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/types.h"
#include "mrmha/engine/lazy_graph.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/world.h"

namespace mrmha::robot {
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
  /// The body box and swept volumes against the World's distance field (Field, the default: conservative,
  /// never clear where FCL collides) or FCL boxes (Fcl; world/world.h, docs/crawl.md).
  world::VolumeChecks volume_checks = world::VolumeChecks::Field;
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

/// A crawl pose on the lattice, as the registry keeps it.
struct PackedCrawlPose {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int16_t th = 0;
  std::uint16_t surface = 0;
  friend bool operator==(const PackedCrawlPose&, const PackedCrawlPose&) = default;
};
struct PackedCrawlPoseHash {
  std::size_t operator()(const PackedCrawlPose& p) const noexcept;
};

class CrawlGraph final : public LazyGraph<PackedCrawlPose, PackedCrawlPoseHash> {
 public:
  /// Borrows `world` and `robot` (both must outlive the graph). Throws
  /// std::invalid_argument for invalid
  /// params (resolution and headings > 0; every primitive moves and turns by a
  /// whole number of headings; the limits admit every primitive after snapping;
  /// costs.move > 0, costs.turn >= 0; sweep_samples >= 1) or a posture without contacts.
  CrawlGraph(const world::World& world, const robot::Robot& robot, CrawlPosture posture, CrawlParams params = {});
  CrawlGraph(const world::World&&, const robot::Robot&, CrawlPosture, CrawlParams = {}) = delete;  // would dangle
  ~CrawlGraph() override;

  /// Places the posture at (x, y) facing yaw (snapped to the lattice) on the
  /// highest surface within [z - 0.3, z + 0.3] that holds all its contacts.
  [[nodiscard]] CrawlStartResult add_start(double x, double y, double z, double yaw);

  [[nodiscard]] CrawlState state(StateId s) const;
  /// The states of a path.
  [[nodiscard]] std::vector<CrawlState> states(const std::vector<StateId>& path) const;
  /// The moves of a path, with costs and whether the crawl controller executes them (always).
  [[nodiscard]] std::vector<CrawlMove> moves(const std::vector<StateId>& path) const;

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
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] double min_edge_cost() const override { return params_.costs.move; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const world::World& world() const noexcept { return world_; }
  [[nodiscard]] const world::Scene& scene() const noexcept { return world_.scene(); }
  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return world_.surfaces(); }
  [[nodiscard]] const robot::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const CrawlPosture& posture() const noexcept { return posture_; }
  [[nodiscard]] const CrawlParams& params() const noexcept { return params_; }

  /// The world query context inside a GraphContext made by make_context().
  [[nodiscard]] static world::WorldQueryContext& world_context(GraphContext& ctx);

 private:
  [[nodiscard]] CrawlPose unpack(const PackedCrawlPose& p) const;
  /// Limits, body box and swept volume of a move whose target is supported.
  [[nodiscard]] CrawlCheck check_move_body(const CrawlPose& from, const CrawlPose& to,
                                           world::WorldQueryContext& ctx) const;
  /// Whether the box [lo, hi] given in `frame` hits the world.
  [[nodiscard]] bool box_hits(const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                              world::WorldQueryContext& ctx) const;

  const world::World& world_;
  const robot::Robot& robot_;
  CrawlPosture posture_;
  CrawlParams params_;
  std::vector<int> turn_steps_;  // dtheta of each primitive in headings
  double corner_radius_ = 0.0;   // largest x-y distance of a body box corner from the COM frame's origin
  const world::DistanceField* field_ = nullptr;  // world_.field() when params_.volume_checks is Field
};

}  // namespace mrmha::crawl
