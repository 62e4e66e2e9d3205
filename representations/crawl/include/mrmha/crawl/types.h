#pragma once
// Basic types of the crawl representation (thesis section 2.5.3: the state is
// (x, y, theta) of the centre of mass of the crawling robot).
//
// A CrawlPose names the COM frame of the crawling posture in the world: its
// origin is the projection of the centre of mass onto the support surface
// (z = the surface's height), its x axis the crawling direction (yaw), z up.
// The posture (posture.h) is stored in that frame.

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace mrmha::crawl {

struct CrawlPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;    // height of the support surface
  double yaw = 0.0;  // crawling direction, radians

  [[nodiscard]] Eigen::Vector3d position() const { return {x, y, z}; }
  [[nodiscard]] Eigen::Vector2d planar() const { return {x, y}; }
  /// The COM frame in the world: Rz(yaw), translated to the position.
  [[nodiscard]] Eigen::Isometry3d transform() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(position());
    t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return t;
  }
};

/// The angle wrapped into (-pi, pi].
[[nodiscard]] inline double wrap_angle(double a) noexcept {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace mrmha::crawl
