// The crawling posture of Atlas (posture.h): it exists, fits under the 0.8 m
// ceiling of a low passage, rests on its four contacts, is stable and free of
// collision in exact mode (checked here independently of the posture code:
// the robot's own collision queries, its COM, the meshes' vertices), is
// deterministic, and the failures are clear errors. Also the lift (lift.h) of
// the posture placed in the world.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/crawl/lift.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/robot/robot.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

#include "crawl/crawl_test_support.h"

namespace mrmha::crawl {
namespace {

using robot::CollisionMode;
using robot::CollisionQuery;
using robot::Robot;

using mrmha::crawl::test::kPi;
using mrmha::crawl::test::posture;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

/// A flat floor of 20 x 20 m at z = 0.
world::Scene flat_floor() {
  world::Scene s;
  world::Ground g;
  g.min = Eigen::Vector2d(-10.0, -10.0);
  g.max = Eigen::Vector2d(10.0, 10.0);
  s.ground = g;
  return s;
}

/// Lowest and highest vertex height of the links' collision meshes at q.
std::pair<double, double> mesh_range(const Robot& r, const robot::Configuration& q,
                                     const std::vector<std::size_t>& links, robot::RobotContext& ctx) {
  const std::vector<Eigen::Isometry3d>& poses = r.forward_kinematics(q, ctx);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const std::size_t l : links) {
    for (const robot::CollisionShape& s : r.model().link(l).collision) {
      if (!s.mesh) continue;
      for (const Eigen::Vector3d& v : s.mesh->vertices) {
        const double z = (poses[l] * (s.origin * v)).z();
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    }
  }
  return {lo, hi};
}

TEST(CrawlPosture, ExistsFitsUnderTheDuctAndIsStableAndCollisionFreeInExactMode) {
  const Robot& r = atlas();
  const CrawlPosture& p = posture();
  ASSERT_TRUE(r.model().within_limits(p.q));
  // In the COM frame: the COM over the origin, heading +x (the torso pitched forward).
  auto ctx = r.make_context();
  const Eigen::Vector3d com = r.center_of_mass(p.q, *ctx);
  EXPECT_NEAR(com.x(), 0.0, 1e-9);
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  EXPECT_NEAR(com.z(), p.com.z(), 1e-9);
  EXPECT_GT(com.z(), 0.2);
  EXPECT_LT(com.z(), 0.45);
  EXPECT_NEAR(p.base_pitch, std::numbers::pi / 2.0, 0.2);
  // Height, from the capsules (conservative) and from the meshes: under ~0.75 m.
  std::vector<std::size_t> all(r.model().links().size());
  for (std::size_t l = 0; l < all.size(); ++l) all[l] = l;
  const auto [lowest, highest] = mesh_range(r, p.q, all, *ctx);
  EXPECT_NEAR(highest, p.mesh_height, 1e-9);
  EXPECT_LT(p.mesh_height, 0.70);
  EXPECT_LE(p.height, 0.75);
  EXPECT_GE(p.height, p.mesh_height);  // capsules contain the meshes
  EXPECT_NEAR(lowest, 0.0, 1e-5);      // the contacts touch the floor, nothing goes below it
  // The body box: every capsule inside it, its top under the 0.8 m ceilings of the scenes, narrower than 1 m.
  const std::vector<Eigen::Isometry3d>& poses = r.forward_kinematics(p.q, *ctx);
  for (const robot::LinkCapsule& c : r.collision_model().capsules()) {
    const robot::Capsule w = robot::transformed(c.capsule, poses[c.link]);
    for (const Eigen::Vector3d& e : {w.a, w.b}) {
      EXPECT_GE(e.x() - w.radius, p.body_min.x());
      EXPECT_LE(e.x() + w.radius, p.body_max.x());
      EXPECT_GE(e.y() - w.radius, p.body_min.y());
      EXPECT_LE(e.y() + w.radius, p.body_max.y());
      EXPECT_LE(e.z() + w.radius, p.body_max.z());
    }
  }
  EXPECT_LT(p.body_max.z(), 0.8);
  EXPECT_LT(p.body_max.y() - p.body_min.y(), 1.0);
  EXPECT_NEAR(p.body_min.z(), 0.03, 1e-12);
  EXPECT_LT(p.width, 0.8);
  EXPECT_GT(p.length, 1.0);
  // Four contacts on the floor: two hands ahead of the COM, two knees behind it.
  ASSERT_EQ(p.contacts.size(), 4U);
  EXPECT_EQ(p.contacts[0].name, "left_hand");
  EXPECT_EQ(p.contacts[3].name, "right_knee");
  for (const CrawlContact& c : p.contacts) {
    EXPECT_NEAR(c.point.z(), 0.0, 1e-5) << c.name;
    EXPECT_NEAR(mesh_range(r, p.q, c.links, *ctx).first, 0.0, 1e-5) << c.name;
  }
  EXPECT_GT(p.contacts[0].point.x(), 0.1);
  EXPECT_GT(p.contacts[0].point.y(), 0.2);
  EXPECT_LT(p.contacts[1].point.y(), -0.2);
  EXPECT_LT(p.contacts[2].point.x(), -0.3);
  EXPECT_GT(p.contacts[2].point.y(), 0.05);
  EXPECT_LT(p.contacts[3].point.y(), -0.05);
  // Every other link clear of the floor.
  std::vector<std::size_t> others;
  for (std::size_t l = 0; l < all.size(); ++l) {
    if (!std::binary_search(p.contact_links.begin(), p.contact_links.end(), l)) others.push_back(l);
  }
  EXPECT_GE(mesh_range(r, p.q, others, *ctx).first, 0.01);
  // Stable: the COM inside the contacts' polygon by the margin.
  std::vector<Eigen::Vector2d> pts;
  for (const CrawlContact& c : p.contacts) pts.emplace_back(c.point.head<2>());
  const double margin = robot::signed_distance_to_polygon(robot::convex_hull(pts), com.head<2>());
  EXPECT_NEAR(margin, p.stability_margin, 1e-9);
  EXPECT_GE(margin, 0.05);
  // Exact mode: no self-collision (robot's own query), and on a floor: no world
  // collision with the contacts exempt, none of the contacts raised by 2 mm.
  const world::CollisionWorld floor(flat_floor());
  auto wctx = r.make_context(&floor);
  CollisionQuery self;
  self.mode = CollisionMode::Exact;
  self.world = false;
  self.all = true;
  EXPECT_FALSE(r.check_collision(p.q, *wctx, self).collision);
  CollisionQuery body;
  body.mode = CollisionMode::Exact;
  body.world_exempt_links = p.contact_links;
  EXPECT_FALSE(r.check_collision(p.q, *wctx, body).collision);
  robot::Configuration raised = p.q;
  raised.base.translation().z() += 0.002;
  CollisionQuery exact;
  exact.mode = CollisionMode::Exact;
  EXPECT_FALSE(r.check_collision(raised, *wctx, exact).collision);
  // ...while sunk 2 mm the contacts hit the floor (the check can fail).
  robot::Configuration sunk = p.q;
  sunk.base.translation().z() -= 0.002;
  EXPECT_TRUE(r.check_collision(sunk, *wctx, exact).collision);
}

TEST(CrawlPosture, IsDeterministicAndHasAClearErrorWhenNothingFits) {
  const CrawlPosture again = make_crawl_posture(atlas());
  EXPECT_EQ(again.q.joints, posture().q.joints);
  EXPECT_TRUE(again.q.base.matrix() == posture().q.base.matrix());
  EXPECT_EQ(again.candidates_tried, posture().candidates_tried);
  // Too low a ceiling: every candidate too high.
  CrawlPostureOptions low;
  low.max_height = 0.5;
  low.base_pitches = {std::numbers::pi / 2.0};
  low.hand_forward = {0.1};
  try {
    (void)make_crawl_posture(atlas(), low);
    FAIL() << "no posture fits under 0.5 m";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("crawl posture: none of the 8 candidates fits robot 'atlas_v3'"), std::string::npos) << what;
    EXPECT_NE(what.find("too high"), std::string::npos) << what;
    EXPECT_NE(what.find("> max_height 0.500"), std::string::npos) << what;
  }
  // Names the options refer to must exist.
  CrawlPostureOptions typo;
  typo.knee_joints[1] = "r_leg_knee";
  try {
    (void)make_crawl_posture(atlas(), typo);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "crawl posture: robot 'atlas_v3' has no active joint 'r_leg_knee' (CrawlPostureOptions::knee_joints)");
  }
  // A robot the defaults are not for.
  const Robot biped = robot::load_robot(kRobots / "test_biped.yaml");
  try {
    (void)make_crawl_posture(biped);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "crawl posture: robot 'test_biped' has no active joint 'back_bkz' (CrawlPostureOptions::joints)");
  }
}

