// Footstep plans checked by the independent validator (validator.h):
//  * scenes/stairs.yaml, goal 'upstairs', from hand-placed starts on the
//    ground: MR-MHA* (sharing always and on_demand) and weighted A*, 1 and 2
//    threads; every plan is solved, satisfies Q at every step, lifts to a
//    stable, collision-free whole body (exact geometry) at every stance, and
//    its reported cost is the cost from the definition;
//  * the suboptimality bound against A* (w = 1) on a small scene (a step
//    onto a box) with a coarse lattice, where A* finishes;
//  * the failure statuses: an unreachable goal behind a wall is NoSolution
//    (the search exhausts, no timeout), a start in an obstacle is
//    StartInCollision, a start off every surface StartUnsupported.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/termination.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/footstep/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "footstep/footstep_test_support.h"
#include "humanoid_test_support.h"

namespace mrmha::footstep {
namespace {

using mrmha::footstep::test::pose;
using mrmha::footstep::test::stairs;
using mrmha::footstep::test::steps;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

struct Start {
  double x, y, yaw;
};

struct Config {
  PlannerKind planner;
  SharingMode sharing;
  double w;
  int threads;
};

std::string describe(const Config& c) {
  std::string s(to_string(c.planner));
  if (c.planner == PlannerKind::MrMha) {
    s += " " + std::string(mrmha::to_string(c.sharing));
  } else {
    std::array<char, 32> w{};
    std::snprintf(w.data(), w.size(), " w %g", c.w);
    s += w.data();
  }
  return s + " threads " + std::to_string(c.threads);
}

PlanRequest request(const std::string& goal, const Start& s, const Config& c, std::uint64_t budget) {
  PlanRequest r;
  r.goal = goal;
  r.x = s.x;
  r.y = s.y;
  r.yaw = s.yaw;
  r.search.kind = c.planner;
  r.search.sharing = c.sharing;
  r.search.w = c.w;
  r.search.parallel.threads = static_cast<unsigned>(c.threads);
  r.max_expansions = budget;
  // Budgets in expansions only: no wall-clock deadline (sanitizer builds run several times slower).
  r.time_limit = std::numeric_limits<double>::infinity();
  return r;
}

/// Everything a solved plan promises, checked without the planner's graph.
void expect_valid_plan(const PlanReport& p, const PlanValidator& validator, FootstepPlanner& planner,
                       const world::Goal& goal, double expected_bound) {
  ASSERT_EQ(p.status, PlanStatus::Solved) << p.message;
  ASSERT_GE(p.states.size(), 2U);
  ASSERT_EQ(p.steps.size() + 1, p.states.size());
  EXPECT_EQ(p.bound, expected_bound);
  // The plan starts at the reported start and ends at the goal.
  EXPECT_EQ(p.states.front().left.position(), p.start.left.position());
  EXPECT_EQ(p.states.front().right.position(), p.start.right.position());
  EXPECT_TRUE(planner.at_goal(p.states.back(), goal));
  // Q at every step, every stance lifted (exact collision geometry, margin 0.02 m).
  const ValidationReport v = validator.validate(p.states);
  EXPECT_TRUE(v.ok) << v.violations.size() << " violations:\n" << v.summary();
  if (v.ok) {
    EXPECT_EQ(v.lifted, p.states.size());
  }
  // The cost from the definition, and the steps' costs summing to it.
  EXPECT_NEAR(plan_cost(steps(), p.states), p.cost, 1e-6);
  double sum = 0.0;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const PlannedStep& st = p.steps[i];
    sum += st.cost;
    EXPECT_EQ(st.foot, p.states[i].next);
    EXPECT_EQ(st.pose.position(), p.states[i + 1].foot(st.foot).position());
    EXPECT_EQ(st.from.position(), p.states[i].foot(st.foot).position());
  }
  EXPECT_NEAR(sum, p.cost, 1e-6);
}

// --- stairs.yaml from the ground -------------------------------------------

/// Hand-placed starts on the ground west of the flight (x 4 .. 6.24, y 1.9 .. 3.1):
/// on its axis facing it; north-west of it turned towards it; side-on in front
/// of it (facing north); close to it, off its axis, turned right; far to the
/// north-west facing south-east (the crate, x 1.6 .. 2.4, y 0.8 .. 1.6, is off all routes).
const std::vector<Start> kGroundStarts = {
    {1.0, 2.5, 0.0}, {1.5, 3.5, -0.5}, {2.8, 2.5, std::numbers::pi / 2}, {3.2, 2.2, -0.3}, {1.0, 4.0, -1.0}};

/// The sanitizer runs of CI set MRMHA_SCEN_STRIDE (> 1) to thin the big sweeps:
/// there the plan sweeps use the first two starts and two configurations.
bool thinned() {
  const char* s = std::getenv("MRMHA_SCEN_STRIDE");
  return s != nullptr && std::strtol(s, nullptr, 10) > 1;
}

std::vector<Start> sweep_starts() {
  if (!thinned()) return kGroundStarts;
  return {kGroundStarts[0], kGroundStarts[3]};
}

TEST(Plans, TheHandPlacedStartsAreValid) {
  const PlanValidator validator(stairs(), atlas(), steps());
  FootstepPlanner planner(stairs(), atlas(), steps());
  for (const Start& s : kGroundStarts) {
    SCOPED_TRACE(::testing::Message() << "start (" << s.x << ", " << s.y << ", " << s.yaw << ")");
    const StartResult r = planner.graph().add_start(s.x, s.y, 0.0, s.yaw);
    ASSERT_EQ(r.status, StartStatus::Ok) << r.message;
    EXPECT_EQ(r.state.left.z, 0.0);
    EXPECT_EQ(r.state.right.z, 0.0);
    EXPECT_EQ(validator.surfaces().surfaces().at(r.state.left_surface).name, "ground");
    EXPECT_EQ(validator.surfaces().surfaces().at(r.state.right_surface).name, "ground");
    const ValidationReport v = validator.validate({r.state});
    EXPECT_TRUE(v.ok) << v.summary();
  }
}

TEST(Plans, StairsFromTheGroundAreValidWithMrMhaStar) {
  const world::Goal& goal = *stairs().find_goal("upstairs");
  const PlanValidator validator(stairs(), atlas(), steps());
  std::vector<Config> configs = {{PlannerKind::MrMha, SharingMode::Always, 2.0, 1},
                                 {PlannerKind::MrMha, SharingMode::OnDemand, 2.0, 1},
                                 {PlannerKind::MrMha, SharingMode::Always, 2.0, 2},
                                 {PlannerKind::MrMha, SharingMode::OnDemand, 2.0, 2}};
  if (thinned()) configs = {configs[0], configs[3]};
  for (const Start& s : sweep_starts()) {
    // A planner per start: independent runs.
    FootstepPlanner planner(stairs(), atlas(), steps());
    for (const Config& c : configs) {
      SCOPED_TRACE(::testing::Message() << "start (" << s.x << ", " << s.y << ", " << s.yaw << ") " << describe(c));
      const auto t0 = std::chrono::steady_clock::now();
      const PlanReport p = planner.plan(request("upstairs", s, c, 40000));
      std::printf("[plans] start (%.2f, %.2f, %.2f) %-28s %s cost %.4f bound %g steps %zu expansions %llu %.2f s\n",
                  s.x, s.y, s.yaw, describe(c).c_str(), to_string(p.status), p.cost, p.bound, p.steps.size(),
                  static_cast<unsigned long long>(p.search.expansions), seconds_since(t0));
      expect_valid_plan(p, validator, planner, goal, 4.0);
      // The top of the flight is reached: the last stance is on the landing.
      if (!p.states.empty()) {
        EXPECT_NEAR(p.states.back().left.z, 1.35, 1e-9);
      }
    }
  }
}

TEST(Plans, StairsFromTheGroundAreValidWithWeightedAStar) {
  // Weighted A* on the anchor heuristic alone needs a large weight to get up
  // the flight within the budget; from these two starts w = 50 does.
  const world::Goal& goal = *stairs().find_goal("upstairs");
  const PlanValidator validator(stairs(), atlas(), steps());
  for (const Start& s : {kGroundStarts[0], kGroundStarts[3]}) {
    FootstepPlanner planner(stairs(), atlas(), steps());
    for (const Config& c : {Config{PlannerKind::WeightedAStar, SharingMode::Always, 50.0, 1},
                            Config{PlannerKind::WeightedAStar, SharingMode::Always, 50.0, 2}}) {
      SCOPED_TRACE(::testing::Message() << "start (" << s.x << ", " << s.y << ", " << s.yaw << ") " << describe(c));
      const auto t0 = std::chrono::steady_clock::now();
      const PlanReport p = planner.plan(request("upstairs", s, c, 40000));
      std::printf("[plans] start (%.2f, %.2f, %.2f) %-28s %s cost %.4f bound %g steps %zu expansions %llu %.2f s\n",
                  s.x, s.y, s.yaw, describe(c).c_str(), to_string(p.status), p.cost, p.bound, p.steps.size(),
                  static_cast<unsigned long long>(p.search.expansions), seconds_since(t0));
      expect_valid_plan(p, validator, planner, goal, 50.0);
    }
  }
}

TEST(Plans, SwingPosesOfTheStraightClimbAreCollisionFree) {
  // Straight up the middle of the flight: the mid-swing single-support poses
  // (swing sole half-way, raised to the higher surface + swing_height / 2)
  // clear the handrails too.
  const world::Goal& goal = *stairs().find_goal("upstairs");
  ValidateOptions o;
  o.swing = true;
  const PlanValidator validator(stairs(), atlas(), steps(), o);
  FootstepPlanner planner(stairs(), atlas(), steps());
  const PlanReport p = planner.plan(
      request("upstairs", kGroundStarts[0], Config{PlannerKind::MrMha, SharingMode::Always, 2.0, 1}, 40000));
  expect_valid_plan(p, validator, planner, goal, 4.0);
  const ValidationReport v = validator.validate(p.states);
  EXPECT_EQ(v.swing_lifted, p.steps.size()) << v.summary();
}

TEST(Plans, EveryStepTheGraphGeneratesSatisfiesQAndLifts) {
  // Seeded random walks over the graph's successors from starts on the ground
  // in front of the flight and on each of its treads: every edge must satisfy
  // Q as re-checked by the validator, and every stance must lift.
  FootstepPlanner planner(stairs(), atlas(), steps());
  FootstepGraph& g = planner.graph();
  ValidateOptions q_only;
  q_only.lift = false;
  const PlanValidator q_check(stairs(), atlas(), steps(), q_only);
  const PlanValidator full(stairs(), atlas(), steps());
  std::vector<Start> starts = {{3.6, 2.5, 0.0}, {3.4, 2.4, 0.4}, {3.0, 2.6, -0.4}, {2.0, 3.5, 2.0}};
  std::vector<double> heights = {0.0, 0.0, 0.0, 0.0};
  for (int k = 1; k <= 8; ++k) {
    starts.push_back({4.0 + (k - 0.5) * 0.28, 2.5, 0.0});
    heights.push_back(0.15 * k);
  }
  std::mt19937_64 rng(11);
  auto ctx = g.make_context();
  std::vector<Edge> succ;
  std::size_t edges = 0;
  std::size_t q_failures = 0;
  std::size_t lift_failures = 0;
  std::string first_q;
  std::string first_lift;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Start& s = starts[i];
    const StartResult r = g.add_start(s.x, s.y, heights[i], s.yaw);
    ASSERT_EQ(r.status, StartStatus::Ok) << "start (" << s.x << ", " << s.y << ", " << heights[i] << "): " << r.message;
    std::vector<FootstepState> walk{g.state(r.id)};
    StateId at = r.id;
    for (int k = 0; k < 30; ++k) {
      succ.clear();
      g.successors(at, *ctx, succ);
      if (succ.empty()) break;
      const Edge& e = succ[std::uniform_int_distribution<std::size_t>(0, succ.size() - 1)(rng)];
      walk.push_back(g.state(e.to));
      // The edge's cost is the cost from the definition.
      EXPECT_NEAR(e.cost, plan_cost(steps(), {walk[walk.size() - 2], walk.back()}), 1e-9);
      at = e.to;
      ++edges;
    }
    const ValidationReport q = q_check.validate(walk);
    q_failures += q.violations.size();
    if (!q.ok && first_q.empty()) first_q = q.summary();
    const ValidationReport l = full.validate(walk);
    lift_failures += l.violations.size();
    if (!l.ok && first_lift.empty()) first_lift = l.summary();
  }
  std::printf("[walks] %zu edges: %zu Q violations, %zu stances that do not lift\n", edges, q_failures, lift_failures);
  EXPECT_GT(edges, 200U);
  EXPECT_EQ(q_failures, 0U) << first_q;
  EXPECT_EQ(lift_failures, 0U) << "first walk with failures:\n" << first_lift;
}

