// The planner conformance suite (after OMPL's PlannerTest): every planner and
// configuration must solve, solve again on the same object with the same
// answer, stop on tiny budgets with ExpansionLimit, report bad starts and
// goals, and handle start == goal.
#include <functional>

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

struct Heuristics {
  Heuristics(const grid::GridGraph& g, heuristics::Cell2 goal)
      : octile(g, goal), manhattan(g, goal, g.connectivity()), misleading(g, g.grid(), goal) {}
  heuristics::OctileDistance octile;
  heuristics::ManhattanDistance manhattan;
  heuristics::MisleadingHeuristic misleading;
};

using Factory = std::function<std::unique_ptr<Planner>(const grid::GridGraph&, const Heuristics&)>;

struct Config {
  std::string name;
  Factory make;
  bool deterministic = true;
  friend void PrintTo(const Config& c, std::ostream* os) { *os << c.name; }
};

PlannerConfig mr(SharingMode s, QueueScheduler q, unsigned threads) {
  PlannerConfig o;
  o.w1 = 2.0;
  o.w2 = 1.5;
  o.sharing = s;
  o.scheduler = q;
  o.parallel.threads = threads;
  o.parallel.mode = ParallelMode::Always;
  return o;
}

std::vector<Config> configs() {
  std::vector<Config> c;
  c.push_back({"astar", [](const grid::GridGraph& g, const Heuristics& h) {
                 return std::make_unique<WeightedAStar>(g, h.octile);
               }});
  c.push_back({"wastar3", [](const grid::GridGraph& g, const Heuristics& h) {
                 PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
                 o.w = 3.0;
                 return std::make_unique<WeightedAStar>(g, h.octile, o);
               }});
  c.push_back({"wastar2_threads2",
               [](const grid::GridGraph& g, const Heuristics& h) {
                 PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
                 o.w = 2.0;
                 o.parallel.threads = 2;
                 o.parallel.mode = ParallelMode::Always;
                 return std::make_unique<WeightedAStar>(g, h.octile, o);
               },
               true});  // one queue: one expansion at a time, deterministic
  c.push_back(
      {"imha", [](const grid::GridGraph& g, const Heuristics& h) {
         PlannerConfig o = PlannerConfig::defaults(PlannerKind::Imha);
         o.w1 = 2.0;
         o.w2 = 1.5;
         return std::make_unique<ImhaStar>(g, h.octile, std::vector<const Heuristic*>{&h.manhattan, &h.misleading}, o);
       }});
  c.push_back({"smha", [](const grid::GridGraph& g, const Heuristics& h) {
                 PlannerConfig o = PlannerConfig::defaults(PlannerKind::Smha);
                 o.w1 = 2.0;
                 o.w2 = 1.5;
                 return make_planner(g, HeuristicLists::single(h.octile, {&h.manhattan, &h.misleading}), o);
               }});
  for (const SharingMode s : {SharingMode::Always, SharingMode::Never, SharingMode::OnDemand}) {
    for (const QueueScheduler q : {QueueScheduler::RoundRobin, QueueScheduler::Thompson}) {
      for (const unsigned t : {1U, 2U}) {
        c.push_back({"mrmha_" + std::string(to_string(s)) + "_" + std::string(to_string(q)) + "_t" + std::to_string(t),
                     [s, q, t](const grid::GridGraph& g, const Heuristics& h) {
                       return std::make_unique<MrMhaStar>(
                           g, HeuristicLists::single(h.octile, {&h.manhattan, &h.misleading}), mr(s, q, t));
                     },
                     t == 1});
      }
    }
  }
  return c;
}

class Conformance : public ::testing::TestWithParam<Config> {
 protected:
  void SetUp() override { set_ = test::load_set({"room-32-32-4.map", "room-32-32-4-random-1.scen"}, 17); }
  test::LoadedSet set_;
};

TEST_P(Conformance, SolveSolveAgainTinyBudgetsBadInput) {
  const Config& cfg = GetParam();
  const grid::GridGraph& g = *set_.graph;
  for (const grid::ScenarioProblem& p : set_.problems) {
    Heuristics h(g, p.goal);
    auto planner = cfg.make(g, h);
    const StateId start = g.state_of(p.start);
    const StateId goal_id = g.state_of(p.goal);
    StateGoal goal(goal_id, true);
    const SearchResult a = planner->solve({start, &goal});
    ASSERT_TRUE(a.solved()) << cfg.name;
    EXPECT_LE(a.cost, planner->suboptimality_bound() * (p.optimal_length + 1e-4));
    EXPECT_EQ(grid::validate_path(g, start, goal_id, a), std::nullopt);
    const SearchResult b = planner->solve({start, &goal});
    ASSERT_TRUE(b.solved());
    if (cfg.deterministic) {
      EXPECT_EQ(a.expansions, b.expansions) << cfg.name;
      EXPECT_EQ(a.path, b.path) << cfg.name;
    }
    for (const std::uint64_t budget : {0ULL, 1ULL, 2ULL}) {
      const SearchResult t = planner->solve({start, &goal}, Termination().with_expansion_budget(budget));
      if (t.status == SearchStatus::Solved) {
        EXPECT_LE(t.expansions, budget);
      } else {
        EXPECT_EQ(t.status, SearchStatus::ExpansionLimit) << cfg.name;
        EXPECT_EQ(t.expansions, budget) << cfg.name;
        EXPECT_TRUE(t.path.empty());
      }
    }
    // Bad start (a blocked cell), bad goal, start == goal, and a normal solve after them.
    StateId blocked = StateId::invalid();
    for (std::uint32_t i = 0; i < g.state_capacity() && !blocked.valid(); ++i) {
      if (!g.is_valid_state(StateId{i})) blocked = StateId{i};
    }
    ASSERT_TRUE(blocked.valid());
    EXPECT_EQ(planner->solve({blocked, &goal}).status, SearchStatus::InvalidStart);
    EXPECT_EQ(planner->solve({StateId{static_cast<std::uint32_t>(g.state_capacity())}, &goal}).status,
              SearchStatus::InvalidStart);
    StateGoal bad_goal(blocked, g.is_valid_state(blocked));
    const SearchResult bg = planner->solve({start, &bad_goal});
    EXPECT_EQ(bg.status, SearchStatus::InvalidGoal);
    EXPECT_FALSE(bg.message.empty());
    StateGoal here(start, true);
    const SearchResult z = planner->solve({start, &here});
    ASSERT_TRUE(z.solved()) << cfg.name;
    EXPECT_EQ(z.cost, 0.0);
    EXPECT_EQ(z.path.size(), 1U);
    const SearchResult c = planner->solve({start, &goal});
    ASSERT_TRUE(c.solved());
    if (cfg.deterministic) {
      EXPECT_EQ(a.path, c.path) << cfg.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, Conformance, ::testing::ValuesIn(configs()),
                         [](const auto& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace mrmha
