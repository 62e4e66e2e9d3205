#pragma once
// FullBodyGraph: the full-body humanoid representation of thesis 2.5.3
// ("Humanoid Representation (Stepping)") as a search graph inside a Tunnel
// (tunnel.h), over a borrowed world::World and robot::Robot (both must
// outlive the graph). Everything below in full, with the numbers:
// docs/fullbody.md.
//
// State: the floating base (x, y, z, roll, pitch, yaw; Z-Y-X Euler angles)
// and every joint of the robot model, on a lattice (base position every
// FullBodyParams::position_resolution metres, base angles and joints every
// angle_resolution radians), plus its contacts: the tunnel stance it is at
// and whether the moving foot of that step is in the air (swinging). Feet in
// contact are at the stance's footholds; the configuration is a function of
// the lattice point (decode()), so a state is its lattice point.
//
// Motion primitives (candidates, Graph::costly_edges):
//  * base deltas: +-d along world x, y, z and +-a in roll, pitch, yaw, the
//    contact feet held at their footholds and a swinging foot at its world
//    pose by limb IK;
//  * swing-foot deltas (swinging): +-d along the step (the x-y direction from
//    the foot's old foothold to its new one), across it, up, and +-a of yaw,
//    solved by the swing leg's IK (the sole's orientation kept);
//  * joint deltas: +-a on each joint of the arms and the torso, and of the
//    swinging leg (no IK);
//  * break a contact (double support, stance i < n): lift the moving foot of
//    step i lift_height straight up (single support on the other foot);
//  * make a contact (swinging): place the swinging foot at the next foothold
//    when its sole is within the place window above it (stance i + 1); when
//    the leg cannot reach it from there, with the base lowered by the first
//    of place_drops from which both legs reach it.
// Every edge is checked at every interpolated configuration
// (trajectory.h's Interpolation), the end state included: joint limits;
// world and self collision, first on the sphere sets against the world's
// distance field when FullBodyParams::field is set (CollisionMode::Spheres:
// free there is free in exact mode, robot.h), then in fast mode, a fast-mode
// hit confirmed in exact mode (feet in contact are exempt from the
// world: their footholds are checked once, in exact mode, by the tracker,
// and on a tight foothold at every configuration; a foot leaving or
// reaching its foothold - its sole frame over the foothold's sole polygon,
// at most 0.12 m above it - is checked alone in exact mode raised by
// sole_clearance); quasi-static stability (COM over the support polygon of
// the contacts' footholds by stability_margin + slide_tolerance, so by
// stability_margin over the soles where they are); contact feet within
// slide_tolerance of their footholds and no sole corner more than
// sole_clearance - 0.5 mm below its foothold (so the foot raised by
// sole_clearance is clear of the surface); a swinging foot at least swing_clearance from the world
// (the field's lower bound, else the fast geometry's distance) except while it leaves or reaches its foothold; the end
// state inside the tunnel.
// Cost of an edge: its primitive's cost (primitive_cost; contact_cost for
// making or breaking a contact) + com_weight x the COM's travel (metres,
// between the end states). The full-body anchor's proof rests on it
// (heuristics.h).
//
// Threads: successors()/evaluate_candidate() may run on several threads,
// each with its own context (make_context()); states are registered in a
// ConcurrentStateRegistry (ids dense, thread-safe).
// Errors: std::invalid_argument for bad params, a tunnel without steps or a
// robot with more than kMaxJoints joints or without two feet.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/lazy_graph.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/world.h"

