#pragma once
// MR-MHA*: Multi-Representation Multi-Heuristic A* (thesis 2.5, Fig. 2.5) with
// the sharing policies of 2.5.2 (Fig. 2.8) and a queue scheduler (round robin
// or Thompson sampling). Kind smha is SMHA* (Aine et al., IJRR 2016): one
// representation, sharing always, round robin. OPEN_0 is keyed by g + w1 * h_0
// (the consistent anchor), every inadmissible heuristic of every representation
// has its own queue (g + w1 * h_i), g-values are shared, successors enter only
// their own representation's queues. Step by step: docs/engine.md.
//
// Guarantees (anchor consistent, costs >= delta > 0, finite graph): cost <=
// w1 * w2 * optimal for every sharing policy and scheduler; at most one
// expansion per state from OPEN_0 and one from all inadmissible queues; complete;
// threads = 1 is deterministic. parallel.threads > 1 on costly edges (or
// ParallelMode::Always): the lock-aware parallel engine, same guarantees,
// timing-dependent schedule (docs/threading.md).
// Errors: std::invalid_argument for a bad config or kind, a missing or
// inconsistent anchor, no inadmissible heuristic, lists that do not match the
// graph. One solve() at a time.

#include <cstdint>
#include <memory>
#include <string>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic_lists.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/planner.h"
#include "mrmha/engine/planner_config.h"

namespace mrmha {

class MrMhaStar final : public Planner {
 public:
  /// Borrows `graph` and the heuristics of `lists`.
  MrMhaStar(const Graph& graph, HeuristicLists lists, const PlannerConfig& config = {});
  ~MrMhaStar() override;

  using Planner::solve;
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] double suboptimality_bound() const override;

  /// Number of queues including the anchor, and which representation queue i
  /// (i >= 1) serves. Throw std::out_of_range for a bad index.
  [[nodiscard]] std::size_t queue_count() const noexcept;
  [[nodiscard]] RepresentationId queue_representation(std::size_t i) const;
  /// Members of queue i at the end of the last solve().
  [[nodiscard]] const IndexedHeap& queue(std::size_t i) const;
  /// Expansions of `s` from the anchor / from the inadmissible queues in the last solve().
  [[nodiscard]] std::uint32_t anchor_expansions_of(StateId s) const;
  [[nodiscard]] std::uint32_t inadmissible_expansions_of(StateId s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrmha
