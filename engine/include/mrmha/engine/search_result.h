#pragma once
// SearchResult: the outcome of one solve() call, as a value.
//
// Outcomes are values, misuse is an exception: a planner returns a status for
// everything that can happen to a well-formed problem (no path, out of time,
// cancelled, bad start) and throws std::invalid_argument only for a
// configuration that is wrong in itself (w < 1, no inadmissible heuristics).

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/engine/state_id.h"

namespace mrmha {

enum class SearchStatus {
  Solved,          // path found; cost <= bound * optimal
  NoSolution,      // the search space was exhausted: no path exists
  Timeout,         // the deadline passed
  Cancelled,       // request_cancel() was called
  ExpansionLimit,  // the expansion budget ran out
  InvalidStart,    // the start is not a valid state of the graph
  InvalidGoal,     // the goal is empty or invalid
};

[[nodiscard]] std::string_view to_string(SearchStatus s) noexcept;

/// Statistics of one queue (or of the single queue of weighted A*).
struct QueueStats {
  std::string name;  // e.g. "anchor", "rep1/h2:stairs"
  RepresentationId representation = 0;
  std::uint64_t expansions = 0;          // states expanded from this queue
  std::uint64_t insertions = 0;          // push-or-update operations on this queue
  std::uint64_t skipped_by_sharing = 0;  // insertions a sharing policy refused
  double seconds = 0.0;                  // time spent expanding from this queue
  /// (expansion number of the whole search, belief mean) samples of a
  /// Thompson-sampling belief; empty for queues without one.
  std::vector<std::pair<std::uint64_t, double>> belief_trace;
};

/// Statistics per representation (MR-MHA*).
struct RepresentationStats {
  std::string name;
  std::uint64_t expansions = 0;  // expansions of states of this representation
  std::uint64_t generated = 0;   // successors of this representation generated
};

/// Statistics of one worker thread (arena slot) of a parallel search.
struct ThreadStats {
  std::uint64_t expansions = 0;
  double busy_seconds = 0.0;  // time spent expanding
};

struct SearchResult {
  SearchStatus status = SearchStatus::NoSolution;
  std::string message;  // why, in words, for anything but Solved

  std::vector<StateId> path;       // start ... goal (empty unless Solved)
  std::vector<double> edge_costs;  // edge_costs[i] = cost of path[i] -> path[i+1]
  double cost = std::numeric_limits<double>::infinity();
  /// The suboptimality factor this result is proven within: cost <= bound * optimal.
  double bound = std::numeric_limits<double>::infinity();

  std::uint64_t expansions = 0;  // all queues together
  std::uint64_t generated = 0;   // successor edges produced by the graph
  double seconds = 0.0;          // wall-clock time of solve()
  std::vector<QueueStats> queues;
  std::vector<RepresentationStats> representations;

  // Parallel search (all planners report these; threads = 1 gives one entry).
  unsigned threads_used = 1;      // worker threads the search ran with
  unsigned peak_concurrency = 1;  // most expansions in progress at one time
  bool edge_parallel = false;     // candidate edges checked concurrently inside expansions
  std::vector<ThreadStats> thread_stats;

  [[nodiscard]] bool solved() const noexcept { return status == SearchStatus::Solved; }
};

}  // namespace mrmha
