// bench_grid: A* on the 200 longest problems (by optimal length) of the Moving
// AI map brc202d (DAO, 530x481, 8-connected, no corner cutting), solved by
//
//   BM_GridAStar_Mrmha                  mrmha::WeightedAStar, w = 1, octile, serial;
//   BM_GridAStar_Boost                  boost::astar_search over an explicit
//                                       boost::adjacency_list of the same edges;
//   BM_GridAStar_Mrmha_threads2         threads = 2, ParallelMode::Auto: a plain
//                                       grid has cheap edges, so the planner keeps
//                                       the serial engine (threads_used = 1);
//   BM_GridAStar_Mrmha_threads2_forced  threads = 2, ParallelMode::Always: the
//                                       lock-aware parallel engine on cheap edges;
//   BM_GridAStar_Boost_ResetOnly        Boost's per-problem reset alone (see there).
//
// One iteration solves all 200 problems with one planner object (heuristic
// swapped through a HeuristicSlot); an untimed warm-up pass comes first, so
// the measured iterations see a planner whose tables have reached their size
// (Boost's property-map vectors are allocated once, outside the loop, too;
// astar_search resets them, O(V), for every problem, inside the timing). The
// Boost graph is built once, outside the timing. Every cost is checked against the
// scenario's optimal length (grid::matches_optimal); a mismatch aborts the
// benchmark with SkipWithError. Counters, per iteration:
//   expansions  states expanded (mrmha: popped non-goal states; Boost:
//               examine_vertex calls, the goal's own call not counted)
//   exp/s       expansions per second of wall-clock time (kIsRate)
//   problems    problems solved per iteration (200)
//   threads_used, peak_conc   what the mrmha planner reports (largest over the problems)
//   rel_time    time per iteration / that of BM_GridAStar_Mrmha in the same run
//               (0 when BM_GridAStar_Mrmha was filtered out)
// All cases use UseRealTime() so the rates of the serial and the threaded runs
// compare directly; the threaded ones also MeasureProcessCPUTime(), so their
// CPU column is the whole process's (all threads).
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <boost/property_map/property_map.hpp>

#include "mrmha/cli/data_files.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/problem.h"
#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/heuristics/distance.h"

