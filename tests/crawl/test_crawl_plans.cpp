// Crawl plans with mrmha::WeightedAStar: through crawl_duct into the pump room
// of scenes/industrial.yaml, and through the only passage of
// scenes/crawl_only.yaml (where a standing robot does not fit); every plan
// checked by the independent validator (validator.h) and every state lifted
// and re-checked in exact mode here; the validator's own failure reports.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/heuristics.h"
#include "mrmha/crawl/lift.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/validator.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "crawl/crawl_test_support.h"
#include "humanoid_test_support.h"

namespace mrmha::crawl {
namespace {

using mrmha::crawl::test::kPi;
using mrmha::crawl::test::posture;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

struct Plan {
  SearchResult result;
  std::vector<CrawlState> states;
};

Plan plan(CrawlGraph& g, const CrawlStartResult& start, const CrawlGoal& goal, CrawlHeuristicKind kind, double w) {
  const CrawlGoalFields fields = make_crawl_goal_fields(g, goal);
  const CrawlHeuristic h(g, fields, kind);
  const CrawlGoalTest test(g, goal);
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
  o.w = w;
  WeightedAStar planner(g, h, o);
  Plan p;
  p.result = planner.solve({start.id, &test}, Termination().with_expansion_budget(100000));
  if (p.result.solved()) p.states = g.states(p.result.path);
  return p;
}

/// Everything a crawl plan promises, checked with the validator and, for the
/// full body, with the robot's own exact collision queries.
void expect_valid_plan(const world::Scene& scene, const CrawlGraph& g, const Plan& p, const CrawlGoal& goal) {
  ASSERT_TRUE(p.result.solved()) << to_string(p.result.status) << ": " << p.result.message;
  ASSERT_EQ(p.states.size(), p.result.path.size());
  EXPECT_TRUE(at_goal(p.states.back().pose, goal));
  // Costs: the search's, the edges', the moves' and the definition's agree.
  double sum = 0.0;
  for (const double c : p.result.edge_costs) sum += c;
  EXPECT_NEAR(sum, p.result.cost, 1e-9);
  EXPECT_NEAR(crawl_plan_cost(g.params().costs, p.states), p.result.cost, 1e-9);
  const std::vector<CrawlMove> moves = g.moves(p.result.path);
  ASSERT_EQ(moves.size() + 1, p.states.size());
  for (std::size_t i = 0; i < moves.size(); ++i) {
    EXPECT_TRUE(moves[i].controller_executable);
    EXPECT_NEAR(moves[i].cost, p.result.edge_costs[i], 1e-12);
  }
  // The independent validator.
  const CrawlValidationReport rep = validate_crawl_plan(scene, atlas(), g.posture(), p.states, g.params().limits);
  EXPECT_TRUE(rep.ok) << rep.summary();
  EXPECT_EQ(rep.lifted, p.states.size());
  EXPECT_EQ(rep.moves, moves.size());
  EXPECT_GT(rep.sweep_boxes, moves.size() * 10);
  EXPECT_GE(rep.min_stability_margin, 0.05);
  // Every lifted state: free of collision in exact mode (contacts exempt from
  // the world, then raised by 2 mm and checked too), all contacts at the surface.
  const world::CollisionWorld w(scene);
  auto ctx = atlas().make_context(&w);
  for (const CrawlState& st : p.states) {
    const CrawlLiftResult lift = lift_crawl_state(atlas(), g.posture(), st.pose, *ctx);
    ASSERT_TRUE(lift.ok()) << lift.message;
    robot::CollisionQuery q;
    q.mode = robot::CollisionMode::Exact;
    q.world_exempt_links = g.posture().contact_links;
    EXPECT_FALSE(atlas().check_collision(lift.q, *ctx, q).collision);
    robot::Configuration raised = lift.q;
    raised.base.translation().z() += 0.002;
    robot::CollisionQuery all;
    all.mode = robot::CollisionMode::Exact;
    EXPECT_FALSE(atlas().check_collision(raised, *ctx, all).collision);
    for (std::size_t c = 0; c < g.posture().contacts.size(); ++c)
      EXPECT_NEAR(g.posture().contact_at(c, st.pose).z(), st.pose.z, 1e-5);
  }
}

TEST(CrawlPlans, IndustrialCrawlDuctIntoThePumpRoom) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), posture());
  // In front of crawl_duct in the hall, facing it; the goal inside the pump room.
  const CrawlStartResult start = g.add_start(3.5, 5.5, 0.0, -kPi / 2.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok) << start.message;
  CrawlGoal goal;
  goal.point = Eigen::Vector3d(3.5, 3.0, 0.0);
  goal.yaw = -kPi / 2.0;
  const Plan fast = plan(g, start, goal, CrawlHeuristicKind::Dijkstra, 2.0);
  expect_valid_plan(scene, g, fast, goal);
  // Through the duct (y 3.9 .. 5.1), ending in the room (south of its wall at y 4.35).
  EXPECT_LT(fast.states.back().pose.y, 4.35);
  EXPECT_TRUE(std::any_of(fast.states.begin(), fast.states.end(),
                          [](const CrawlState& s) { return s.pose.y > 3.9 && s.pose.y < 5.1; }));
  for (const CrawlState& s : fast.states) {
    if (s.pose.y < 5.1 + 0.9 && s.pose.y > 3.9 - 0.9) {
      EXPECT_NEAR(s.pose.x, 3.5, 0.06);  // in the duct: along its axis
      EXPECT_NEAR(std::abs(wrap_angle(s.pose.yaw + kPi / 2.0)), 0.0, 1e-9);
    }
  }
  EXPECT_LE(fast.result.expansions, 200U);
  // With the consistent anchor and w = 1: optimal, and the wA* plan within its bound.
  const Plan optimal = plan(g, start, goal, CrawlHeuristicKind::Anchor, 1.0);
  expect_valid_plan(scene, g, optimal, goal);
  EXPECT_EQ(optimal.result.bound, 1.0);
  EXPECT_LE(optimal.result.cost, fast.result.cost + 1e-9);
  // 2.25 m (to the goal circle) at 0.2 m per move costs 12 moves of 0.1 plus the distance.
  EXPECT_NEAR(optimal.result.cost, 3.5, 1e-9);
}

