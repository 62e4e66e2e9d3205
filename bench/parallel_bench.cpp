// bench_parallel: what a second thread buys the planners (and what it costs).
//
// Slow edges (BM_SlowEdge_*): mrmha::test::CpuBurningGraph (tests/support/) over a Moving AI
// GridGraph; every edge check burns edge_us microseconds of real CPU work,
// the stand-in for a collision check. Planners:
//   WAStar  weighted A*, w = 2, octile;
//   MrMha   MR-MHA* with one representation (HeuristicLists::single): octile
//           anchor, manhattan and misleading inadmissible, w1 = 2, w2 = 1.5,
//           sharing always (round robin): SMHA*.
// Problems (fixed; 8-connected Moving AI rules):
//   edge_us:50    brc202d.map.scen problems 263 and 321 (0-based, file order;
//                 ~1.6k-2.2k expansions and ~12k-16k edge checks each:
//                 about 0.6-0.8 s per search on one core);
//   edge_us:1000  arena.map.scen problems 112 and 151 (50-114 expansions,
//                 ~370-860 edge checks: 0.4-0.9 s per search on one core).
// One iteration solves the case's problems with one planner object (heuristics
// swapped through HeuristicSlots); 3 iterations, wall-clock time.
//
// Cheap edges (BM_CheapEdge_*): the plain GridGraph of brc202d, the 50 longest
// problems, the same two planners, planner_threads 1 vs 2 with
// ParallelMode::Auto (the engine keeps cheap-edge graphs serial: threads_used
// says which engine ran).
//
// planner_threads is ParallelOptions::threads of the planner (Google
// Benchmark's own ->Threads() is not used: one benchmark thread drives it).
// Counters, per iteration unless a rate:
//   expansions    states expanded (all threads)
//   exp/s         expansions per wall-clock second (kIsRate)
//   exp_t0/exp_t1 expansions done by arena slot 0 / 1 (SearchResult::thread_stats)
//   cost          sum of the solution costs of the case's problems
//   peak_conc     most expansions in progress at once (largest over the problems)
//   checks/s      edge checks per wall-clock second (CpuBurningGraph::checks(), kIsRate;
//                 includes the checks the planners' path reconstruction repeats)
//   burn_util     checks * edge_us / (planner_threads * wall time): the share of
//                 the cores' time spent inside edge checks (1 = perfect)
//   threads_used  worker threads the search ran with (largest over the problems)
//   speedup       wall time per iteration of the planner_threads:1 case of the
//                 same configuration / this case's (planner_threads:2 only; 0
//                 when the :1 case did not run in this process)
//   others_cores  cores kept busy by other processes meanwhile (Linux: /proc/stat
//                 minus this process's CPU time); a speedup is only meaningful
//                 when this is near 0 for both cases (2-core machines!)
// The CPU column is the whole process's CPU time (MeasureProcessCPUTime).
// The whole program runs in about a minute on 2 cores.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <unistd.h>
#endif

#include <benchmark/benchmark.h>

#include "mrmha/cli/data_files.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/heuristic_lists.h"
#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/termination.h"
#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"

#include "support/cpu_burning_graph.h"

namespace {

namespace grid = mrmha::grid;

/// CPU seconds the whole machine has spent busy (user, nice, system, irq,
/// softirq, steal of /proc/stat's "cpu" line); 0 where there is no /proc/stat.
double machine_busy_seconds() {
#if defined(__linux__)
  std::ifstream f("/proc/stat");
  std::string label;
  unsigned long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  if (f >> label >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal && label == "cpu") {
    const long hz = sysconf(_SC_CLK_TCK);
    return static_cast<double>(user + nice + system + irq + softirq + steal) / static_cast<double>(hz > 0 ? hz : 100);
  }
#endif
  return 0.0;
}

/// CPU seconds of this process, all threads.
double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Measures how many cores other processes kept busy while a benchmark ran,
/// so a speedup measured on a loaded machine can be judged.
class OthersMeter {
 public:
  OthersMeter() : machine0_(machine_busy_seconds()), process0_(process_cpu_seconds()) {}
  /// Average number of cores used by everything but this process over `wall` seconds.
  [[nodiscard]] double cores(double wall) const {
    const double others = (machine_busy_seconds() - machine0_) - (process_cpu_seconds() - process0_);
    return wall > 0.0 ? std::max(0.0, others / wall) : 0.0;
  }

