#include "mrmha/grid/path_validation.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "text_util.h"

namespace mrmha::grid {

namespace {

std::string where(const GridGraph& g, StateId s) {
  if (!s.valid()) return "the invalid StateId";
  std::ostringstream os;
  os << "state " << s.value();
  if (s.value() < g.state_capacity()) {
    const auto w = static_cast<std::uint32_t>(g.grid().width());
    os << " (" << s.value() % w << ", " << s.value() / w << ")";
  }
  return os.str();
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

bool close(double a, double b) noexcept { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

std::optional<std::string> validate_path(const GridGraph& graph, StateId start, StateId goal,
                                         std::span<const StateId> path, std::span<const double> edge_costs,
                                         double claimed_cost) {
  // Deliberately not using graph.successors() or the graph's move masks: the
  // rules are re-derived here from the occupancy grid.
  const OccupancyGrid2D& grid = graph.grid();
  const std::int64_t w = grid.width();
  const std::size_t n = grid.size();
  if (path.empty()) return "the path is empty";
  if (edge_costs.size() + 1 != path.size()) {
    return detail::cat("the path has ", path.size(), " states but ", edge_costs.size(), " edge costs (expected ",
                       path.size() - 1, ')');
  }
  if (path.front() != start) {
    return detail::cat("the path starts at ", where(graph, path.front()), ", not at the start ", where(graph, start));
  }
  struct XY {
    std::int64_t x, y;
  };
  auto xy = [&](StateId s) {
    return XY{static_cast<std::int64_t>(s.value()) % w, static_cast<std::int64_t>(s.value()) / w};
  };
  auto free_cell = [&](std::int64_t x, std::int64_t y) {
    return x >= 0 && y >= 0 && x < w && y < grid.height() &&
           grid.passable(static_cast<std::int32_t>(x), static_cast<std::int32_t>(y));
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const StateId s = path[i];
    if (!s.valid() || s.value() >= n) {
      return detail::cat("path[", i, "] is ", where(graph, s), ", outside the ", w, 'x', grid.height(), " grid");
    }
    const XY c = xy(s);
    if (!free_cell(c.x, c.y)) return detail::cat("path[", i, "] ", where(graph, s), " is a blocked cell");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const XY a = xy(path[i]);
    const XY b = xy(path[i + 1]);
    const std::int64_t dx = b.x - a.x;
    const std::int64_t dy = b.y - a.y;
    const std::string edge =
        detail::cat("edge ", i, " from ", where(graph, path[i]), " to ", where(graph, path[i + 1]));
    if (dx == 0 && dy == 0) return edge + " does not move";
    if (std::abs(dx) > 1 || std::abs(dy) > 1) return edge + " is not between adjacent cells";
    const bool diagonal = dx != 0 && dy != 0;
    if (diagonal && graph.connectivity() == Connectivity::Four) {
      return edge + " is a diagonal move in a 4-connected grid";
    }
    if (diagonal && (!free_cell(a.x + dx, a.y) || !free_cell(a.x, a.y + dy))) {
      return edge + " cuts a corner (a diagonal move needs both orthogonal neighbours free)";
    }
    const double expected = diagonal ? std::numbers::sqrt2 : 1.0;
    if (!std::isfinite(edge_costs[i]) || !close(edge_costs[i], expected)) {
      return detail::cat(edge, " has cost ", num(edge_costs[i]), ", expected ", num(expected));
    }
    sum += edge_costs[i];
  }
  if (path.back() != goal) {
    return detail::cat("the path ends at ", where(graph, path.back()), ", not at the goal ", where(graph, goal));
  }
  if (!std::isfinite(claimed_cost) || !close(sum, claimed_cost)) {
    return detail::cat("the edge costs add up to ", num(sum), ", but the claimed cost is ", num(claimed_cost));
  }
  return std::nullopt;
}

std::optional<std::string> validate_path(const GridGraph& graph, StateId start, StateId goal,
                                         const SearchResult& result) {
  if (!result.solved()) return detail::cat("the result is ", to_string(result.status), ", not Solved");
  return validate_path(graph, start, goal, result.path, result.edge_costs, result.cost);
}

}  // namespace mrmha::grid
