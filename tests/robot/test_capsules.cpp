// The fast geometry: segment distance against brute force, capsule fitting
// (every vertex inside, every triangle inside one capsule: conservative), and
// the capsules of every Atlas and test-robot link checked against their meshes.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/capsule.h"
#include "mrmha/robot/collision_model.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

Eigen::Vector3d random_point(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

double brute_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int kSteps = 400;
  for (int i = 0; i <= kSteps; ++i) {
    const Eigen::Vector3d p = p0 + (p1 - p0) * (i / static_cast<double>(kSteps));
    // For a fixed p the closest point on [q0, q1] is a projection.
    const Eigen::Vector3d d = q1 - q0;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - q0).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (q0 + t * d - p).norm());
  }
  return best;
}

TEST(Capsules, SegmentDistanceMatchesBruteForce) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p0 = random_point(rng, 1.0);
    const Eigen::Vector3d q0 = random_point(rng, 1.0);
    Eigen::Vector3d p1 = random_point(rng, 1.0);
    Eigen::Vector3d q1 = random_point(rng, 1.0);
    if (i % 10 == 1) q1 = q0 + (p1 - p0) * 0.7;  // parallel
    if (i % 10 == 2) p1 = p0;                    // a point
    if (i % 10 == 3) q1 = q0;
    const double exact = std::sqrt(segment_distance_squared(p0, p1, q0, q1));
    const double brute = brute_segment_distance(p0, p1, q0, q1);
    EXPECT_LE(exact, brute + 1e-12) << i;
    EXPECT_GE(exact, brute - 0.01) << i;  // the brute force samples p every 1/400 of the segment
  }
  // Hand-computed: crossing segments 1 apart; parallel ones side by side.
  EXPECT_NEAR(segment_distance_squared({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}), 1.0, 1e-15);
  EXPECT_NEAR(segment_distance_squared({0, 0, 0}, {1, 0, 0}, {0.5, 2, 0}, {3, 2, 0}), 4.0, 1e-15);
  EXPECT_NEAR(segment_distance_squared({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.0, 1e-15);
  const Capsule a{{0, 0, 0}, {1, 0, 0}, 0.2};
  const Capsule b{{0, 0.5, 0}, {1, 0.5, 0}, 0.2};
  EXPECT_NEAR(capsule_distance(a, b), 0.1, 1e-15);
  EXPECT_FALSE(capsules_overlap(a, b));
  EXPECT_TRUE(capsules_overlap(a, Capsule{{0, 0.39, 0}, {1, 0.39, 0}, 0.2}));
}

TEST(Capsules, FitContainsEveryPointAndIsTight) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    // A stretched, rotated, shifted point cloud.
    const Eigen::Vector3d stretch(0.05 + 0.5 * (i % 7), 0.1, 0.02 + 0.01 * (i % 5));
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.3 * i, random_point(rng, 1.0).normalized()).toRotationMatrix();
    const Eigen::Vector3d shift = random_point(rng, 2.0);
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k < 50 + i; ++k) pts.push_back(rot * random_point(rng, 1.0).cwiseProduct(stretch) + shift);
    const Capsule c = fit_capsule(pts);
    for (const Eigen::Vector3d& p : pts) ASSERT_TRUE(c.contains(p)) << i;
    // Not absurdly large: within the bounding sphere of the cloud.
    double far = 0.0;
    for (const Eigen::Vector3d& p : pts) far = std::max(far, (p - shift).norm());
    EXPECT_LE(c.radius, far + 1e-6) << i;
  }
  // A 1 x 0.1 x 0.1 box's corners: every corner on the circle of radius
  // sqrt(0.05^2 + 0.05^2) about the long axis, so the best segment is the box's full length.
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.emplace_back((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.05 : -0.05, (k & 4) ? 0.05 : -0.05);
  const Capsule box = fit_capsule(corners);
  EXPECT_NEAR(box.radius, std::sqrt(0.005), 1e-6);
  EXPECT_NEAR(box.length(), 1.0, 1e-6);
  EXPECT_NEAR(std::abs((box.b - box.a).normalized().x()), 1.0, 1e-6);
  EXPECT_LT(box.volume(), 0.0175);  // pi r^2 + 4/3 pi r^3 = 0.0172; the box itself is 0.01
}

