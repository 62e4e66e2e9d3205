// wA* stays within w x optimal, IMHA* and SMHA* within w1 x w2 x optimal with
// the misleading heuristic among their inadmissible ones; every path valid.
// All problems of the small sets, every 7th of arena, every 25th of brc202d
// and every 400th of maze512 (MRMHA_SCEN_STRIDE multiplies these).
#include <gtest/gtest.h>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/planners/imha_star.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/grid/path_validation.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"

#include "support/movingai_fixture.h"

namespace mrmha {
namespace {

std::size_t base_stride(const std::string& map) {
  if (map == "arena.map") return 7;
  if (map == "brc202d.map") return 25;
  if (map == "maze512-1-0.map") return 400;
  return 1;
}

class Bounds : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Bounds, SuboptimalPlannersKeepTheirBound) {
  const test::MovingAiSet& set = test::movingai_sets()[GetParam()];
  test::LoadedSet l = test::load_set(set, base_stride(set.map) * test::env_stride());
  const grid::GridGraph& g = *l.graph;
  std::size_t checked = 0;
  for (const grid::ScenarioProblem& p : l.problems) {
    const StateId start = g.state_of(p.start);
    const StateId goal_id = g.state_of(p.goal);
    StateGoal goal(goal_id, true);
    const Problem prob{start, &goal};
    heuristics::OctileDistance octile(g, p.goal);
    heuristics::ManhattanDistance manhattan(g, p.goal, g.connectivity());
    heuristics::MisleadingOptions mopt;
    mopt.seed = p.line;
    heuristics::MisleadingHeuristic misleading(g, g.grid(), p.goal, mopt);
    const double tol = grid::optimal_tolerance(p.optimal_text);
    auto check = [&](Planner& planner, double bound) {
      const SearchResult r = planner.solve(prob);
      ASSERT_EQ(r.status, SearchStatus::Solved) << planner.name() << " line " << p.line;
      EXPECT_EQ(r.bound, bound) << planner.name();
      EXPECT_LE(r.cost, bound * (p.optimal_length + tol)) << planner.name() << " " << set.map << " line " << p.line;
      ASSERT_EQ(grid::validate_path(g, start, goal_id, r), std::nullopt) << planner.name() << " line " << p.line;
    };
    for (const double w : {1.5, 3.0}) {
      PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
      o.w = w;
      WeightedAStar wastar(g, octile, o);
      check(wastar, w);
    }
    PlannerConfig mha = PlannerConfig::defaults(PlannerKind::Imha);
    mha.w1 = 2.0;
    mha.w2 = 1.5;
    ImhaStar imha(g, octile, {&manhattan, &misleading}, mha);
    check(imha, 3.0);
    mha.kind = PlannerKind::Smha;
    auto smha = make_planner(g, HeuristicLists::single(octile, {&manhattan, &misleading}), mha);
    check(*smha, 3.0);
    // The misleading heuristic alone, too: the anchor must still pull the search out.
    auto smha_bad = make_planner(g, HeuristicLists::single(octile, {&misleading}), mha);
    check(*smha_bad, 3.0);
    ++checked;
  }
  EXPECT_GT(checked, 0U);
}

INSTANTIATE_TEST_SUITE_P(MovingAi, Bounds, ::testing::Range<std::size_t>(0, 7), [](const auto& param_info) {
  std::string n = test::movingai_sets()[param_info.param].map;
  n = n.substr(0, n.find('.'));
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
});

}  // namespace
}  // namespace mrmha
