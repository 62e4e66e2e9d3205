#pragma once
// Lifting a ladder state (four contacts) to a full-body configuration of the
// robot: the ladder graph searches over where the hands hold and the feet
// stand (types.h); before a plan is accepted (validator.h) or turned into a
// motion, each state needs a whole-body configuration that holds those
// contacts and hits nothing. lift_ladder_state() finds one.
//
// Method:
//  1. Start from Robot::nominal_configuration(): torso joints nominal, limbs
//     as seeds for the IK. The base gets the climbing posture of posture.h
//     (LadderLiftOptions::posture, the same defaults as the graph's): facing
//     the rungs and leaning back from the ladder's axis, lateral position =
//     the mean of the four contacts, distance behind the rung plane =
//     body_distance() + an offset (distance_offsets, in order), position along
//     the ladder = the middle of the reach intervals (place_body()) + an offset
//     (along_offsets, in order, each kept inside the intervals), for each lean
//     offset (lean_offsets). A distance and lean at which no position along
//     the ladder lets every limb reach: the next one.
//  2. Four limb IKs (humanoid::solve_limb_ik, seeded, deterministic): the legs
//     to their sole frames (6-D: the sole flat on the rung's top, heading the
//     ladder's yaw), then the arms to the grasp points on the rung axes
//     (position only, IkOptions::orientation_weight = 0 by default: the model
//     has no hand to close, so the wrist keeps whatever orientation reaches).
//  3. Collisions: self-collision and the world with options.mode, all four
//     end-effector links exempt from the world; then the feet alone against
//     the world, the configuration raised by sole_clearance, in EXACT mode (a
//     foot rests on its rung: as in footstep/lift.cpp); then each hand link
//     alone (exact mode): it may intersect only the rung it holds (its palm
//     surrounds the rung's axis), any other solid is a collision.
//  4. Stability. A climber holding on with its hands is not balanced on its
//     feet alone, and static_stability()'s ground polygon (x-y) is meaningless
//     on a ladder. The criterion used: project the centre of mass and the
//     contacts onto the rung plane (plane coordinates lateral and along, see
//     posture.h); the COM must lie inside the convex hull of the contacts'
//     projections (the feet's sole polygons' corners and the hands' grasp
//     points) by stability_margin. It says the weight line along the ladder's
//     normal passes between the holds, the quasi-static condition for a body
//     hanging on rigid grasps and standing on rungs with friction; it does
//     not model grip forces. `require_stability = false` only reports it.
//  The first attempt that passes everything is returned; otherwise the one
//  that got furthest (stability > collision > IK > unreachable; among IK
//  failures the smallest end-effector error), with its reason in `message`.
//
// Targets: LadderSpace::contacts() builds the input from a state; the
// validator builds it independently. LadderContacts::touching indexes the
// solids of ctx.world(), which must be the scene's CollisionWorld (or none:
// then only self-collision is checked, and stability).
//
// Threads: a pure function of its arguments plus the caller's context (see
// humanoid/robot.h): several threads may lift at once with their own contexts.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/humanoid/configuration.h"
#include "mrmha/humanoid/inverse_kinematics.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/ladder/posture.h"
#include "mrmha/ladder/types.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

/// What a lift needs to know about a ladder state.
struct LadderContacts {
  world::Ladder ladder;                                           // the ladder climbed
  std::array<Eigen::Isometry3d, humanoid::kLimbCount> targets{};  // end-effector frames, by limb
  std::array<std::size_t, humanoid::kLimbCount> touching{};       // solid (CollisionWorld::solids()) each limb touches
};

[[nodiscard]] inline humanoid::IkOptions default_ladder_leg_ik() {
  humanoid::IkOptions o;
  o.max_restarts = 2;
  return o;
}
[[nodiscard]] inline humanoid::IkOptions default_ladder_arm_ik() {
  humanoid::IkOptions o;
  o.orientation_weight = 0.0;
  o.max_restarts = 4;
  o.seed = 3;
  return o;
}

struct LadderLiftOptions {
  humanoid::CollisionMode mode = humanoid::CollisionMode::Exact;
  /// Metres: the feet are checked against the world raised by this much.
  double sole_clearance = 0.002;
  /// Metres: the COM projection at least this far inside the contacts' hull (plane coordinates).
  double stability_margin = 0.02;
  /// false: stability is reported (stability_margin of the result) but not required.
  bool require_stability = true;
  /// The posture model (posture.h); the same defaults as LadderParams::posture.
  PostureParams posture;
  humanoid::IkOptions leg_ik = default_ladder_leg_ik();
  humanoid::IkOptions arm_ik = default_ladder_arm_ik();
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
  humanoid::Configuration q;  // the best configuration found (valid only if ok())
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
[[nodiscard]] LadderLiftResult lift_ladder_state(const humanoid::Robot& robot, const LadderContacts& contacts,
                                                 humanoid::RobotContext& ctx, const LadderLiftOptions& options = {});

/// Steps 2-4 for one given base pose (no placement search): IK, collisions, stability.
[[nodiscard]] LadderLiftResult lift_ladder_state_at(const humanoid::Robot& robot, const LadderContacts& contacts,
                                                    const Eigen::Isometry3d& base, humanoid::RobotContext& ctx,
                                                    const LadderLiftOptions& options = {});

/// The stability criterion of lift_ladder_state() for a configuration: the
/// signed distance (plane coordinates) of the COM's projection to the hull of
/// the contacts' projections (feet: sole corners at the targets; hands: the
/// grasp points). Fills `com` when given.
[[nodiscard]] double ladder_stability_margin(const humanoid::Robot& robot, const humanoid::Configuration& q,
                                             const LadderContacts& contacts, humanoid::RobotContext& ctx,
                                             Eigen::Vector3d* com = nullptr);

}  // namespace mrmha::ladder
