// A* returns the optimal cost on every problem of every shipped Moving AI set
// (ground truth from the benchmark files, not from our own code). The two big
// sets are split into shards so that ctest -j spreads them over the cores.
#include <gtest/gtest.h>

#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/grid/path_validation.h"
#include "mrmha/heuristics/distance.h"

#include "support/movingai_fixture.h"

namespace mrmha {
namespace {

struct Shard {
  std::size_t set;
  std::size_t shards;
  std::size_t index;
  friend void PrintTo(const Shard& s, std::ostream* os) {
    *os << "set " << s.set << " shard " << s.index << "/" << s.shards;
  }
};

class AStarOptimal : public ::testing::TestWithParam<Shard> {};

TEST_P(AStarOptimal, EveryProblemOptimalAndPathValid) {
  const Shard sh = GetParam();
  const std::size_t stride = test::env_stride();
  test::LoadedSet l = test::load_set(test::movingai_sets()[sh.set], sh.shards * stride, sh.index * stride);
  ASSERT_FALSE(l.problems.empty());
  const grid::GridGraph& g = *l.graph;
  heuristics::OctileDistance h0(g, l.problems[0].goal);
  HeuristicSlot slot(h0);
  WeightedAStar astar(g, slot);
  for (const grid::ScenarioProblem& p : l.problems) {
    heuristics::OctileDistance h(g, p.goal);
    slot.set(h);
    const StateId start = g.state_of(p.start);
    const StateId goal_id = g.state_of(p.goal);
    StateGoal goal(goal_id, true);
    const SearchResult r = astar.solve({start, &goal});
    ASSERT_EQ(r.status, SearchStatus::Solved) << l.map.name << " line " << p.line << ": " << r.message;
    ASSERT_TRUE(grid::matches_optimal(p, r.cost))
        << l.map.name << " line " << p.line << ": cost " << r.cost << " optimal " << p.optimal_text;
    ASSERT_EQ(grid::validate_path(g, start, goal_id, r), std::nullopt) << l.map.name << " line " << p.line;
    ASSERT_EQ(r.bound, 1.0);
  }
}

std::vector<Shard> shards() {
  std::vector<Shard> v;
  for (std::size_t s = 0; s < test::movingai_sets().size(); ++s) {
    const std::size_t n =
        test::movingai_sets()[s].map == "maze512-1-0.map" ? 8 : (test::movingai_sets()[s].map == "brc202d.map" ? 2 : 1);
    for (std::size_t i = 0; i < n; ++i) v.push_back(Shard{s, n, i});
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(MovingAi, AStarOptimal, ::testing::ValuesIn(shards()), [](const auto& param_info) {
  std::string n = test::movingai_sets()[param_info.param.set].map;
  n = n.substr(0, n.find('.'));
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n + "_shard" + std::to_string(param_info.param.index);
});

}  // namespace
}  // namespace mrmha
