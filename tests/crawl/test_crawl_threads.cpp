// The crawl graph from several threads: the graph conformance suite
// (support/graph_conformance.h: concurrent successors equal serial ones,
// candidates, costs, dense and distinct ids), and a two-thread weighted A*
// (candidate edges checked concurrently) finds the serial plan's cost.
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
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"
#include "support/graph_conformance.h"

namespace mrmha::crawl {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

TEST(CrawlThreads, GraphConformance) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), make_crawl_posture(atlas()));
  const CrawlStartResult start = g.add_start(3.5, 5.5, 0.0, -std::numbers::pi / 2.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok) << start.message;
  test::ConformanceOptions o;
  o.roots = {start.id};
  o.walk_steps = 300;
  o.distinct_states = true;
  const test::ConformanceReport r = test::check_graph_conformance(g, o);
  EXPECT_GT(g.state_count(), 100U);
  EXPECT_GT(r.states, 100U);
}

TEST(CrawlThreads, TwoThreadWeightedAStarMatchesSerial) {
  const world::Scene scene = world::load_scene(kScenes / "crawl_only.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), make_crawl_posture(atlas()));
  const CrawlStartResult start = g.add_start(1.5, 2.5, 0.0, 0.0);
  ASSERT_EQ(start.status, CrawlStartStatus::Ok);
  const CrawlGoal goal = crawl_goal(*scene.find_goal("east"));
  const CrawlGoalFields fields = make_crawl_goal_fields(g, goal);
  const CrawlHeuristic h(g, fields, CrawlHeuristicKind::Anchor);
  const CrawlGoalTest test(g, goal);
  std::vector<double> costs;
  for (const unsigned threads : {1U, 2U}) {
    PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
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
