// The lock-aware parallel engine: bounds for every thread count, per-state
// expansion limits, real concurrency, cancel, exceptions, deadlines, stress.
// Labelled "threaded": CI also runs these under ThreadSanitizer.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>
#include <tbb/info.h>

#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"

#include "support/cpu_burning_graph.h"
#include "support/explicit_graph.h"
#include "support/path_check.h"

namespace mrmha {
namespace {

using test::CpuBurningGraph;
using test::LatticeGraph;
using test::ManhattanTo;
using test::RandomLattice;

PlannerConfig wa(double w, unsigned threads) {
  PlannerConfig o;
  o.kind = w == 1.0 ? PlannerKind::AStar : PlannerKind::WeightedAStar;
  o.w = w;
  o.parallel.threads = threads;
  o.parallel.mode = ParallelMode::Always;
  return o;
}

PlannerConfig mo(SharingMode sharing, QueueScheduler sched, unsigned threads, double w1 = 2.0, double w2 = 1.5) {
  PlannerConfig o;
  o.w1 = w1;
  o.w2 = w2;
  o.sharing = sharing;
  o.scheduler = sched;
  o.parallel.threads = threads;
  o.parallel.mode = ParallelMode::Always;
  return o;
}

/// A deliberately bad heuristic with depressions: Manhattan to the goal minus
/// deep wells around a few seeded cells.
class Wells final : public Heuristic {
 public:
  Wells(const RandomLattice& g, StateId goal, std::uint64_t seed) : g_(g), base_(g.width(), goal, 1.0) {
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 4; ++i) wells_.push_back(g.random_free(rng));
  }
  [[nodiscard]] double evaluate(StateId s) const override {
    double h = 2.0 * base_.evaluate(s);
    for (StateId w : wells_) {
      const double d = ManhattanTo(g_.width(), w).evaluate(s);
      if (d < 8) h -= 40.0 * (8 - d);
    }
    return std::max(0.0, h);
  }
  [[nodiscard]] bool admissible() const override { return false; }
  [[nodiscard]] bool consistent() const override { return false; }
  [[nodiscard]] std::string name() const override { return "wells"; }

 private:
  const RandomLattice& g_;
  ManhattanTo base_;
  std::vector<StateId> wells_;
};

/// The worker threads a search with `threads` really runs with: the arena's width.
unsigned arena_width(unsigned threads) {
  return std::min(threads, static_cast<unsigned>(tbb::info::default_concurrency()));
}

void expect_expansion_limits(const MrMhaStar& p, std::size_t capacity) {
  for (std::uint32_t i = 0; i < capacity; ++i) {
    ASSERT_LE(p.anchor_expansions_of(StateId{i}), 1U) << "state " << i;
    ASSERT_LE(p.inadmissible_expansions_of(StateId{i}), 1U) << "state " << i;
  }
}

TEST(Parallel, BoundsForEveryThreadCountOnRandomLattices) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RandomLattice g(48, 48, 0.25, seed);
    std::mt19937_64 rng(100 + seed);
    const char* stride_env = std::getenv("MRMHA_SCEN_STRIDE");
    const int stride = stride_env != nullptr ? std::max(1, std::atoi(stride_env)) : 1;
    for (int pair = 0; pair < std::max(2, 12 / stride); ++pair) {
      const StateId start = g.random_free(rng);
      const StateId goal_id = g.random_free(rng);
      StateGoal goal(goal_id, true);
      const Problem prob{start, &goal};
      ManhattanTo h(g.width(), goal_id);
      ManhattanTo h3(g.width(), goal_id, 3.0, "manhattan*3");
      Wells wells(g, goal_id, seed * 7 + static_cast<std::uint64_t>(pair));
      WeightedAStar serial(g, h);
      const SearchResult opt = serial.solve(prob);
      for (const unsigned t : {2U, 4U, 8U}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " pair " + std::to_string(pair) + " threads " +
                     std::to_string(t));
        WeightedAStar astar(g, h, wa(1.0, t));
        const SearchResult r1 = astar.solve(prob);
        ASSERT_EQ(r1.status, opt.status);
        if (!opt.solved()) continue;
        EXPECT_NEAR(r1.cost, opt.cost, 1e-9);
        EXPECT_EQ(r1.threads_used, arena_width(t));
        EXPECT_EQ(r1.thread_stats.size(), arena_width(t));
        EXPECT_EQ(test::check_path(g, prob, r1), std::nullopt);
        for (std::uint32_t i = 0; i < g.state_capacity(); ++i) ASSERT_LE(astar.expansions_of(StateId{i}), 1U);

        WeightedAStar wastar(g, h, wa(2.0, t));
        const SearchResult r2 = wastar.solve(prob);
        ASSERT_TRUE(r2.solved());
        EXPECT_LE(r2.cost, 2.0 * opt.cost + 1e-9);
        EXPECT_EQ(test::check_path(g, prob, r2), std::nullopt);

        for (const SharingMode sm : {SharingMode::Always, SharingMode::Never, SharingMode::OnDemand}) {
          for (const QueueScheduler sc : {QueueScheduler::RoundRobin, QueueScheduler::Thompson}) {
            MrMhaStar mha(g, HeuristicLists::single(h, {&h3, &wells}), mo(sm, sc, t));
            const SearchResult r = mha.solve(prob);
            ASSERT_TRUE(r.solved()) << r.message;
            EXPECT_LE(r.cost, 3.0 * opt.cost + 1e-9) << to_string(sm) << " " << to_string(sc);
            EXPECT_EQ(r.bound, 3.0);
            EXPECT_EQ(test::check_path(g, prob, r), std::nullopt);
            expect_expansion_limits(mha, g.state_capacity());
          }
        }
      }
    }
  }
}

