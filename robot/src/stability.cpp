#include "mrmha/robot/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrmha::robot {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], *it) <= 0.0) --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1);
  return hull;
}

double signed_distance_to_polygon(std::span<const Eigen::Vector2d> polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n == 0) return -std::numeric_limits<double>::infinity();
  if (n == 1) return -(polygon[0] - p).norm();
  if (n == 2) return -segment_distance(p, polygon[0], polygon[1]);
  bool inside = true;
  double boundary = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    if (cross(a, b, p) < 0.0) inside = false;
    boundary = std::min(boundary, segment_distance(p, a, b));
  }
  return inside ? boundary : -boundary;
}

std::vector<Eigen::Vector2d> support_polygon(const Robot& robot, std::span<const Eigen::Isometry3d> poses,
                                             std::span<const std::size_t> contacts) {
  std::vector<Eigen::Vector2d> points;
  for (const std::size_t e : contacts) {
    if (e >= robot.description().end_effectors.size())
      throw std::invalid_argument("support_polygon: no such end effector");
    const Eigen::Isometry3d pose = robot.end_effector_pose(poses, e);
    for (const Eigen::Vector2d& c : robot.description().end_effectors[e].contact_polygon) {
      points.push_back((pose * Eigen::Vector3d(c.x(), c.y(), 0.0)).head<2>());
    }
  }
  return convex_hull(std::move(points));
}

StabilityReport static_stability(const Robot& robot, const Configuration& q, std::span<const std::size_t> contacts,
                                 double margin, RobotContext& ctx) {
  StabilityReport r;
  const auto& poses = robot.forward_kinematics(q, ctx);
  r.com = robot.model().center_of_mass(poses);
  r.polygon = support_polygon(robot, poses, contacts);
  r.margin = signed_distance_to_polygon(r.polygon, r.com.head<2>());
  r.stable = r.polygon.size() >= 3 && r.margin >= margin;
  return r;
}

}  // namespace mrmha::robot
