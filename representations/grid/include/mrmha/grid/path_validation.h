#pragma once
// Independent checking of a grid path, as returned by a planner.
//
// validate_path does not trust GridGraph::successors(): it recomputes every
// move from the occupancy grid (in bounds, passable, adjacent, allowed by the
// connectivity, no corner cutting) and its cost (1 or sqrt(2)).

#include <optional>
#include <span>
#include <string>

#include "mrmha/engine/search_result.h"
#include "mrmha/engine/state_id.h"
#include "mrmha/grid/grid_graph.h"

namespace mrmha::grid {

/// The first problem with the path, in words, or nullopt when it is a valid
/// path from `start` to `goal` whose edge costs are the grid's and add up to
/// `claimed_cost`. Checked, in order: the path is not empty; edge_costs has
/// path.size() - 1 entries; it starts at `start`; every state is a passable
/// cell; every step is an allowed move; every edge cost equals the move's cost
/// (within 1e-9 relative); it ends at `goal`; the sum of the edge costs equals
/// claimed_cost within 1e-9 relative (max(1, |claimed_cost|) * 1e-9).
[[nodiscard]] std::optional<std::string> validate_path(const GridGraph& graph, StateId start, StateId goal,
                                                       std::span<const StateId> path,
                                                       std::span<const double> edge_costs, double claimed_cost);

/// The same for a SearchResult (its path, edge_costs and cost); a result that
/// is not Solved is reported as an error.
[[nodiscard]] std::optional<std::string> validate_path(const GridGraph& graph, StateId start, StateId goal,
                                                       const SearchResult& result);

}  // namespace mrmha::grid
