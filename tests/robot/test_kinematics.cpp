// Forward kinematics and centre of mass against transforms computed by hand
// (robots/test_chain.urdf), the configuration order, and the Atlas nominal pose.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/robot.h"

#include "robot_test_support.h"
#include "support/test_constants.h"

namespace mrmha::robot {
namespace {

using testing::chain;
using testing::isometry_near;

using mrmha::test::kPi;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = t;
  p.linear() = r;
  return p;
}

Eigen::Matrix3d columns(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  return m;
}

const Eigen::Matrix3d kRz90 = columns({0, 1, 0}, {-1, 0, 0}, {0, 0, 1});

TEST(Kinematics, ChainStructure) {
  const RobotModel& m = chain().model();
  ASSERT_EQ(m.links().size(), 5u);
  EXPECT_EQ(m.link(0).name, "base");
  EXPECT_EQ(m.link(4).name, "tool");
  ASSERT_EQ(m.dof_count(), 3u);
  EXPECT_EQ(m.dof_names(), (std::vector<std::string>{"j1", "j2", "j3"}));
  EXPECT_EQ(m.total_dof(), 9u);
  EXPECT_EQ(m.joint(m.joint_index("j3")).type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(m.lower_limits()[1], -2.0);
  EXPECT_DOUBLE_EQ(m.upper_limits()[2], 0.2);
  EXPECT_DOUBLE_EQ(m.total_mass(), 3.75);
  // link3 and tool are one rigid body.
  EXPECT_EQ(m.link(3).body, m.link(4).body);
  EXPECT_EQ(m.body_count(), 4u);
}

TEST(Kinematics, ChainAtZeroByHand) {
  const Robot& r = chain();
  auto ctx = r.make_context();
  Configuration q = r.model().zero_configuration();
  const auto& p = r.forward_kinematics(q, *ctx);
  EXPECT_TRUE(isometry_near(p[0], Eigen::Isometry3d::Identity(), 1e-12));
  EXPECT_TRUE(isometry_near(p[1], pose({0, 0, 0.1}, Eigen::Matrix3d::Identity()), 1e-12));
  EXPECT_TRUE(isometry_near(p[2], pose({0, 0, 0.6}, kRz90), 1e-12));
  EXPECT_TRUE(isometry_near(p[3], pose({0, 0.4, 0.6}, kRz90), 1e-12));
  EXPECT_TRUE(isometry_near(p[4], pose({0, 0.5, 0.6}, kRz90), 1e-12));
}

TEST(Kinematics, ChainMovedByHand) {
  // base at (1, 2, 0.5); j1 = 90 deg about z, j2 = -90 deg about y, j3 = 0.1.
  // Ry(-90) takes x to z and z to -x; Rz(90) twice is Rz(180); so link2 has
  // x = (0, 0, 1), y = (0, -1, 0), z = (1, 0, 0), and the prismatic joint moves along world +z.
  const Robot& r = chain();
  auto ctx = r.make_context();
  Configuration q = r.model().zero_configuration();
  q.base.translation() = Eigen::Vector3d(1, 2, 0.5);
  q.joints << kPi / 2, -kPi / 2, 0.1;
  const auto& p = r.forward_kinematics(q, *ctx);
  const Eigen::Matrix3d r2 = columns({0, 0, 1}, {0, -1, 0}, {1, 0, 0});
  EXPECT_TRUE(isometry_near(p[1], pose({1, 2, 0.6}, kRz90), 1e-12));
  EXPECT_TRUE(isometry_near(p[2], pose({1, 2, 1.1}, r2), 1e-12));
  EXPECT_TRUE(isometry_near(p[3], pose({1, 2, 1.6}, r2), 1e-12));
  EXPECT_TRUE(isometry_near(p[4], pose({1, 2, 1.7}, r2), 1e-12));
}

TEST(Kinematics, ChainRotatedBaseByHand) {
  // Base turned 90 deg about x (y -> z, z -> -y): the zero pose tipped over.
  const Robot& r = chain();
  auto ctx = r.make_context();
  Configuration q = r.model().zero_configuration();
  const Eigen::Matrix3d rx90 = columns({1, 0, 0}, {0, 0, 1}, {0, -1, 0});
  q.base.linear() = rx90;
  const auto& p = r.forward_kinematics(q, *ctx);
  EXPECT_TRUE(isometry_near(p[1], pose({0, -0.1, 0}, rx90), 1e-12));
  EXPECT_TRUE(isometry_near(p[3], pose({0, -0.6, 0.4}, rx90 * kRz90), 1e-12));
}

TEST(Kinematics, ChainCenterOfMassByHand) {
  // Zero pose: 2 kg at (0, 0, 0.05), 1 kg at (0, 0, 0.35), 0.5 kg at (0, 0.2, 0.6),
  // 0.25 kg at (0, 0.4, 0.6): total 3.75 kg, sum m*y = 0.2, sum m*z = 0.9.
  const Robot& r = chain();
  auto ctx = r.make_context();
  const Eigen::Vector3d com = r.center_of_mass(r.model().zero_configuration(), *ctx);
  EXPECT_NEAR(com.x(), 0.0, 1e-12);
  EXPECT_NEAR(com.y(), 0.2 / 3.75, 1e-12);
  EXPECT_NEAR(com.z(), 0.9 / 3.75, 1e-12);
}

TEST(Kinematics, WrongSizeIsRefused) {
  const Robot& r = chain();
  auto ctx = r.make_context();
  Configuration q;
  q.joints = Eigen::VectorXd::Zero(2);
  EXPECT_THROW((void)r.forward_kinematics(q, *ctx), std::invalid_argument);
}

TEST(Kinematics, ContextOfAnotherRobotIsRefused) {
  auto ctx = testing::biped().make_context();
  EXPECT_THROW((void)chain().forward_kinematics(chain().model().zero_configuration(), *ctx), std::invalid_argument);
}

TEST(Kinematics, ChildPoseIsParentTimesJoint) {
  // For random configurations of Atlas: every link pose equals its parent's
  // pose times the joint transform, and rotations stay orthonormal.
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(0.1 * i, -0.2, 1.0);
    base.linear() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Configuration q = r.random_configuration(rng, base);
    const auto& p = r.forward_kinematics(q, *ctx);
    const RobotModel& m = r.model();
    EXPECT_TRUE(isometry_near(p[0], base, 1e-15));
    for (std::size_t l = 1; l < m.links().size(); ++l) {
      const Joint& j = m.joint(m.link(l).parent_joint);
      const double v = j.dof == kNone ? 0.0 : q.joints[static_cast<Eigen::Index>(j.dof)];
      EXPECT_TRUE(isometry_near(p[l], p[m.link(l).parent_link] * j.transform(v), 1e-12));
      EXPECT_NEAR((p[l].linear() * p[l].linear().transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    }
  }
}

TEST(Kinematics, AtlasNominalStandsOnItsSoles) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration q = r.nominal_configuration();
  EXPECT_TRUE(r.model().within_limits(q));
  // The right sole is the lower one (its mesh is 0.38 mm deeper): on z = 0; the left 0.38 mm above.
  const double expected_z[2] = {0.081351 - 0.080970, 0.0};
  for (const Limb leg : {Limb::LeftLeg, Limb::RightLeg}) {
    const Eigen::Isometry3d sole = r.end_effector_pose(q, r.description().limb(leg).end_effector, *ctx);
    EXPECT_NEAR(sole.translation().z(), expected_z[static_cast<std::size_t>(leg)], 1e-9) << to_string(leg);
    // Feet flat: the sole's z axis is the world's.
    EXPECT_NEAR(sole.linear().col(2).z(), 1.0, 1e-9) << to_string(leg);
  }
  // The pelvis stands about 0.9 m high (legs 0.05 + 0.374 + 0.422 + 0.081 m, knees bent).
  EXPECT_GT(q.base.translation().z(), 0.85);
  EXPECT_LT(q.base.translation().z(), 0.93);
  // Left foot on the left.
  EXPECT_GT(r.end_effector_pose(q, r.description().limb(Limb::LeftLeg).end_effector, *ctx).translation().y(), 0.05);
}

TEST(Kinematics, AtlasCenterOfMassIsTheMassWeightedMean) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration q = r.nominal_configuration();
  const auto& p = r.forward_kinematics(q, *ctx);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t l = 0; l < p.size(); ++l) {
    sum += r.model().link(l).mass * (p[l] * r.model().link(l).com);
    mass += r.model().link(l).mass;
  }
  EXPECT_NEAR(mass, r.model().total_mass(), 1e-9);
  EXPECT_TRUE((r.center_of_mass(q, *ctx) - sum / mass).isZero(1e-12));
  // Moving the base moves the COM with it.
  Configuration moved = q;
  moved.base.translation() += Eigen::Vector3d(1, -2, 0.5);
  EXPECT_TRUE((r.center_of_mass(moved, *ctx) - sum / mass - Eigen::Vector3d(1, -2, 0.5)).isZero(1e-12));
}

}  // namespace
}  // namespace mrmha::robot
