#pragma once
// Exact grid distances: a backward Dijkstra from the goal cell(s) over an
// OccupancyGrid2D under the move rules of occupancy_grid.h (4- or
// 8-connected, no corner cutting), and the heuristic that looks the result up.
//
// ExactGridDistance is the "exact backward-Dijkstra heuristic": on a graph
// whose moves are exactly the grid's (a GridGraph over the same grid and
// connectivity) it is the true cost-to-go h*, hence admissible and
// consistent, and +infinity exactly on the cells from which the goal cannot be
// reached. Over any other Projection2D it is admissible and consistent as long
// as the graph's edges move the projected cell by allowed grid moves at
// Moving AI costs or more (it is then a relaxation). A weight w <= 1 keeps
// both properties; w > 1 loses them (flags false).
//
// Floating point: distances are sums of 1s and sqrt(2)s accumulated from the
// goal outward, so a forward search may add up the same optimal path to a
// value a few ulps different. Consistency holds exactly in floating point
// (see dijkstra.h); equality with a forward path cost holds to ~1e-12.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "mrmha/engine/heuristic.h"
#include "mrmha/heuristics/occupancy_grid.h"
#include "mrmha/heuristics/projection.h"

namespace mrmha::heuristics {

/// A value per cell of a width x height grid (row-major, like OccupancyGrid2D).
class GridDistanceField {
 public:
  GridDistanceField() = default;
  /// Throws std::invalid_argument when distances.size() != width * height.
  GridDistanceField(std::int32_t width, std::int32_t height, std::vector<double> distances);

  [[nodiscard]] std::int32_t width() const noexcept { return width_; }
  [[nodiscard]] std::int32_t height() const noexcept { return height_; }
  [[nodiscard]] std::size_t size() const noexcept { return values_.size(); }

  /// +infinity out of bounds.
  [[nodiscard]] double at(std::int32_t x, std::int32_t y) const noexcept {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return std::numeric_limits<double>::infinity();
    return values_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }
  [[nodiscard]] double at(Cell2 c) const noexcept { return at(c.x, c.y); }
  /// Precondition: i < size().
  [[nodiscard]] double at_index(std::size_t i) const noexcept { return values_[i]; }
  [[nodiscard]] bool reachable(Cell2 c) const noexcept { return at(c) < std::numeric_limits<double>::infinity(); }

  [[nodiscard]] const std::vector<double>& values() const noexcept { return values_; }

 private:
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::vector<double> values_;
};

/// Exact distance from every cell to the nearest of `goals` (the cost-to-go)
/// under `connectivity`. +infinity for blocked cells and cells that cannot
/// reach a goal; goals that are blocked or out of bounds are ignored (with no
/// usable goal the whole field is +infinity).
[[nodiscard]] GridDistanceField grid_dijkstra(const OccupancyGrid2D& grid, std::span<const Cell2> goals,
                                              Connectivity connectivity = Connectivity::Eight);
[[nodiscard]] GridDistanceField grid_dijkstra(const OccupancyGrid2D& grid, Cell2 goal,
                                              Connectivity connectivity = Connectivity::Eight);

class ExactGridDistance final : public Heuristic {
 public:
  /// Runs grid_dijkstra(grid, goal, connectivity). Throws std::invalid_argument
  /// unless weight is finite and >= 0.
  ExactGridDistance(const Projection2D& projection, const OccupancyGrid2D& grid, Cell2 goal,
                    Connectivity connectivity = Connectivity::Eight, double weight = 1.0);
  /// Over a precomputed field (which must be a backward distance field for
  /// the flags to be honest; e.g. from grid_dijkstra with several goals).
  ExactGridDistance(const Projection2D& projection, GridDistanceField field, double weight = 1.0);

  /// weight * distance of the projected cell; +infinity when it cannot reach
  /// the goal or lies outside the grid.
  [[nodiscard]] double evaluate(StateId s) const override {
    if (direct_) {
      const std::size_t i = s.value();
      return i < size_ ? h_[i] : std::numeric_limits<double>::infinity();
    }
    const Cell2 c = project_(s);
    if (c.x < 0 || c.y < 0 || c.x >= field_.width() || c.y >= field_.height()) {
      return std::numeric_limits<double>::infinity();
    }
    return h_[static_cast<std::size_t>(c.y) * static_cast<std::size_t>(field_.width()) + static_cast<std::size_t>(c.x)];
  }
  [[nodiscard]] bool admissible() const override { return weight_ <= 1.0; }
  [[nodiscard]] bool consistent() const override { return weight_ <= 1.0; }
  [[nodiscard]] std::string name() const override;

  /// The unweighted distance field.
  [[nodiscard]] const GridDistanceField& field() const noexcept { return field_; }
  [[nodiscard]] double weight() const noexcept { return weight_; }

 private:
  ProjectionView project_;
  GridDistanceField field_;
  double weight_;
  std::vector<double> weighted_;  // weight * field_, only when weight != 1
  const double* h_ = nullptr;     // field_ values or weighted_
  std::size_t size_ = 0;
  bool direct_ = false;  // the projection is the identity on field_'s cell indices
};

}  // namespace mrmha::heuristics
