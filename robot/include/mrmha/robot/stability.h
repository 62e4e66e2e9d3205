#pragma once
// Support polygon and quasi-static stability.
//
// The support polygon of a set of contacts (end effectors) is the convex hull,
// in world x-y, of their contact polygons (a foot's sole corners, a hand's
// contact point) at the robot's configuration. A configuration is
// quasi-statically stable when the projection of the centre of mass lies
// inside that polygon at least `margin` from every edge (signed distance to
// the boundary >= margin). The contacts are not checked for touching the
// ground: that is the caller's (the footstep planner's) business.

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"

namespace mrmha::robot {

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone
/// chain). 0, 1 or 2 points for degenerate inputs.
[[nodiscard]] std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Signed distance from p to the boundary of a convex counter-clockwise
/// polygon: positive inside, negative outside. A polygon of fewer than 3
/// points has no inside: minus the distance to its point or segment.
/// -infinity for an empty polygon.
[[nodiscard]] double signed_distance_to_polygon(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p);

/// The support polygon of `contacts` (indices into the description's end
/// effectors) for links at `poses` (from forward kinematics).
[[nodiscard]] std::vector<Eigen::Vector2d> support_polygon(const Robot& robot, std::span<const Eigen::Isometry3d> poses,
                                                           std::span<const std::size_t> contacts);

struct StabilityReport {
  bool stable = false;
  double margin = 0.0;  // signed distance of the COM projection to the polygon's boundary
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> polygon;
};

/// Quasi-static stability of q on `contacts` with the given margin (metres).
[[nodiscard]] StabilityReport static_stability(const Robot& robot, const Configuration& q,
                                               std::span<const std::size_t> contacts, double margin, RobotContext& ctx);

}  // namespace mrmha::robot