// --- small scenes built in code ----------------------------------------------

world::Scene ground_scene(const std::string& name, const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  world::Scene s;
  s.name = name;
  world::Ground g;
  g.min = min;
  g.max = max;
  s.ground = g;
  return s;
}

world::Box box(const std::string& name, const Eigen::Vector3d& size, double x, double y, double z) {
  world::Box b;
  b.name = name;
  b.size = size;
  b.pose.x = x;
  b.pose.y = y;
  b.pose.z = z;
  return b;
}

world::Goal goal_at(const std::string& name, double x, double y, double z, double yaw) {
  world::Goal g;
  g.name = name;
  g.pose.x = x;
  g.pose.y = y;
  g.pose.z = z;
  g.pose.yaw = yaw;
  return g;
}

FootstepParams coarse() {
  FootstepParams p;
  p.resolution = 0.05;
  return p;
}

/// Ground 3 x 2 m with a box 0.15 m high over x 2 .. 3 (a step up), the goal on it.
world::Scene step_scene() {
  world::Scene s = ground_scene("step", {0.0, 0.0}, {3.0, 2.0});
  s.boxes.push_back(box("step", {1.0, 2.0, 0.15}, 2.5, 1.0, 0.075));
  s.goals.push_back(goal_at("top", 2.6, 1.0, 0.15, 0.0));
  world::validate_scene(s);
  return s;
}

