// Planner behaviour on small explicit graphs: configuration errors, statuses,
// optimality on hand-made graphs, the sharing and DTS components.
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "mrmha/engine/planners/imha_star.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/engine/sharing/dynamic_thompson.h"
#include "mrmha/engine/sharing/sharing_policy.h"

#include "support/explicit_graph.h"

namespace mrmha {
namespace {

using test::ExplicitGraph;
using test::LatticeGraph;
using test::TableHeuristic;

WeightedAStarOptions wopt(double w, unsigned threads = 1) {
  WeightedAStarOptions o;
  o.w = w;
  o.parallel.threads = threads;
  return o;
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

// 0 -> 1 -> 3 costs 1 + 1, 0 -> 2 -> 3 costs 0.5 + 2, 0 -> 3 costs 5.
struct Diamond : ExplicitGraph {
  Diamond() : ExplicitGraph(5) {  // state 4 is unreachable
    add_edge(0, 1, 1.0);
    add_edge(1, 3, 1.0);
    add_edge(0, 2, 0.5);
    add_edge(2, 3, 2.0);
    add_edge(0, 3, 5.0);
  }
};

TEST(WeightedAStar, RejectsBadWeights) {
  Diamond g;
  ZeroHeuristic h;
  EXPECT_EQ(what_of([&] { WeightedAStar p(g, h, wopt(0.5)); }),
            "weighted A*: weight w must be a finite number >= 1, got 0.5");
  EXPECT_NE(what_of([&] {
              WeightedAStar p(g, h, wopt(std::nan("")));
            }).find("weight w must be a finite number >= 1, got nan"),
            std::string::npos);
  EXPECT_NE(what_of([&] { WeightedAStar p(g, h, wopt(std::numeric_limits<double>::infinity())); }).find("got inf"),
            std::string::npos);
}

TEST(WeightedAStar, OptimalOnDiamondWithPathAndCosts) {
  Diamond g;
  ZeroHeuristic h;
  WeightedAStar astar(g, h);
  StateGoal goal(StateId{3}, true);
  const SearchResult r = astar.solve({StateId{0}, &goal});
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  ASSERT_EQ(r.path.size(), 3U);
  EXPECT_EQ(r.path[1], StateId{1});
  ASSERT_EQ(r.edge_costs.size(), 2U);
  EXPECT_DOUBLE_EQ(r.edge_costs[0] + r.edge_costs[1], 2.0);
  EXPECT_EQ(r.bound, 1.0);
}

TEST(WeightedAStar, StatusesForBadStartGoalAndNoPath) {
  Diamond g;
  ZeroHeuristic h;
  WeightedAStar astar(g, h);
  StateGoal unreachable(StateId{4}, true);
  const SearchResult none = astar.solve({StateId{0}, &unreachable});
  EXPECT_EQ(none.status, SearchStatus::NoSolution);
  EXPECT_EQ(none.message, "search space exhausted after 4 expansions: no path to the goal");
  StateGoal ok(StateId{3}, true);
  EXPECT_EQ(astar.solve({StateId{99}, &ok}).status, SearchStatus::InvalidStart);
  EXPECT_EQ(astar.solve({StateId::invalid(), &ok}).status, SearchStatus::InvalidStart);
  StateGoal bad(StateId{3}, false);
  EXPECT_EQ(astar.solve({StateId{0}, &bad}).status, SearchStatus::InvalidGoal);
  EXPECT_EQ(astar.solve({StateId{0}, nullptr}).status, SearchStatus::InvalidGoal);
  // Start is the goal: zero-length path.
  StateGoal at_start(StateId{0}, true);
  const SearchResult z = astar.solve({StateId{0}, &at_start});
  ASSERT_EQ(z.status, SearchStatus::Solved);
  EXPECT_EQ(z.cost, 0.0);
  EXPECT_EQ(z.path.size(), 1U);
}

TEST(WeightedAStar, ReopensWithAdmissibleInconsistentHeuristic) {
  // h(1) is admissible but inconsistent: 1 is reached first via the expensive
  // edge and must be reopened to find the optimal cost.
  ExplicitGraph g(4);
  g.add_edge(0, 1, 4.0);
  g.add_edge(0, 2, 1.0);
  g.add_edge(2, 1, 1.0);
  g.add_edge(1, 3, 1.0);
  TableHeuristic h({0.0, 0.0, 3.0, 0.0}, /*admissible=*/true, /*consistent=*/false);
  WeightedAStar astar(g, h);
  StateGoal goal(StateId{3}, true);
  const SearchResult r = astar.solve({StateId{0}, &goal});
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_DOUBLE_EQ(r.cost, 3.0);
  EXPECT_EQ(astar.expansions_of(StateId{1}), 2U);
}

TEST(Termination, ExpansionBudget) {
  LatticeGraph g(300, 300);
  ZeroHeuristic h;
  WeightedAStar astar(g, h);
  StateGoal goal(g.at(299, 299), true);
  const SearchResult r = astar.solve({g.at(0, 0), &goal}, Termination().with_expansion_budget(100));
  EXPECT_EQ(r.status, SearchStatus::ExpansionLimit);
  EXPECT_EQ(r.expansions, 100U);
  EXPECT_EQ(r.message, "expansion budget exhausted after 100 expansions");
  EXPECT_TRUE(r.path.empty());
  const SearchResult zero = astar.solve({g.at(0, 0), &goal}, Termination().with_expansion_budget(0));
  EXPECT_EQ(zero.status, SearchStatus::ExpansionLimit);
  EXPECT_EQ(zero.expansions, 0U);
}

TEST(Termination, DeadlineInThePast) {
  LatticeGraph g(300, 300);
  ZeroHeuristic h;
  WeightedAStar astar(g, h);
  StateGoal goal(g.at(299, 299), true);
  const SearchResult r = astar.solve({g.at(0, 0), &goal},
                                     Termination().with_deadline(Termination::Clock::now() - std::chrono::seconds(1)));
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_EQ(r.expansions, 0U);
}

TEST(Termination, DeadlineHonouredMidSearch) {
  LatticeGraph g(3000, 3000);
  g.on_expand = [](StateId) { std::this_thread::sleep_for(std::chrono::microseconds(20)); };
  ZeroHeuristic h;
  WeightedAStar astar(g, h);
  StateGoal goal(g.at(2999, 2999), true);
  const auto t0 = Termination::Clock::now();
  const SearchResult r = astar.solve({g.at(0, 0), &goal}, Termination().with_timeout(std::chrono::milliseconds(50)));
  const double s = std::chrono::duration<double>(Termination::Clock::now() - t0).count();
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_GT(r.expansions, 0U);
  EXPECT_LT(s, 1.0);  // generous: 32 expansions of ~20 us past the deadline at most, plus scheduling noise
}

template <class MakePlanner>
void cancel_from_other_thread(MakePlanner make) {
  LatticeGraph g(2000, 2000);
  std::promise<void> reached;
  std::promise<void> cancelled;
  std::shared_future<void> cancelled_f = cancelled.get_future().share();
  std::uint64_t calls = 0;
  g.on_expand = [&](StateId) {
    if (++calls == 1000) {
      reached.set_value();
      cancelled_f.wait();
    }
  };
  StateGoal goal(g.at(1999, 1999), true);
  Termination term;
  std::thread canceller([&] {
    reached.get_future().wait();
    term.request_cancel();
    cancelled.set_value();
  });
  auto planner = make(g);
  const SearchResult r = planner->solve({g.at(0, 0), &goal}, term);
  canceller.join();
  EXPECT_EQ(r.status, SearchStatus::Cancelled);
  EXPECT_EQ(r.expansions, 1000U);
  EXPECT_EQ(r.message, "cancelled after 1000 expansions");
}

TEST(Termination, CancelFromAnotherThreadMidSearch) {
  ZeroHeuristic h;
  cancel_from_other_thread([&](const Graph& g) { return std::make_unique<WeightedAStar>(g, h); });
  TableHeuristic inad(std::vector<double>(2000 * 2000, 0.0), false, false);
  cancel_from_other_thread([&](const Graph& g) { return make_smha_star(g, h, {&inad}, 2.0, 2.0); });
  cancel_from_other_thread(
      [&](const Graph& g) { return std::make_unique<ImhaStar>(g, h, std::vector<const Heuristic*>{&inad}); });
}

TEST(MhaConfig, RejectsBadConfigurations) {
  Diamond g;
  ZeroHeuristic h0;
  TableHeuristic inconsistent({0, 0, 0, 0, 0}, false, false, "bad");
  EXPECT_EQ(what_of([&] { (void)make_smha_star(g, h0, {}, 2.0, 2.0); }),
            "MR-MHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  EXPECT_EQ(what_of([&] { (void)make_smha_star(g, h0, {&inconsistent}, 0.9, 2.0); }),
            "MR-MHA*: weight w1 must be a finite number >= 1, got 0.9");
  EXPECT_EQ(what_of([&] { (void)make_smha_star(g, h0, {&inconsistent}, 2.0, 0.5); }),
            "MR-MHA*: weight w2 must be a finite number >= 1, got 0.5");
  EXPECT_NE(what_of([&] { (void)make_smha_star(g, h0, {&inconsistent}, std::nan(""), 2.0); }).find("w1 must be"),
            std::string::npos);
  EXPECT_EQ(what_of([&] { (void)make_smha_star(g, inconsistent, {&h0}, 2.0, 2.0); }),
            "MR-MHA*: the anchor heuristic 'bad' is not consistent; the w1*w2 bound needs a consistent anchor");
  HeuristicLists two;
  two.anchor = &h0;
  two.inadmissible = {{&inconsistent}, {&inconsistent}};
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, two); }),
            "MR-MHA*: heuristic lists name 2 representations but the graph has 1");
  EXPECT_EQ(what_of([&] { ImhaStar p(g, h0, {}); }),
            "IMHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  EXPECT_EQ(what_of([&] {
              ImhaStar p(g, h0, {&inconsistent}, ImhaOptions{1.0, 0.0});
            }),
            "IMHA*: weight w2 must be a finite number >= 1, got 0");
  MrMhaOptions o;
  o.on_demand_threshold = 1.5;
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, HeuristicLists::single(h0, {&inconsistent}), o); }),
            "MR-MHA*: on_demand_threshold must lie in [0, 1], got 1.500000");
  MrMhaOptions o2;
  o2.dts.window = 0;
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, HeuristicLists::single(h0, {&inconsistent}), o2); }),
            "DTS: window C must be a finite number > 0, got 0.000000");
  EXPECT_EQ(what_of([] { (void)parse_sharing_mode("sometimes"); }),
            "unknown sharing mode 'sometimes' (expected always, never or on_demand)");
  EXPECT_EQ(what_of([] { (void)parse_queue_scheduler("fifo"); }),
            "unknown queue scheduler 'fifo' (expected round_robin or dts)");
}

