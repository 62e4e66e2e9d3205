#pragma once
// Random-start experiments on a multi-level scene, for the CLI and the
// benchmarks: the same seeded start/goal pairs for every planner, the
// optimal cost of each pair (ExactDistance, a backward Dijkstra), and one
// record per run.
//
// Planner: make_planner(graph, lists, config.search) with the scene's
// heuristics (make_scene_heuristics(graph, goal, anchor)): astar and wastar
// search with the anchor alone (bound w), mrmha with every inadmissible
// heuristic of the scene (bound w1*w2). SMHA* in the only form a
// multi-representation graph admits is mrmha with sharing always and round
// robin; kinds imha and smha need a single-representation graph and are
// refused (std::invalid_argument from make_planner).
//
// Start/goal pairs: with a goal point (default "goal"), every run uses it and
// the starts are random walk states of the start level (default: the first
// level of the scene); with random_goals, each run also draws its goal among
// the walk states of the goal level (default: the top level). Pairs whose
// goal cannot be reached, or whose start is the goal, are drawn again. The
// pairs depend only on the scene, seed, starts and the start/goal fields, so
// runs of different planners with the same seed are paired.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"
#include "mrmha/multilevel/heuristics.h"
#include "mrmha/multilevel/multilevel_graph.h"

namespace mrmha::multilevel {

struct MultiRunConfig {
  PlannerConfig search;  // the planner of every run (its seed: the dts scheduler's)
  std::size_t starts = 50;
  std::uint64_t seed = 1;  // of the start/goal pairs
  AnchorKind anchor = AnchorKind::Euclidean3D;
  std::string goal_point = "goal";  // used unless random_goals
  bool random_goals = false;
  std::string start_level;                                   // empty: the first level
  std::string goal_level;                                    // random goals only; empty: the top level
  std::uint64_t expansion_budget = Termination::kUnlimited;  // per run
  double timeout_seconds = 0.0;                              // per run; <= 0: none
};

struct RunRecord {
  std::size_t run = 0;
  StateId start;
  StateId goal;
  SearchStatus status = SearchStatus::NoSolution;
  double cost = 0.0;  // +infinity unless solved
  double optimal = 0.0;
  double bound = 0.0;  // the planner's proven factor
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  double seconds = 0.0;
  std::size_t path_states = 0;
  std::vector<std::pair<std::string, std::uint64_t>> queue_expansions;  // (queue name, expansions)

  /// cost / optimal (1 when both are 0).
  [[nodiscard]] double suboptimality() const noexcept { return optimal > 0.0 ? cost / optimal : 1.0; }
};

/// The start/goal pairs of `config` (validated as in run_random_starts).
[[nodiscard]] std::vector<std::pair<StateId, StateId>> sample_start_goal_pairs(const MultiLevelGraph& graph,
                                                                               const MultiRunConfig& config);

/// Runs the configured planner on every pair. Throws std::invalid_argument for
/// a planner the graph cannot run, a missing point or level, a bad
/// config.search (from make_planner), and std::runtime_error when no reachable
/// pair can be drawn.
[[nodiscard]] std::vector<RunRecord> run_random_starts(const MultiLevelGraph& graph, const MultiRunConfig& config);

struct RunSummary {
  std::size_t runs = 0;
  std::size_t solved = 0;
  double median_expansions = 0.0;
  double mean_expansions = 0.0;
  double mean_seconds = 0.0;
  double mean_suboptimality = 0.0;  // over solved runs
  double max_suboptimality = 0.0;
};
[[nodiscard]] RunSummary summarize(const std::vector<RunRecord>& records);

}  // namespace mrmha::multilevel