TEST(Plans, CostIsWithinTheBoundOfTheOptimalAStarCost) {
  const world::Scene scene = step_scene();
  const world::Goal& goal = *scene.find_goal("top");
  const PlanValidator validator(scene, atlas(), steps());
  const std::vector<Config> configs = {{PlannerKind::WeightedAStar, SharingMode::Always, 2.0, 1},
                                       {PlannerKind::WeightedAStar, SharingMode::Always, 2.0, 2},
                                       {PlannerKind::MrMha, SharingMode::Always, 2.0, 1},
                                       {PlannerKind::MrMha, SharingMode::OnDemand, 2.0, 1},
                                       {PlannerKind::MrMha, SharingMode::Always, 2.0, 2},
                                       {PlannerKind::MrMha, SharingMode::OnDemand, 2.0, 2}};
  for (const Start& s : {Start{1.8, 1.0, 0.0}, Start{1.6, 0.9, 0.0}}) {
    FootstepPlanner planner(scene, atlas(), steps(), coarse());
    const Config astar{PlannerKind::WeightedAStar, SharingMode::Always, 1.0, 1};
    auto t0 = std::chrono::steady_clock::now();
    const PlanReport ref = planner.plan(request("top", s, astar, 60000));
    std::printf("[bound] start (%.2f, %.2f, %.2f) %-28s %s cost %.4f steps %zu expansions %llu %.2f s\n", s.x, s.y,
                s.yaw, "A* (wastar w 1)", to_string(ref.status), ref.cost, ref.steps.size(),
                static_cast<unsigned long long>(ref.search.expansions), seconds_since(t0));
    SCOPED_TRACE(::testing::Message() << "start (" << s.x << ", " << s.y << ", " << s.yaw << ")");
    expect_valid_plan(ref, validator, planner, goal, 1.0);
    // The plan climbs the step.
    EXPECT_NEAR(ref.states.back().left.z, 0.15, 1e-9);
    for (const Config& c : configs) {
      SCOPED_TRACE(describe(c));
      t0 = std::chrono::steady_clock::now();
      const PlanReport p = planner.plan(request("top", s, c, 60000));
      std::printf("[bound] start (%.2f, %.2f, %.2f) %-28s %s cost %.4f bound %g steps %zu expansions %llu %.2f s\n",
                  s.x, s.y, s.yaw, describe(c).c_str(), to_string(p.status), p.cost, p.bound, p.steps.size(),
                  static_cast<unsigned long long>(p.search.expansions), seconds_since(t0));
      expect_valid_plan(p, validator, planner, goal, c.planner == PlannerKind::MrMha ? 4.0 : 2.0);
      EXPECT_LE(p.cost, p.bound * ref.cost + 1e-9);
      EXPECT_GE(p.cost, ref.cost - 1e-9) << "A* is optimal";
    }
    // Parallel A* is optimal too.
    const PlanReport par =
        planner.plan(request("top", s, Config{PlannerKind::WeightedAStar, SharingMode::Always, 1.0, 2}, 60000));
    ASSERT_EQ(par.status, PlanStatus::Solved) << par.message;
    EXPECT_NEAR(par.cost, ref.cost, 1e-9);
  }
}

