#pragma once
// ParallelSearch: the lock-aware parallel engine behind parallel.threads > 1
// of weighted A* and MR-MHA* (docs/threading.md: the model, the lock order and
// why the bound holds). Internal to the planners.
//
// Workers are tasks on a tbb::task_arena of min(threads, cores) slots. A worker
// (1) under the search lock asks the queue core (mha_queues.h) for a queue no
// other worker is expanding from, pops its best state and records it in
// flight; (2) outside every lock generates and checks its successors
// (candidate edges concurrently when the graph offers them); (3) relaxes each
// successor under that state's stripe lock; (4) under the search lock inserts
// the improved successors and ends the expansion. The goal and w2 tests count
// the anchor keys of states in flight, which keeps cost <= w1 * w2 * optimal
// (w for weighted A*). A worker with nothing to do ends its task; nothing
// spins. Every worker stops on success, exhaustion, deadline, budget, cancel
// or an exception, which solve() rethrows.

#include <cstdint>
#include <memory>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic_lists.h"
#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_observer.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"

namespace mrmha::detail {

struct ParallelSpec {
  const Graph* graph = nullptr;
  HeuristicLists lists;  // weighted A*: the anchor and one empty list per representation
  PlannerConfig config;  // validated; kind astar/wastar (one queue) or smha/mrmha
  double bound = 1.0;    // the planner's suboptimality_bound(), reported in results
};

class ParallelSearch : private NonCopyable<ParallelSearch> {
 public:
  explicit ParallelSearch(ParallelSpec spec);
  ~ParallelSearch();

  /// Runs one search, reporting to `observer` (may be null) under the search
  /// lock. Rethrows the first exception a worker met.
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination, SearchObserver* observer);

  [[nodiscard]] std::uint32_t anchor_expansions_of(StateId s) const;
  [[nodiscard]] std::uint32_t inadmissible_expansions_of(StateId s) const;
  /// Members of queue i at the end of the last solve().
  [[nodiscard]] const IndexedHeap& queue(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrmha::detail
