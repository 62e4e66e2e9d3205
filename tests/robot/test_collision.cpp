// Collision checks: self-collision poses computed by hand (test chain, test
// biped) and constructed on Atlas (arm folded into the torso), the nominal
// pose free, the robot against a wall at a known distance (CollisionWorld),
// feet standing on the ground, and the fast mode never answering "free" where
// the exact mode finds a collision, over thousands of seeded random configurations.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

#include "robot_test_support.h"
#include "support/test_constants.h"

namespace mrmha::robot {
namespace {

using testing::dof;

using mrmha::test::kPi;

CollisionQuery query(CollisionMode mode, bool all = true) {
  CollisionQuery q;
  q.mode = mode;
  q.all = all;
  return q;
}

bool contains(const std::vector<CollisionPair>& pairs, const CollisionPair& p) {
  return std::find(pairs.begin(), pairs.end(), p) != pairs.end();
}

/// Every pair of `sub` is in `super`.
::testing::AssertionResult subset(const std::vector<CollisionPair>& sub, const std::vector<CollisionPair>& super) {
  for (const CollisionPair& p : sub) {
    if (!contains(super, p))
      return ::testing::AssertionFailure() << "pair " << p.link_a << "-" << p.link_b << " missing";
  }
  return ::testing::AssertionSuccess();
}

/// The exact answer without any of Robot's shortcuts (capsule filters, the
/// bounding-box query): every checked link pair's FCL shapes against each
/// other, every link's shapes against the world. Sorted like Robot's report
/// (self pairs in checked-pair order, then world contacts by link).
std::vector<CollisionPair> reference_pairs(const Robot& r, const Configuration& q, const world::CollisionWorld* w,
                                           const std::vector<std::size_t>& exempt) {
  const RobotCollisionModel& cm = r.collision_model();
  std::vector<Eigen::Isometry3d> poses;
  r.model().forward_kinematics(q, poses);
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  for (const ExactShape& s : cm.exact_shapes()) {
    objects.push_back(std::make_unique<fcl::CollisionObjectd>(s.geometry, poses[s.link] * s.origin));
    objects.back()->computeAABB();
  }
  std::vector<CollisionPair> out;
  fcl::CollisionRequestd request;
  for (const auto& [a, b] : cm.checked_pairs()) {
    bool hit = false;
    for (std::size_t i = cm.exact_range(a).first; i < cm.exact_range(a).second && !hit; ++i) {
      for (std::size_t j = cm.exact_range(b).first; j < cm.exact_range(b).second && !hit; ++j) {
        fcl::CollisionResultd result;
        hit = fcl::collide(objects[i].get(), objects[j].get(), request, result) > 0;
      }
    }
    if (hit) out.push_back({a, b});
  }
  if (w != nullptr) {
    auto wctx = w->make_context();
    for (std::size_t l = 0; l < r.model().links().size(); ++l) {
      if (std::find(exempt.begin(), exempt.end(), l) != exempt.end()) continue;
      bool hit = false;
      for (std::size_t i = cm.exact_range(l).first; i < cm.exact_range(l).second && !hit; ++i) {
        hit = w->collides(*objects[i], *wctx);
      }
      if (hit) out.push_back({l, kNone});
    }
  }
  return out;
}

// ---------------------------------------------------------------------------
// Self-collision
// ---------------------------------------------------------------------------

TEST(SelfCollision, ChainByHand) {
  // j2 = 90 deg turns link2 straight down from (0, 0, 0.6): link3's sphere
  // (radius 0.05) sits 0.4 + j3 lower. At j3 = 0 its centre (0, 0, 0.2) is on
  // link1's cylinder axis (z in [0.15, 0.55]); at j3 = 0.15 it is at z = 0.05,
  // inside the base box (z in [0, 0.1]) and clear of the cylinder.
  const Robot& r = testing::chain();
  auto ctx = r.make_context();
  const std::size_t base = 0, link1 = 1, link3 = 3;
  Configuration q = r.model().zero_configuration();
  for (const CollisionMode m : {CollisionMode::Fast, CollisionMode::Exact}) {
    EXPECT_FALSE(r.in_collision(q, *ctx, query(m))) << static_cast<int>(m);
  }
  q.joints << 0.0, kPi / 2, 0.0;
  const CollisionReport exact = r.check_collision(q, *ctx, query(CollisionMode::Exact));
  EXPECT_EQ(exact.pairs, (std::vector<CollisionPair>{{link1, link3}}));
  EXPECT_TRUE(subset(exact.pairs, r.check_collision(q, *ctx, query(CollisionMode::Fast)).pairs));
  q.joints << 0.0, kPi / 2, 0.15;
  const CollisionReport low = r.check_collision(q, *ctx, query(CollisionMode::Exact));
  EXPECT_EQ(low.pairs, (std::vector<CollisionPair>{{base, link3}}));
  EXPECT_TRUE(subset(low.pairs, r.check_collision(q, *ctx, query(CollisionMode::Fast)).pairs));
  // Self-collision off: nothing to find without a world.
  CollisionQuery none = query(CollisionMode::Exact);
  none.self = false;
  EXPECT_FALSE(r.in_collision(q, *ctx, none));
}

TEST(SelfCollision, BipedArmIntoTorso) {
  // Shoulder roll -0.6 turns the left upper arm (from (0, 0.27, 0.45)) inward:
  // its lower end reaches y = 0.27 - 0.275 sin 0.6 = 0.12 < 0.15 at z = 0.22,
  // inside the torso box.
  const Robot& r = testing::biped();
  const RobotModel& m = r.model();
  auto ctx = r.make_context();
  Configuration q = r.nominal_configuration();
  for (const CollisionMode mode : {CollisionMode::Fast, CollisionMode::Exact}) {
    EXPECT_FALSE(r.in_collision(q, *ctx, query(mode))) << "nominal, mode " << static_cast<int>(mode);
  }
  q.joints[dof(m, "l_shoulder_roll")] = -0.6;
  const CollisionReport exact = r.check_collision(q, *ctx, query(CollisionMode::Exact));
  EXPECT_TRUE(exact.collision);
  EXPECT_TRUE(contains(exact.pairs, {m.link_index("torso"), m.link_index("l_upper_arm")}));
  EXPECT_TRUE(subset(exact.pairs, r.check_collision(q, *ctx, query(CollisionMode::Fast)).pairs));
  // First-hit mode stops at one pair.
  EXPECT_EQ(r.check_collision(q, *ctx, query(CollisionMode::Exact, false)).pairs.size(), 1u);
}

TEST(SelfCollision, AtlasNominalIsFree) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration q = r.nominal_configuration();
  for (const CollisionMode mode : {CollisionMode::Fast, CollisionMode::Exact}) {
    const CollisionReport rep = r.check_collision(q, *ctx, query(mode));
    EXPECT_FALSE(rep.collision) << "mode " << static_cast<int>(mode) << ": "
                                << (rep.pairs.empty() ? ""
                                                      : r.model().link(rep.pairs[0].link_a).name + "-" +
                                                            r.model().link(rep.pairs[0].link_b).name);
  }
  EXPECT_GT(r.self_distance_fast(q, *ctx), 0.0);
}

TEST(SelfCollision, AtlasArmFoldedIntoTorso) {
  // Shoulder forward (shy -1.5), elbow fully folded (elx 2.3): the left
  // forearm and hand end up inside the chest.
  const Robot& r = testing::atlas();
  const RobotModel& m = r.model();
  auto ctx = r.make_context();
  Configuration q = r.nominal_configuration();
  q.joints[dof(m, "l_arm_shy")] = -1.5;
  q.joints[dof(m, "l_arm_shx")] = 0.0;
  q.joints[dof(m, "l_arm_ely")] = 1.5;
  q.joints[dof(m, "l_arm_elx")] = 2.3;
  const CollisionReport exact = r.check_collision(q, *ctx, query(CollisionMode::Exact));
  EXPECT_TRUE(contains(exact.pairs, {m.link_index("utorso"), m.link_index("l_hand")}));
  EXPECT_TRUE(contains(exact.pairs, {m.link_index("utorso"), m.link_index("l_farm")}));
  EXPECT_TRUE(subset(exact.pairs, r.check_collision(q, *ctx, query(CollisionMode::Fast)).pairs));
  // The right arm stays clear.
  for (const CollisionPair& p : exact.pairs) EXPECT_NE(m.link(p.link_b).name[0], 'r') << m.link(p.link_b).name;
}

TEST(SelfCollision, AtlasFastNeverFreeWhereExactCollides) {
  const Robot& r = testing::atlas();
  auto ctx = r.make_context();
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(2024);
  int exact_hits = 0;
  int fast_hits = 0;
  constexpr int kSamples = 3000;
  for (int i = 0; i < kSamples; ++i) {
    const Configuration q = r.random_configuration(rng, nominal.base);
    const bool exact = r.in_collision(q, *ctx, query(CollisionMode::Exact, false));
    const bool fast = r.in_collision(q, *ctx, query(CollisionMode::Fast, false));
    exact_hits += exact ? 1 : 0;
    fast_hits += fast ? 1 : 0;
    ASSERT_TRUE(fast || !exact) << "sample " << i;
    if (i % 6 == 0) {  // the pairs too, and the exact mode against the plain FCL answer
      const std::vector<CollisionPair> reference = reference_pairs(r, q, nullptr, {});
      const std::vector<CollisionPair> exact_pairs = r.check_collision(q, *ctx, query(CollisionMode::Exact)).pairs;
      ASSERT_EQ(exact_pairs, reference) << "sample " << i;
      ASSERT_TRUE(subset(reference, r.check_collision(q, *ctx, query(CollisionMode::Fast)).pairs)) << "sample " << i;
    }
  }
  // The test means something only if collisions happen, and fast is not "always in collision".
  EXPECT_GT(exact_hits, kSamples / 5);
  EXPECT_LT(fast_hits, kSamples);
}

// ---------------------------------------------------------------------------
// Robot against the world
// ---------------------------------------------------------------------------

world::Scene ground_scene() {
  world::Scene s;
  s.name = "test";
  world::Ground g;
  g.z = 0.0;
  g.thickness = 0.1;
  g.min = {-5.0, -5.0};
  g.max = {5.0, 5.0};
  s.ground = g;
  return s;
}

world::Box box(const char* name, const Eigen::Vector3d& size, double x, double y, double z, double yaw = 0.0) {
  world::Box b;
  b.name = name;
  b.size = size;
  b.pose.x = x;
  b.pose.y = y;
  b.pose.z = z;
  b.pose.yaw = yaw;
  return b;
}

std::vector<std::size_t> feet(const Robot& r) {
  return {r.description().end_effector(Limb::LeftLeg).link, r.description().end_effector(Limb::RightLeg).link};
}

TEST(WorldCollision, BipedAgainstAWallAtAKnownDistance) {
  // The wall's face is at x = 0.9; the biped's front (pelvis and torso boxes,
  // the feet left out) at x = 0.1 at the nominal pose: 0.8 m apart. No
  // ground: the wall is all there is (the shins are 0.1 m above the floor).
  world::Scene scene;
  scene.boxes.push_back(box("wall", {0.2, 3.0, 2.0}, 1.0, 0.0, 1.0));
  const world::CollisionWorld w(scene);
  const Robot& r = testing::biped();
  auto ctx = r.make_context(&w);
  CollisionQuery standing = query(CollisionMode::Exact);
  standing.world_exempt_links = feet(r);
  Configuration q = r.nominal_configuration();
  ASSERT_NEAR(q.base.translation().z(), 0.9, 1e-12);
  const double exact = r.world_distance(q, *ctx, CollisionMode::Exact, standing.world_exempt_links);
  EXPECT_NEAR(exact, 0.8, 1e-4);
  const double fast = r.world_distance(q, *ctx, CollisionMode::Fast, standing.world_exempt_links);
  EXPECT_LE(fast, exact + 1e-9);
  EXPECT_GT(fast, 0.6);  // the torso capsule reaches x = 0.18 at most
  for (const CollisionMode mode : {CollisionMode::Fast, CollisionMode::Exact}) {
    standing.mode = mode;
    EXPECT_FALSE(r.in_collision(q, *ctx, standing));
  }
  // 0.75 m closer: 5 cm left.
  q.base.translation().x() = 0.75;
  EXPECT_NEAR(r.world_distance(q, *ctx, CollisionMode::Exact, standing.world_exempt_links), 0.05, 1e-4);
  standing.mode = CollisionMode::Exact;
  EXPECT_FALSE(r.in_collision(q, *ctx, standing));
  // 0.85 m: the pelvis and torso are 5 cm inside the wall.
  q.base.translation().x() = 0.85;
  const CollisionReport rep = r.check_collision(q, *ctx, standing);
  EXPECT_TRUE(contains(rep.pairs, {r.model().link_index("pelvis"), kNone}));
  EXPECT_TRUE(contains(rep.pairs, {r.model().link_index("torso"), kNone}));
  EXPECT_EQ(r.world_distance(q, *ctx, CollisionMode::Exact, standing.world_exempt_links), 0.0);
  EXPECT_EQ(r.world_distance(q, *ctx, CollisionMode::Fast, standing.world_exempt_links), 0.0);
  standing.mode = CollisionMode::Fast;
  EXPECT_TRUE(subset(rep.pairs, r.check_collision(q, *ctx, standing).pairs));
  // World checks off: free (self-collision only).
  standing.world = false;
  EXPECT_FALSE(r.in_collision(q, *ctx, standing));
}

TEST(WorldCollision, FeetOnTheGround) {
  // The nominal pose puts the lowest sole on z = 0. Sunk by 1 mm, the feet
  // are in the ground: the world check says so unless they are exempt (the
  // world's advice: never rely on exact touching, ~1e-16 decides it).
  const world::CollisionWorld w(ground_scene());
  for (const Robot* r : {&testing::biped(), &testing::atlas()}) {
    auto ctx = r->make_context(&w);
    Configuration q = r->nominal_configuration();
    // Lifted by 2 mm the lowest foot is 2 mm from the ground.
    q.base.translation().z() += 0.002;
    EXPECT_NEAR(r->world_distance(q, *ctx, CollisionMode::Exact), 0.002, 1e-6) << r->description().name;
    EXPECT_FALSE(r->in_collision(q, *ctx, query(CollisionMode::Exact))) << r->description().name;
    q.base.translation().z() -= 0.003;
    CollisionQuery all = query(CollisionMode::Exact);
    const CollisionReport rep = r->check_collision(q, *ctx, all);
    EXPECT_EQ(rep.pairs, (std::vector<CollisionPair>{{feet(*r)[0], kNone}, {feet(*r)[1], kNone}}))
        << r->description().name;
    EXPECT_EQ(r->world_distance(q, *ctx, CollisionMode::Exact), 0.0) << r->description().name;
    all.world_exempt_links = feet(*r);
    EXPECT_FALSE(r->in_collision(q, *ctx, all)) << r->description().name;
    all.mode = CollisionMode::Fast;
    EXPECT_FALSE(r->in_collision(q, *ctx, all)) << r->description().name;
  }
}

TEST(WorldCollision, NoWorldMeansNoWorldCollision) {
  const Robot& r = testing::biped();
  auto ctx = r.make_context();
  EXPECT_EQ(ctx->world(), nullptr);
  EXPECT_TRUE(std::isinf(r.world_distance(r.nominal_configuration(), *ctx, CollisionMode::Exact)));
}

world::Scene cluttered_scene() {
  world::Scene s = ground_scene();
  s.boxes.push_back(box("crate", {0.6, 0.6, 0.8}, 0.7, 0.0, 0.4, 0.3));
  s.boxes.push_back(box("wall", {0.2, 2.0, 2.0}, -0.9, 0.0, 1.0));
  world::Obstacle pipe;
  pipe.name = "pipe";
  pipe.shape = world::ObstacleShape::Cylinder;
  pipe.radius = 0.1;
  pipe.length = 2.0;
  pipe.pose.x = 0.0;
  pipe.pose.y = 0.8;
  pipe.pose.z = 1.2;
  pipe.pose.roll = kPi / 2;
  s.obstacles.push_back(pipe);
  world::Obstacle pump;
  pump.name = "pump";
  pump.size = {0.4, 0.4, 0.5};
  pump.pose.y = -0.9;
  pump.pose.z = 0.25;
  pump.pose.yaw = 0.5;
  s.obstacles.push_back(pump);
  return s;
}

TEST(WorldCollision, AtlasFastNeverFreeWhereExactCollides) {
  const world::CollisionWorld w(cluttered_scene());
  const Robot& r = testing::atlas();
  auto ctx = r.make_context(&w);
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> xy(-1.0, 1.0);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  int world_hits = 0;
  constexpr int kSamples = 2000;
  for (int i = 0; i < kSamples; ++i) {
    Eigen::Isometry3d base = nominal.base;
    base.translation().x() = xy(rng);
    base.translation().y() = xy(rng);
    base.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Configuration q = (i % 2 == 0) ? r.random_configuration(rng, base) : Configuration{base, nominal.joints};
    CollisionQuery wq = query(CollisionMode::Exact, false);
    wq.self = false;
    if (i % 3 != 0) wq.world_exempt_links = feet(r);
    const bool exact_world = r.in_collision(q, *ctx, wq);
    wq.mode = CollisionMode::Fast;
    const bool fast_world = r.in_collision(q, *ctx, wq);
    world_hits += exact_world ? 1 : 0;
    ASSERT_TRUE(fast_world || !exact_world) << "sample " << i;
    // The whole check (self + world), and the pairs.
    CollisionQuery full = query(CollisionMode::Exact);
    full.world_exempt_links = wq.world_exempt_links;
    const CollisionReport exact = r.check_collision(q, *ctx, full);
    full.mode = CollisionMode::Fast;
    const CollisionReport fast = r.check_collision(q, *ctx, full);
    ASSERT_TRUE(subset(exact.pairs, fast.pairs)) << "sample " << i;
    if (i % 4 == 0) {
      ASSERT_EQ(exact.pairs, reference_pairs(r, q, &w, full.world_exempt_links)) << "sample " << i;
    }
  }
  EXPECT_GT(world_hits, kSamples / 5);
  EXPECT_LT(world_hits, kSamples);
}

TEST(WorldCollision, ExactDistanceIsNeverBelowFast) {
  // Capsules contain the meshes, so they are never farther from the world.
  const world::CollisionWorld w(cluttered_scene());
  const Robot& r = testing::atlas();
  auto ctx = r.make_context(&w);
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(5);
  for (int i = 0; i < 40; ++i) {
    Eigen::Isometry3d base = nominal.base;
    base.translation().x() = -0.3 + 0.015 * i;
    base.translation().y() = 0.1;
    const Configuration q = r.random_configuration(rng, base);
    const double fast = r.world_distance(q, *ctx, CollisionMode::Fast, feet(r));
    const double exact = r.world_distance(q, *ctx, CollisionMode::Exact, feet(r));
    if (exact > 1e-3) {
      EXPECT_LE(fast, exact + 1e-6) << i;
    }
  }
}

}  // namespace
}  // namespace mrmha::robot
