// Planner behaviour on small explicit graphs: configuration errors, statuses,
// optimality on hand-made graphs, the sharing and DTS components.
#include <chrono>
#include <future>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "mrmha/engine/planner_config.h"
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

PlannerConfig wopt(double w, unsigned threads = 1) {
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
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

// Request fields give the time limit as a double: +infinity (and anything past a year) means no
// deadline; NaN, zero and negative values are refused by name (never a cast of NaN to the clock).
TEST(Termination, TimeLimitInSeconds) {
  EXPECT_FALSE(Termination().with_time_limit(std::numeric_limits<double>::infinity()).has_deadline());
  EXPECT_FALSE(Termination().with_time_limit(1e300).has_deadline());
  const Termination t = Termination().with_time_limit(30.0);
  ASSERT_TRUE(t.has_deadline());
  EXPECT_GT(t.deadline(), Termination::Clock::now() + std::chrono::seconds(29));
  EXPECT_LE(t.deadline(), Termination::Clock::now() + std::chrono::seconds(30));
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      (void)Termination().with_time_limit(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("time limit must be a positive number of seconds"), std::string::npos);
    }
  }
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
  cancel_from_other_thread([&](const Graph& g) {
    return make_planner(g, HeuristicLists::single(h, {&inad}), PlannerConfig::defaults(PlannerKind::Smha));
  });
  cancel_from_other_thread(
      [&](const Graph& g) { return std::make_unique<ImhaStar>(g, h, std::vector<const Heuristic*>{&inad}); });
}

PlannerConfig smha(double w1, double w2) {
  PlannerConfig c = PlannerConfig::defaults(PlannerKind::Smha);
  c.w1 = w1;
  c.w2 = w2;
  return c;
}

TEST(MhaConfig, RejectsBadConfigurations) {
  Diamond g;
  ZeroHeuristic h0;
  TableHeuristic inconsistent({0, 0, 0, 0, 0}, false, false, "bad");
  auto make = [&](const Heuristic& anchor, std::vector<const Heuristic*> inad, const PlannerConfig& c) {
    (void)make_planner(g, HeuristicLists::single(anchor, std::move(inad)), c);
  };
  EXPECT_EQ(what_of([&] { make(h0, {}, smha(2.0, 2.0)); }),
            "MR-MHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  EXPECT_EQ(what_of([&] { make(h0, {&inconsistent}, smha(0.9, 2.0)); }),
            "SMHA*: weight w1 must be a finite number >= 1, got 0.9");
  EXPECT_EQ(what_of([&] { make(h0, {&inconsistent}, smha(2.0, 0.5)); }),
            "SMHA*: weight w2 must be a finite number >= 1, got 0.5");
  EXPECT_EQ(what_of([&] { make(h0, {&inconsistent}, smha(std::nan(""), 2.0)); }),
            "SMHA*: weight w1 must be a finite number >= 1, got nan");
  EXPECT_EQ(what_of([&] { make(inconsistent, {&h0}, smha(2.0, 2.0)); }),
            "MR-MHA*: the anchor heuristic 'bad' is not consistent; the w1*w2 bound needs a consistent anchor");
  HeuristicLists two;
  two.anchor = &h0;
  two.inadmissible = {{&inconsistent}, {&inconsistent}};
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, two); }),
            "MR-MHA*: heuristic lists name 2 representations but the graph has 1");
  EXPECT_EQ(what_of([&] { (void)make_planner(g, two, smha(2.0, 2.0)); }),
            "SMHA*: heuristic lists name 2 representations but the graph has 1");
  EXPECT_EQ(what_of([&] { ImhaStar p(g, h0, {}); }),
            "IMHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  PlannerConfig imha = PlannerConfig::defaults(PlannerKind::Imha);
  imha.w1 = 1.0;
  imha.w2 = 0.0;
  EXPECT_EQ(what_of([&] { ImhaStar p(g, h0, {&inconsistent}, imha); }),
            "IMHA*: weight w2 must be a finite number >= 1, got 0");
  imha.w2 = 1.0;
  imha.parallel.threads = 2;
  EXPECT_EQ(what_of([&] { ImhaStar p(g, h0, {&inconsistent}, imha); }),
            "IMHA*: threads must be 1 (IMHA* runs serially), got 2");
  PlannerConfig o;
  o.on_demand_threshold = 1.5;
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, HeuristicLists::single(h0, {&inconsistent}), o); }),
            "MR-MHA*: on_demand_threshold must lie in [0, 1], got 1.5");
  PlannerConfig o2;
  o2.dts.window = 0;
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, HeuristicLists::single(h0, {&inconsistent}), o2); }),
            "MR-MHA*: dts.window must be a finite number > 0, got 0");
  o2 = PlannerConfig{};
  o2.dts.beta0 = -1;
  EXPECT_EQ(what_of([&] { o2.validate(); }), "MR-MHA*: dts.beta0 must be a finite number > 0, got -1");
  o2 = PlannerConfig{};
  o2.belief_trace_stride = 0;
  EXPECT_EQ(what_of([&] { o2.validate(); }), "MR-MHA*: belief_trace_stride must be >= 1, got 0");
  o2 = PlannerConfig{};
  o2.parallel.threads = 0;
  EXPECT_EQ(what_of([&] { o2.validate(); }), "MR-MHA*: threads must lie in [1, 256], got 0");
  o2.parallel.threads = 257;
  EXPECT_EQ(what_of([&] { WeightedAStar p(g, h0, o2); }), "MR-MHA*: threads must lie in [1, 256], got 257");
  o2.parallel.threads = 2;
  o2.parallel.expansions_in_flight = 3;
  EXPECT_EQ(what_of([&] { o2.validate(); }), "MR-MHA*: expansions_in_flight must lie in [0, threads 2], got 3");
  o2.parallel.expansions_in_flight = 0;
  EXPECT_EQ(what_of([&] { WeightedAStar p(g, h0, PlannerConfig{}); }),
            "weighted A*: planner kind 'mrmha' is not astar or wastar (make_planner builds every kind)");
  EXPECT_EQ(what_of([&] { MrMhaStar p(g, HeuristicLists::single(h0, {&inconsistent}), wopt(2.0)); }),
            "MR-MHA*: planner kind 'wastar' is not smha or mrmha (make_planner builds every kind)");
  EXPECT_EQ(what_of([&] { ImhaStar p(g, h0, {&inconsistent}, PlannerConfig{}); }),
            "IMHA*: planner kind 'mrmha' is not imha (make_planner builds every kind)");
  EXPECT_EQ(what_of([&] { (void)make_planner(g, HeuristicLists{}, PlannerConfig{}); }), "MR-MHA*: no anchor heuristic");
  // astar ignores w; wastar ignores the MHA* fields.
  PlannerConfig astar = PlannerConfig::defaults(PlannerKind::AStar);
  astar.w = -3.0;
  astar.w1 = 0.0;
  EXPECT_EQ(what_of([&] { astar.validate(); }), "<no exception>");
  PlannerConfig wastar = wopt(1.5);
  wastar.dts.window = 0.0;
  EXPECT_EQ(what_of([&] { wastar.validate(); }), "<no exception>");
}