 private:
  double machine0_;
  double process0_;
};
namespace heur = mrmha::heuristics;

/// The heuristics of one problem (they depend on its goal).
struct ProblemHeuristics {
  ProblemHeuristics(const grid::GridGraph& g, heur::Cell2 goal)
      : octile(g, goal), manhattan(g, goal, g.connectivity()), misleading(g, g.grid(), goal) {}
  heur::OctileDistance octile;
  heur::ManhattanDistance manhattan;
  heur::MisleadingHeuristic misleading;
};

/// A map, its grid graph, a set of its scenario problems and their heuristics.
struct ProblemSet {
  grid::MovingAiMap map;
  std::unique_ptr<grid::GridGraph> graph;
  std::vector<grid::ScenarioProblem> problems;
  std::vector<std::unique_ptr<ProblemHeuristics>> heuristics;  // per problem
};

std::vector<grid::ScenarioProblem> load_scenario(const grid::MovingAiMap& map, const std::string& scen) {
  std::vector<grid::ScenarioProblem> all = grid::parse_scenario(scen);
  grid::validate_scenario_against_map(all, map, scen);
  return all;
}

/// A Moving AI file of data/movingai/ (mrmha/cli/data_files.h: the working directory, $MRMHA_DATA_DIR, share/mrmha).
std::string movingai_file(const std::string& name) { return mrmha::cli::find_data_file("data/movingai/" + name); }

void finish_set(ProblemSet& s) {
  s.graph = std::make_unique<grid::GridGraph>(s.map.grid);
  for (const auto& p : s.problems) s.heuristics.push_back(std::make_unique<ProblemHeuristics>(*s.graph, p.goal));
}

/// Problems `indices` (0-based, file order) of a scenario.
std::unique_ptr<ProblemSet> pick(const std::string& map_file, const std::string& scen_file,
                                 const std::vector<std::size_t>& indices) {
  auto s = std::make_unique<ProblemSet>();
  s->map = grid::parse_map(movingai_file(map_file));
  const std::vector<grid::ScenarioProblem> all = load_scenario(s->map, movingai_file(scen_file));
  for (const std::size_t i : indices) s->problems.push_back(all.at(i));
  finish_set(*s);
  return s;
}

/// The `count` longest problems (by optimal length; ties keep file order).
std::unique_ptr<ProblemSet> longest(const std::string& map_file, const std::string& scen_file, std::size_t count) {
  auto s = std::make_unique<ProblemSet>();
  s->map = grid::parse_map(movingai_file(map_file));
  std::vector<grid::ScenarioProblem> all = load_scenario(s->map, movingai_file(scen_file));
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.optimal_length > b.optimal_length; });
  if (all.size() > count) all.resize(count);
  s->problems = std::move(all);
  finish_set(*s);
  return s;
}

const ProblemSet& slow_set(int edge_us) {
  static const std::unique_ptr<ProblemSet> kBrc202d = pick("brc202d.map", "brc202d.map.scen", {263, 321});
  static const std::unique_ptr<ProblemSet> kArena = pick("arena.map", "arena.map.scen", {112, 151});
  if (edge_us == 50) return *kBrc202d;
  if (edge_us == 1000) return *kArena;
  throw std::invalid_argument("bench_parallel: no problem set for edge_us " + std::to_string(edge_us));
}

const ProblemSet& cheap_set() {
  static const std::unique_ptr<ProblemSet> kSet = longest("brc202d.map", "brc202d.map.scen", 50);
  return *kSet;
}

/// One CpuBurningGraph per edge cost, shared by all cases (calibrated once, so
/// the threads 1 and 2 cases burn exactly the same work per edge).
const mrmha::test::CpuBurningGraph& burning_graph(int edge_us) {
  static std::map<int, std::unique_ptr<mrmha::test::CpuBurningGraph>> graphs;
  auto& g = graphs[edge_us];
  if (!g) g = std::make_unique<mrmha::test::CpuBurningGraph>(*slow_set(edge_us).graph, static_cast<double>(edge_us));
  return *g;
}

