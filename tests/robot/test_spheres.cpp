// The sphere mode (CollisionMode::Spheres): the sphere covers contain their capsules and every
// triangle of Atlas's meshes, the nominal pose is free, self pairs are the checked link pairs,
// and against the exact mode (FCL meshes) on scenes/industrial.yaml and scenes/stairs.yaml over
// 100 000 seeded configurations per scene (10 000 under a sanitizer) the sphere mode never says
// free where the exact mode finds a collision; the false-rejection rate is measured and bounded.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/robot.h"
#include "mrmha/robot/spheres.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/scene.h"

#include "robot_test_support.h"
#include "sanitizer_test_support.h"
#include "support/test_constants.h"

namespace mrmha::robot {
namespace {

using mrmha::test::kPi;

bool in_union(const std::vector<Sphere>& spheres, const Eigen::Vector3d& p) {
  return std::any_of(spheres.begin(), spheres.end(),
                     [&](const Sphere& s) { return (p - s.centre).norm() <= s.radius; });
}

TEST(Spheres, CapsuleCoverContainsTheCapsule) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double length : {0.0, 0.05, 0.3, 1.2}) {
    const Capsule c{Eigen::Vector3d(0.1, -0.2, 0.3),
                    Eigen::Vector3d(0.1, -0.2, 0.3) + Eigen::Vector3d(1, 2, 2) * (length / 3), 0.07};
    const std::vector<Sphere> cover = cover_capsule(c);
    ASSERT_FALSE(cover.empty());
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d p =
          c.a + (c.b - c.a) * (0.5 + 0.6 * u(rng)) + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      if (!c.contains(p)) continue;
      ASSERT_TRUE(in_union(cover, p)) << "length " << length << " point " << p.transpose();
    }
  }
  EXPECT_THROW((void)cover_capsule(Capsule{}, SphereFitOptions{0.0, 0.0}), std::invalid_argument);
}

TEST(Spheres, AtlasSpheresContainEveryTriangle) {
  const Robot& r = testing::atlas();
  const RobotCollisionModel& cm = r.collision_model();
  std::size_t checked = 0;
  for (std::size_t l = 0; l < r.model().links().size(); ++l) {
    const auto [first, last] = cm.sphere_range(l);
    std::vector<Sphere> own;
    for (std::size_t i = first; i < last; ++i) {
      own.push_back(cm.spheres()[i].sphere);
      EXPECT_EQ(cm.spheres()[i].link, l);
    }
    EXPECT_EQ(own.empty(), !cm.has_geometry(l)) << r.model().link(l).name;
    // The bounding sphere contains every sphere.
    for (const Sphere& s : own)
      EXPECT_LE((s.centre - cm.link_bound(l).centre).norm() + s.radius, cm.link_bound(l).radius) << l;
    for (const CollisionShape& shape : r.model().link(l).collision) {
      ASSERT_EQ(shape.type, ShapeType::Mesh);
      const TriangleMesh& m = *shape.mesh;
      for (const auto& t : m.triangles) {
        const Eigen::Vector3d a = shape.origin * m.vertices[t[0]];
        const Eigen::Vector3d b = shape.origin * m.vertices[t[1]];
        const Eigen::Vector3d c = shape.origin * m.vertices[t[2]];
        // The corners and a barycentric grid of points on the triangle.
        constexpr int kSteps = 4;
        for (int i = 0; i <= kSteps; ++i) {
          for (int j = 0; i + j <= kSteps; ++j) {
            const double u = static_cast<double>(i) / kSteps;
            const double v = static_cast<double>(j) / kSteps;
            const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
            ASSERT_TRUE(in_union(own, p)) << r.model().link(l).name << " point " << p.transpose();
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 200000U);
  EXPECT_EQ(cm.sphere_pairs().size(), cm.checked_pairs().size());
  for (std::size_t i = 0; i < cm.sphere_pairs().size(); ++i) {
    EXPECT_EQ(cm.sphere_pairs()[i].a, cm.checked_pairs()[i].first);
    EXPECT_EQ(cm.sphere_pairs()[i].b, cm.checked_pairs()[i].second);
  }
  EXPECT_LE(cm.spheres().size(), 120U);  // 92 at spacing 1 (docs/robot.md)
}

TEST(Spheres, NominalFreeAndSelfWithoutAField) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  CollisionQuery q;
  q.mode = CollisionMode::Spheres;
  EXPECT_FALSE(r.in_collision(r.nominal_configuration(), *ctx, q));
  // The arm folded into the torso (test_collision.cpp): found, with the exact pairs among the reported ones.
  const RobotModel& m = r.model();
  Configuration folded = r.nominal_configuration();
  folded.joints[testing::dof(m, "l_arm_shy")] = -1.5;
  folded.joints[testing::dof(m, "l_arm_shx")] = 0.0;
  folded.joints[testing::dof(m, "l_arm_ely")] = 1.5;
  folded.joints[testing::dof(m, "l_arm_elx")] = 2.3;
  q.all = true;
  const CollisionReport spheres = r.check_collision(folded, *ctx, q);
  q.mode = CollisionMode::Exact;
  const CollisionReport exact = r.check_collision(folded, *ctx, q);
  ASSERT_TRUE(exact.collision);
  for (const CollisionPair& p : exact.pairs)
    EXPECT_NE(std::find(spheres.pairs.begin(), spheres.pairs.end(), p), spheres.pairs.end()) << p.link_a;
  // A world without a field: refused.
  world::Scene scene;
  scene.boxes.push_back(world::Box{"b", {1, 1, 1}, {}, 0});
  scene.boxes.back().pose.x = 3.0;
  const world::CollisionWorld w(scene);
  auto no_field = r.make_context(&w);
  q.mode = CollisionMode::Spheres;
  EXPECT_THROW((void)r.in_collision(r.nominal_configuration(), *no_field, q), std::invalid_argument);
}

TEST(Spheres, KinematicsMatchTheModel) {
  // The sphere mode's own forward kinematics (unit-axis joints, polynomial sines) leaves the link
  // poses of the context within 1e-11 of RobotModel::forward_kinematics.
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  std::mt19937_64 rng(9);
  CollisionQuery q;
  q.mode = CollisionMode::Spheres;
  q.all = true;
  std::vector<Eigen::Isometry3d> reference;
  for (int i = 0; i < 500; ++i) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(10.0 * (i % 7), -3.0, 1.0);
    base.linear() = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Configuration c = r.random_configuration(rng, base);
    (void)r.check_collision(c, *ctx, q);
    r.model().forward_kinematics(c, reference);
    for (std::size_t l = 0; l < reference.size(); ++l) {
      ASSERT_LT((ctx->link_poses()[l].matrix() - reference[l].matrix()).cwiseAbs().maxCoeff(), 1e-11)
          << "sample " << i << " link " << l;
    }
  }
}

struct Tally {
  int kind = 0;  // 0: random joints, 1: nominal joints moved by up to 0.3 rad
  int checks = 0;
  int spheres_free = 0;
  int sampled = 0;           // checked in both modes
  int exact_free = 0;        // of the sampled
  int false_rejections = 0;  // sampled: exact free, spheres not
  int fast_false_rejections = 0;
};

/// Seeded configurations spread over the scene: random joints within the limits (every other
/// one), or the nominal joints with each joint moved by up to 0.3 rad, at random positions and
/// headings, 0-0.3 m above the nominal height; the feet exempt from the world in 2 of 3.
std::array<Tally, 2> against_exact(const std::string& file, int n, std::uint64_t seed) {
  const Robot& r = testing::atlas();
  const world::Scene scene = world::load_scene(std::filesystem::path(MRMHA_SCENES_DIR) / file);
  const world::CollisionWorld w(scene);
  const world::DistanceField field(w);
  auto ctx = r.make_context(&w, &field);
  auto plain = r.make_context(&w);  // exact mode without the field's sphere filters: the ground truth
  const Configuration nominal = r.nominal_configuration();
  const Eigen::AlignedBox3d b = w.bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<std::size_t> feet = {r.description().end_effector(Limb::LeftLeg).link,
                                         r.description().end_effector(Limb::RightLeg).link};
  std::array<Tally, 2> tallies;
  tallies[1].kind = 1;
  for (int i = 0; i < n; ++i) {
    Tally& t = tallies[static_cast<std::size_t>(i % 2)];
    Eigen::Isometry3d base = nominal.base;
    base.translation().x() = b.min().x() + u(rng) * b.sizes().x();
    base.translation().y() = b.min().y() + u(rng) * b.sizes().y();
    base.translation().z() += 0.3 * u(rng) + (i % 5 == 0 ? u(rng) * b.sizes().z() : 0.0);
    base.linear() = Eigen::AngleAxisd(kPi * (2.0 * u(rng) - 1.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Configuration q = r.random_configuration(rng, base);
    if (i % 2 == 1) {
      for (Eigen::Index d = 0; d < q.joints.size(); ++d) q.joints[d] = nominal.joints[d] + 0.3 * (2.0 * u(rng) - 1.0);
      r.model().clamp_to_limits(q);
    }
    CollisionQuery query;
    query.mode = CollisionMode::Spheres;
    if (i % 3 != 0) query.world_exempt_links = feet;
    query.self = i % 7 != 0;  // some world-only checks (no early exit on self-collision)
    const bool spheres = r.in_collision(q, *ctx, query);
    ++t.checks;
    if (!spheres) ++t.spheres_free;
    const bool sample = i % 10 < 2;  // both kinds
    if (spheres && !sample) continue;
    query.mode = CollisionMode::Exact;
    const bool exact = r.in_collision(q, *plain, query);
    if (!spheres) {
      EXPECT_FALSE(exact) << file << " sample " << i;
    }
    if (sample) {
      // Exact mode with the field (its links and pairs filtered by the sphere sets first) answers as without.
      EXPECT_EQ(r.in_collision(q, *ctx, query), exact) << file << " sample " << i;
      ++t.sampled;
      if (!exact) {
        ++t.exact_free;
        if (spheres) ++t.false_rejections;
        query.mode = CollisionMode::Fast;
        if (r.in_collision(q, *ctx, query)) ++t.fast_false_rejections;
      }
    }
  }
  return tallies;
}

TEST(Spheres, NeverFreeWhereExactCollidesIndustrialAndStairs) {
  const int n = mrmha::test::kSanitized ? 10000 : 100000;
  for (const char* file : {"industrial.yaml", "stairs.yaml"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::array<Tally, 2> tallies = against_exact(file, n, 2026);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const Tally& t : tallies) {
      const double rate = t.exact_free > 0 ? static_cast<double>(t.false_rejections) / t.exact_free : 0.0;
      const double fast_rate = t.exact_free > 0 ? static_cast<double>(t.fast_false_rejections) / t.exact_free : 0.0;
      std::printf(
          "[ spheres  ] %s, %s: %d checks, %d free; of %d also checked exactly, %d exact-free: spheres reject %d "
          "(%.1f%%), capsules (Fast) %d (%.1f%%); %.2f s for both kinds\n",
          file, t.kind == 0 ? "random joints" : "nominal +- 0.3 rad", t.checks, t.spheres_free, t.sampled, t.exact_free,
          t.false_rejections, 100.0 * rate, t.fast_false_rejections, 100.0 * fast_rate, s);
      EXPECT_GT(t.spheres_free, t.checks / 20) << file << " kind " << t.kind;  // free answers happen ...
      EXPECT_GT(t.exact_free, t.sampled / 10) << file << " kind " << t.kind;
      // ... and the spheres reject at most a few more exact-free configurations than the capsules.
      EXPECT_LT(rate, fast_rate + 0.1) << file << " kind " << t.kind;
    }
  }
}

}  // namespace
}  // namespace mrmha::robot