TEST(Vocabulary, OneSpellingPerWordAndExactErrors) {
  for (const PlannerKind k :
       {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha, PlannerKind::MrMha}) {
    EXPECT_EQ(parse_planner_kind(to_string(k)), k);
  }
  EXPECT_EQ(to_string(PlannerKind::WeightedAStar), "wastar");
  EXPECT_EQ(parse_queue_scheduler("round_robin"), QueueScheduler::RoundRobin);
  EXPECT_EQ(parse_queue_scheduler("rr"), QueueScheduler::RoundRobin);  // the documented alias
  EXPECT_EQ(parse_queue_scheduler("dts"), QueueScheduler::Thompson);
  EXPECT_EQ(to_string(QueueScheduler::Thompson), "dts");
  for (const SharingMode m : {SharingMode::Always, SharingMode::Never, SharingMode::OnDemand}) {
    EXPECT_EQ(parse_sharing_mode(to_string(m)), m);
  }
  EXPECT_EQ(parse_parallel_mode("always"), ParallelMode::Always);
  EXPECT_EQ(what_of([] { (void)parse_planner_kind("dijkstra"); }),
            "unknown planner 'dijkstra' (expected astar, wastar, imha, smha or mrmha)");
  EXPECT_EQ(what_of([] { (void)parse_sharing_mode("sometimes"); }),
            "unknown sharing mode 'sometimes' (expected always, never or on_demand)");
  EXPECT_EQ(what_of([] { (void)parse_queue_scheduler("fifo"); }),
            "unknown queue scheduler 'fifo' (expected round_robin or dts)");
  EXPECT_EQ(what_of([] { (void)parse_parallel_mode("never"); }),
            "unknown parallel mode 'never' (expected auto or always)");
}

TEST(PlannerConfig, DescribeNamesWhatTheKindUses) {
  PlannerConfig c;
  c.sharing = SharingMode::OnDemand;
  c.w1 = 10;
  c.w2 = 100;
  c.parallel.threads = 2;
  EXPECT_EQ(c.describe(), "mrmha, sharing on_demand, scheduler round_robin, w1 10, w2 100 (bound 1000), threads 2");
  PlannerConfig d = c;
  d.on_demand_threshold = 0.25;
  d.scheduler = QueueScheduler::Thompson;
  d.seed = 7;
  EXPECT_EQ(d.describe(),
            "mrmha, sharing on_demand, scheduler dts, threshold 0.25, seed 7, w1 10, w2 100 (bound 1000), threads 2");
  c.kind = PlannerKind::WeightedAStar;
  c.w = 100;
  EXPECT_EQ(c.describe(), "wastar, w 100, threads 2");
  c.kind = PlannerKind::Smha;
  c.parallel.mode = ParallelMode::Always;
  EXPECT_EQ(c.describe(), "smha, w1 10, w2 100 (bound 1000), threads 2 (parallel always)");
  EXPECT_EQ(PlannerConfig::defaults(PlannerKind::AStar).describe(), "astar, threads 1");
}