TEST(Plans, AGoalBehindAWallIsNoSolutionNotATimeout) {
  // Ground 1.5 x 1.0 m; a wall 0.1 m thick and 2 m high across it at
  // x = 0.85 .. 0.95 (its top is a surface, but 2 m up); the goal on the
  // ground behind it (x = 1.25). Coarse lattice: the search space is small.
  world::Scene scene = ground_scene("walled", {0.0, 0.0}, {1.5, 1.0});
  scene.boxes.push_back(box("wall", {0.1, 1.0, 2.0}, 0.9, 0.5, 1.0));
  scene.goals.push_back(goal_at("behind", 1.25, 0.5, 0.0, 0.0));
  world::validate_scene(scene);  // the goal stands on a free support surface
  for (const Config& c : {Config{PlannerKind::WeightedAStar, SharingMode::Always, 2.0, 1},
                          Config{PlannerKind::MrMha, SharingMode::Always, 2.0, 1},
                          Config{PlannerKind::MrMha, SharingMode::OnDemand, 2.0, 2}}) {
    SCOPED_TRACE(describe(c));
    FootstepPlanner planner(scene, atlas(), steps(), coarse());
    const auto t0 = std::chrono::steady_clock::now();
    const PlanReport p = planner.plan(request("behind", Start{0.4, 0.5, 0.0}, c, 200000));
    std::printf("[nosolution] %-28s %s expansions %llu %.2f s: %s\n", describe(c).c_str(), to_string(p.status),
                static_cast<unsigned long long>(p.search.expansions), seconds_since(t0), p.message.c_str());
    EXPECT_EQ(p.status, PlanStatus::NoSolution) << p.message;
    EXPECT_LT(p.search.expansions, 200000U);
    EXPECT_NE(p.message.find("cannot be reached"), std::string::npos) << p.message;
    EXPECT_TRUE(p.states.empty());
  }
}

