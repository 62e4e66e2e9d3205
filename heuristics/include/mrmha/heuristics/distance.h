#pragma once
// Distance heuristics over a Projection2D: the distance in the plane from the
// projected cell of a state to a goal cell, times a weight.
//
// Flags assume the graph's edges move the projected cell by grid moves at
// Moving AI costs (1 straight, sqrt(2) diagonal, see occupancy_grid.h) or more,
// as a GridGraph does; obstacles only make true distances longer. With weight
// w <= 1:
//   octile     admissible + consistent on 8- and 4-connected grids
//              (it is the exact 8-connected distance without obstacles)
//   euclidean  admissible + consistent on 8- and 4-connected grids
//   manhattan  admissible + consistent on 4-connected grids only; on
//              8-connected grids a diagonal move costs sqrt(2) < 2, so it is
//              neither (its flags say so)
// A weight w > 1 makes every one of them inadmissible and inconsistent (flags
// false). Values are exact up to floating-point rounding (an ulp or so), which
// consistency checks should allow for.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "mrmha/engine/heuristic.h"
#include "mrmha/heuristics/occupancy_grid.h"
#include "mrmha/heuristics/projection.h"

namespace mrmha::heuristics {

/// max(dx, dy) + (sqrt(2) - 1) * min(dx, dy): the 8-connected distance on an empty grid.
[[nodiscard]] inline double octile_distance(Cell2 a, Cell2 b) noexcept {
  const double dx = std::abs(static_cast<double>(a.x) - static_cast<double>(b.x));
  const double dy = std::abs(static_cast<double>(a.y) - static_cast<double>(b.y));
  return std::max(dx, dy) + (kDiagonalCost - 1.0) * std::min(dx, dy);
}

[[nodiscard]] inline double euclidean_distance(Cell2 a, Cell2 b) noexcept {
  const double dx = static_cast<double>(a.x) - static_cast<double>(b.x);
  const double dy = static_cast<double>(a.y) - static_cast<double>(b.y);
  return std::sqrt(dx * dx + dy * dy);
}

[[nodiscard]] inline double manhattan_distance(Cell2 a, Cell2 b) noexcept {
  return std::abs(static_cast<double>(a.x) - static_cast<double>(b.x)) +
         std::abs(static_cast<double>(a.y) - static_cast<double>(b.y));
}

/// Shared state of the distance heuristics: the projection, the goal cell, the weight.
class PlanarDistanceHeuristic : public Heuristic {
 public:
  /// Throws std::invalid_argument unless weight is finite and >= 0.
  PlanarDistanceHeuristic(const Projection2D& projection, Cell2 goal, double weight);

  [[nodiscard]] Cell2 goal() const noexcept { return goal_; }
  [[nodiscard]] double weight() const noexcept { return weight_; }

 protected:
  /// "base" or "base(w=W)".
  [[nodiscard]] std::string weighted_name(const char* base) const;

  ProjectionView project_;
  Cell2 goal_;
  double weight_;
};

class OctileDistance final : public PlanarDistanceHeuristic {
 public:
  OctileDistance(const Projection2D& projection, Cell2 goal, double weight = 1.0)
      : PlanarDistanceHeuristic(projection, goal, weight) {}

  [[nodiscard]] double evaluate(StateId s) const override { return weight_ * octile_distance(project_(s), goal_); }
  [[nodiscard]] bool admissible() const override { return weight_ <= 1.0; }
  [[nodiscard]] bool consistent() const override { return weight_ <= 1.0; }
  [[nodiscard]] std::string name() const override { return weighted_name("octile"); }
};

class EuclideanDistance final : public PlanarDistanceHeuristic {
 public:
  EuclideanDistance(const Projection2D& projection, Cell2 goal, double weight = 1.0)
      : PlanarDistanceHeuristic(projection, goal, weight) {}

  [[nodiscard]] double evaluate(StateId s) const override { return weight_ * euclidean_distance(project_(s), goal_); }
  [[nodiscard]] bool admissible() const override { return weight_ <= 1.0; }
  [[nodiscard]] bool consistent() const override { return weight_ <= 1.0; }
  [[nodiscard]] std::string name() const override { return weighted_name("euclidean"); }
};

class ManhattanDistance final : public PlanarDistanceHeuristic {
 public:
  /// `connectivity` is that of the graph searched; it decides the flags.
  ManhattanDistance(const Projection2D& projection, Cell2 goal, Connectivity connectivity, double weight = 1.0)
      : PlanarDistanceHeuristic(projection, goal, weight), connectivity_(connectivity) {}

  [[nodiscard]] double evaluate(StateId s) const override { return weight_ * manhattan_distance(project_(s), goal_); }
  [[nodiscard]] bool admissible() const override { return connectivity_ == Connectivity::Four && weight_ <= 1.0; }
  [[nodiscard]] bool consistent() const override { return connectivity_ == Connectivity::Four && weight_ <= 1.0; }
  [[nodiscard]] std::string name() const override { return weighted_name("manhattan"); }
  [[nodiscard]] Connectivity connectivity() const noexcept { return connectivity_; }

 private:
  Connectivity connectivity_;
};

}  // namespace mrmha::heuristics