TEST(MakePlanner, EveryKindBuildsItsPlanner) {
  Diamond g;
  ZeroHeuristic h0;
  TableHeuristic inad({1, 1, 1, 0, 9}, false, false, "inad");
  const HeuristicLists lists = HeuristicLists::single(h0, {&inad});
  StateGoal goal(StateId{3}, true);
  const char* names[] = {"A*(zero)", "wA*(w=1.5, zero)", "IMHA*(w1=2, w2=2)",
                         "SMHA*(w1=2, w2=2, sharing=always, scheduler=round_robin)",
                         "SMHA*(w1=2, w2=2, sharing=never, scheduler=dts)"};
  const double bounds[] = {1.0, 1.5, 4.0, 4.0, 4.0};
  int i = 0;
  for (const PlannerKind k :
       {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha, PlannerKind::MrMha}) {
    PlannerConfig c = PlannerConfig::defaults(k);
    c.w = 1.5;
    c.sharing = SharingMode::Never;  // smha forces always and round robin; mrmha keeps them
    c.scheduler = QueueScheduler::Thompson;
    const auto p = make_planner(g, lists, c);
    EXPECT_EQ(p->name(), names[i]);
    EXPECT_EQ(p->suboptimality_bound(), bounds[i]);
    const SearchResult r = p->solve({StateId{0}, &goal});
    ASSERT_TRUE(r.solved()) << names[i];
    EXPECT_LE(r.cost, bounds[i] * 2.0 + 1e-12);
    ++i;
  }
}

/// Records what a planner reports.
struct Recorder final : SearchObserver {
  std::vector<std::pair<StateId, std::size_t>> expanded;
  std::vector<QueueInsertEvent> inserted;
  void on_expand(StateId s, std::size_t q) override { expanded.emplace_back(s, q); }
  void on_insert(const QueueInsertEvent& e) override { inserted.push_back(e); }
};

TEST(SearchObserver, EverySerialPlannerReportsEachExpansionAndInsertion) {
  LatticeGraph g(12, 12);
  StateGoal goal(g.at(11, 11), true);
  ZeroHeuristic h0;
  TableHeuristic inad(std::vector<double>(144, 0.0), false, false, "zero2");
  const HeuristicLists lists = HeuristicLists::single(h0, {&inad, &inad});
  for (const PlannerKind k :
       {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha, PlannerKind::MrMha}) {
    SCOPED_TRACE(std::string(to_string(k)));
    const auto p = make_planner(g, lists, PlannerConfig::defaults(k));
    Recorder rec;
    p->set_observer(&rec);
    const SearchResult r = p->solve({g.at(0, 0), &goal});
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(rec.expanded.size(), r.expansions);
    std::vector<std::uint64_t> per_queue(r.queues.size(), 0);
    for (const auto& [s, q] : rec.expanded) {
      ASSERT_LT(q, r.queues.size());
      ++per_queue[q];
    }
    for (std::size_t q = 0; q < r.queues.size(); ++q) EXPECT_EQ(per_queue[q], r.queues[q].expansions) << q;
    // Every counted insertion is reported, and so is the start's (once per queue it entered).
    std::uint64_t counted = 0;
    for (const QueueStats& qs : r.queues) counted += qs.insertions;
    std::size_t start_events = 0;
    for (const QueueInsertEvent& e : rec.inserted)
      if (e.state == g.at(0, 0)) ++start_events;
    EXPECT_GE(start_events, 1U);
    const bool single_queue = k == PlannerKind::AStar || k == PlannerKind::WeightedAStar;
    EXPECT_EQ(rec.inserted.size(), single_queue ? counted : counted + start_events);
    // An observer changes nothing.
    p->set_observer(nullptr);
    const SearchResult again = p->solve({g.at(0, 0), &goal});
    EXPECT_EQ(again.expansions, r.expansions);
    EXPECT_EQ(again.path, r.path);
  }
}

struct OtherContext final : GraphContext {};
struct MyContext final : GraphContext {
  int scratch = 7;
};

TEST(ContextCast, ChecksTheDynamicTypeAndReturnsTheSameObject) {
  MyContext mine;
  OtherContext other;
  GraphContext& a = mine;
  GraphContext& b = other;
  EXPECT_EQ(&context_cast<MyContext>(a), &mine);
  EXPECT_EQ(checked_context_cast<MyContext>(a).scratch, 7);
  const GraphContext& ca = mine;
  EXPECT_EQ(&context_cast<MyContext>(ca), &mine);
  try {
    (void)checked_context_cast<MyContext>(b);
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("context_cast: the GraphContext is a "), std::string::npos) << what;
    EXPECT_NE(what.find(typeid(OtherContext).name()), std::string::npos) << what;
    EXPECT_NE(what.find(typeid(MyContext).name()), std::string::npos) << what;
  }
#ifndef NDEBUG
  EXPECT_THROW((void)context_cast<MyContext>(b), std::logic_error);  // debug builds check context_cast too
#endif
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