// Issue 15: the goal's fields honour the plan's time limit (a 400 m hall built them for minutes past 1 s); a
// plan whose fields are not built in time is a timeout, and nothing half-built is kept for the next plan.
TEST(Plans, TheGoalFieldsHonourTheTimeLimit) {
  world::Scene scene = step_scene();
  FootstepPlanner planner(scene, atlas(), steps(), coarse());
  const Config c{PlannerKind::MrMha, SharingMode::Always, 2.0, 1};
  PlanRequest r = request("top", Start{0.5, 1.0, 0.0}, c, 10);
  r.time_limit = 1e-9;
  const PlanReport late = planner.plan(r);
  EXPECT_EQ(late.status, PlanStatus::Timeout);
  EXPECT_EQ(late.message,
            "goal 'top': anchor field: not built within the time limit (1e-09 s; the fields of a goal are built by "
            "its first plan and cover the whole scene)");
  EXPECT_EQ(late.search.expansions, 0U);
  EXPECT_NEAR(late.start.left.x, 0.5, 1e-9);  // the start is reported
  r.time_limit = 60.0;
  const PlanReport next = planner.plan(r);
  EXPECT_EQ(next.status, PlanStatus::Solved) << next.message;
  EXPECT_GT(next.field_seconds, 0.0);  // built now: the timed-out plan cached nothing
}

