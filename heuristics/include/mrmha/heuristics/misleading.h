#pragma once
// MisleadingHeuristic: a deliberately bad heuristic for testing that MHA*
// keeps its suboptimality bound whatever its inadmissible heuristics do.
//
//   h(c) = max(0, scale * octile(c, goal) - sum_i depression_i(c))
//   depression_i(c) = depth_i * max(0, 1 - euclid(c, well_i) / radius)
//   depth_i = depth_fraction * scale * octile(well_i, goal)
//
// Each "well" is a conical depression around a passable cell; with the
// default depth_fraction = 1 its centre looks exactly like the goal (h = 0),
// and inside the radius h falls toward the centre much faster than the true
// cost does, so a greedy search is drawn into the wells and explores them out
// before it gets anywhere. Wells are placed at seeded-random passable cells,
// by default only among the cells at least half the largest octile distance
// away from the goal (FarFromGoal), where they mislead the most.
//
// Deterministic: the same grid, goal and options give the same wells on every
// platform (own SplitMix64 generator, no std:: distributions). Values are
// tabulated per cell in the constructor; evaluate() is one lookup.
// Flags: neither admissible nor consistent (the tests find edges where it is
// inconsistent on every map they use). h(goal) = 0 always.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mrmha/engine/heuristic.h"
#include "mrmha/heuristics/occupancy_grid.h"
#include "mrmha/heuristics/projection.h"

namespace mrmha::heuristics {

enum class WellPlacement : std::uint8_t {
  Random,      // any passable cell
  FarFromGoal  // passable cells with octile(c, goal) >= half the largest such distance
};

struct MisleadingOptions {
  std::uint64_t seed = 1;
  std::int32_t wells = 8;
  /// Radius of a well in cells; <= 0 picks max(4, min(width, height) / 8).
  double radius = 0.0;
  /// Depth of a well as a fraction of its centre's scaled octile distance.
  double depth_fraction = 1.0;
  /// Multiplies the octile part (values > 1 also overestimate everywhere).
  double scale = 1.0;
  WellPlacement placement = WellPlacement::FarFromGoal;
};

class MisleadingHeuristic final : public Heuristic {
 public:
  /// Throws std::invalid_argument for negative wells, or a non-finite or
  /// negative depth_fraction or scale.
  MisleadingHeuristic(const Projection2D& projection, const OccupancyGrid2D& grid, Cell2 goal,
                      MisleadingOptions options = {});

  /// The tabulated value of the projected cell; scale * octile outside the grid.
  [[nodiscard]] double evaluate(StateId s) const override {
    if (direct_) {
      const std::size_t i = s.value();
      if (i < table_.size()) return table_[i];
    }
    return value_at(project_(s));
  }
  [[nodiscard]] bool admissible() const override { return false; }
  [[nodiscard]] bool consistent() const override { return false; }
  [[nodiscard]] std::string name() const override;

  [[nodiscard]] double value_at(Cell2 c) const noexcept;
  [[nodiscard]] const std::vector<Cell2>& wells() const noexcept { return wells_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  [[nodiscard]] const MisleadingOptions& options() const noexcept { return options_; }

 private:
  ProjectionView project_;
  Cell2 goal_;
  MisleadingOptions options_;
  std::int32_t width_;
  std::int32_t height_;
  double radius_;
  std::vector<Cell2> wells_;
  std::vector<double> table_;  // per cell of the grid
  bool direct_ = false;
};

}  // namespace mrmha::heuristics