TEST(CrawlPlans, CrawlOnlySceneRouteThroughTheLowPassage) {
  const world::Scene scene = world::load_scene(kScenes / "crawl_only.yaml");
  const world::World world(scene);
  // A standing robot does not fit: a 1.8 m tall box in the passage hits it, and
  // the footstep graph's volumes (the standing Atlas) cannot stand there.
  const world::CollisionWorld w(scene);
  auto wctx = w.make_context();
  Eigen::Isometry3d standing = Eigen::Isometry3d::Identity();
  standing.translate(Eigen::Vector3d(4.0, 2.5, 0.901));
  EXPECT_TRUE(w.box_collides(Eigen::Vector3d(0.3, 0.5, 1.8), standing, *wctx));
  standing.translation().z() = 0.301;  // a 0.6 m box fits
  EXPECT_FALSE(w.box_collides(Eigen::Vector3d(0.3, 0.5, 0.6), standing, *wctx));
  footstep::FootstepGraph walk(world, atlas(), footstep::default_footstep_set(atlas()));
  EXPECT_EQ(walk.add_start(4.0, 2.5, 0.0, 0.0).status, footstep::StartStatus::InCollision);
  EXPECT_EQ(walk.add_start(1.5, 2.5, 0.0, 0.0).status, footstep::StartStatus::Ok);  // west of the wall it stands
  // Crawling through.
  CrawlGraph g(world, atlas(), posture());
  const CrawlStartResult start = g.add_start(1.5, 2.5, 0.0, 0.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok) << start.message;
  const CrawlGoal goal = crawl_goal(*scene.find_goal("east"));
  const Plan p = plan(g, start, goal, CrawlHeuristicKind::Dijkstra, 2.0);
  expect_valid_plan(scene, g, p, goal);
  EXPECT_GT(p.states.back().pose.x, 4.5);
  bool through = false;
  for (const CrawlState& s : p.states) {
    if (s.pose.x > 3.5 && s.pose.x < 4.5) {
      through = true;
      EXPECT_GT(s.pose.y, 2.0);
      EXPECT_LT(s.pose.y, 3.0);
    }
  }
  EXPECT_TRUE(through);
  EXPECT_LE(p.result.expansions, 500U);
}

