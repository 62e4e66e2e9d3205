#pragma once
// OccupancyGrid2D: a rectangular grid of passable / blocked cells, and the
// move rules of 4- and 8-connected grid path finding.
//
// Cells are addressed by (x, y), x the column and y the row, both from 0 at
// the top-left (the Moving AI convention); index(x, y) = y * width + x.
//
// Move rules (Moving AI's, see data/movingai/README.md):
//  * Connectivity::Four: the 4 orthogonal moves, cost 1.
//  * Connectivity::Eight: additionally the 4 diagonal moves, cost sqrt(2). A
//    diagonal move needs both orthogonal neighbours it passes between to be
//    passable (no corner cutting, no squeezing between two blocked cells).
//  * Both ends of a move must be in bounds and passable.
// The rules are symmetric: a move a -> b is allowed iff b -> a is, at the same
// cost. Backward searches (grid_dijkstra.h) rely on that.

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace mrmha::heuristics {

struct Cell2 {
  std::int32_t x = 0;
  std::int32_t y = 0;

  friend constexpr bool operator==(const Cell2&, const Cell2&) = default;
};

enum class Connectivity : std::uint8_t { Four, Eight };

[[nodiscard]] constexpr const char* to_string(Connectivity c) noexcept {
  return c == Connectivity::Four ? "4-connected" : "8-connected";
}

/// Cost of a diagonal move.
inline constexpr double kDiagonalCost = std::numbers::sqrt2;

/// One of the 8 grid moves. Moves 0..3 are orthogonal, 4..7 diagonal; a
/// diagonal move k passes between the orthogonal moves side_a and side_b
/// (both must be allowed for it to be allowed). Orthogonal moves have
/// side_a == side_b == -1.
struct GridMove {
  std::int32_t dx;
  std::int32_t dy;
  double cost;
  std::int32_t side_a;
  std::int32_t side_b;
};

/// The move table, in the fixed order successors are generated in:
/// W, E, N, S, NW, NE, SW, SE (N is y - 1).
inline constexpr std::array<GridMove, 8> kGridMoves{{
    {-1, 0, 1.0, -1, -1},
    {1, 0, 1.0, -1, -1},
    {0, -1, 1.0, -1, -1},
    {0, 1, 1.0, -1, -1},
    {-1, -1, kDiagonalCost, 0, 2},
    {1, -1, kDiagonalCost, 1, 2},
    {-1, 1, kDiagonalCost, 0, 3},
    {1, 1, kDiagonalCost, 1, 3},
}};

/// Number of moves of kGridMoves used by a connectivity (a prefix).
[[nodiscard]] constexpr std::size_t move_count(Connectivity c) noexcept { return c == Connectivity::Four ? 4 : 8; }

class OccupancyGrid2D {
 public:
  /// An empty 0 x 0 grid.
  OccupancyGrid2D() = default;
  /// A width x height grid, every cell passable (or every cell blocked).
  /// Throws std::invalid_argument for negative sizes or more than 2^32 - 1 cells.
  OccupancyGrid2D(std::int32_t width, std::int32_t height, bool passable = true);
  /// From explicit cells: cells[index(x, y)] != 0 means passable.
  /// Throws std::invalid_argument when cells.size() != width * height.
  OccupancyGrid2D(std::int32_t width, std::int32_t height, std::vector<std::uint8_t> cells);

  /// From rows of characters ('.' or 'G' passable, anything else blocked);
  /// all rows must have the same length. Handy for tests and small examples.
  [[nodiscard]] static OccupancyGrid2D from_rows(const std::vector<std::string>& rows);

  [[nodiscard]] std::int32_t width() const noexcept { return width_; }
  [[nodiscard]] std::int32_t height() const noexcept { return height_; }
  /// width * height.
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }

  [[nodiscard]] bool in_bounds(std::int32_t x, std::int32_t y) const noexcept {
    return x >= 0 && y >= 0 && x < width_ && y < height_;
  }
  [[nodiscard]] bool in_bounds(Cell2 c) const noexcept { return in_bounds(c.x, c.y); }

  /// y * width + x. Precondition: in_bounds(x, y).
  [[nodiscard]] std::size_t index(std::int32_t x, std::int32_t y) const noexcept {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  [[nodiscard]] std::size_t index(Cell2 c) const noexcept { return index(c.x, c.y); }
  /// Inverse of index(). Precondition: i < size().
  [[nodiscard]] Cell2 cell(std::size_t i) const noexcept {
    const auto w = static_cast<std::size_t>(width_);
    return Cell2{static_cast<std::int32_t>(i % w), static_cast<std::int32_t>(i / w)};
  }

  /// False for cells out of bounds.
  [[nodiscard]] bool passable(std::int32_t x, std::int32_t y) const noexcept {
    return in_bounds(x, y) && cells_[index(x, y)] != 0;
  }
  [[nodiscard]] bool passable(Cell2 c) const noexcept { return passable(c.x, c.y); }
  /// Precondition: i < size().
  [[nodiscard]] bool passable_at(std::size_t i) const noexcept { return cells_[i] != 0; }

  /// Precondition: in_bounds(x, y).
  void set_passable(std::int32_t x, std::int32_t y, bool passable) noexcept { cells_[index(x, y)] = passable ? 1 : 0; }

  /// The cells, row-major, 1 = passable, 0 = blocked.
  [[nodiscard]] const std::vector<std::uint8_t>& cells() const noexcept { return cells_; }
  [[nodiscard]] std::size_t passable_count() const noexcept;

  friend bool operator==(const OccupancyGrid2D&, const OccupancyGrid2D&) = default;

 private:
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::vector<std::uint8_t> cells_;
};

/// Whether the move `m` from `from` is allowed under the rules above (the
/// reference implementation; graphs precompute it, tests compare against it).
[[nodiscard]] bool move_allowed(const OccupancyGrid2D& grid, Cell2 from, const GridMove& m) noexcept;

/// Whether `from` -> `to` is one allowed move of `connectivity` (adjacent,
/// distinct, both passable, no corner cutting). Writes its cost to *cost.
[[nodiscard]] bool move_between(const OccupancyGrid2D& grid, Cell2 from, Cell2 to, Connectivity connectivity,
                                double* cost = nullptr) noexcept;

}  // namespace mrmha::heuristics
