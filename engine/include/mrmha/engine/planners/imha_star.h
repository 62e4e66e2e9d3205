#pragma once
// IMHA*: Independent Multi-Heuristic A* (Aine et al., "Multi-Heuristic A*",
// IJRR 2016, Algorithm 1), over a single representation.
//
// An anchor search with a consistent heuristic h_0 and n inadmissible searches,
// each with its own heuristic h_i AND its own g-values, back pointers, OPEN and
// CLOSED lists: the searches share nothing but the graph. Round robin over
// i = 1..n: if OPEN_i.minkey <= w2 * OPEN_0.minkey, search i expands (after
// the test g_i(goal) <= OPEN_i.minkey, which returns search i's path);
// otherwise the anchor does (after g_0(goal) <= OPEN_0.minkey). Keys are
// g_i + w1 * h_i. No search re-expands a state.
//
// Guarantees (anchor consistent): cost <= w1 * w2 * optimal; each state is
// expanded at most once per search (n + 1 times in all); complete.
// Throws std::invalid_argument for w1 < 1, w2 < 1, NaN, no inadmissible
// heuristic, an inconsistent anchor.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/planner.h"
#include "mrmha/engine/planners/node_table.h"

namespace mrmha {

struct ImhaOptions {
  double w1 = 2.0;
  double w2 = 2.0;
};

class ImhaStar final : public Planner {
 public:
  ImhaStar(const Graph& graph, const Heuristic& anchor, std::vector<const Heuristic*> inadmissible,
           ImhaOptions options = {});

  using Planner::solve;
  [[nodiscard]] SearchResult solve(const Problem& problem, const Termination& termination) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] double suboptimality_bound() const override { return options_.w1 * options_.w2; }

  /// How often search i (0 = anchor) expanded `s` in the last solve().
  [[nodiscard]] std::uint32_t expansions_of(std::size_t search, StateId s) const;

 private:
  struct Search {
    const Heuristic* h = nullptr;
    detail::NodeTable nodes;
    IndexedHeap open;
    double goal_g = detail::kInfinity;
    StateId goal;
  };
  void expand(Search& search, StateId s, const class Goal& goal, SearchResult& result, QueueStats& stats);

  const Graph& graph_;
  ImhaOptions options_;
  std::vector<Search> searches_;  // [0] = anchor
  std::unique_ptr<GraphContext> ctx_;
  std::vector<Edge> succ_;
};

}  // namespace mrmha