namespace mrmha::fullbody {

/// The most joints (Configuration::joints) a robot may have here.
inline constexpr std::size_t kMaxJoints = 64;

/// The IK options of the graph: IkOptions{} without restarts (the seed is the
/// parent state, a few millimetres away) and 30 iterations.
[[nodiscard]] inline robot::IkOptions default_fullbody_ik() {
  robot::IkOptions o;
  o.max_restarts = 0;
  o.max_iterations = 30;
  return o;
}

struct FullBodyParams {
  // The lattice.
  double position_resolution = 0.001;  // metres (base position)
  double angle_resolution = 0.001;     // radians (base angles, joints)
  // The primitives (every magnitude in each direction).
  std::vector<double> base_steps = {0.02, 0.06};   // metres
  std::vector<double> base_turns = {0.05};         // radians
  std::vector<double> swing_steps = {0.03, 0.09};  // metres
  std::vector<double> swing_turns = {0.1};         // radians
  std::vector<double> joint_steps = {0.1};         // radians
  bool arm_joint_deltas = true;                    // joint deltas on the arms
  bool torso_joint_deltas = true;                  // ... on the torso joints
  bool leg_joint_deltas = true;                    // ... on the swinging leg
  double lift_height = 0.05;                       // metres: breaking a contact lifts the sole this much
  double place_height = 0.10;                      // make a contact from at most this above the foothold (and from
                                                   // at most sole_clearance - 0.5 mm below it)
  double place_xy = 0.05;                          // ... at most this far in x-y
  double place_yaw = 0.15;                         // ... with the yaw at most this far
  /// When the swing leg cannot reach the foothold, make the contact with the base lowered by the first of
  /// these (metres) from which both legs reach (the stance leg held by IK).
  std::vector<double> place_drops = {0.02, 0.04, 0.06};
  // The checks.
  Interpolation interpolation;
  double stability_margin = 0.02;  // metres
  double slide_tolerance = 0.003;  // metres: a contact foot's sole frame from its foothold
  double slide_angle = 0.02;       // radians
  double swing_clearance = 0.01;   // metres
  double sole_clearance = 0.002;   // metres
  // The costs.
  double primitive_cost = 0.05;  // > 0
  double contact_cost = 0.5;     // > 0
  double com_weight = 1.0;       // per metre of COM travel, >= 0
  robot::IkOptions ik = default_fullbody_ik();
  /// Borrowed, optional: the distance field of the graph's world (world/distance_field.h, built from
  /// world.collision()), which must outlive the graph. When set, every configuration is checked on the
  /// robot's sphere sets against it first (CollisionMode::Spheres, conservative: what it shows free is
  /// free in exact mode), and only what it cannot show free goes to the fast and exact checks; the edges
  /// are those of the unset field (docs/fullbody.md). track_plan, track_multiplan and adaptive_plan set
  /// it to the World's field (World::field()) when it is null.
  const world::DistanceField* field = nullptr;
  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// What the heuristics need of a state, computed once when it is registered.
struct StateFeatures {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  double base_yaw = 0.0;
  std::array<Eigen::Vector4d, 2> soles{};  // left, right sole frames: x, y, z, yaw
};

/// A state of the graph on its lattice; features are not part of the key.
struct PackedBody {
  std::uint16_t stance = 0;
  std::uint8_t swinging = 0;
  std::array<std::int32_t, 6> base{};             // x, y, z (position_resolution), roll, pitch, yaw (angle_resolution)
  std::array<std::int16_t, kMaxJoints> joints{};  // angle_resolution
  StateFeatures features;
  friend bool operator==(const PackedBody& a, const PackedBody& b) noexcept {
    return a.stance == b.stance && a.swinging == b.swinging && a.base == b.base && a.joints == b.joints;
  }
};
struct PackedBodyHash {
  std::size_t operator()(const PackedBody& p) const noexcept;
};

/// A state as a configuration.
struct FullBodyState {
  std::size_t stance = 0;
  bool swinging = false;
  robot::Configuration q;
  StateFeatures features;
};

/// The kinds of primitives, for statistics and output.
/// Transfer: not a primitive of the graph but FullBodyGraph::transfer's double-support motion between two
/// windows of a tracked segment (tracker.h). Snap: an edge of an extra candidate (ExtraCandidates: the
/// macro-actions' snap actions).
enum class PrimitiveKind : std::uint8_t { Base, Swing, Joint, Break, Make, Transfer, Snap };
/// How many kinds there are (PrimitiveKind's values are 0 .. kPrimitiveKinds - 1).
inline constexpr std::size_t kPrimitiveKinds = 7;
[[nodiscard]] const char* to_string(PrimitiveKind k) noexcept;

/// Why foot `foot` cannot stand at `pose`, or empty when it can: no support surface holds its whole sole
/// (within footstep::kGoalHeightTolerance of its z), or its exact geometry, raised by `clearance`, hits the
/// world ("the foot hits staircase 'flight' step 3 (exact geometry, 0.002 m above its sole)").
[[nodiscard]] std::string foothold_problem(const world::World& world, const robot::Robot& robot, footstep::Foot foot,
                                           const footstep::FootPose& pose, double clearance,
                                           world::WorldQueryContext& wctx);

/// q with the robot description's tracking_joints set (the tracking phase's
/// start posture, e.g. Atlas's forearms raised clear of the thighs).
[[nodiscard]] robot::Configuration with_tracking_posture(const robot::Robot& robot, robot::Configuration q);

/// Extra successor candidates of the graph's states (docs/fullbody.md, "Extra candidates"; the macro-actions'
/// snap actions, docs/macro_actions.md): target configurations in the state's own phase (the same stance and
/// contacts: no contact is made or broken, so the anchor's proof holds, heuristics.h). A target far from the
/// state is not reached along one straight interpolation, which would let the contact feet slide: the edge is
/// a held motion (extra_motion(): waypoints every 0.02 m / 0.05 rad, the base, the arm and torso joints and a
/// swinging sole interpolated, the legs by IK, the contact feet at their footholds), and every edge between
/// its waypoints is checked as a primitive's edge: joint limits (a target beyond them by more than 1e-6 rad is
/// refused), every interpolated configuration in the search's collision mode with its stability, contact and
/// clearance rules, each waypoint inside the tunnel; the target is snapped to the lattice first. Its cost is
/// the sum of its edges' (primitive_cost + com_weight x the COM's travel each). Thread-safe: target() is
/// called from the search's workers.
class ExtraCandidates {
 public:
  virtual ~ExtraCandidates() = default;
  /// How many candidates every state of a phase (swinging or not) has.
  [[nodiscard]] virtual std::size_t count(bool swinging) const = 0;
  /// Candidate k (< count(swinging)) of a state at `stance` with configuration q and features f: its target in
  /// *target (same robot; the stance's contact feet where they must stand); false when it has none.
  [[nodiscard]] virtual bool target(std::size_t stance, bool swinging, const robot::Configuration& q,
                                    const StateFeatures& f, std::size_t k, robot::Configuration& target) const = 0;
};

struct FullBodyStart {
  bool ok = false;
  StateId id;
  robot::Configuration q;  // the start configuration (on the lattice when ok)
  std::string message;     // why not ok
};

class FullBodyGraph final : public LazyGraph<PackedBody, PackedBodyHash> {
 public:
  FullBodyGraph(const world::World& world, const robot::Robot& robot, Tunnel tunnel, FullBodyParams params = {});
  FullBodyGraph(const world::World&&, const robot::Robot&, Tunnel, FullBodyParams = {}) = delete;  // dangling
  ~FullBodyGraph() override;

