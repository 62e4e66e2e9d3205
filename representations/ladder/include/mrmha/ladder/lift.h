#pragma once
// Lifting a ladder state (four contacts) to a full-body configuration of the
// robot: lift_ladder_state() finds a configuration that holds the contacts
// (the legs' IK to their sole frames, the arms' to the grasp points), collides
// with nothing (exact geometry; the feet and hands may touch only their rungs)
// and satisfies the ladder stability criterion (the COM projected on the rung
// plane inside the contacts' hull by stability_margin). The base is placed by
// the climbing posture (posture.h) and, when that fails, at the offsets of
// LadderLiftOptions. Result: the first attempt that passes everything, else the
// one that got furthest (stability > collision > IK > unreachable), its reason
// in `message`. The method in full: docs/ladder.md, "Lifting to the full body".
// Targets: LadderSpace::contacts() (or the validator) builds the input;
// LadderContacts::touching indexes the solids of ctx.world(), which must be the
// scene's CollisionWorld (or none: then only self-collision and stability).
// Threads: a pure function of its arguments plus the caller's context (see
// robot/robot.h): several threads may lift at once with their own contexts.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/ladder/posture.h"
#include "mrmha/ladder/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

/// What a lift needs to know about a ladder state.
struct LadderContacts {
  world::Ladder ladder;                                        // the ladder climbed
  std::array<Eigen::Isometry3d, robot::kLimbCount> targets{};  // end-effector frames, by limb
  std::array<std::size_t, robot::kLimbCount> touching{};       // solid (CollisionWorld::solids()) each limb touches
};

[[nodiscard]] inline robot::IkOptions default_ladder_leg_ik() {
  robot::IkOptions o;
  o.max_restarts = 2;
  return o;
}
[[nodiscard]] inline robot::IkOptions default_ladder_arm_ik() {
  robot::IkOptions o;
  o.orientation_weight = 0.0;
  o.max_restarts = 4;
  o.seed = 3;
  return o;
}

struct LadderLiftOptions {
  robot::CollisionMode mode = robot::CollisionMode::Exact;
  /// Metres: the feet are checked against the world raised by this much.
  double sole_clearance = 0.002;
  /// Metres: the COM projection at least this far inside the contacts' hull (plane coordinates).
  double stability_margin = 0.02;
  /// false: stability is reported (stability_margin of the result) but not required.
  bool require_stability = true;
  /// The posture model (posture.h); the same defaults as LadderParams::posture.
  PostureParams posture;
  robot::IkOptions leg_ik = default_ladder_leg_ik();
  robot::IkOptions arm_ik = default_ladder_arm_ik();
  /// Leans tried (radians, added to posture.lean), in order (at least one).
  std::vector<double> lean_offsets = {0.0};
  /// Body distances tried at each lean (metres, added to body_distance()), in order (at least one).
  std::vector<double> distance_offsets = {0.0, 0.05, -0.05};
  /// Positions along the ladder tried at each distance (metres, added to the
  /// middle of the reach intervals; skipped outside them), in order (at least one).
  std::vector<double> along_offsets = {0.0, -0.05, 0.05};

  /// Throws std::invalid_argument unless sole_clearance is finite and >= 0,
  /// stability_margin finite, every offset list non-empty and finite, and the posture valid.
  void validate() const;
};

enum class LadderLiftFailure { None, Unreachable, Ik, SelfCollision, WorldCollision, Unstable };

/// "none", "unreachable", "ik", "self collision", "world collision", "unstable".
[[nodiscard]] const char* to_string(LadderLiftFailure f) noexcept;

struct LadderLiftResult {
  robot::Configuration q;  // the best configuration found (valid only if ok())
  LadderLiftFailure failure = LadderLiftFailure::None;
  /// Signed distance of the COM's projection to the contacts' hull boundary (plane coordinates; positive inside).
  double stability_margin = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// The largest end-effector position error of the four IKs, metres.
  double contact_error = 0.0;
  /// The body placement used: distance behind the rung plane, position along the ladder, lean.
  double body_distance = 0.0;
  double along = 0.0;
  double lean = 0.0;
  /// Placements tried (that got as far as IK).
  int attempts = 0;
  /// Why it failed ("left_arm IK: the hand stays 0.031 m from its target ...",
  /// "link 'l_farm' collides with ladder 'ladder_a' rung 5", ...); empty when ok().
  std::string message;

  [[nodiscard]] bool ok() const noexcept { return failure == LadderLiftFailure::None; }
};

/// See the header comment. Throws std::invalid_argument for invalid options,
/// non-finite targets, or a robot without foot end effectors on its legs.
[[nodiscard]] LadderLiftResult lift_ladder_state(const robot::Robot& robot, const LadderContacts& contacts,
                                                 robot::RobotContext& ctx, const LadderLiftOptions& options = {});

/// Steps 2-4 for one given base pose (no placement search): IK, collisions, stability.
[[nodiscard]] LadderLiftResult lift_ladder_state_at(const robot::Robot& robot, const LadderContacts& contacts,
                                                    const Eigen::Isometry3d& base, robot::RobotContext& ctx,
                                                    const LadderLiftOptions& options = {});

/// The stability criterion of lift_ladder_state() for a configuration: the
/// signed distance (plane coordinates) of the COM's projection to the hull of
/// the contacts' projections (feet: sole corners at the targets; hands: the
/// grasp points). Fills `com` when given.
[[nodiscard]] double ladder_stability_margin(const robot::Robot& robot, const robot::Configuration& q,
                                             const LadderContacts& contacts, robot::RobotContext& ctx,
                                             Eigen::Vector3d* com = nullptr);

}  // namespace mrmha::ladder
