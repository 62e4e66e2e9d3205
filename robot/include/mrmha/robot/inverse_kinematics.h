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

#include <cstddef>
#include <cstdint>
#include <vector>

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

/// Position-only IK of points fixed on links (not end effectors: a crawling robot's knees, docs/crawl.md): damped
/// least squares, dq = J^T (J J^T + damping^2 I)^-1 e over the stacked, weighted point errors, with a
/// forward-difference Jacobian over `dofs` (Configuration::joints indices) and, when asked, the base's height and
/// its rotations about the world's x and y axes (the base's x, y and yaw and every other joint kept); each step
/// clamped into the joint limits and halved while it does not reduce the weighted error.
struct PointIkOptions {
  double tolerance = 1e-4;  // metres (every point)
  int max_iterations = 100;
  double damping = 0.003;    // metres
  double delta = 1e-6;       // radians (metres), of the finite differences
  bool base_height = false;  // the base's z may move
  bool base_tilt = false;    // the base may turn about the world's x and y axes (through its origin)
};

struct PointTarget {
  std::size_t link = 0;
  Eigen::Vector3d point{0.0, 0.0, 0.0};   // in the link's frame
  Eigen::Vector3d target{0.0, 0.0, 0.0};  // world
  double weight = 1.0;                    // > 0
};

/// Moves `dofs` of q (and its base, per options) so the points reach their targets; q receives the best
/// configuration found (within limits). IkResult::position_error is the largest point error, success when it is
/// within options.tolerance; orientation_error is 0. Throws std::invalid_argument for a configuration of the wrong
/// size, a bad link or dof index, a non-finite target or bad options.
[[nodiscard]] IkResult solve_points_ik(const Robot& robot, const std::vector<PointTarget>& targets,
                                       const std::vector<std::size_t>& dofs, Configuration& q, RobotContext& ctx,
                                       const PointIkOptions& options = {});
/// One point (`point` on `link` to `target`).
[[nodiscard]] IkResult solve_point_ik(const Robot& robot, std::size_t link, const Eigen::Vector3d& point,
                                      const std::vector<std::size_t>& dofs, const Eigen::Vector3d& target,
                                      Configuration& q, RobotContext& ctx, const PointIkOptions& options = {});

}  // namespace mrmha::robot
