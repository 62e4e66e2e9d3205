#include "mrmha/engine/planners/path_builder.h"

#include <algorithm>
#include <stdexcept>

#include "mrmha/engine/planners/node_table.h"

namespace mrmha::detail {

void build_path(const Graph& graph, GraphContext& ctx, StateId start, StateId goal,
                const std::function<StateId(StateId)>& parent, SearchResult& result) {
  result.path.clear();
  result.edge_costs.clear();
  for (StateId s = goal; s.valid(); s = parent(s)) {
    result.path.push_back(s);
    if (result.path.size() > graph.state_capacity() + 1)
      throw std::logic_error("build_path: back pointers form a cycle");
  }
  std::reverse(result.path.begin(), result.path.end());
  if (result.path.empty() || result.path.front() != start)
    throw std::logic_error("build_path: back pointers do not lead to the start");
  std::vector<Edge> succ;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < result.path.size(); ++i) {
    succ.clear();
    graph.successors(result.path[i], ctx, succ);
    double best = kInfinity;
    for (const Edge& e : succ) {
      if (e.to == result.path[i + 1]) best = std::min(best, e.cost);
    }
    if (best == kInfinity) {
      throw std::logic_error("build_path: no edge " + graph.describe(result.path[i]) + " -> " +
                             graph.describe(result.path[i + 1]));
    }
    result.edge_costs.push_back(best);
    total += best;
  }
  result.cost = total;
}

}  // namespace mrmha::detail