TEST(DynamicThompson, UpdateMatchesHandComputedValues) {
  DtsBelief b(1.0, 1.0);
  const double C = 4.0;
  b.update(1.0, C);  // 1+1 < 4: add
  EXPECT_DOUBLE_EQ(b.alpha(), 2.0);
  EXPECT_DOUBLE_EQ(b.beta(), 1.0);
  b.update(0.0, C);  // 3 < 4: add
  EXPECT_DOUBLE_EQ(b.alpha(), 2.0);
  EXPECT_DOUBLE_EQ(b.beta(), 2.0);
  b.update(1.0, C);                        // 4 >= 4: scale by 4/5 after adding
  EXPECT_DOUBLE_EQ(b.alpha(), 3.0 * 0.8);  // 2.4
  EXPECT_DOUBLE_EQ(b.beta(), 2.0 * 0.8);   // 1.6
  b.update(0.0, C);                        // 4.0 >= 4: scale
  EXPECT_DOUBLE_EQ(b.alpha(), 2.4 * 0.8);  // 1.92
  EXPECT_DOUBLE_EQ(b.beta(), 2.6 * 0.8);   // 2.08
  EXPECT_NEAR(b.mean(), 1.92 / 4.0, 1e-15);
  // The window keeps alpha + beta at C from then on.
  for (int i = 0; i < 100; ++i) b.update(1.0, C);
  EXPECT_NEAR(b.alpha() + b.beta(), C, 1e-12);
  EXPECT_GT(b.mean(), 0.99);
}