  /// The start in double support at stance 0 from a configuration standing
  /// on its footholds (e.g. footstep::lift_stance's): snapped to the lattice
  /// and checked like an edge's end state.
  [[nodiscard]] FullBodyStart add_start(const robot::Configuration& q);

  [[nodiscard]] FullBodyState state(StateId s) const;
  /// Double support at the last stance.
  [[nodiscard]] bool is_goal(StateId s) const;
  [[nodiscard]] const StateFeatures& features_of(const PackedBody& p) const noexcept { return p.features; }
  [[nodiscard]] StateFeatures features(StateId s) const { return packed(s).features; }
  /// A copy of the lattice point of `s` (with its features): one registry lookup.
  [[nodiscard]] PackedBody lattice_point(StateId s) const { return packed(s); }
  [[nodiscard]] std::size_t stance_of(StateId s) const { return packed(s).stance; }
  [[nodiscard]] bool swinging(StateId s) const { return packed(s).swinging != 0; }
  /// The configuration of a lattice point.
  [[nodiscard]] robot::Configuration decode(const PackedBody& p) const;
  /// A motion in double support at stance 0 from `from` to `to` (both standing on its footholds, e.g. where
  /// a window of the segment ended and a fresh lift of that stance): waypoints every max_step_translation of
  /// base travel and max_step_angle of base rotation or joint change, base and the arm and torso joints
  /// interpolated (translation and joints linearly, orientation by slerp), the legs by IK holding both feet at
  /// their footholds; every edge between waypoints checked as the graph's edges are (interpolated
  /// configurations, the end included, and the tunnel). Returns the waypoints after `from`, `to` last, and
  /// the cost of each edge (primitive_cost + com_weight x COM travel); empty when a check fails (why in *why).
  struct Transfer {
    std::vector<robot::Configuration> waypoints;
    std::vector<double> costs;
  };
  [[nodiscard]] Transfer transfer(const robot::Configuration& from, const robot::Configuration& to,
                                  std::string* why = nullptr) const {
    return transfer(from, to, 0, why);
  }
  /// The same at stance `stance`.
  [[nodiscard]] Transfer transfer(const robot::Configuration& from, const robot::Configuration& to, std::size_t stance,
                                  std::string* why) const;

