#pragma once
// An independent path checker for tests: every consecutive pair must be a real
// edge of the graph with the stated cost, and the costs must add up.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"

namespace mrmha::test {

inline std::optional<std::string> check_path(const Graph& g, const Problem& p, const SearchResult& r) {
  if (r.path.empty()) return "empty path";
  if (r.path.front() != p.start) return "path does not start at the start";
  if (!p.goal->contains(r.path.back())) return "path does not end in the goal";
  if (r.edge_costs.size() + 1 != r.path.size()) return "edge_costs has the wrong length";
  auto ctx = g.make_context();
  std::vector<Edge> succ;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    succ.clear();
    g.successors(r.path[i], *ctx, succ);
    bool found = false;
    for (const Edge& e : succ) {
      if (e.to == r.path[i + 1] && std::abs(e.cost - r.edge_costs[i]) <= 1e-12) found = true;
    }
    if (!found)
      return "no edge " + g.describe(r.path[i]) + " -> " + g.describe(r.path[i + 1]) + " with cost " +
             std::to_string(r.edge_costs[i]);
    total += r.edge_costs[i];
  }
  if (std::abs(total - r.cost) > 1e-9 * std::max(1.0, total))
    return "costs add up to " + std::to_string(total) + ", not " + std::to_string(r.cost);
  return std::nullopt;
}

}  // namespace mrmha::test