TEST(Capsules, FitCapsulesCoverEveryTriangle) {
  // An L-shaped mesh: two long boxes at right angles; several capsules fit it
  // better than one, and each triangle lies in one capsule.
  TriangleMesh m;
  auto add_box = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (int k = 0; k < 8; ++k)
      m.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
    const std::uint32_t f[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                                    {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    for (const auto& t : f) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  };
  add_box({0, 0, 0}, {1, 0.1, 0.1});
  add_box({0, 0, 0}, {0.1, 1, 0.1});
  const std::vector<Capsule> one = fit_capsules(m, {}, {.max_capsules = 1});
  const std::vector<Capsule> many = fit_capsules(m, {}, {.max_capsules = 4});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_GT(many.size(), 1u);
  double v_many = 0.0;
  for (const Capsule& c : many) v_many += c.volume();
  EXPECT_LT(v_many, 0.85 * one.front().volume());
  for (const auto& cs : {one, many}) {
    for (const auto& t : m.triangles) {
      bool inside = false;
      for (const Capsule& c : cs) {
        inside =
            inside || (c.contains(m.vertices[t[0]]) && c.contains(m.vertices[t[1]]) && c.contains(m.vertices[t[2]]));
      }
      EXPECT_TRUE(inside);
    }
  }
}

/// Every triangle of every collision shape of `robot` lies inside one capsule
/// of its link: the fast mode's geometry contains the exact one.
void expect_capsules_contain_meshes(const Robot& robot) {
  const RobotModel& m = robot.model();
  const RobotCollisionModel& cm = robot.collision_model();
  std::size_t vertices = 0;
  for (std::size_t l = 0; l < m.links().size(); ++l) {
    const auto [c0, c1] = cm.capsule_range(l);
    EXPECT_EQ(c0 == c1, m.link(l).collision.empty()) << m.link(l).name;
    for (const CollisionShape& s : m.link(l).collision) {
      if (s.type != ShapeType::Mesh) continue;
      for (const auto& t : s.mesh->triangles) {
        bool inside = false;
        for (std::size_t c = c0; c < c1 && !inside; ++c) {
          const Capsule& cap = cm.capsules()[c].capsule;
          inside = cap.contains(s.origin * s.mesh->vertices[t[0]]) && cap.contains(s.origin * s.mesh->vertices[t[1]]) &&
                   cap.contains(s.origin * s.mesh->vertices[t[2]]);
        }
        ASSERT_TRUE(inside) << m.link(l).name;
        vertices += 3;
      }
    }
  }
  if (robot.model().name() == "drc_skeleton") {
    EXPECT_GT(vertices, 40000u);
  }
}

TEST(Capsules, AtlasCapsulesContainEveryMeshVertex) { expect_capsules_contain_meshes(testing::atlas()); }

TEST(Capsules, FclCapsuleFrameMatchesTheSegment) {
  // The FCL capsule (z axis, centred) of each link capsule has the same end points.
  for (const LinkCapsule& lc : testing::atlas().collision_model().capsules()) {
    const double half = 0.5 * lc.capsule.length();
    const Eigen::Vector3d a = lc.frame * Eigen::Vector3d(0, 0, -half);
    const Eigen::Vector3d b = lc.frame * Eigen::Vector3d(0, 0, half);
    EXPECT_TRUE((a - lc.capsule.a).isZero(1e-9) || (a - lc.capsule.b).isZero(1e-9));
    EXPECT_TRUE((b - lc.capsule.b).isZero(1e-9) || (b - lc.capsule.a).isZero(1e-9));
  }
}

TEST(Capsules, PrimitivesOfTheBiped) {
  const Robot& r = testing::biped();
  const RobotModel& m = r.model();
  const RobotCollisionModel& cm = r.collision_model();
  // Cylinders: the capsule of the same axis and radius.
  const auto [t0, t1] = cm.capsule_range(m.link_index("l_thigh"));
  ASSERT_EQ(t1 - t0, 1u);
  const Capsule& thigh = cm.capsules()[t0].capsule;
  EXPECT_NEAR(thigh.radius, 0.04, 1e-6);
  EXPECT_NEAR(thigh.length(), 0.3, 1e-9);
  EXPECT_NEAR(0.5 * (thigh.a + thigh.b).z(), -0.2, 1e-12);
  // Spheres: a point capsule.
  const auto [h0, h1] = cm.capsule_range(m.link_index("l_hand"));
  ASSERT_EQ(h1 - h0, 1u);
  EXPECT_NEAR(cm.capsules()[h0].capsule.length(), 0.0, 1e-15);
  EXPECT_NEAR(cm.capsules()[h0].capsule.radius, 0.04, 1e-12);
  // Boxes: every corner inside.
  for (const char* name : {"pelvis", "torso", "l_foot"}) {
    const Link& link = m.link(m.link_index(name));
    const auto [b0, b1] = cm.capsule_range(m.link_index(name));
    ASSERT_EQ(b1 - b0, 1u);
    const CollisionShape& s = link.collision.at(0);
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner =
          s.origin *
          (0.5 * s.box_size.cwiseProduct(Eigen::Vector3d((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1)));
      EXPECT_TRUE(cm.capsules()[b0].capsule.contains(corner)) << name;
    }
  }
}

TEST(Capsules, SelfCollisionPairs) {
  const Robot& r = testing::biped();
  const RobotModel& m = r.model();
  const RobotCollisionModel& cm = r.collision_model();
  auto id = [&](const char* n) { return m.link_index(n); };
  // Adjacent: never checked. Two apart through a geometry-less link: checked.
  EXPECT_FALSE(cm.pair_checked(id("pelvis"), id("torso")));
  EXPECT_FALSE(cm.pair_checked(id("l_thigh"), id("l_shin")));
  EXPECT_TRUE(cm.pair_checked(id("l_thigh"), id("l_foot")));
  EXPECT_TRUE(cm.pair_checked(id("torso"), id("l_upper_arm")));
  EXPECT_TRUE(cm.pair_checked(id("l_hand"), id("r_hand")));
  // Listed in test_biped.yaml.
  EXPECT_FALSE(cm.pair_checked(id("l_thigh"), id("r_thigh")));
  EXPECT_EQ(cm.listed_pair_count(), 1u);
  // 14 links with geometry: 91 pairs; 11 adjacent (pelvis-torso, pelvis-thighs, thigh-shin, shin-foot,
  // upper arm-forearm, forearm-hand; the upper arms hang from geometry-less shoulders), 1 listed.
  EXPECT_EQ(cm.adjacent_pair_count(), 11u);
  EXPECT_EQ(cm.checked_pairs().size(), 91u - 11u - 1u);
  // The geometry-less shoulder links never appear.
  for (const auto& [a, b] : cm.checked_pairs()) {
    EXPECT_TRUE(cm.has_geometry(a));
    EXPECT_TRUE(cm.has_geometry(b));
  }
}

}  // namespace
}  // namespace mrmha::robot