  /// The controller model of step i (docs/fullbody.md, "The controller model"): from `from` (double support
  /// at stance i), a scripted motion to double support at stance i + 1 without search. Keyframes by
  /// footstep::lift_single_support (exact mode, pelvis down to 0.24 m below nominal, the walking posture it
  /// checks): the weight shifted over the stance foot (the lifted keyframe with the moving foot put down by
  /// IK; a transfer), the moving foot lifted lift_height, carried along a parabola (apex 0.10 m above the
  /// higher foothold, a keyframe every 0.05 m, its yaw interpolated) to lift_height above its new foothold,
  /// and placed. Between keyframes the feet are held by IK (a waypoint every 0.02 m of base or swing-foot
  /// travel, 0.05 rad of base rotation or arm/torso joints) and every edge is checked as the graph's edges are
  /// (interpolated configurations in the phase's contacts, the tunnel). Empty (why in *why) when a keyframe
  /// does not lift or an edge fails a check: the step is then not executable by the controller.
  struct Scripted {
    std::vector<robot::Configuration> waypoints;  // after `from`
    std::vector<double> costs;                    // per edge (primitive_cost or contact_cost + COM travel)
    std::vector<PrimitiveKind> kinds;             // transfer, break, swing, make
    std::vector<std::size_t> stances;             // per waypoint
    std::vector<bool> swinging;                   // per waypoint: the moving foot in the air
  };
  [[nodiscard]] Scripted controller_step(const robot::Configuration& from, std::size_t i,
                                         std::string* why = nullptr) const;
  /// Why candidate k of s is not an edge (or "valid: ..."): for diagnostics, not for the search (a context of its own).
  [[nodiscard]] std::string explain_candidate(StateId s, std::size_t k) const;
  /// The primitive kind of candidate k of a state of this phase (Snap for the extra candidates, after the primitives).
  [[nodiscard]] PrimitiveKind candidate_kind(bool swinging, std::size_t k) const;
  /// Adds extra candidates (ExtraCandidates) after the primitives of every state; never during a search.
  void add_extra_candidates(std::shared_ptr<const ExtraCandidates> extra);
  /// The candidates of the primitives of a phase (the extra ones follow them).
  [[nodiscard]] std::size_t primitive_count(bool swinging) const noexcept;
  /// Whether `to` is the lattice point of an extra candidate's target of `from` (the edge's kind is then Snap;
  /// the cost of an edge depends only on its end states, so an equal primitive's edge costs the same).
  [[nodiscard]] bool extra_edge(StateId from, StateId to) const;
  /// The motion of an extra candidate's edge (extra_edge(from, to)), as the search checked it: waypoints every
  /// 0.02 m of base or swinging-foot travel and 0.05 rad of base rotation or arm/torso joint change, the base,
  /// arm and torso joints and the swinging sole interpolated, the legs by IK (the contact feet at their
  /// footholds), every edge between waypoints checked as the graph's edges are; `to`'s configuration last, and
  /// each edge's cost (primitive_cost + com_weight x COM travel; their sum is the search's edge cost). Empty
  /// when it fails.
  [[nodiscard]] Transfer extra_motion(StateId from, StateId to) const;

