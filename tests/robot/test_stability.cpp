// Convex hulls, polygon distances, support polygons of given contacts and the
// quasi-static stability test on constructed poses (biped: numbers by hand;
// Atlas: standing, one foot, leaning).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/stability.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

using testing::dof;

TEST(Polygon, ConvexHull) {
  const std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {1, 1}, {0.2, 0.9}};
  const std::vector<Eigen::Vector2d> hull = convex_hull(pts);
  ASSERT_EQ(hull.size(), 4u);  // interior, duplicate and collinear points dropped
  EXPECT_TRUE(hull[0].isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(hull[1].isApprox(Eigen::Vector2d(1, 0)));  // counter-clockwise
  EXPECT_TRUE(hull[2].isApprox(Eigen::Vector2d(1, 1)));
  EXPECT_TRUE(hull[3].isApprox(Eigen::Vector2d(0, 1)));
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);
  // Random clouds: every point inside or on the hull.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    std::vector<Eigen::Vector2d> cloud;
    for (int k = 0; k < 30; ++k) cloud.emplace_back(u(rng), u(rng));
    const auto h = convex_hull(cloud);
    for (const auto& p : cloud) EXPECT_GE(signed_distance_to_polygon(h, p), -1e-12);
  }
}

TEST(Polygon, SignedDistance) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(signed_distance_to_polygon(square, {1, 0.5}), 0.5);
  EXPECT_NEAR(signed_distance_to_polygon(square, {1.9, 0.5}), 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(signed_distance_to_polygon(square, {3, 0.5}), -1.0);
  EXPECT_DOUBLE_EQ(signed_distance_to_polygon(square, {3, 2}), -std::sqrt(2.0));
  const std::vector<Eigen::Vector2d> segment = {{0, 0}, {1, 0}};
  EXPECT_DOUBLE_EQ(signed_distance_to_polygon(segment, {0.5, 0.25}), -0.25);
  EXPECT_TRUE(std::isinf(signed_distance_to_polygon({}, {0, 0})));
}

std::vector<std::size_t> contacts(const Robot& r, std::initializer_list<Limb> limbs) {
  std::vector<std::size_t> out;
  for (const Limb l : limbs) out.push_back(r.description().limb(l).end_effector);
  return out;
}

TEST(Stability, BipedStandingByHand) {
  // Soles: x in [-0.07, 0.13] (foot box centre 0.03 ahead of the ankle), y in
  // [0.05, 0.15] and [-0.15, -0.05]. COM x: the two feet (1 kg each) at
  // x = 0.03, everything else at 0: 0.06 / 48 = 0.00125; y = 0 by symmetry.
  const Robot& r = testing::biped();
  auto ctx = r.make_context();
  const Configuration q = r.nominal_configuration();
  const StabilityReport both = static_stability(r, q, contacts(r, {Limb::LeftLeg, Limb::RightLeg}), 0.02, *ctx);
  EXPECT_NEAR(both.com.x(), 0.06 / 48.0, 1e-12);
  EXPECT_NEAR(both.com.y(), 0.0, 1e-12);
  ASSERT_EQ(both.polygon.size(), 4u);
  EXPECT_NEAR(both.polygon[0].x(), -0.07, 1e-12);
  EXPECT_NEAR(both.polygon[0].y(), -0.15, 1e-12);
  EXPECT_NEAR(both.polygon[2].x(), 0.13, 1e-12);
  EXPECT_NEAR(both.polygon[2].y(), 0.15, 1e-12);
  EXPECT_TRUE(both.stable);
  EXPECT_NEAR(both.margin, 0.07 + 0.06 / 48.0, 1e-12);  // nearest edge: the heels
  // The margin asked for decides.
  EXPECT_FALSE(static_stability(r, q, contacts(r, {Limb::LeftLeg, Limb::RightLeg}), 0.08, *ctx).stable);
  // One foot: the COM (y = 0) is 0.05 beside the left sole.
  const StabilityReport left = static_stability(r, q, contacts(r, {Limb::LeftLeg}), 0.0, *ctx);
  EXPECT_FALSE(left.stable);
  EXPECT_NEAR(left.margin, -0.05, 1e-12);
  // No contacts: never stable.
  EXPECT_FALSE(static_stability(r, q, {}, 0.0, *ctx).stable);
}

TEST(Stability, BipedLeaningForward) {
  // Hips pitched by a, ankles by -a: the feet stay flat but move back under
  // the body by 0.8 s (s = sin a; hip to ankle 0.8 m), the legs' masses too
  // (thigh 3 kg at 0.2 s, shin 2 kg at 0.6 s, foot 1 kg at 0.8 s back), so per
  // leg sum m x = 0.03 - 2.6 s and COM x = (0.06 - 5.2 s) / 48. Front edge
  // 0.13 - 0.8 s, back edge -0.07 - 0.8 s, sides 0.15 from the COM:
  //   margin = min(0.12875 - 0.691667 s, 0.07125 + 0.691667 s, 0.15),
  // stable (margin >= 0) while s < 0.12875 / 0.691667, a < 0.187.
  const Robot& r = testing::biped();
  auto ctx = r.make_context();
  const auto feet = contacts(r, {Limb::LeftLeg, Limb::RightLeg});
  for (const double a : {0.0, 0.05, 0.1, 0.15, 0.18, 0.19, 0.25}) {
    Configuration q = r.nominal_configuration();
    for (const char* side : {"l", "r"}) {
      q.joints[dof(r.model(), std::string(side) + "_hip_pitch")] = a;
      q.joints[dof(r.model(), std::string(side) + "_ankle")] = -a;
    }
    const double s = std::sin(a);
    const double k = 0.8 - 5.2 / 48.0;
    const double expected = std::min({0.13 - 0.06 / 48.0 - k * s, 0.07 + 0.06 / 48.0 + k * s, 0.15});
    const StabilityReport rep = static_stability(r, q, feet, 0.0, *ctx);
    EXPECT_NEAR(rep.com.x(), (0.06 - 5.2 * s) / 48.0, 1e-12) << a;
    EXPECT_NEAR(rep.margin, expected, 1e-12) << a;
    EXPECT_EQ(rep.stable, a < 0.187) << a << " margin " << rep.margin;
  }
}

TEST(Stability, AtlasStandingOneFootAndHands) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration q = r.nominal_configuration();
  const StabilityReport both = static_stability(r, q, contacts(r, {Limb::LeftLeg, Limb::RightLeg}), 0.05, *ctx);
  EXPECT_TRUE(both.stable);
  EXPECT_GT(both.margin, 0.08);
  EXPECT_EQ(both.polygon.size(), 4u);
  EXPECT_NEAR(both.com.y(), 0.0, 0.01);  // left-right symmetric
  EXPECT_GT(both.com.z(), 0.95);
  EXPECT_LT(both.com.z(), 1.15);
  EXPECT_FALSE(static_stability(r, q, contacts(r, {Limb::RightLeg}), 0.0, *ctx).stable);
  // Hands add contact points: support with feet and hands is at least as large.
  const StabilityReport four =
      static_stability(r, q, contacts(r, {Limb::LeftLeg, Limb::RightLeg, Limb::LeftArm, Limb::RightArm}), 0.05, *ctx);
  EXPECT_GE(four.margin, both.margin - 1e-12);
}

}  // namespace
}  // namespace mrmha::robot
