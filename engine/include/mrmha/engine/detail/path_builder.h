#pragma once
// Path reconstruction shared by the planners: follow back pointers from the
// goal to the start. Each state stores the cost of the edge its back pointer
// names (the edge that last lowered its g), so a path is rebuilt without
// calling the graph again: with costly edge checks (a collision check per
// edge) regenerating successors along the path used to cost a serial tail of
// one expansion per path state.

#include <functional>
#include <vector>

#include "mrmha/engine/search_result.h"
#include "mrmha/engine/state_id.h"

namespace mrmha::detail {

/// A back pointer and the cost of the edge parent -> state.
struct PathLink {
  StateId parent;
  double cost = 0.0;
};

/// Fills result.path, result.edge_costs and result.cost (the sum of the edge
/// costs). `link(s)` gives the back pointer of `s` (invalid at the start).
/// `state_bound` bounds the path length (cycle guard). Throws
/// std::logic_error when the back pointers do not lead from the goal to the
/// start (a planner bug, never user input).
void build_path(StateId start, StateId goal, std::size_t state_bound, const std::function<PathLink(StateId)>& link,
                SearchResult& result);

}  // namespace mrmha::detail
