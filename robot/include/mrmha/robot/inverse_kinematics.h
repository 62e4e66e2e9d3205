#pragma once
// Numeric inverse kinematics of one limb: moves only that limb's joints so its
// end-effector frame reaches a world pose, the base and every other joint kept.
//
// Method: Levenberg-Marquardt on the 6-D pose error (position in metres,
// orientation as the rotation vector of R_target * R^T, weighted by
// orientation_weight metres per radian), with the damping lambda = E + 1e-9
// of Sugihara (IEEE T-RO 2011; E = half the weighted squared error) scaled up
// on rejected steps. Joint limits are kept by projection: each trial step is
// clamped into the limits, and joints at a limit whose step points outward
// leave the least-squares system. When an attempt stalls, it restarts from a
// seeded random point within the limits (max_restarts; deterministic given
// IkOptions::seed). The best configuration found is always within limits.

#include <cstdint>

#include <Eigen/Geometry>

#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"
#include "mrmha/robot/robot_description.h"

namespace mrmha::robot {

struct IkOptions {
  double position_tolerance = 1e-4;     // metres
  double orientation_tolerance = 1e-3;  // radians
  double orientation_weight = 0.3;      // metres per radian; 0: position only
  int max_iterations = 60;              // per attempt
  int max_restarts = 30;
  std::uint64_t seed = 1;
};

struct IkResult {
  bool success = false;
  double position_error = 0.0;     // metres, of the returned configuration
  double orientation_error = 0.0;  // radians
  int iterations = 0;              // over all attempts
  int restarts = 0;
};

/// Solves for `target` (world pose of the limb's end-effector frame), starting
/// from q's joints; q receives the solution (or the best attempt, within limits).
/// Throws std::invalid_argument for a configuration of the wrong size or a
/// non-finite target.
[[nodiscard]] IkResult solve_limb_ik(const Robot& robot, Limb limb, const Eigen::Isometry3d& target, Configuration& q,
                                     RobotContext& ctx, const IkOptions& options = {});

}  // namespace mrmha::robot
