#pragma once
// SurfacePose: a frame standing flat on a support surface, (x, y, z, yaw) with
// z the surface's height and roll = pitch = 0; the common part of the
// representations' poses (footstep::FootPose: a sole frame; crawl::CrawlPose:
// the crawling posture's COM frame). A plain value; wrap_angle() normalises
// headings and
// mean_heading() averages two.

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace mrmha::world {

struct SurfacePose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;    // height of the surface
  double yaw = 0.0;  // heading (the frame's x axis), radians

  [[nodiscard]] Eigen::Vector3d position() const { return {x, y, z}; }
  [[nodiscard]] Eigen::Vector2d planar() const { return {x, y}; }
  /// The frame in the world: Rz(yaw), translated to the position.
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

/// The circular mean of two headings (wrap_angle(a) when they are opposite).
[[nodiscard]] inline double mean_heading(double a, double b) noexcept {
  const double s = std::sin(a) + std::sin(b);
  const double c = std::cos(a) + std::cos(b);
  if (s * s + c * c < 1e-18) return wrap_angle(a);
  return std::atan2(s, c);
}

}  // namespace mrmha::world