TEST(Parallel, ThreadsOneIsTheSerialPlannerBitForBit) {
  RandomLattice g(64, 64, 0.3, 9);
  std::mt19937_64 rng(5);
  for (int pair = 0; pair < 10; ++pair) {
    const StateId start = g.random_free(rng);
    const StateId goal_id = g.random_free(rng);
    StateGoal goal(goal_id, true);
    ManhattanTo h(g.width(), goal_id);
    ManhattanTo h3(g.width(), goal_id, 3.0);
    PlannerConfig one = mo(SharingMode::OnDemand, QueueScheduler::Thompson, 1);
    PlannerConfig plain = one;
    plain.parallel = ParallelOptions{};
    MrMhaStar a(g, HeuristicLists::single(h, {&h3}), one);
    MrMhaStar b(g, HeuristicLists::single(h, {&h3}), plain);
    const SearchResult ra = a.solve({start, &goal});
    const SearchResult rb = b.solve({start, &goal});
    EXPECT_EQ(ra.expansions, rb.expansions);
    EXPECT_EQ(ra.path, rb.path);
  }
}

TEST(Parallel, TwoWorkersReallyExpandAtOnce) {
  RandomLattice base(60, 60, 0.2, 3);
  CpuBurningGraph g(base, 50.0);
  std::mt19937_64 rng(11);
  const StateId start = base.random_free(rng);
  StateId goal_id = base.random_free(rng);
  StateGoal goal(goal_id, true);
  ManhattanTo h(base.width(), goal_id);
  ManhattanTo h2(base.width(), goal_id, 2.0, "m2");
  ManhattanTo h4(base.width(), goal_id, 4.0, "m4");
  MrMhaStar mha(g, HeuristicLists::single(h, {&h2, &h4}),
                mo(SharingMode::Always, QueueScheduler::RoundRobin, 2, 1.0, 10.0));
  unsigned peak = 0;
  for (int i = 0; i < 10 && peak < 2; ++i) peak = std::max(peak, mha.solve({start, &goal}).peak_concurrency);
  EXPECT_GE(peak, 2U);
}

