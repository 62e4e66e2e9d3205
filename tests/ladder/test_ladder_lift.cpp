// Lifting ladder states to whole-body Atlas configurations (lift.h):
//  * the bottom state of ladder_a (feet on rungs 2 and 1, hands on rung 5)
//    lifts: every end effector on its contact, within the joint limits,
//    collision-free in exact mode (hands touching only the rung they hold,
//    feet free 2 mm above their rungs), stable by the ladder criterion;
//  * every successor of that state in the LadderGraph lifts too (the graph's
//    kinematic check guarantees it); with the kinematic check off, the
//    cheaper graph's successors are listed with the lift's verdict (the report
//    of which fail and why) and the checked graph's successors are a subset;
//  * deterministic; the failure modes name their reason: contacts out of
//    reach (unreachable), a hand target inside the platform (world collision
//    besides the held rung), an invalid option.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"
#include "ladder/ladder_test_support.h"

namespace mrmha::ladder {
namespace {

using mrmha::ladder::test::bottom;
using mrmha::ladder::test::industrial;
using mrmha::ladder::test::state;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

/// Everything a successful lift promises, checked independently of lift.cpp.
void expect_lifted(const LadderLiftResult& r, const LadderSpace& sp, const LadderState& s, robot::RobotContext& ctx) {
  ASSERT_TRUE(r.ok()) << to_string(s) << ": " << to_string(r.failure) << ": " << r.message;
  const robot::Robot& robot = atlas();
  EXPECT_TRUE(robot.model().within_limits(r.q));
  const LadderContacts c = sp.contacts(s);
  for (const Limb l : kAllLimbs) {
    const Eigen::Isometry3d ee = robot.end_effector_pose(r.q, robot.description().limb(l).end_effector, ctx);
    EXPECT_LE((ee.translation() - c.targets[index(l)].translation()).norm(), 1e-3) << robot::to_string(l);
    if (is_leg(l)) {  // flat soles heading along the ladder
      EXPECT_LE(Eigen::AngleAxisd(ee.linear() * c.targets[index(l)].linear().transpose()).angle(), 0.01);
    }
  }
  // Exact collision: nothing but the hands and feet touches the world; no self-collision.
  robot::CollisionQuery q;
  q.mode = robot::CollisionMode::Exact;
  for (const Limb l : kAllLimbs) q.world_exempt_links.push_back(robot.description().end_effector(l).link);
  EXPECT_FALSE(robot.in_collision(r.q, ctx, q));
  // Feet: free 2 mm up. Hands: only their own rung.
  robot::Configuration up = r.q;
  up.base.translation().z() += 0.002;
  robot::CollisionQuery feet;
  feet.mode = robot::CollisionMode::Exact;
  feet.self = false;
  for (std::size_t link = 0; link < robot.model().links().size(); ++link) {
    if (link != robot.description().end_effector(Limb::LeftLeg).link &&
        link != robot.description().end_effector(Limb::RightLeg).link)
      feet.world_exempt_links.push_back(link);
  }
  EXPECT_FALSE(robot.in_collision(up, ctx, feet));
  const auto wctx = sp.world().collision().make_context();
  const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(r.q, ctx);
  for (const Limb l : {Limb::LeftArm, Limb::RightArm}) {
    const std::size_t link = robot.description().end_effector(l).link;
    const auto [first, last] = robot.collision_model().exact_range(link);
    for (std::size_t i = first; i < last; ++i) {
      fcl::CollisionObjectd o(*robot.collision_model().exact_shapes()[i].prototype);
      o.setTransform(poses[link] * robot.collision_model().exact_shapes()[i].origin);
      o.computeAABB();
      for (const std::size_t hit : sp.world().collision().colliding_solids(o, *wctx))
        EXPECT_EQ(hit, sp.rung_solid(s[l].rung))
            << world::describe(industrial().scene(), sp.world().collision().solids()[hit]);
    }
  }
  // The stability criterion recomputed.
  EXPECT_GE(ladder_stability_margin(robot, r.q, c, ctx), 0.02);
  EXPECT_NEAR(ladder_stability_margin(robot, r.q, c, ctx), r.stability_margin, 1e-12);
}

TEST(LadderLift, BottomStateLiftsInExactMode) {
  LadderGraph g(industrial(), "ladder_a", atlas());
  const LadderSpace& sp = g.space();
  auto ctx = atlas().make_context(&sp.world().collision());
  const LadderLiftResult r = lift_ladder_state(atlas(), sp.contacts(bottom()), *ctx);
  expect_lifted(r, sp, bottom(), *ctx);
  // The graph's placement was the first one tried.
  EXPECT_EQ(r.attempts, 1);
  const BodyPlacement p = sp.place(bottom());
  EXPECT_LE((r.q.base.translation() - p.base.translation()).norm(), 1e-12);
  EXPECT_NEAR(r.body_distance, p.distance, 1e-12);
  EXPECT_NEAR(r.lean, -0.3, 1e-12);
  // Deterministic.
  const LadderLiftResult again = lift_ladder_state(atlas(), sp.contacts(bottom()), *ctx);
  EXPECT_EQ(again.q.joints, r.q.joints);
  std::printf("bottom state: COM (%.3f, %.3f, %.3f), ladder stability margin %.3f m, pelvis %.3f m behind the rungs\n",
              r.com.x(), r.com.y(), r.com.z(), r.stability_margin, r.body_distance);
}

TEST(LadderLift, SuccessorsOfTheBottomStateLift) {
  LadderGraph g(industrial(), "ladder_a", atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok()) << start.message;
  auto gctx = g.make_context();
  std::vector<Edge> succ;
  g.successors(start.id, *gctx, succ);
  ASSERT_GE(succ.size(), 5U);
  auto ctx = atlas().make_context(&g.space().world().collision());
  std::vector<LadderState> checked;
  for (const Edge& e : succ) {
    const LadderState s = g.state(e.to);
    checked.push_back(s);
    const LadderLiftResult r = lift_ladder_state(atlas(), g.space().contacts(s), *ctx);
    expect_lifted(r, g.space(), s, *ctx);
  }
  // The same graph without the kinematic check: more successors; the lift's verdict on each.
  LadderParams p;
  p.kinematic_check = false;
  LadderGraph cheap(industrial(), "ladder_a", atlas(), p);
  const LadderGraph::AddResult cs = cheap.add_state(bottom());
  ASSERT_TRUE(cs.ok());
  auto cctx = cheap.make_context();
  std::vector<Edge> csucc;
  cheap.successors(cs.id, *cctx, csucc);
  EXPECT_GE(csucc.size(), succ.size());
  int lifted = 0;
  for (const Edge& e : csucc) {
    const LadderState s = cheap.state(e.to);
    const bool in_checked = std::find(checked.begin(), checked.end(), s) != checked.end();
    const LadderLiftResult r = lift_ladder_state(atlas(), cheap.space().contacts(s), *ctx);
    lifted += r.ok() ? 1 : 0;
    std::printf("  %-34s kinematic check %-4s lift %s%s%s\n", to_string(s).c_str(), in_checked ? "ok" : "no",
                r.ok() ? "ok" : to_string(r.failure), r.ok() ? "" : ": ", r.message.c_str());
    if (in_checked) {
      EXPECT_TRUE(r.ok());
    }
  }
  std::printf("%zu successors with the kinematic check, %zu without (%d of them lift)\n", succ.size(), csucc.size(),
              lifted);
  for (const LadderState& s : checked) {
    EXPECT_TRUE(std::any_of(csucc.begin(), csucc.end(), [&](const Edge& e) { return cheap.state(e.to) == s; }))
        << to_string(s);
  }
}

TEST(LadderLift, FailuresNameTheirReason) {
  LadderGraph g(industrial(), "ladder_a", atlas());
  const LadderSpace& sp = g.space();
  auto ctx = atlas().make_context(&sp.world().collision());
  // Hands far above the feet: no body placement reaches both.
  LadderContacts far = sp.contacts(state({1, 1}, {1, -1}, {8, 1}, {8, -1}));
  LadderLiftResult r = lift_ladder_state(atlas(), far, *ctx);
  EXPECT_EQ(r.failure, LadderLiftFailure::Unreachable);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
  // Without a world: only self-collision is checked, and the bottom state still lifts.
  auto bare = atlas().make_context();
  EXPECT_TRUE(lift_ladder_state(atlas(), sp.contacts(bottom()), *bare).ok());
  // A hand may touch only the rung it holds: claiming the left hand holds rung 4 while it grasps rung 5 makes
  // rung 5 a world collision, named.
  LadderContacts wrong = sp.contacts(bottom());
  wrong.touching[index(Limb::LeftArm)] = sp.rung_solid(4);
  r = lift_ladder_state(atlas(), wrong, *ctx);
  ASSERT_EQ(r.failure, LadderLiftFailure::WorldCollision) << r.message;
  EXPECT_NE(r.message.find("hand link 'l_hand' collides with ladder 'ladder_a' rung 5"), std::string::npos)
      << r.message;
  // The stability requirement: demanding a margin no state has makes it fail as "unstable", with the margin.
  LadderLiftOptions o;
  o.stability_margin = 5.0;
  r = lift_ladder_state(atlas(), sp.contacts(bottom()), *ctx, o);
  EXPECT_EQ(r.failure, LadderLiftFailure::Unstable);
  EXPECT_NE(r.message.find("unstable"), std::string::npos);
  o.require_stability = false;
  EXPECT_TRUE(lift_ladder_state(atlas(), sp.contacts(bottom()), *ctx, o).ok());
  // Invalid options and inputs.
  o = LadderLiftOptions{};
  o.distance_offsets.clear();
  EXPECT_THROW((void)lift_ladder_state(atlas(), sp.contacts(bottom()), *ctx, o), std::invalid_argument);
  LadderContacts nan = sp.contacts(bottom());
  nan.targets[0].translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)lift_ladder_state(atlas(), nan, *ctx), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::ladder
