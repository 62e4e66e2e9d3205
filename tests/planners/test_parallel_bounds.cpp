// The parallel engine on ground truth: the Moving AI sets (optimal lengths
// from the benchmark files) and the multi-level scenes (optimum from an exact
// backward Dijkstra), for threads = 1, 2, 4 and 8 (more threads than cores
// must still be right), several seeds. With w = 1 the cost is optimal for
// every thread count; otherwise within w, or w1 * w2. Every path is checked.
// Labelled "threaded": CI also runs it under ThreadSanitizer.
#include <gtest/gtest.h>

#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/grid/path_validation.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"
#include "mrmha/multilevel/heuristics.h"
#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

#include "support/movingai_fixture.h"
#include "support/path_check.h"

namespace mrmha {
namespace {

constexpr unsigned kThreadCounts[] = {1, 2, 4, 8};

std::size_t stride_of(const std::string& map) {
  if (map == "maze512-1-0.map") return 600;
  if (map == "brc202d.map") return 120;
  if (map == "arena.map") return 8;
  if (map == "empty-8-8.map") return 1;
  return 12;
}

class ParallelMovingAi : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ParallelMovingAi, BoundsForEveryThreadCount) {
  const test::MovingAiSet& set = test::movingai_sets()[GetParam()];
  test::LoadedSet l = test::load_set(set, stride_of(set.map) * test::env_stride());
  const grid::GridGraph& g = *l.graph;
  ASSERT_FALSE(l.problems.empty());
  for (const grid::ScenarioProblem& p : l.problems) {
    const StateId start = g.state_of(p.start);
    const StateId goal_id = g.state_of(p.goal);
    StateGoal goal(goal_id, true);
    const Problem prob{start, &goal};
    const double tol = grid::optimal_tolerance(p.optimal_text);
    heuristics::OctileDistance octile(g, p.goal);
    heuristics::ManhattanDistance manhattan(g, p.goal, g.connectivity());
    for (const unsigned t : kThreadCounts) {
      SCOPED_TRACE(set.map + " line " + std::to_string(p.line) + " threads " + std::to_string(t));
      for (const double w : {1.0, 2.0}) {
        PlannerConfig o = PlannerConfig::defaults(w == 1.0 ? PlannerKind::AStar : PlannerKind::WeightedAStar);
        o.w = w;
        o.parallel.threads = t;
        o.parallel.mode = ParallelMode::Always;
        WeightedAStar wa(g, octile, o);
        const SearchResult r = wa.solve(prob);
        ASSERT_TRUE(r.solved()) << r.message;
        if (w == 1.0) {
          EXPECT_TRUE(grid::matches_optimal(p, r.cost)) << r.cost << " vs " << p.optimal_text;
        } else {
          EXPECT_LE(r.cost, w * (p.optimal_length + tol));
        }
        ASSERT_EQ(grid::validate_path(g, start, goal_id, r), std::nullopt);
      }
      for (const std::uint64_t seed : {1ULL, 2ULL}) {
        heuristics::MisleadingOptions mopt;
        mopt.seed = seed * 1000 + p.line;
        heuristics::MisleadingHeuristic misleading(g, g.grid(), p.goal, mopt);
        PlannerConfig o;
        o.w1 = 2.0;
        o.w2 = 1.5;
        o.sharing = seed == 1 ? SharingMode::Always : SharingMode::OnDemand;
        o.scheduler = seed == 1 ? QueueScheduler::RoundRobin : QueueScheduler::Thompson;
        o.seed = seed;
        o.parallel.threads = t;
        o.parallel.mode = ParallelMode::Always;
        MrMhaStar mha(g, HeuristicLists::single(octile, {&manhattan, &misleading}), o);
        const SearchResult r = mha.solve(prob);
        ASSERT_TRUE(r.solved()) << r.message;
        EXPECT_LE(r.cost, 3.0 * (p.optimal_length + tol));
        ASSERT_EQ(grid::validate_path(g, start, goal_id, r), std::nullopt);
        for (const StateId s : r.path) {
          ASSERT_LE(mha.anchor_expansions_of(s), 1U);
          ASSERT_LE(mha.inadmissible_expansions_of(s), 1U);
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(MovingAi, ParallelMovingAi, ::testing::Range<std::size_t>(0, 7), [](const auto& param_info) {
  std::string n = test::movingai_sets()[param_info.param].map;
  n = n.substr(0, n.find('.'));
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
});

class ParallelScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(ParallelScenes, MrMhaBoundsForEveryThreadCountAndPolicy) {
  const multilevel::Scene scene = multilevel::parse_scene(std::string(MRMHA_SCENES_DIR) + "/" + GetParam());
  const multilevel::MultiLevelGraph graph(scene);
  multilevel::SplitMix64 rng(42);
  const std::size_t pairs = std::max<std::size_t>(2, 16 / test::env_stride());
  std::size_t checked = 0;
  for (std::size_t k = 0; k < pairs * 4 && checked < pairs; ++k) {
    const StateId start = graph.sample_walk_state(rng, 0);
    const StateId goal_id = graph.sample_walk_state(rng, graph.top_level());
    multilevel::ExactDistance exact(graph, goal_id);
    const double opt = exact.evaluate(start);
    if (!std::isfinite(opt) || start == goal_id) continue;
    ++checked;
    const multilevel::SceneHeuristics h = multilevel::make_scene_heuristics(graph, goal_id);
    StateGoal goal(goal_id, true);
    const Problem prob{start, &goal};
    for (const unsigned t : kThreadCounts) {
      for (const SharingMode sm : {SharingMode::Always, SharingMode::Never, SharingMode::OnDemand}) {
        for (const std::uint64_t seed : {1ULL, 7ULL}) {
          PlannerConfig o;
          o.w1 = seed == 1 ? 2.0 : 10.0;
          o.w2 = seed == 1 ? 2.0 : 100.0;
          o.sharing = sm;
          o.scheduler = seed == 1 ? QueueScheduler::RoundRobin : QueueScheduler::Thompson;
          o.seed = seed;
          o.parallel.threads = t;
          o.parallel.mode = ParallelMode::Always;
          MrMhaStar mha(graph, h.lists(), o);
          const SearchResult r = mha.solve(prob);
          ASSERT_TRUE(r.solved()) << r.message;
          EXPECT_LE(r.cost, o.w1 * o.w2 * opt * (1 + 1e-9) + 1e-9) << GetParam() << " threads " << t;
          ASSERT_EQ(test::check_path(graph, prob, r), std::nullopt);
        }
      }
      PlannerConfig wo = PlannerConfig::defaults(PlannerKind::AStar);
      wo.parallel.threads = t;
      wo.parallel.mode = ParallelMode::Always;
      WeightedAStar astar(graph, *h.anchor, wo);
      const SearchResult r = astar.solve(prob);
      ASSERT_TRUE(r.solved());
      EXPECT_NEAR(r.cost, opt, 1e-9 * std::max(1.0, opt)) << GetParam() << " threads " << t;
    }
  }
  EXPECT_GE(checked, 2U);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ParallelScenes,
                         ::testing::Values("two_level.txt", "three_level.txt", "local_minimum.txt"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace mrmha
