#pragma once
// Lifting a footstep stance to a full-body configuration of the robot: the
// footstep planner searches over foot placements (types.h); before a stance
// is accepted, or when a plan is turned into a motion, it needs a whole-body
// configuration that stands on those feet, keeps its balance and hits
// nothing. lift_stance() (double support) and lift_single_support() (one foot
// down, the other in the air) find one.
//
// Method (both functions):
//  1. Start from Robot::nominal_configuration(): the description's nominal
//     joints (knees bent, arms in their nominal pose), torso joints as there.
//     Only the base and the two legs' joints ever change.
//  2. The floating base (the pelvis) gets roll = pitch = 0 and the yaw of the
//     circular mean of the feet's headings (the swing sole's heading: the yaw
//     of its x axis); its x-y is put where the nominal pose's centre of mass
//     (measured relative to the base, rotated by that yaw) falls on the COM
//     target (first: the centroid of the support polygon, both soles' convex
//     hull in double support, the stance sole in single support); its height
//     is the nominal base height above the soles plus a pelvis height offset,
//     counted from the LOWER sole target.
//  3. Each leg is solved with humanoid::solve_limb_ik (LiftOptions::ik,
//     seeded: deterministic), after a reach pre-check (the ankle the sole
//     target implies must lie within the sum of the leg's link lengths of the
//     hip; cheap rejection of hopeless stances). The first solve starts from
//     the nominal legs, later ones from the previous solution.
//  4. The centre of mass is measured; while the configuration is not
//     quasi-statically stable with LiftOptions::stability_margin, the pelvis
//     x-y is moved by the COM's error to the target and the legs solved again
//     (at most max_pelvis_iterations times).
//  5. Collisions: self-collision and the world with options.mode, the
//     supporting feet exempt from the world (they touch it by design); then
//     the supporting feet alone against the world, the whole configuration
//     raised by sole_clearance, always with the EXACT geometry (a foot's
//     capsule reaches several centimetres below its sole, so the fast
//     geometry cannot tell a foot resting on a surface from one inside it).
//     The swing foot of lift_single_support is not exempt: it must clear
//     the world like any other link. Without a world in the context (made
//     by make_context() without one) only self-collision is checked.
//  Search: for each pelvis height offset (LiftOptions::pelvis_height_offsets:
//  nominal first, then lower: a higher foot on stairs, or a long step, is
//  only reached with the pelvis lower), steps 2-5 with the COM over the
//  centroid; only when that ends in a world collision, the other COM targets
//  (LiftOptions::com_targets: leaning back from an obstacle in front, ...).
//  The first configuration that passes everything is returned; when none
//  does, the attempt that got furthest (collision > unstable > IK; among IK
//  failures the smallest foot error, among unstable ones the largest margin;
//  else the first), with its reason in `message`.
//
// Cost (Atlas on scenes/industrial.yaml, Release, on the shared 2-core
// machine with a load average of about 8): a flat stance that succeeds at
// the first try takes 65-70 us in either mode with the feet 0.34 m apart
// (about 15 000 lifts/s; single support about the same), 230 us at 0.22 m in
// exact mode, where the thigh capsules touch and the thigh meshes are asked.
// Failures cost up to one attempt per height (and COM target, for world
// collisions).
//
// Targets: a FootPose is the sole frame (the description's end-effector
// frame of the foot), flat at the surface height. Inputs must be finite;
// the robot's description must have both legs with foot end effectors
// (std::invalid_argument otherwise).
//
// Threads: both functions are pure functions of their arguments plus the
// caller's context: the robot is only read, all scratch (forward kinematics,
// IK, collision objects) lives in `ctx`, which must be this thread's (see
// humanoid/robot.h); several threads may lift with their own contexts.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/footstep/types.h"
#include "mrmha/humanoid/configuration.h"
#include "mrmha/humanoid/inverse_kinematics.h"
#include "mrmha/humanoid/robot.h"

