#pragma once
// Weighted A* (Pohl 1970; the wA* of thesis section 2.2 and the baseline of
// Tables 2.1-2.3 and Fig. 2.11).
//
// Key f(s) = g(s) + w * h(s), ties broken towards smaller h, then smaller id.
// The goal test is applied when a state is popped, so with w = 1 and an
// admissible heuristic this is A* and the cost is optimal.
//
// Guarantee: cost <= w * optimal when h is admissible. With a consistent h no
// state is ever re-expanded (Likhachev et al., ARA*: the bound holds without
// re-expansions); with an admissible but inconsistent h closed states are
// reopened when their g improves, which keeps the bound. With an inadmissible
// h the result carries bound = infinity (no guarantee). Complete on finite
// graphs: NoSolution means no path exists (or none avoids h = infinity states
// when h is inadmissible).
//
// Threads (options.parallel): with threads > 1 on a graph with costly edges
// (or ParallelMode::Always) the search runs on the lock-aware parallel engine
// (parallel/parallel_search.h, docs/threading.md): one queue, so one expansion
// at a time, with the candidate edges of each expansion checked concurrently.
// The same bound holds; the parallel engine never reopens, so it needs a
// consistent (or a plainly inadmissible) heuristic and throws otherwise.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/parallel/parallel_options.h"
#include "mrmha/engine/parallel/parallel_search.h"
#include "mrmha/engine/planner.h"
#include "mrmha/engine/planners/node_table.h"

namespace mrmha {

struct WeightedAStarOptions {
  double w = 1.0;            // heuristic weight, >= 1
  ParallelOptions parallel;  // threads = 1: the serial algorithm
};

class WeightedAStar final : public Planner {
 public:
  /// Borrows `graph` and `h`. Throws std::invalid_argument when w < 1 or NaN.
  WeightedAStar(const Graph& graph, const Heuristic& h, WeightedAStarOptions options = {});

  using Planner::solve;
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] double suboptimality_bound() const override;

  /// How often each state was expanded in the last solve() (tests use this).
  [[nodiscard]] std::uint32_t expansions_of(StateId s) const;

 private:
  const Graph& graph_;
  const Heuristic& h_;
  WeightedAStarOptions options_;
  bool reopen_;
  detail::NodeTable nodes_;
  IndexedHeap open_;
  std::unique_ptr<GraphContext> ctx_;
  std::vector<Edge> succ_;
  bool use_parallel_ = false;
  std::unique_ptr<detail::ParallelSearch> parallel_;
};

}  // namespace mrmha
