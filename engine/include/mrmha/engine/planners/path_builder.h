#pragma once
// Path reconstruction shared by the planners: follow back pointers from the
// goal to the start, and take each edge's cost from the graph itself (the
// cheapest edge bp -> s), so the reported cost is the cost of a real path.

#include <functional>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/search_result.h"

namespace mrmha::detail {

/// Fills result.path, result.edge_costs and result.cost. `parent(s)` gives the
/// back pointer (invalid at the start). Throws std::logic_error when a back
/// pointer names no edge of the graph (a planner bug, never user input).
void build_path(const Graph& graph, GraphContext& ctx, StateId start, StateId goal,
                const std::function<StateId(StateId)>& parent, SearchResult& result);

}  // namespace mrmha::detail
