// Inverse kinematics per limb: round trips (FK of the solution reaches the
// target within tolerance, joint limits kept, other joints untouched) for many
// seeded random reachable targets on every Atlas limb; unreachable targets
// fail with an honest residual; position-only mode on the 3-joint biped legs;
// solve_points_ik: a point of Atlas's thigh (the crawl's knee) placed by the hip's joints, two points at once
// with the base's height and tilt, limits kept, the unreachable reported.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/inverse_kinematics.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

double rotation_angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

class AtlasIk : public ::testing::TestWithParam<Limb> {};

TEST_P(AtlasIk, RoundTripsOnRandomReachableTargets) {
  const Robot& r = testing::atlas();
  const Limb limb = GetParam();
  const LimbChain& chain = r.description().limb(limb);
  auto ctx = r.make_context();
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(100 + static_cast<std::uint64_t>(limb));
  IkOptions options;
  constexpr int kTargets = 150;
  int solved = 0;
  for (int i = 0; i < kTargets; ++i) {
    // A random configuration defines a reachable target; the solve starts from
    // it with the limb at its nominal joints (the rest, e.g. the torso, as in the target).
    const Configuration goal = r.random_configuration(rng, nominal.base);
    const Eigen::Isometry3d target = r.end_effector_pose(goal, chain.end_effector, *ctx);
    Configuration q = goal;
    for (const std::size_t d : chain.dofs)
      q.joints[static_cast<Eigen::Index>(d)] = nominal.joints[static_cast<Eigen::Index>(d)];
    const Configuration before = q;
    options.seed = static_cast<std::uint64_t>(i) + 1;
    const IkResult res = solve_limb_ik(r, limb, target, q, *ctx, options);
    ASSERT_TRUE(r.model().within_limits(q)) << i;
    const Eigen::Isometry3d reached = r.end_effector_pose(q, chain.end_effector, *ctx);
    EXPECT_NEAR((reached.translation() - target.translation()).norm(), res.position_error, 1e-12) << i;
    if (res.success) {
      ++solved;
      EXPECT_LE(res.position_error, options.position_tolerance) << i;
      EXPECT_LE(rotation_angle(reached, target), options.orientation_tolerance + 1e-9) << i;
    }
    // Only the limb's joints moved.
    for (Eigen::Index k = 0; k < q.joints.size(); ++k) {
      const bool in_limb =
          std::find(chain.dofs.begin(), chain.dofs.end(), static_cast<std::size_t>(k)) != chain.dofs.end();
      if (!in_limb) {
        EXPECT_EQ(q.joints[k], before.joints[k]) << i << " joint " << k;
      }
    }
  }
  EXPECT_EQ(solved, kTargets) << to_string(limb);
}

std::string limb_name(const ::testing::TestParamInfo<Limb>& p) { return to_string(p.param); }

INSTANTIATE_TEST_SUITE_P(Limbs, AtlasIk, ::testing::ValuesIn(kAllLimbs), limb_name);

TEST(Ik, UnreachableTargetFailsHonestly) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  Configuration q = r.nominal_configuration();
  const std::size_t foot = r.description().limb(Limb::LeftLeg).end_effector;
  Eigen::Isometry3d target = r.end_effector_pose(q, foot, *ctx);
  target.translation().z() -= 1.0;  // a metre below the sole: out of the leg's reach
  IkOptions o;
  o.max_restarts = 3;
  const IkResult res = solve_limb_ik(r, Limb::LeftLeg, target, q, *ctx, o);
  EXPECT_FALSE(res.success);
  EXPECT_GT(res.position_error, 0.5);
  EXPECT_EQ(res.restarts, 3);
  EXPECT_TRUE(r.model().within_limits(q));
  // The leg is stretched towards it: the best attempt is closer than the start.
  EXPECT_LT(res.position_error, 1.0);
}

TEST(Ik, SolutionIsDeterministicForASeed) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(9);
  const Configuration goal = r.random_configuration(rng, nominal.base);
  const Eigen::Isometry3d target = r.end_effector_pose(goal, r.description().limb(Limb::RightArm).end_effector, *ctx);
  Configuration a = goal;
  Configuration b = goal;
  for (const std::size_t d : r.description().limb(Limb::RightArm).dofs) {
    a.joints[static_cast<Eigen::Index>(d)] = b.joints[static_cast<Eigen::Index>(d)] = 0.5;
  }
  (void)solve_limb_ik(r, Limb::RightArm, target, a, *ctx);
  auto other = r.make_context();
  (void)solve_limb_ik(r, Limb::RightArm, target, b, *other);
  EXPECT_EQ(a.joints, b.joints);
}