TEST(CrawlLift, PlacesThePostureAndChecksItInExactMode) {
  const Robot& r = atlas();
  const CrawlPosture& p = posture();
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::CollisionWorld w(scene);
  auto ctx = r.make_context(&w);
  // Inside crawl_duct (x 3.0 .. 4.0, y 3.9 .. 5.1, ceiling at 0.8), facing -y.
  CrawlPose in_duct;
  in_duct.x = 3.5;
  in_duct.y = 4.5;
  in_duct.yaw = -std::numbers::pi / 2.0;
  const CrawlLiftResult ok = lift_crawl_state(r, p, in_duct, *ctx);
  ASSERT_TRUE(ok.ok()) << to_string(ok.failure) << ": " << ok.message;
  EXPECT_TRUE(ok.message.empty());
  EXPECT_NEAR(ok.stability_margin, p.stability_margin, 1e-9);
  EXPECT_NEAR(ok.com.x(), 3.5, 1e-9);
  EXPECT_NEAR(ok.com.y(), 4.5, 1e-9);
  // The placed contacts are where the posture says.
  const std::vector<Eigen::Isometry3d>& poses = r.forward_kinematics(ok.q, *ctx);
  const Eigen::Isometry3d to_world = in_duct.transform();
  const Eigen::Isometry3d base_in_com = p.q.base;
  EXPECT_TRUE((poses[0].matrix() - (to_world * base_in_com).matrix()).cwiseAbs().maxCoeff() < 1e-12);
  for (std::size_t c = 0; c < p.contacts.size(); ++c) {
    const Eigen::Vector3d at = p.contact_at(c, in_duct);
    EXPECT_NEAR(at.z(), 0.0, 1e-5);
    EXPECT_GT(at.x(), 3.0);
    EXPECT_LT(at.x(), 4.0);
  }
  // 15 cm higher the torso's meshes reach the duct's ceiling (0.657 + 0.15 > 0.8).
  CrawlPose high = in_duct;
  high.z = 0.15;
  const CrawlLiftResult ceiling = lift_crawl_state(r, p, high, *ctx);
  EXPECT_EQ(ceiling.failure, CrawlLiftFailure::WorldCollision);
  EXPECT_NE(ceiling.message.find("low passage 'crawl_duct'"), std::string::npos) << ceiling.message;
  // Sunk 1 cm into the floor: the contacts intersect the ground.
  CrawlPose sunk = in_duct;
  sunk.y = 6.5;
  sunk.z = -0.01;
  const CrawlLiftResult ground = lift_crawl_state(r, p, sunk, *ctx);
  EXPECT_EQ(ground.failure, CrawlLiftFailure::ContactCollision);
  EXPECT_NE(ground.message.find("ground"), std::string::npos) << ground.message;
  // Turned across the duct: the body hits its walls.
  CrawlPose across = in_duct;
  across.yaw = 0.0;
  EXPECT_NE(lift_crawl_state(r, p, across, *ctx).failure, CrawlLiftFailure::None);
  // A stricter margin than the posture has: unstable.
  CrawlLiftOptions strict;
  strict.stability_margin = p.stability_margin + 0.01;
  const CrawlLiftResult unstable = lift_crawl_state(r, p, in_duct, *ctx, strict);
  EXPECT_EQ(unstable.failure, CrawlLiftFailure::Unstable);
  EXPECT_NE(unstable.message.find("unstable"), std::string::npos);
  CrawlPose nan = in_duct;
  nan.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)lift_crawl_state(r, p, nan, *ctx), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::crawl