namespace {

constexpr std::size_t kProblems = 200;

/// The map, its graph and the 200 longest problems, loaded once.
struct Workload {
  mrmha::grid::MovingAiMap map;
  std::unique_ptr<mrmha::grid::GridGraph> graph;
  std::vector<mrmha::grid::ScenarioProblem> problems;
  std::vector<std::unique_ptr<mrmha::heuristics::OctileDistance>> octile;  // per problem
};

const Workload& workload() {
  static const Workload kWorkload = [] {
    Workload l;  // data/movingai/ (mrmha/cli/data_files.h: the working directory, $MRMHA_DATA_DIR, share/mrmha)
    l.map = mrmha::grid::parse_map(mrmha::cli::find_data_file("data/movingai/brc202d.map"));
    std::vector<mrmha::grid::ScenarioProblem> all =
        mrmha::grid::parse_scenario(mrmha::cli::find_data_file("data/movingai/brc202d.map.scen"));
    mrmha::grid::validate_scenario_against_map(all, l.map, "brc202d.map.scen");
    // Longest first; equal lengths keep file order (stable), so the set is fixed.
    std::stable_sort(all.begin(), all.end(),
                     [](const auto& a, const auto& b) { return a.optimal_length > b.optimal_length; });
    if (all.size() > kProblems) all.resize(kProblems);
    l.problems = std::move(all);
    l.graph = std::make_unique<mrmha::grid::GridGraph>(l.map.grid);
    for (const auto& p : l.problems) {
      l.octile.push_back(std::make_unique<mrmha::heuristics::OctileDistance>(*l.graph, p.goal));
    }
    return l;
  }();
  return kWorkload;
}

/// Wall-clock seconds per iteration of BM_GridAStar_Mrmha, for rel_time.
double g_mrmha_seconds_per_iteration = 0.0;

void report(benchmark::State& state, std::uint64_t expansions, double seconds, unsigned threads_used, unsigned peak,
            bool reference) {
  const auto iters = static_cast<double>(state.iterations());
  state.counters["expansions"] = benchmark::Counter(static_cast<double>(expansions) / iters);
  state.counters["exp/s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["problems"] = benchmark::Counter(static_cast<double>(kProblems));
  state.counters["threads_used"] = benchmark::Counter(threads_used);
  state.counters["peak_conc"] = benchmark::Counter(peak);
  const double per_iter = seconds / iters;
  if (reference) g_mrmha_seconds_per_iteration = per_iter;
  state.counters["rel_time"] = g_mrmha_seconds_per_iteration > 0.0 ? per_iter / g_mrmha_seconds_per_iteration : 0.0;
}

void run_mrmha(benchmark::State& state, unsigned threads, mrmha::ParallelMode mode, bool reference) {
  const Workload& w = workload();
  const mrmha::grid::GridGraph& graph = *w.graph;
  mrmha::HeuristicSlot h(*w.octile.front());
  mrmha::PlannerConfig o = mrmha::PlannerConfig::defaults(mrmha::PlannerKind::AStar);
  o.parallel.threads = threads;
  o.parallel.mode = mode;
  // One planner object for every problem and iteration.
  const std::unique_ptr<mrmha::Planner> planner = mrmha::make_planner(graph, mrmha::HeuristicLists::single(h, {}), o);

  std::uint64_t expansions = 0;
  unsigned threads_used = 0;
  unsigned peak = 0;
  // Solves the 200 problems; false (after SkipWithError) when a cost is not optimal.
  auto solve_all = [&]() {
    for (std::size_t i = 0; i < w.problems.size(); ++i) {
      const auto& p = w.problems[i];
      h.set(*w.octile[i]);
      const mrmha::StateId goal_id = graph.state_of(p.goal);
      const mrmha::StateGoal goal(goal_id, graph.is_valid_state(goal_id));
      const mrmha::SearchResult r = planner->solve(mrmha::Problem{graph.state_of(p.start), &goal});
      benchmark::DoNotOptimize(r.cost);
      if (!r.solved() || !mrmha::grid::matches_optimal(p, r.cost)) {
        state.SkipWithError(("problem at scenario line " + std::to_string(p.line) + ": cost " + std::to_string(r.cost) +
                             ", optimal " + p.optimal_text)
                                .c_str());
        return false;
      }
      expansions += r.expansions;
      threads_used = std::max(threads_used, r.threads_used);
      peak = std::max(peak, r.peak_concurrency);
    }
    return true;
  };
  // Warm-up pass, untimed: the planner's side tables grow to their final size
  // and the pages are touched, as in a long-running planner serving many problems.
  if (!solve_all()) return;
  expansions = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!solve_all()) return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report(state, expansions, seconds, threads_used, peak, reference);
}

void BM_GridAStar_Mrmha(benchmark::State& state) { run_mrmha(state, 1, mrmha::ParallelMode::Auto, true); }
void BM_GridAStar_Mrmha_threads2(benchmark::State& state) { run_mrmha(state, 2, mrmha::ParallelMode::Auto, false); }
void BM_GridAStar_Mrmha_threads2_forced(benchmark::State& state) {
  run_mrmha(state, 2, mrmha::ParallelMode::Always, false);
}

// --- Boost.Graph ---

using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;
using BoostVertex = boost::graph_traits<BoostGraph>::vertex_descriptor;

/// The GridGraph's edges (8-connected, no corner cutting, costs 1 and sqrt(2))
/// as an explicit adjacency list; vertex i is cell i (y * width + x).
BoostGraph make_boost_graph(const mrmha::grid::GridGraph& grid) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<double> weights;
  const std::size_t n = grid.state_capacity();
  for (std::size_t v = 0; v < n; ++v) {
    grid.for_each_successor(mrmha::StateId{static_cast<mrmha::StateId::value_type>(v)},
                            [&](mrmha::StateId to, double cost) {
                              edges.emplace_back(v, to.value());
                              weights.push_back(cost);
                            });
  }
  return BoostGraph(edges.begin(), edges.end(), weights.begin(), n);
}

/// Octile distance to the goal, the same admissible and consistent heuristic as mrmha's.
class OctileHeuristic : public boost::astar_heuristic<BoostGraph, double> {
 public:
  OctileHeuristic(const mrmha::grid::GridGraph& grid, mrmha::heuristics::Cell2 goal) : grid_(&grid), goal_(goal) {}
  double operator()(BoostVertex v) const {
    return mrmha::heuristics::octile_distance(
        grid_->cell_of(mrmha::StateId{static_cast<mrmha::StateId::value_type>(v)}), goal_);
  }

 private:
  const mrmha::grid::GridGraph* grid_;
  mrmha::heuristics::Cell2 goal_;
};

struct FoundGoal {};

/// Counts examine_vertex (the pops) and ends the search by throwing when the
/// goal is popped: the early-exit idiom of the Boost.Graph A* documentation.
class GoalVisitor : public boost::default_astar_visitor {
 public:
  GoalVisitor(BoostVertex goal, std::uint64_t* expansions) : goal_(goal), expansions_(expansions) {}
  void examine_vertex(BoostVertex u, const BoostGraph& /*g*/) {
    if (u == goal_) throw FoundGoal{};
    ++*expansions_;
  }