/// The planner of `kind` over `graph` with the weights of `mrmha grid` (its preset: w 2, w1 2, w2 1.5, sharing
/// always, round robin), reading its heuristics from the slots.
struct PlannerSetup {
  mrmha::HeuristicSlot anchor;
  mrmha::HeuristicSlot manhattan;
  mrmha::HeuristicSlot misleading;
  std::unique_ptr<mrmha::Planner> planner;

  PlannerSetup(mrmha::PlannerKind kind, const mrmha::Graph& graph, const ProblemHeuristics& h0, unsigned threads)
      : anchor(h0.octile), manhattan(h0.manhattan), misleading(h0.misleading) {
    mrmha::PlannerConfig o = mrmha::cli::preset("grid").config;
    o.kind = kind;
    o.parallel.threads = threads;
    planner = mrmha::make_planner(graph, mrmha::HeuristicLists::single(anchor, {&manhattan, &misleading}), o);
  }
  void set(const ProblemHeuristics& h) {
    anchor.set(h.octile);
    manhattan.set(h.manhattan);
    misleading.set(h.misleading);
  }
};

/// Totals over the measured iterations.
struct Totals {
  std::uint64_t expansions = 0;
  std::uint64_t exp_t0 = 0;
  std::uint64_t exp_t1 = 0;
  double cost = 0.0;
  unsigned peak = 0;
  unsigned threads_used = 0;
};

/// Solves every problem of `set` once; false (after SkipWithError) when one is
/// not solved or its cost breaks the planner's bound.
bool solve_all(benchmark::State& state, const ProblemSet& set, const mrmha::Graph& graph, PlannerSetup& ps, Totals& t) {
  for (std::size_t i = 0; i < set.problems.size(); ++i) {
    const grid::ScenarioProblem& p = set.problems[i];
    ps.set(*set.heuristics[i]);
    const mrmha::StateId goal_id = set.graph->state_of(p.goal);
    const mrmha::StateGoal goal(goal_id, graph.is_valid_state(goal_id));
    const mrmha::SearchResult r = ps.planner->solve(mrmha::Problem{set.graph->state_of(p.start), &goal});
    benchmark::DoNotOptimize(r.cost);
    const double bound = ps.planner->suboptimality_bound();
    if (!r.solved() || r.cost > bound * p.optimal_length + bound * grid::optimal_tolerance(p.optimal_text)) {
      state.SkipWithError(("problem at scenario line " + std::to_string(p.line) + ": status " +
                           std::string(mrmha::to_string(r.status)) + ", cost " + std::to_string(r.cost) + ", optimal " +
                           p.optimal_text)
                              .c_str());
      return false;
    }
    t.expansions += r.expansions;
    if (!r.thread_stats.empty()) t.exp_t0 += r.thread_stats[0].expansions;
    if (r.thread_stats.size() > 1) t.exp_t1 += r.thread_stats[1].expansions;
    t.cost += r.cost;
    t.peak = std::max(t.peak, r.peak_concurrency);
    t.threads_used = std::max(t.threads_used, r.threads_used);
  }
  return true;
}

/// Wall seconds per iteration of the planner_threads:1 case of each configuration.
std::map<std::string, double>& serial_seconds() {
  static std::map<std::string, double> m;
  return m;
}

void report(benchmark::State& state, const Totals& t, double seconds, unsigned threads, const std::string& config) {
  const auto iters = static_cast<double>(state.iterations());
  state.counters["expansions"] = static_cast<double>(t.expansions) / iters;
  state.counters["exp/s"] = benchmark::Counter(static_cast<double>(t.expansions), benchmark::Counter::kIsRate);
  state.counters["exp_t0"] = static_cast<double>(t.exp_t0) / iters;
  state.counters["exp_t1"] = static_cast<double>(t.exp_t1) / iters;
  state.counters["cost"] = t.cost / iters;
  state.counters["peak_conc"] = t.peak;
  state.counters["threads_used"] = t.threads_used;
  const double per_iter = seconds / iters;
  if (threads == 1) {
    serial_seconds()[config] = per_iter;
  } else {
    const auto it = serial_seconds().find(config);
    state.counters["speedup"] = it == serial_seconds().end() ? 0.0 : it->second / per_iter;
  }
}