  // Graph
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] double min_edge_cost() const override { return params_.primitive_cost; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const world::World& world() const noexcept { return world_; }
  [[nodiscard]] const robot::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const Tunnel& tunnel() const noexcept { return tunnel_; }
  [[nodiscard]] const FullBodyParams& params() const noexcept { return params_; }
  /// The support polygon (world x-y, counter-clockwise) of stance i, both feet.
  [[nodiscard]] const std::vector<Eigen::Vector2d>& stance_polygon(std::size_t i) const { return polygons_.at(i); }
  /// The sole polygon of foot f at stance i (world x-y).
  [[nodiscard]] const std::vector<Eigen::Vector2d>& sole_polygon(std::size_t i, footstep::Foot f) const;
  /// Whether foot f's foothold at stance i is tight: moved by slide_tolerance + 2 mm or turned by slide_angle,
  /// the foot (exact, raised by sole_clearance) hits the world (a riser behind it, a post beside it). A
  /// contact foot on a tight foothold is checked alone in exact mode, raised, at every configuration.
  [[nodiscard]] bool tight_foothold(std::size_t i, footstep::Foot f) const;
  /// On a tight foothold: the distance (exact, FCL) from the foot at the foothold, raised by sole_clearance, to
  /// the world (0 otherwise). A contact foot whose sole frame is e from its foothold and turned by a is left
  /// out of that check while e + a x foot_reach(f) < this: no point of it can reach the world.
  [[nodiscard]] double tight_clearance(std::size_t i, footstep::Foot f) const;
  /// A bound of the distance from foot f's sole frame to any point of its exact geometry (metres).
  [[nodiscard]] double foot_reach(footstep::Foot f) const noexcept { return foot_reach_[static_cast<int>(f)]; }
  /// Robot links of the feet (left, right) and their end effectors.
  [[nodiscard]] std::size_t foot_link(footstep::Foot f) const noexcept { return foot_link_[static_cast<int>(f)]; }
  [[nodiscard]] std::size_t foot_effector(footstep::Foot f) const noexcept { return foot_ee_[static_cast<int>(f)]; }

  /// The per-thread context's robot context (for tools that share a graph context).
  [[nodiscard]] static robot::RobotContext& robot_context(GraphContext& ctx);

  struct Primitive;  // defined in the sources

 private:
  [[nodiscard]] bool evaluate(StateId s, std::size_t k, GraphContext& ctx, Edge& out, std::string* why) const;
  /// Extra candidate j's target of a state (the sources in order), within the joint limits; false otherwise.
  [[nodiscard]] bool extra_target(std::size_t stance, bool swinging, const robot::Configuration& q,
                                  const StateFeatures& f, std::size_t j, robot::Configuration& target,
                                  std::string* why) const;
  [[nodiscard]] bool pack(const robot::Configuration& q, std::size_t stance, bool swinging, PackedBody& out) const;
  [[nodiscard]] bool check_end(const robot::Configuration& q, std::size_t stance, bool swinging,
                               robot::RobotContext& rc, std::string* why) const;

  const world::World& world_;
  const robot::Robot& robot_;
  Tunnel tunnel_;
  FullBodyParams params_;
  std::vector<Primitive> double_prims_;
  std::vector<Primitive> swing_prims_;
  std::vector<std::vector<Eigen::Vector2d>> polygons_;              // per stance, both soles
  std::vector<std::array<std::vector<Eigen::Vector2d>, 2>> soles_;  // per stance, per foot
  std::array<std::size_t, 2> foot_link_{};
  std::array<std::size_t, 2> foot_ee_{};
  std::array<robot::Limb, 2> leg_{robot::Limb::LeftLeg, robot::Limb::RightLeg};
  std::vector<bool> continuous_;                        // per joint: no limits (wrapped to [-pi, pi])
  std::vector<std::array<bool, 2>> tight_;              // per stance, per foot (tight_foothold())
  std::vector<std::array<double, 2>> tight_clearance_;  // per stance, per foot (tight_clearance())
  std::array<double, 2> foot_reach_{};
  std::vector<std::shared_ptr<const ExtraCandidates>> extra_;
};

}  // namespace mrmha::fullbody
