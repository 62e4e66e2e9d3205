// The ladder graph from several threads: lazily registered states, per-thread
// check contexts (world query + robot context for the kinematic check). Two
// threads walk the graph at random from the bottom state of ladder_a,
// registering states concurrently; afterwards, serially, every state they
// expanded has exactly the same successors (ids and costs), and a serial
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

TEST(LadderThreads, ConcurrentSuccessorsMatchSerial) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  LadderGraph g(scene, "ladder_a", atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok()) << start.message;
  constexpr int kThreads = 2;
  constexpr int kSteps = 25;
  std::vector<std::vector<std::pair<StateId, std::vector<Edge>>>> seen(kThreads);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) {
    pool.emplace_back([&, t] {
      std::mt19937_64 rng(static_cast<std::uint64_t>(t) + 7);
      auto ctx = g.make_context();
      StateId s = start.id;
      for (int k = 0; k < kSteps; ++k) {
        std::vector<Edge> succ;
        g.successors(s, *ctx, succ);
        seen[static_cast<std::size_t>(t)].emplace_back(s, succ);
        if (succ.empty()) break;
        s = succ[std::uniform_int_distribution<std::size_t>(0, succ.size() - 1)(rng)].to;
      }
    });
  }
  for (std::thread& th : pool) th.join();
  auto ctx = g.make_context();
  LadderGraph fresh(scene, "ladder_a", atlas());
  auto fctx = fresh.make_context();
  std::size_t checked = 0;
  for (const auto& per_thread : seen) {
    for (const auto& [s, succ] : per_thread) {
      std::vector<Edge> again;
      g.successors(s, *ctx, again);
      ASSERT_EQ(again.size(), succ.size()) << g.describe(s);
      for (std::size_t i = 0; i < succ.size(); ++i) {
        EXPECT_EQ(again[i].to, succ[i].to);
        EXPECT_EQ(again[i].cost, succ[i].cost);
      }
      // A graph that never saw threads: the same successor states and costs (its ids differ).
      const LadderGraph::AddResult f = fresh.add_state(g.state(s));
      ASSERT_TRUE(f.ok());
      std::vector<Edge> serial;
      fresh.successors(f.id, *fctx, serial);
      ASSERT_EQ(serial.size(), succ.size());
      for (std::size_t i = 0; i < succ.size(); ++i) {
        EXPECT_EQ(fresh.state(serial[i].to), g.state(succ[i].to));
        EXPECT_EQ(serial[i].cost, succ[i].cost);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, static_cast<std::size_t>(kThreads * 10));
  // Every registered id names a distinct state.
  std::vector<LadderState> all;
  for (std::uint32_t i = 0; i < g.state_count(); ++i) all.push_back(g.state(StateId{i}));
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) ASSERT_FALSE(all[i] == all[j]);
  }
}

TEST(LadderThreads, TwoThreadWeightedAStarMatchesSerialCost) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  LadderGraph g(scene, "ladder_a", atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok());
  const LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
  const LadderGoalFields f = make_ladder_goal_fields(g, goal);
  const LadderHeuristic anchor(g, f, LadderHeuristicKind::Anchor);
  LadderStateGoal sg(g, goal);
  WeightedAStarOptions serial;
  serial.w = 1.0;
  WeightedAStar a(g, anchor, serial);
  const SearchResult r1 = a.solve({start.id, &sg}, Termination().with_expansion_budget(5000));
  ASSERT_TRUE(r1.solved()) << r1.message;
  WeightedAStarOptions two = serial;
  two.parallel.threads = 2;
  WeightedAStar b(g, anchor, two);
  const SearchResult r2 = b.solve({start.id, &sg}, Termination().with_expansion_budget(5000));
  ASSERT_TRUE(r2.solved()) << r2.message;
  EXPECT_EQ(r2.threads_used, 2U);
  EXPECT_NEAR(r1.cost, r2.cost, 1e-9);  // A* with a consistent anchor: both optimal
}

}  // namespace
}  // namespace mrmha::ladder