TEST(Ik, BipedLegPositionOnly) {
  // Three pitch joints cannot reach arbitrary poses; position-only targets in
  // the leg's sagittal plane they can.
  const Robot& r = testing::biped();
  auto ctx = r.make_context();
  const Configuration nominal = r.nominal_configuration();
  IkOptions o;
  o.orientation_weight = 0.0;
  std::mt19937_64 rng(4);
  for (int i = 0; i < 50; ++i) {
    const Configuration goal = r.random_configuration(rng, nominal.base);
    const std::size_t foot = r.description().limb(Limb::RightLeg).end_effector;
    const Eigen::Isometry3d target = r.end_effector_pose(goal, foot, *ctx);
    Configuration q = nominal;
    const IkResult res = solve_limb_ik(r, Limb::RightLeg, target, q, *ctx, o);
    EXPECT_TRUE(res.success) << i;
    EXPECT_LE((r.end_effector_pose(q, foot, *ctx).translation() - target.translation()).norm(), o.position_tolerance);
    EXPECT_TRUE(r.model().within_limits(q));
  }
}

TEST(Ik, BadInputIsRefused) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  Configuration q = r.nominal_configuration();
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW((void)solve_limb_ik(r, Limb::LeftArm, nan, q, *ctx), std::invalid_argument);
  Configuration small;
  small.joints = Eigen::VectorXd::Zero(3);
  EXPECT_THROW((void)solve_limb_ik(r, Limb::LeftArm, Eigen::Isometry3d::Identity(), small, *ctx),
               std::invalid_argument);
  // A robot without a description of its limbs.
  const Robot& c = testing::chain();
  auto cctx = c.make_context();
  Configuration cq = c.model().zero_configuration();
  EXPECT_THROW((void)solve_limb_ik(c, Limb::LeftLeg, Eigen::Isometry3d::Identity(), cq, *cctx), std::invalid_argument);
}

TEST(Ik, PointsOfLinksByTheirJointsAndTheBase) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const RobotModel& m = r.model();
  const std::size_t thigh = m.link_index("l_uleg");
  const Eigen::Vector3d knee(0.06, 0.03, -0.35);  // near the knee, in the thigh's frame
  std::vector<std::size_t> hip;
  for (const char* j : {"l_leg_hpz", "l_leg_hpx", "l_leg_hpy"}) hip.push_back(m.joint(m.joint_index(j)).dof);
  std::mt19937_64 rng(5);
  const Configuration nominal = r.nominal_configuration();
  for (int i = 0; i < 10; ++i) {
    Configuration goal = nominal;
    std::uniform_real_distribution<double> u(-0.15, 0.15);  // inside the limits (hpz: [-0.17, 1.22])
    for (const std::size_t d : hip) goal.joints[static_cast<Eigen::Index>(d)] += u(rng);
    m.clamp_to_limits(goal);
    const Eigen::Vector3d target = r.forward_kinematics(goal, *ctx)[thigh] * knee;
    Configuration q = nominal;
    const IkResult res = solve_point_ik(r, thigh, knee, hip, target, q, *ctx);
    EXPECT_TRUE(res.success) << i << ": " << res.position_error << " after " << res.iterations;
    EXPECT_LE((r.forward_kinematics(q, *ctx)[thigh] * knee - target).norm(), 1e-4);
    EXPECT_TRUE(m.within_limits(q));
    for (Eigen::Index k = 0; k < q.joints.size(); ++k) {  // only the hip moved
      if (std::find(hip.begin(), hip.end(), static_cast<std::size_t>(k)) == hip.end()) {
        EXPECT_EQ(q.joints[k], nominal.joints[k]);
      }
    }
  }
  // A point on a sphere around the hip cannot move along its radius by the hip alone; with the base's height it can.
  const Eigen::Vector3d at = r.forward_kinematics(nominal, *ctx)[thigh] * knee;
  const std::size_t rthigh = m.link_index("r_uleg");
  const Eigen::Vector3d rknee(0.06, -0.03, -0.35);
  const Eigen::Vector3d rat = r.forward_kinematics(nominal, *ctx)[rthigh] * rknee;
  std::vector<std::size_t> both = hip;
  for (const char* j : {"r_leg_hpz", "r_leg_hpx", "r_leg_hpy"}) both.push_back(m.joint(m.joint_index(j)).dof);
  const std::vector<PointTarget> up = {{thigh, knee, at + Eigen::Vector3d(0, 0, 0.05), 1.0},
                                       {rthigh, rknee, rat + Eigen::Vector3d(0, 0, 0.05), 1.0}};
  Configuration fixed = nominal;
  EXPECT_FALSE(solve_points_ik(r, up, both, fixed, *ctx).success);
  Configuration moving = nominal;
  PointIkOptions o;
  o.base_height = true;
  o.base_tilt = true;
  const IkResult res = solve_points_ik(r, up, both, moving, *ctx, o);
  EXPECT_TRUE(res.success) << res.position_error;
  EXPECT_NEAR(moving.base.translation().z() - nominal.base.translation().z(), 0.05, 0.01);
  EXPECT_DOUBLE_EQ(moving.base.translation().x(), nominal.base.translation().x());
  // Bad input.
  Configuration q = nominal;
  EXPECT_THROW((void)solve_point_ik(r, m.links().size(), knee, hip, at, q, *ctx), std::invalid_argument);
  EXPECT_THROW((void)solve_point_ik(r, thigh, knee, {r.dof_count()}, at, q, *ctx), std::invalid_argument);
  EXPECT_THROW((void)solve_point_ik(r, thigh, knee, hip, Eigen::Vector3d::Constant(std::nan("")), q, *ctx),
               std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::robot
