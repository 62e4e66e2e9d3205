#pragma once
// Lifting a footstep stance to a full-body configuration of the robot:
// lift_stance() (double support) and lift_single_support() (one foot down,
// the other in the air) find a configuration that stands on the given feet,
// keeps its balance (the COM inside the support polygon by
// LiftOptions::stability_margin) and hits nothing (self-collision and the
// world; the supporting feet checked with exact geometry). Only the base and
// the legs change from Robot::nominal_configuration(). The method, the
// pelvis heights and COM targets tried, and the cost: docs/footsteps.md,
// "Lifting to the full body".
// Result: the first configuration that passes everything; else the attempt
// that got furthest (collision > unstable > IK), its reason in `message`.
// Targets: a FootPose is the sole frame, flat at the surface height. Errors:
// std::invalid_argument for non-finite inputs or a robot without two legs
// with foot end effectors. Threads: pure functions of their arguments and the
// caller's context, which must be this thread's (robot/robot.h).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/footstep/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"

namespace mrmha::footstep {

/// The leg IK options of LiftOptions: IkOptions{} with 2 restarts instead of
/// 30 (why: docs/footsteps.md, "Lifting to the full body").
[[nodiscard]] inline robot::IkOptions default_lift_ik() {
  robot::IkOptions o;
  o.max_restarts = 2;
  return o;
}

struct LiftOptions {
  /// Metres: the COM projection at least this far inside the support polygon.
  double stability_margin = 0.02;
  /// Self- and world collision of everything but the supporting feet.
  robot::CollisionMode mode = robot::CollisionMode::Exact;
  /// Metres: the supporting feet are checked against the world raised by this
  /// much (they rest on surfaces, and FCL counts touching as colliding).
  double sole_clearance = 0.002;
  /// Per leg (the seed: left leg seed, right leg seed + 1).
  robot::IkOptions ik = default_lift_ik();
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
  robot::Configuration q;  // the best configuration found (a whole-body configuration; valid only if ok())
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
[[nodiscard]] LiftResult lift_stance(const robot::Robot& robot, const FootPose& left, const FootPose& right,
                                     robot::RobotContext& ctx, const LiftOptions& options = {});

/// Single support on `stance` (flat at `stance_pose`), the other foot's sole
/// frame at `swing_foot_pose` (any orientation, e.g. lifted mid-step), the
/// COM over the stance sole by the margin.
[[nodiscard]] LiftResult lift_single_support(const robot::Robot& robot, Foot stance, const FootPose& stance_pose,
                                             const Eigen::Isometry3d& swing_foot_pose, robot::RobotContext& ctx,
                                             const LiftOptions& options = {});

}  // namespace mrmha::footstep
