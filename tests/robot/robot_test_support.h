#pragma once
// Shared fixtures of the humanoid tests: file locations, robots loaded once per
// test program (loading Atlas builds 29 BVHs and fits its capsules), small
// helpers. Robots are immutable, so sharing them between tests is safe.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/robot/robot.h"
#include "mrmha/robot/robot_error.h"

namespace mrmha::robot::testing {

inline const std::filesystem::path kRobots{MRMHA_ROBOTS_DIR};
inline const std::filesystem::path kAtlasUrdf{MRMHA_ATLAS_URDF};

inline const Robot& atlas() {
  static const Robot robot = load_robot(kAtlasUrdf, kRobots / "atlas_v3.yaml");
  return robot;
}

inline const Robot& biped() {
  static const Robot robot = load_robot(kRobots / "test_biped.yaml");
  return robot;
}

inline const Robot& chain() {
  // The chain has no limbs of its own; borrow a minimal description.
  static const Robot robot = [] {
    RobotModel model = load_urdf(kRobots / "test_chain.urdf");
    RobotDescription d;
    d.name = model.name();
    return Robot(std::move(model), std::move(d));
  }();
  return robot;
}

/// The configuration index of a joint.
inline Eigen::Index dof(const RobotModel& m, const std::string& joint) {
  return static_cast<Eigen::Index>(m.joint(m.joint_index(joint)).dof);
}

/// what() of the RobotError `f` throws, or "<no error>".
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const RobotError& e) {
    return e.what();
  }
  return "<no error>";
}

inline ::testing::AssertionResult isometry_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  const double d = (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max difference " << d << "\n" << a.matrix() << "\nvs\n" << b.matrix();
}

}  // namespace mrmha::robot::testing