// expansions_in_flight = 1: one expansion at a time on two workers (its candidates on both), the serial
// search's cost; with the same problem and 2 in flight, TwoWorkersReallyExpandAtOnce sees 2 at once.
TEST(Parallel, OneExpansionInFlightNeverOverlaps) {
  RandomLattice base(60, 60, 0.2, 3);
  CpuBurningGraph g(base, 50.0);
  std::mt19937_64 rng(11);
  const StateId start = base.random_free(rng);
  StateId goal_id = base.random_free(rng);
  StateGoal goal(goal_id, true);
  ManhattanTo h(base.width(), goal_id);
  ManhattanTo h2(base.width(), goal_id, 2.0, "m2");
  ManhattanTo h4(base.width(), goal_id, 4.0, "m4");
  PlannerConfig one = mo(SharingMode::Always, QueueScheduler::RoundRobin, 2, 1.0, 10.0);
  one.parallel.expansions_in_flight = 1;
  MrMhaStar mha(g, HeuristicLists::single(h, {&h2, &h4}), one);
  PlannerConfig serial = one;
  serial.parallel.threads = 1;
  serial.parallel.expansions_in_flight = 0;
  MrMhaStar ref(g, HeuristicLists::single(h, {&h2, &h4}), serial);
  const SearchResult rs = ref.solve({start, &goal});
  for (int i = 0; i < 5; ++i) {
    const SearchResult r = mha.solve({start, &goal});
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(r.peak_concurrency, 1U);
    EXPECT_EQ(r.cost, rs.cost);
  }
}

TEST(Parallel, EdgeLevelParallelismUsedForCostlyEdges) {
  RandomLattice base(30, 30, 0.1, 4);
  CpuBurningGraph g(base, 10.0);
  std::mt19937_64 rng(12);
  const StateId start = base.random_free(rng);
  const StateId goal_id = base.random_free(rng);
  StateGoal goal(goal_id, true);
  ManhattanTo h(base.width(), goal_id);
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::AStar);
  o.parallel.threads = 2;  // Auto mode: costly edges select the parallel engine
  WeightedAStar astar(g, h, o);
  const SearchResult r = astar.solve({start, &goal});
  WeightedAStar serial(base, h);
  const SearchResult opt = serial.solve({start, &goal});
  ASSERT_EQ(r.status, opt.status);
  EXPECT_TRUE(r.edge_parallel);
  EXPECT_EQ(r.threads_used, arena_width(2));
  if (opt.solved()) {
    EXPECT_NEAR(r.cost, opt.cost, 1e-9);
  }
}

TEST(Parallel, AutoModeKeepsCheapGraphsSerial) {
  RandomLattice g(30, 30, 0.1, 4);
  StateGoal goal(StateId{899}, true);
  ManhattanTo h(30, StateId{899});
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::AStar);
  o.parallel.threads = 2;
  WeightedAStar astar(g, h, o);
  EXPECT_EQ(astar.solve({StateId{0}, &goal}).threads_used, 1U);  // cheap edges: the serial engine ran
}

TEST(Parallel, CancelFromAnotherThreadWhileTwoWorkersRun) {
  LatticeGraph base(1500, 1500);
  CpuBurningGraph g(base, 5.0);
  ZeroHeuristic h0;
  test::TableHeuristic bad(std::vector<double>(1500 * 1500, 0.0), false, false);
  StateGoal goal(base.at(1499, 1499), true);
  MrMhaStar mha(g, HeuristicLists::single(h0, {&bad}), mo(SharingMode::Always, QueueScheduler::RoundRobin, 2));
  Termination term;
  std::thread canceller([&] {
    while (g.checks() < 4000) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    term.request_cancel();
  });
  const auto t0 = std::chrono::steady_clock::now();
  const SearchResult r = mha.solve({base.at(0, 0), &goal}, term);
  canceller.join();
  EXPECT_EQ(r.status, SearchStatus::Cancelled);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
  EXPECT_NE(r.message.find("cancelled after"), std::string::npos);
}