void slow_edge(benchmark::State& state, mrmha::PlannerKind kind) {
  const int edge_us = static_cast<int>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  const ProblemSet& set = slow_set(edge_us);
  const mrmha::test::CpuBurningGraph& graph = burning_graph(edge_us);
  PlannerSetup ps(kind, graph, *set.heuristics.front(), threads);

  // Warm-up, untimed: a few expansions create the parallel engine and bring
  // the TBB worker into its arena (which takes a while the first time).
  {
    const auto& p = set.problems.front();
    const mrmha::StateId goal_id = set.graph->state_of(p.goal);
    const mrmha::StateGoal goal(goal_id, true);
    benchmark::DoNotOptimize(ps.planner->solve(mrmha::Problem{set.graph->state_of(p.start), &goal},
                                               mrmha::Termination{}.with_expansion_budget(3)));
  }

  Totals t;
  const std::uint64_t checks0 = graph.checks();
  const OthersMeter others;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!solve_all(state, set, graph, ps, t)) return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto checks = static_cast<double>(graph.checks() - checks0);
  const std::string config = std::string(mrmha::to_string(kind)) + "/" + std::to_string(edge_us);
  report(state, t, seconds, threads, config);
  state.counters["checks/s"] = benchmark::Counter(checks, benchmark::Counter::kIsRate);
  state.counters["burn_util"] = checks * edge_us * 1e-6 / (static_cast<double>(threads) * seconds);
  state.counters["others_cores"] = others.cores(seconds);
}

void cheap_edge(benchmark::State& state, mrmha::PlannerKind kind) {
  const auto threads = static_cast<unsigned>(state.range(0));
  const ProblemSet& set = cheap_set();
  const grid::GridGraph& graph = *set.graph;
  PlannerSetup ps(kind, graph, *set.heuristics.front(), threads);
  Totals t;
  if (!solve_all(state, set, graph, ps, t)) return;  // warm-up, untimed: tables reach their size
  t = Totals{};
  const OthersMeter others;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!solve_all(state, set, graph, ps, t)) return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report(state, t, seconds, threads, "cheap/" + std::string(mrmha::to_string(kind)));
  state.counters["others_cores"] = others.cores(seconds);
}

void BM_SlowEdge_WAStar(benchmark::State& state) { slow_edge(state, mrmha::PlannerKind::WeightedAStar); }
void BM_SlowEdge_MrMha(benchmark::State& state) { slow_edge(state, mrmha::PlannerKind::MrMha); }
void BM_CheapEdge_WAStar(benchmark::State& state) { cheap_edge(state, mrmha::PlannerKind::WeightedAStar); }
void BM_CheapEdge_MrMha(benchmark::State& state) { cheap_edge(state, mrmha::PlannerKind::MrMha); }

void slow_cases(benchmark::internal::Benchmark* b) {
  b->ArgNames({"edge_us", "planner_threads"});
  for (const std::int64_t us : {50, 1000}) {
    for (const std::int64_t th : {1, 2}) b->Args({us, th});
  }
  b->UseRealTime()->MeasureProcessCPUTime()->Iterations(3)->Unit(benchmark::kMillisecond);
}

void cheap_cases(benchmark::internal::Benchmark* b) {
  b->ArgName("planner_threads")
      ->Arg(1)
      ->Arg(2)
      ->UseRealTime()
      ->MeasureProcessCPUTime()
      ->MinTime(1.0)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_SlowEdge_WAStar)->Apply(slow_cases);
BENCHMARK(BM_SlowEdge_MrMha)->Apply(slow_cases);
BENCHMARK(BM_CheapEdge_WAStar)->Apply(cheap_cases);
BENCHMARK(BM_CheapEdge_MrMha)->Apply(cheap_cases);

BENCHMARK_MAIN();