TEST(CrawlValidator, ReportsBrokenPlans) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), posture());
  const CrawlStartResult start = g.add_start(3.5, 5.5, 0.0, -kPi / 2.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok);
  CrawlGoal goal;
  goal.point = Eigen::Vector3d(3.5, 3.0, 0.0);
  goal.yaw = -kPi / 2.0;
  const Plan p = plan(g, start, goal, CrawlHeuristicKind::Dijkstra, 2.0);
  ASSERT_TRUE(p.result.solved());
  ASSERT_GE(p.states.size(), 8U);
  const CrawlPlanValidator v(scene, atlas(), posture(), g.params().limits);
  ASSERT_TRUE(v.validate(p.states).ok);
  const auto first = [](const CrawlValidationReport& r) { return r.violations.empty() ? "" : r.violations[0].what; };
  {  // a jump of 0.5 m
    std::vector<CrawlState> s(p.states.begin(), p.states.begin() + 3);
    s[2] = s[1];
    s[2].pose.y -= 0.5;
    const CrawlValidationReport r = v.validate(s);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(first(r), "move 2: planar travel 0.5 > max_step 0.25");
  }
  {  // a state in the duct turned by 22.5 degrees: the body box hits a wall, the meshes do not yet
    std::vector<CrawlState> s(p.states.begin(), p.states.end());
    std::size_t k = 0;
    while (k < s.size() && !(s[k].pose.y < 4.8 && s[k].pose.y > 4.2)) ++k;
    ASSERT_LT(k, s.size());
    s[k].pose.yaw += kPi / 8.0;
    const CrawlValidationReport r = v.validate(s);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(first(r), "state " + std::to_string(k) + " (3.5, " + std::to_string(s[k].pose.y).substr(0, 3) +
                            ", 0, yaw -1.178097): the body box hits the world");
    EXPECT_EQ(r.summary().find("lift failed"), std::string::npos) << r.summary();
    EXPECT_NE(r.summary().find("move " + std::to_string(k) + ": the swept volume hits the world"), std::string::npos);
  }
  {  // turned by 45 degrees: the lift fails too, against the duct
    std::vector<CrawlState> s(p.states.begin(), p.states.end());
    std::size_t k = 0;
    while (k < s.size() && !(s[k].pose.y < 4.8 && s[k].pose.y > 4.2)) ++k;
    ASSERT_LT(k, s.size());
    s[k].pose.yaw += kPi / 4.0;
    const CrawlValidationReport r = v.validate(s);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.summary().find("state " + std::to_string(k)), std::string::npos) << r.summary();
    EXPECT_NE(r.summary().find("the body box hits the world"), std::string::npos) << r.summary();
    EXPECT_NE(r.summary().find("lift failed"), std::string::npos) << r.summary();
    EXPECT_NE(r.summary().find("crawl_duct"), std::string::npos) << r.summary();
  }
  {  // a wrong surface and a wrong height
    std::vector<CrawlState> s = {p.states[0]};
    s[0].surface = 5;
    EXPECT_NE(first(v.validate(s)).find("state 0 (3.5, 5.5, 0, yaw -1.570796): z 0 is not the height "),
              std::string::npos)
        << first(v.validate(s));
    s[0] = p.states[0];
    s[0].pose.z = 0.1;
    EXPECT_NE(first(v.validate(s)).find("z 0.1 is not the height 0 of ground"), std::string::npos);
    s[0] = p.states[0];
    s[0].surface = 100000;
    EXPECT_NE(first(v.validate(s)).find("out of range"), std::string::npos);
  }
  {  // off the floor: the hands over its edge
    std::vector<CrawlState> s = {p.states[0]};
    s[0].pose.x = 0.1;
    s[0].pose.y = 6.0;
    s[0].pose.yaw = kPi;
    EXPECT_NE(first(v.validate(s)).find("contact left_hand at (-0.14"), std::string::npos) << first(v.validate(s));
  }
  {  // a turn of 45 degrees in one move
    std::vector<CrawlState> s = {p.states[0], p.states[0]};
    s[1].pose.yaw += kPi / 4.0;
    EXPECT_NE(v.validate(s).summary().find("move 1: heading change 0.785398 exceeds max_turn 0.4\n"), std::string::npos)
        << v.validate(s).summary();
  }
  EXPECT_FALSE(v.validate({}).ok);
}

TEST(CrawlValidator, SweepOfATurnIntoAPole) {
  // The pole of test_crawl_graph.cpp: both ends clear, the turn sweeps it.
  world::Scene s;
  world::Ground ground;
  ground.min = Eigen::Vector2d(0.0, 0.0);
  ground.max = Eigen::Vector2d(6.0, 4.0);
  s.ground = ground;
  world::Obstacle pole;
  pole.name = "pole";
  pole.size = Eigen::Vector3d(0.02, 0.02, 0.6);
  pole.pose.x = 2.703;
  pole.pose.y = 2.53;
  pole.pose.z = 0.3;
  s.obstacles.push_back(pole);
  CrawlState a;
  a.pose.x = 2.0;
  a.pose.y = 2.0;
  CrawlState b = a;
  b.pose.yaw = kPi / 8.0;
  CrawlState c = a;
  c.pose.yaw = -kPi / 8.0;
  const CrawlPlanValidator v(s, atlas(), posture());
  EXPECT_TRUE(v.validate({a}).ok);
  EXPECT_TRUE(v.validate({b}).ok);
  EXPECT_TRUE(v.validate({a, c}).ok) << v.validate({a, c}).summary();
  const CrawlValidationReport r = v.validate({a, b});
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.violations.size(), 1U);
  EXPECT_NE(r.violations[0].what.find("move 1: the swept volume hits the world"), std::string::npos);
  EXPECT_NEAR(crawl_plan_cost(CrawlCosts{}, {a, b, c}), 2 * 0.1 + 0.3 * (kPi / 8.0 + kPi / 4.0), 1e-12);
}

}  // namespace
}  // namespace mrmha::crawl