TEST(Parallel, ExceptionFromSuccessorReachesTheCaller) {
  RandomLattice g(40, 40, 0.0, 1);
  g.throw_at = StateId{41};  // (1, 1): reached early from (0, 0)
  StateGoal goal(StateId{1599}, true);
  ManhattanTo h(40, StateId{1599});
  ManhattanTo h3(40, StateId{1599}, 3.0);
  for (const unsigned t : {2U, 4U}) {
    MrMhaStar mha(g, HeuristicLists::single(h, {&h3}), mo(SharingMode::Always, QueueScheduler::RoundRobin, t));
    try {
      (void)mha.solve({StateId{0}, &goal});
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "successor generator failed at (1, 1)");
    }
    // The planner is usable again afterwards.
    g.throw_at = StateId::invalid();
    const SearchResult r = mha.solve({StateId{0}, &goal});
    EXPECT_TRUE(r.solved());
    g.throw_at = StateId{41};
  }
}

TEST(Parallel, DeadlineHonouredWithTwoWorkers) {
  LatticeGraph base(1500, 1500);
  CpuBurningGraph g(base, 20.0);
  ZeroHeuristic h0;
  test::TableHeuristic bad(std::vector<double>(1500 * 1500, 0.0), false, false);
  StateGoal goal(base.at(1499, 1499), true);
  MrMhaStar mha(g, HeuristicLists::single(h0, {&bad}), mo(SharingMode::Always, QueueScheduler::RoundRobin, 2));
  const auto t0 = std::chrono::steady_clock::now();
  const SearchResult r = mha.solve({base.at(0, 0), &goal}, Termination().with_timeout(std::chrono::milliseconds(200)));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_GT(r.expansions, 0U);
  // Costly edges: the clock is read before every expansion, so the overshoot is
  // one expansion per worker (~4 edges x 20 us) plus scheduling noise.
  EXPECT_LT(s, 0.2 + 0.8);
}

TEST(Parallel, ExpansionBudgetIsExact) {
  LatticeGraph g(300, 300);
  ZeroHeuristic h0;
  test::TableHeuristic bad(std::vector<double>(300 * 300, 0.0), false, false);
  StateGoal goal(g.at(299, 299), true);
  MrMhaStar mha(g, HeuristicLists::single(h0, {&bad}), mo(SharingMode::Always, QueueScheduler::RoundRobin, 2));
  const SearchResult r = mha.solve({g.at(0, 0), &goal}, Termination().with_expansion_budget(500));
  EXPECT_EQ(r.status, SearchStatus::ExpansionLimit);
  EXPECT_EQ(r.expansions, 500U);
}

TEST(Parallel, NoSolutionWhenExhausted) {
  RandomLattice g(20, 20, 0.0, 1);
  // Goal outside the reachable set: a goal predicate nobody satisfies.
  PredicateGoal none([](StateId) { return false; }, "nowhere");
  ManhattanTo h(20, StateId{399});
  ManhattanTo h3(20, StateId{399}, 3.0);
  MrMhaStar mha(g, HeuristicLists::single(h, {&h3}), mo(SharingMode::OnDemand, QueueScheduler::RoundRobin, 2));
  const SearchResult r = mha.solve({StateId{0}, &none});
  EXPECT_EQ(r.status, SearchStatus::NoSolution);
  // Exhaustive: the anchor expands every state exactly once; the inadmissible
  // queue at most once each.
  for (std::uint32_t i = 0; i < 400; ++i) {
    ASSERT_EQ(mha.anchor_expansions_of(StateId{i}) + mha.inadmissible_expansions_of(StateId{i}) >= 1, true) << i;
  }
  EXPECT_GE(r.expansions, 400U);
  EXPECT_LE(r.expansions, 800U);
}

/// Records what the parallel engine reports. No lock: the engine promises
/// that observer calls never overlap (they run under its search lock), and
/// ThreadSanitizer would report these vectors if they did.
struct Recorder final : SearchObserver {
  std::vector<std::pair<StateId, std::size_t>> expanded;
  std::vector<QueueInsertEvent> inserted;
  void on_expand(StateId s, std::size_t q) override { expanded.emplace_back(s, q); }
  void on_insert(const QueueInsertEvent& e) override { inserted.push_back(e); }
};

