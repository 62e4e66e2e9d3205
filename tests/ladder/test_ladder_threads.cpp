// The ladder graph from several threads: the graph conformance suite
// (support/graph_conformance.h) from the bottom state of ladder_a (per-thread
// check contexts: world query + robot context for the kinematic check), and a
// graph built from scratch agrees on the same states. Also: weighted A* with
// two threads (edge-parallel candidate checks) finds a plan of the serial
// plan's cost.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/ladder/heuristics.h"
#include "mrmha/ladder/ladder_graph.h"

#include "humanoid_test_support.h"
#include "support/graph_conformance.h"

namespace mrmha::ladder {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

LadderState bottom() {
  LadderState s;
  s[Limb::LeftLeg] = {2, 1};
  s[Limb::RightLeg] = {1, -1};
  s[Limb::LeftArm] = {5, 1};
  s[Limb::RightArm] = {5, -1};
  return s;
}

TEST(LadderThreads, GraphConformance) {
  const world::World world(world::load_scene(kScenes / "industrial.yaml"));
  LadderGraph g(world, "ladder_a", atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok()) << start.message;
  test::ConformanceOptions o;
  o.roots = {start.id};
  o.walk_steps = 25;
  o.distinct_states = true;
  (void)test::check_graph_conformance(g, o);
  // A graph that never saw threads gives the same successor states and costs (its ids differ).
  LadderGraph fresh(world, "ladder_a", atlas());
  auto ctx = g.make_context();
  auto fctx = fresh.make_context();
  const std::size_t n = std::min<std::size_t>(g.state_count(), 40);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::vector<Edge> succ;
    g.successors(StateId{i}, *ctx, succ);
    const LadderGraph::AddResult f = fresh.add_state(g.state(StateId{i}));
    ASSERT_TRUE(f.ok()) << f.message;
    std::vector<Edge> serial;
    fresh.successors(f.id, *fctx, serial);
    ASSERT_EQ(serial.size(), succ.size()) << g.describe(StateId{i});
    for (std::size_t k = 0; k < succ.size(); ++k) {
      EXPECT_EQ(fresh.state(serial[k].to), g.state(succ[k].to));
      EXPECT_EQ(serial[k].cost, succ[k].cost);
    }
  }
}

TEST(LadderThreads, TwoThreadWeightedAStarMatchesSerialCost) {
  const world::World world(world::load_scene(kScenes / "industrial.yaml"));
  LadderGraph g(world, "ladder_a", atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok());
  const LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
  const LadderGoalFields f = make_ladder_goal_fields(g, goal);
  const LadderHeuristic anchor(g, f, LadderHeuristicKind::Anchor);
  LadderStateGoal sg(g, goal);
  PlannerConfig serial = PlannerConfig::defaults(PlannerKind::WeightedAStar);
  serial.w = 1.0;
  WeightedAStar a(g, anchor, serial);
  const SearchResult r1 = a.solve({start.id, &sg}, Termination().with_expansion_budget(5000));
  ASSERT_TRUE(r1.solved()) << r1.message;
  PlannerConfig two = serial;
  two.parallel.threads = 2;
  WeightedAStar b(g, anchor, two);
  const SearchResult r2 = b.solve({start.id, &sg}, Termination().with_expansion_budget(5000));
  ASSERT_TRUE(r2.solved()) << r2.message;
  EXPECT_EQ(r2.threads_used, 2U);
  EXPECT_NEAR(r1.cost, r2.cost, 1e-9);  // A* with a consistent anchor: both optimal
}

}  // namespace
}  // namespace mrmha::ladder