TEST(Plans, StartsInCollisionAndOffTheSurfaces) {
  FootstepPlanner planner(stairs(), atlas(), steps());
  const PlanValidator validator(stairs(), atlas(), steps());
  const Config c{PlannerKind::MrMha, SharingMode::Always, 2.0, 1};
  // Facing the crate's west face (x = 1.6) with the toes 5 cm short of it:
  // the soles are on free ground, the arms are in the crate.
  const double x = 1.6 - 0.05 - 0.1315;
  const PlanReport crate = planner.plan(request("upstairs", Start{x, 1.2, 0.0}, c, 1000));
  EXPECT_EQ(crate.status, PlanStatus::StartInCollision) << crate.message;
  EXPECT_EQ(crate.search.expansions, 0U);
  // The validator agrees: Q holds, the lifted body hits the crate.
  const ValidationReport v = validator.validate({crate.start});
  ASSERT_FALSE(v.ok);
  for (const Violation& e : v.violations) EXPECT_NE(e.what.find("box 'crate'"), std::string::npos) << e.what;
  // Inside the wall of a small scene (the soles on the ground right beside it).
  world::Scene walled = ground_scene("walled", {0.0, 0.0}, {1.5, 1.0});
  walled.boxes.push_back(box("wall", {0.1, 1.0, 2.0}, 0.9, 0.5, 1.0));
  walled.goals.push_back(goal_at("behind", 1.25, 0.5, 0.0, 0.0));
  FootstepPlanner small(walled, atlas(), steps(), coarse());
  const PlanReport wall = small.plan(request("behind", Start{0.70, 0.5, 0.0}, c, 1000));
  EXPECT_EQ(wall.status, PlanStatus::StartInCollision) << wall.message;
  // Off every surface (west of the ground), and hanging over the ground's edge.
  for (const Start& s : {Start{-3.0, 2.5, 0.0}, Start{0.05, 2.5, 0.0}, Start{2.0, -0.5, 1.0}}) {
    SCOPED_TRACE(::testing::Message() << "start (" << s.x << ", " << s.y << ", " << s.yaw << ")");
    const PlanReport off = planner.plan(request("upstairs", s, c, 1000));
    EXPECT_EQ(off.status, PlanStatus::StartUnsupported) << off.message;
    EXPECT_EQ(off.search.expansions, 0U);
    EXPECT_FALSE(validator.validate({off.start}).ok);
  }
}

}  // namespace
}  // namespace mrmha::footstep
