#include "mrmha/engine/detail/path_builder.h"

#include <algorithm>
#include <stdexcept>

namespace mrmha::detail {

void build_path(StateId start, StateId goal, std::size_t state_bound, const std::function<PathLink(StateId)>& link,
                SearchResult& result) {
  result.path.clear();
  result.edge_costs.clear();
  StateId s = goal;
  while (s.valid()) {
    result.path.push_back(s);
    if (result.path.size() > state_bound + 1) throw std::logic_error("build_path: back pointers form a cycle");
    const PathLink l = link(s);
    if (l.parent.valid()) result.edge_costs.push_back(l.cost);
    s = l.parent;
  }
  std::reverse(result.path.begin(), result.path.end());
  std::reverse(result.edge_costs.begin(), result.edge_costs.end());
  if (result.path.empty() || result.path.front() != start)
    throw std::logic_error("build_path: back pointers do not lead to the start");
  double total = 0.0;
  for (const double c : result.edge_costs) total += c;
  result.cost = total;
}

}  // namespace mrmha::detail
