#pragma once
// Helpers of the world tests: scene text with numbered lines, error capture,
// foot polygons, small scenes built in code.

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/scene.h"

namespace mrmha::world::test {

inline const std::filesystem::path kScenes{MRMHA_SCENES_DIR};
inline constexpr double kHalfPi = 1.5707963267948966;

inline std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// "<no error>" or SceneError::what() of parsing `text` as "bad.yaml".
inline std::string parse_error(const std::string& text) {
  try {
    (void)parse_scene_text(text, "bad.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "<no error>";
}

/// "<no error>" or the std::invalid_argument message of validate_scene().
inline std::string validation_error(const Scene& s) {
  try {
    validate_scene(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

/// A rectangle (foot) of length along yaw and width across, centred at (x, y), counter-clockwise.
inline std::vector<Eigen::Vector2d> foot(double x, double y, double yaw = 0.0, double length = 0.25,
                                         double width = 0.13) {
  const Eigen::Vector2d c(x, y);
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * length * u;
  const Eigen::Vector2d b = 0.5 * width * v;
  return {c - a - b, c + a - b, c + a + b, c - a + b};
}

/// An axis-aligned box element.
inline Box make_box(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                    double yaw = 0.0) {
  Box b;
  b.name = name;
  b.size = size;
  b.pose.x = centre.x();
  b.pose.y = centre.y();
  b.pose.z = centre.z();
  b.pose.yaw = yaw;
  return b;
}

inline Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, z));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

}  // namespace mrmha::world::test