TEST(Parallel, ObserverSeesEveryExpansionAndInsertionOfBothEngines) {
  RandomLattice base(40, 40, 0.2, 6);
  CpuBurningGraph g(base, 2.0);
  std::mt19937_64 rng(31);
  const StateId start = base.random_free(rng);
  const StateId goal_id = base.random_free(rng);
  StateGoal goal(goal_id, true);
  ManhattanTo h(base.width(), goal_id);
  ManhattanTo h2(base.width(), goal_id, 2.0, "m2");
  ManhattanTo h4(base.width(), goal_id, 4.0, "m4");
  for (const bool mha : {false, true}) {
    SCOPED_TRACE(mha ? "MR-MHA*" : "A*");
    std::unique_ptr<Planner> p;
    if (mha) {
      p = std::make_unique<MrMhaStar>(g, HeuristicLists::single(h, {&h2, &h4}),
                                      mo(SharingMode::OnDemand, QueueScheduler::Thompson, 2, 1.5, 4.0));
    } else {
      p = std::make_unique<WeightedAStar>(g, h, wa(1.0, 2));
    }
    Recorder rec;
    p->set_observer(&rec);
    const SearchResult r = p->solve({start, &goal});
    ASSERT_EQ(r.threads_used, arena_width(2));  // the parallel engine ran
    ASSERT_TRUE(r.solved()) << r.message;
    // A search of some length; the parallel engines' count depends on the threads' timing (48 was
    // seen under ThreadSanitizer, so the bar is well below it).
    EXPECT_GT(r.expansions, 20U);
    EXPECT_EQ(rec.expanded.size(), r.expansions);
    std::vector<std::uint64_t> per_queue(r.queues.size(), 0);
    for (const auto& [s, q] : rec.expanded) {
      ASSERT_LT(q, r.queues.size());
      ++per_queue[q];
    }
    for (std::size_t q = 0; q < r.queues.size(); ++q) EXPECT_EQ(per_queue[q], r.queues[q].expansions) << q;
    std::uint64_t counted = 0;
    for (const QueueStats& qs : r.queues) counted += qs.insertions;
    std::size_t start_events = 0;
    for (const QueueInsertEvent& e : rec.inserted) {
      if (e.state == start) ++start_events;
    }
    EXPECT_GE(start_events, 1U);
    EXPECT_EQ(rec.inserted.size(), counted + start_events);  // the parallel engine does not count the start's
  }
}

TEST(Parallel, StressThousandsOfShortPlans) {
  // 2000 plans back to back with threads = 2: one planner reused (its
  // heuristics swapped per goal) and a fresh planner every 50th plan.
  RandomLattice g(16, 16, 0.2, 21);
  std::mt19937_64 rng(77);
  ManhattanTo h_init(16, StateId{0});
  ManhattanTo h3_init(16, StateId{0}, 3.0);
  HeuristicSlot h(h_init);
  HeuristicSlot h3(h3_init);
  auto make = [&](int i) {
    return std::make_unique<MrMhaStar>(
        g, HeuristicLists::single(h, {&h3}),
        mo(i % 2 == 0 ? SharingMode::Always : SharingMode::OnDemand, QueueScheduler::RoundRobin, 2));
  };
  auto mha = make(0);
  int solved = 0;
  for (int i = 0; i < 2000; ++i) {
    const StateId start = g.random_free(rng);
    const StateId goal_id = g.random_free(rng);
    StateGoal goal(goal_id, true);
    ManhattanTo hg(16, goal_id);
    ManhattanTo hg3(16, goal_id, 3.0);
    h.set(hg);
    h3.set(hg3);
    if (i % 50 == 49) mha = make(i);
    const SearchResult r = mha->solve({start, &goal});
    ASSERT_TRUE(r.status == SearchStatus::Solved || r.status == SearchStatus::NoSolution);
    if (r.solved()) {
      ++solved;
      ASSERT_EQ(test::check_path(g, {start, &goal}, r), std::nullopt);
    }
  }
  EXPECT_GT(solved, 1000);
}

}  // namespace
}  // namespace mrmha