namespace mrmha::footstep {

/// The leg IK options of LiftOptions: IkOptions{} with 2 restarts instead of
/// 30. From the nominal legs a reachable sole converges without restarts
/// (measured on Atlas: the same successes with 0, 2 and 30); an unreachable one
/// would pay for all of them at every pelvis height and COM target tried.
[[nodiscard]] inline humanoid::IkOptions default_lift_ik() {
  humanoid::IkOptions o;
  o.max_restarts = 2;
  return o;
}

struct LiftOptions {
  /// Metres: the COM projection at least this far inside the support polygon.
  double stability_margin = 0.02;
  /// Self- and world collision of everything but the supporting feet.
  humanoid::CollisionMode mode = humanoid::CollisionMode::Exact;
  /// Metres: the supporting feet are checked against the world raised by this
  /// much (they rest on surfaces, and FCL counts touching as colliding).
  double sole_clearance = 0.002;
  /// Per leg (the seed: left leg seed, right leg seed + 1).
  humanoid::IkOptions ik = default_lift_ik();
  /// Pelvis re-placements to bring the COM over the support polygon.
  int max_pelvis_iterations = 8;
  /// Pelvis heights tried, metres relative to the nominal height above the
  /// lower sole, in this order (at least one).
  std::vector<double> pelvis_height_offsets = {0.0, -0.04, -0.08, -0.12, -0.16};
  /// COM targets tried at each height after a world collision (standing next
  /// to an obstacle), in this order: fractions of the room the margin leaves
  /// between the support polygon's centroid and its boundary along the pelvis
  /// heading (x: forward +, backward -) and across it (y: left +, right -);
  /// each component in [-1, 1]. (0, 0) is the centroid, tried first.
  std::vector<Eigen::Vector2d> com_targets = {{0.0, 0.0}, {-0.5, 0.0}, {0.5, 0.0}, {-0.9, 0.0},
                                              {0.9, 0.0}, {0.0, 0.5},  {0.0, -0.5}};
};

enum class LiftFailure { None, Ik, Unstable, SelfCollision, WorldCollision };

/// "none", "ik", "unstable", "self collision", "world collision".
[[nodiscard]] const char* to_string(LiftFailure f) noexcept;

struct LiftResult {
  humanoid::Configuration q;  // the best configuration found (a whole-body configuration; valid only if ok())
  LiftFailure failure = LiftFailure::None;
  /// Signed distance of the COM projection to the support polygon's boundary (positive inside).
  double stability_margin = 0.0;
  /// Distance of the worse foot's sole frame from its target, metres (IK's
  /// residual; for a target the reach pre-check refused, how far beyond reach
  /// its ankle is: a lower bound).
  double foot_position_error = 0.0;
  /// Base height above the lower sole target (double support: the lower foot;
  /// single support: the lower of stance and swing), metres.
  double pelvis_height = 0.0;
  /// Pelvis re-placements made for the COM at that height.
  int pelvis_iterations = 0;
  /// The COM target used (from LiftOptions::com_targets): metres from the
  /// support polygon's centroid in the pelvis heading frame (x forward, y left).
  Eigen::Vector2d com_shift = Eigen::Vector2d::Zero();
  /// Why it failed ("left_leg IK: the sole stays 0.412 m and 0.100 rad from its target ...",
  /// "link 'l_lleg' collides with box 'crate_2'", ...); empty when ok().
  std::string message;

  [[nodiscard]] bool ok() const noexcept { return failure == LiftFailure::None; }
};

/// Double support: both feet flat at their poses, the pelvis placed above
/// them for quasi-static stability (COM inside the convex hull of both soles
/// by the margin), torso and arms at the description's nominal values.
[[nodiscard]] LiftResult lift_stance(const humanoid::Robot& robot, const FootPose& left, const FootPose& right,
                                     humanoid::RobotContext& ctx, const LiftOptions& options = {});

/// Single support on `stance` (flat at `stance_pose`), the other foot's sole
/// frame at `swing_foot_pose` (any orientation, e.g. lifted mid-step), the
/// COM over the stance sole by the margin.
[[nodiscard]] LiftResult lift_single_support(const humanoid::Robot& robot, Foot stance, const FootPose& stance_pose,
                                             const Eigen::Isometry3d& swing_foot_pose, humanoid::RobotContext& ctx,
                                             const LiftOptions& options = {});

}  // namespace mrmha::footstep
