#pragma once
// Weighted A* (Pohl 1970; the wA* of thesis section 2.2 and the baseline of
// Tables 2.1-2.3 and Fig. 2.11). Key f(s) = g(s) + w * h(s), ties towards
// smaller h, then smaller id; the goal test is applied when a state is popped.
//
// Guarantees: cost <= w * optimal when h is admissible (w = 1, kind astar:
// optimal); result.bound = infinity for an inadmissible h. A consistent h never
// re-expands a state; an admissible, inconsistent h reopens closed states,
// which keeps the bound. Complete on finite graphs.
//
// Configuration: PlannerConfig of kind astar (w = 1) or wastar (config.w).
// Threads: with parallel.threads > 1 on a graph with costly edges (or
// ParallelMode::Always) the search runs on the lock-aware parallel engine (one
// queue, the candidate edges of each expansion checked concurrently; same
// bound; docs/threading.md). That engine never reopens, so an admissible but
// inconsistent h is refused there.
// Errors: std::invalid_argument for a bad config or kind, or the refused
// combination above. One solve() at a time.

#include <cstdint>
#include <memory>
#include <string>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/planner.h"
#include "mrmha/engine/planner_config.h"

namespace mrmha {

class WeightedAStar final : public Planner {
 public:
  /// Borrows `graph` and `h`. The default configuration is A*.
  WeightedAStar(const Graph& graph, const Heuristic& h,
                const PlannerConfig& config = PlannerConfig::defaults(PlannerKind::AStar));
  ~WeightedAStar() override;

  using Planner::solve;
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] double suboptimality_bound() const override;

  /// How often each state was expanded in the last solve() (tests use this).
  [[nodiscard]] std::uint32_t expansions_of(StateId s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrmha
