#pragma once
// IMHA*: Independent Multi-Heuristic A* (Aine et al., "Multi-Heuristic A*",
// IJRR 2016, Algorithm 1), over a single representation.
//
// An anchor search with a consistent heuristic h_0 and n inadmissible searches,
// each with its own heuristic h_i and its own g-values, back pointers, OPEN and
// CLOSED lists: the searches share nothing but the graph. Round robin over
// i = 1..n: if OPEN_i.minkey <= w2 * OPEN_0.minkey search i expands (after the
// test g_i(goal) <= OPEN_i.minkey, which returns search i's path); otherwise
// the anchor does (after g_0(goal) <= OPEN_0.minkey). Keys are g_i + w1 * h_i.
//
// Guarantees (anchor consistent): cost <= w1 * w2 * optimal; each state is
// expanded at most once per search; complete. Serial only (threads must be 1).
// Configuration: PlannerConfig of kind imha (w1, w2). Errors:
// std::invalid_argument for a bad config or another kind, no inadmissible
// heuristic, a null one, an inconsistent anchor. One solve() at a time.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/planner.h"
#include "mrmha/engine/planner_config.h"

namespace mrmha {

class ImhaStar final : public Planner {
 public:
  /// Borrows `graph` and the heuristics.
  ImhaStar(const Graph& graph, const Heuristic& anchor, std::vector<const Heuristic*> inadmissible,
           const PlannerConfig& config = PlannerConfig::defaults(PlannerKind::Imha));
  ~ImhaStar() override;

  using Planner::solve;
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] double suboptimality_bound() const override;

  /// How often search i (0 = anchor) expanded `s` in the last solve().
  [[nodiscard]] std::uint32_t expansions_of(std::size_t search, StateId s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrmha
