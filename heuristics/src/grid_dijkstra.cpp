#include "mrmha/heuristics/grid_dijkstra.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "mrmha/heuristics/dijkstra.h"

namespace mrmha::heuristics {

GridDistanceField::GridDistanceField(std::int32_t width, std::int32_t height, std::vector<double> distances)
    : width_(width), height_(height), values_(std::move(distances)) {
  if (width < 0 || height < 0 || values_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("GridDistanceField: distances.size() != width * height");
  }
}

GridDistanceField grid_dijkstra(const OccupancyGrid2D& grid, std::span<const Cell2> goals, Connectivity connectivity) {
  std::vector<DijkstraSource> sources;
  sources.reserve(goals.size());
  for (const Cell2& g : goals) {
    if (grid.passable(g)) sources.push_back(DijkstraSource{static_cast<std::uint32_t>(grid.index(g)), 0.0});
  }
  const std::int32_t w = grid.width();
  const std::size_t moves = move_count(connectivity);
  const std::uint8_t* cells = grid.cells().data();
  // The move rules are symmetric, so the predecessors of a cell are its
  // successors at the same costs: a forward enumeration serves the backward search.
  auto for_each_edge = [&](std::uint32_t u, auto&& relax) {
    const auto x = static_cast<std::int32_t>(u % static_cast<std::uint32_t>(w));
    const auto y = static_cast<std::int32_t>(u / static_cast<std::uint32_t>(w));
    bool open[4] = {false, false, false, false};
    for (std::size_t k = 0; k < moves; ++k) {
      const GridMove& m = kGridMoves[k];
      const std::int32_t nx = x + m.dx;
      const std::int32_t ny = y + m.dy;
      if (!grid.in_bounds(nx, ny)) continue;
      const std::size_t v = grid.index(nx, ny);
      if (cells[v] == 0) continue;
      if (k < 4) {
        open[k] = true;
      } else if (!open[m.side_a] || !open[m.side_b]) {
        continue;
      }
      relax(static_cast<std::uint32_t>(v), m.cost);
    }
  };
  std::vector<double> dist = dense_dijkstra(grid.size(), sources, for_each_edge);
  return GridDistanceField(grid.width(), grid.height(), std::move(dist));
}

GridDistanceField grid_dijkstra(const OccupancyGrid2D& grid, Cell2 goal, Connectivity connectivity) {
  return grid_dijkstra(grid, std::span<const Cell2>(&goal, 1), connectivity);
}

ExactGridDistance::ExactGridDistance(const Projection2D& projection, const OccupancyGrid2D& grid, Cell2 goal,
                                     Connectivity connectivity, double weight)
    : ExactGridDistance(projection, grid_dijkstra(grid, goal, connectivity), weight) {}

ExactGridDistance::ExactGridDistance(const Projection2D& projection, GridDistanceField field, double weight)
    : project_(projection), field_(std::move(field)), weight_(weight), size_(field_.size()) {
  if (!std::isfinite(weight) || weight < 0.0) {
    throw std::invalid_argument("ExactGridDistance: weight must be finite and >= 0");
  }
  if (weight_ == 1.0) {
    h_ = field_.values().data();
  } else {
    weighted_.reserve(size_);
    for (double d : field_.values()) weighted_.push_back(std::isinf(d) ? d : weight_ * d);
    h_ = weighted_.data();
  }
  direct_ = project_.dense_width() > 0 && project_.dense_width() == field_.width();
}

std::string ExactGridDistance::name() const {
  if (weight_ == 1.0) return "exact-grid";
  std::ostringstream os;
  os << "exact-grid(w=" << weight_ << ")";
  return os.str();
}

}  // namespace mrmha::heuristics