TEST(DynamicThompson, SamplesAreInUnitIntervalAndTrackMean) {
  DtsBelief b(8.0, 2.0);
  std::mt19937_64 rng(3);
  double sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = b.sample(rng);
    ASSERT_GE(x, 0.0);
    ASSERT_LE(x, 1.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 20000, 0.8, 0.01);
}

TEST(SharingPolicy, AcceptanceRules) {
  std::vector<DtsBelief> beliefs{DtsBelief(1, 1), DtsBelief(9, 1), DtsBelief(1, 9)};
  AlwaysShare always;
  NeverShare never;
  ShareOnDemand sod(0.5);
  EXPECT_TRUE(always.accepts(1, 2, beliefs, false, false));
  EXPECT_FALSE(never.accepts(1, 2, beliefs, false, false));
  EXPECT_TRUE(never.accepts(1, 1, beliefs, false, false));
  EXPECT_FALSE(never.accepts(1, 0, beliefs, false, false));  // anchor expansions are "another queue" too
  EXPECT_TRUE(never.accepts(1, 2, beliefs, true, false));    // hand-offs between representations are not sharing
  EXPECT_FALSE(sod.accepts(1, 2, beliefs, false, false));    // queue 1 progresses (mean 0.9): refuses
  EXPECT_FALSE(sod.accepts(1, 2, beliefs, true, false));     // ... hand-offs too, as in Fig. 2.8
  EXPECT_TRUE(sod.accepts(2, 1, beliefs, false, false));     // queue 2 stalls (mean 0.1): accepts
  EXPECT_TRUE(sod.accepts(1, 1, beliefs, false, false));     // its own successors always
  EXPECT_TRUE(sod.accepts(1, 2, beliefs, false, true));      // an empty queue accepts: it cannot progress alone
  EXPECT_FALSE(never.accepts(1, 2, beliefs, false, true));   // never means never
}

}  // namespace
}  // namespace mrmha
