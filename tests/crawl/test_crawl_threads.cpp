// The crawl graph from several threads: lazily registered states, per-thread
// world contexts; the successors two threads generate concurrently equal the
// serial ones, and a two-thread weighted A* (candidate edges checked
// concurrently) finds the serial plan's cost.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/heuristics.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

namespace mrmha::crawl {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

TEST(CrawlThreads, ConcurrentSuccessorGenerationMatchesSerial) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  CrawlGraph g(scene, atlas(), make_crawl_posture(atlas()));
  const CrawlStartResult start = g.add_start(3.5, 5.5, 0.0, -std::numbers::pi / 2.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok) << start.message;
  // Two threads walk the graph at random from the same start, registering states concurrently.
  constexpr int kThreads = 2;
  constexpr int kSteps = 300;
  std::vector<std::vector<std::pair<StateId, std::vector<Edge>>>> seen(kThreads);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) {
    pool.emplace_back([&, t] {
      std::mt19937_64 rng(static_cast<std::uint64_t>(t) + 5);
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
  // Afterwards, on one thread: the same successors (same ids, same costs), and
  // every registered state is a distinct pose.
  auto ctx = g.make_context();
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
      ++checked;
    }
  }
  EXPECT_EQ(checked, static_cast<std::size_t>(kThreads * kSteps));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < g.state_count(); ++i) names.push_back(g.describe(StateId{static_cast<std::uint32_t>(i)}));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  EXPECT_GT(g.state_count(), 100U);
}

TEST(CrawlThreads, TwoThreadWeightedAStarMatchesSerial) {
  const world::Scene scene = world::load_scene(kScenes / "crawl_only.yaml");
  CrawlGraph g(scene, atlas(), make_crawl_posture(atlas()));
  const CrawlStartResult start = g.add_start(1.5, 2.5, 0.0, 0.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok);
  const CrawlGoal goal = crawl_goal(*scene.find_goal("east"));
  const CrawlGoalFields fields = make_crawl_goal_fields(g, goal);
  const CrawlHeuristic h(g, fields, CrawlHeuristicKind::Anchor);
  const CrawlGoalTest test(g, goal);
  std::vector<double> costs;
  for (const unsigned threads : {1U, 2U}) {
    WeightedAStarOptions o;
    o.w = 3.0;
    o.parallel.threads = threads;
    WeightedAStar planner(g, h, o);
    const SearchResult r = planner.solve({start.id, &test}, Termination().with_expansion_budget(50000));
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.threads_used, threads);
    EXPECT_EQ(r.edge_parallel, threads > 1);
    costs.push_back(r.cost);
  }
  EXPECT_NEAR(costs[0], costs[1], 1e-9);
}

}  // namespace
}  // namespace mrmha::crawl
