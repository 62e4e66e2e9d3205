#pragma once
// ParallelSearch: the lock-aware parallel engine behind the `threads` option
// of weighted A* and MR-MHA* (docs/threading.md). Internal to the planners.
//
// Model. Workers are tasks on a tbb::task_arena of `threads` slots. A worker
// repeatedly (1) under the search lock picks a queue that no other worker is
// expanding, pops its best state s, marks s closed for that queue's kind
// (anchor or inadmissible), records (s, key_0(s)) in the in-flight set; (2)
// outside every queue lock generates and checks s's successors (candidate
// edges concurrently when the graph offers them); (3) relaxes each successor's
// g-value under that state's stripe lock; (4) under the search lock inserts the
// improved successors into OPEN_0 and the queues of their own representation
// and removes s from the in-flight set. A worker that finds nothing it may
// expand ends its task; workers that complete an expansion start new tasks up
// to `threads` when there is work, so an idle core never spins and stays free
// for the edge-level parallel_for of a busy worker.
//
// Bound keeping ("lock-aware"). Let M_0 = min(OPEN_0.minkey, key_0 of every
// state in flight). The goal tests are g(goal) <= M_0 and g(goal) <=
// OPEN_i.minkey <= w2 * M_0, and the anchor pops s only when key_0(s) <= M_0.
// A state in flight has left OPEN_0 but its successors are not inserted yet;
// the first not-yet-expanded state of an optimal path is always in OPEN_0 or in
// flight with key_0 <= w1 * (g* + h), which is what the serial proof of
// cost <= w1 * w2 * optimal (w for weighted A*) needs. No state is reopened:
// each is expanded at most once from OPEN_0 and at most once from all
// inadmissible queues together, as in the serial algorithm.

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/sharing/dynamic_thompson.h"
#include "mrmha/engine/sharing/sharing_policy.h"
#include "mrmha/engine/termination.h"

namespace mrmha {
enum class QueueScheduler;
}

namespace mrmha::detail {

struct ParallelQueueSpec {
  RepresentationId rep = 0;
  std::size_t slot = 0;  // index of the queue's heuristic in a state's h cache (anchor: 0)
  const Heuristic* h = nullptr;
  std::string name;
};

struct ParallelSpec {
  const Graph* graph = nullptr;
  const Heuristic* anchor = nullptr;
  std::vector<std::vector<const Heuristic*>> lists;  // inadmissible heuristics per representation
  std::vector<ParallelQueueSpec> queues;             // [0] = anchor
  std::vector<std::vector<std::size_t>> rep_queues;  // inadmissible queue indices per representation
  double w1 = 1.0;
  double w2 = 1.0;
  const SharingPolicy* policy = nullptr;  // nullptr: always share
  bool thompson_scheduler = false;
  DtsParameters dts;
  std::uint64_t seed = 1;
  std::uint32_t belief_trace_stride = 64;
  unsigned threads = 2;
  bool edge_parallel = true;
  double bound = 1.0;
};

class ParallelSearch {
 public:
  explicit ParallelSearch(ParallelSpec spec);
  ~ParallelSearch();
  ParallelSearch(const ParallelSearch&) = delete;
  ParallelSearch& operator=(const ParallelSearch&) = delete;

  /// Runs one search. Rethrows the first exception a worker met.
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination);

  [[nodiscard]] std::uint32_t anchor_expansions_of(StateId s) const;
  [[nodiscard]] std::uint32_t inadmissible_expansions_of(StateId s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrmha::detail