 private:
  BoostVertex goal_;
  std::uint64_t* expansions_;
};

void BM_GridAStar_Boost(benchmark::State& state) {
  const Workload& w = workload();
  const mrmha::grid::GridGraph& grid = *w.graph;
  const BoostGraph g = make_boost_graph(grid);  // once, outside the timed loop
  const std::size_t n = boost::num_vertices(g);
  // Property maps over vectors allocated once; astar_search resets all of
  // them for every problem (O(V), part of Boost's cost and so timed).
  std::vector<BoostVertex> pred(n);
  std::vector<double> dist(n);
  std::vector<double> rank(n);
  std::vector<boost::default_color_type> color(n);
  const auto index = boost::get(boost::vertex_index, g);
  const auto weight = boost::get(boost::edge_weight, g);
  const double inf = std::numeric_limits<double>::infinity();

  std::uint64_t expansions = 0;
  auto solve_all = [&]() {
    for (const auto& p : w.problems) {
      const BoostVertex start = grid.state_of(p.start).value();
      const BoostVertex goal = grid.state_of(p.goal).value();
      bool found = false;
      try {
        boost::astar_search(g, start, OctileHeuristic(grid, p.goal), GoalVisitor(goal, &expansions),
                            boost::make_iterator_property_map(pred.begin(), index),
                            boost::make_iterator_property_map(rank.begin(), index),
                            boost::make_iterator_property_map(dist.begin(), index), weight, index,
                            boost::make_iterator_property_map(color.begin(), index), std::less<>(),
                            boost::closed_plus<double>(inf), inf, 0.0);
      } catch (const FoundGoal&) {
        found = true;
      }
      benchmark::DoNotOptimize(dist[goal]);
      if (!found || !mrmha::grid::matches_optimal(p, dist[goal])) {
        state.SkipWithError(("Boost: problem at scenario line " + std::to_string(p.line) + ": cost " +
                             std::to_string(dist[goal]) + ", optimal " + p.optimal_text)
                                .c_str());
        return false;
      }
    }
    return true;
  };
  if (!solve_all()) return;  // warm-up, untimed (as for mrmha)
  expansions = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (!solve_all()) return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report(state, expansions, seconds, 1, 1, false);
  state.counters["edges"] = benchmark::Counter(static_cast<double>(boost::num_edges(g)));
}

/// Boost's fixed cost per problem alone: astar_search from the goal to itself
/// (the visitor stops at the first examine_vertex), i.e. the O(V) reset of
/// the four property maps plus the heap's set-up. Not a comparison case: it
/// tells how much of BM_GridAStar_Boost's time is the per-problem reset.
void BM_GridAStar_Boost_ResetOnly(benchmark::State& state) {
  const Workload& w = workload();
  const mrmha::grid::GridGraph& grid = *w.graph;
  const BoostGraph g = make_boost_graph(grid);
  const std::size_t n = boost::num_vertices(g);
  std::vector<BoostVertex> pred(n);
  std::vector<double> dist(n);
  std::vector<double> rank(n);
  std::vector<boost::default_color_type> color(n);
  const auto index = boost::get(boost::vertex_index, g);
  const auto weight = boost::get(boost::edge_weight, g);
  const double inf = std::numeric_limits<double>::infinity();
  std::uint64_t expansions = 0;
  for (auto _ : state) {
    for (const auto& p : w.problems) {
      const BoostVertex goal = grid.state_of(p.goal).value();
      try {
        boost::astar_search(g, goal, OctileHeuristic(grid, p.goal), GoalVisitor(goal, &expansions),
                            boost::make_iterator_property_map(pred.begin(), index),
                            boost::make_iterator_property_map(rank.begin(), index),
                            boost::make_iterator_property_map(dist.begin(), index), weight, index,
                            boost::make_iterator_property_map(color.begin(), index), std::less<>(),
                            boost::closed_plus<double>(inf), inf, 0.0);
      } catch (const FoundGoal&) {
        benchmark::DoNotOptimize(dist[goal]);
      }
    }
  }
  state.counters["problems"] = benchmark::Counter(static_cast<double>(kProblems));
  state.counters["vertices"] = benchmark::Counter(static_cast<double>(n));
}

}  // namespace

BENCHMARK(BM_GridAStar_Mrmha)->UseRealTime()->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAStar_Boost)->UseRealTime()->MinTime(3.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAStar_Boost_ResetOnly)->UseRealTime()->MinTime(1.0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAStar_Mrmha_threads2)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(3.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridAStar_Mrmha_threads2_forced)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->MinTime(3.0)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
