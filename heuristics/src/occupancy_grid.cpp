#include "mrmha/heuristics/occupancy_grid.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <utility>

namespace mrmha::heuristics {

namespace {

std::size_t checked_cell_count(std::int32_t width, std::int32_t height) {
  if (width < 0 || height < 0) throw std::invalid_argument("OccupancyGrid2D: negative width or height");
  const auto n = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  if (n >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("OccupancyGrid2D: more than 2^32 - 2 cells");
  }
  return static_cast<std::size_t>(n);
}

bool is_passable_char(char c) noexcept { return c == '.' || c == 'G'; }

}  // namespace

OccupancyGrid2D::OccupancyGrid2D(std::int32_t width, std::int32_t height, bool passable)
    : width_(width), height_(height), cells_(checked_cell_count(width, height), passable ? 1 : 0) {}

OccupancyGrid2D::OccupancyGrid2D(std::int32_t width, std::int32_t height, std::vector<std::uint8_t> cells)
    : width_(width), height_(height), cells_(std::move(cells)) {
  if (cells_.size() != checked_cell_count(width, height)) {
    throw std::invalid_argument("OccupancyGrid2D: cells.size() != width * height");
  }
  for (auto& c : cells_) c = c != 0 ? 1 : 0;
}

OccupancyGrid2D OccupancyGrid2D::from_rows(const std::vector<std::string>& rows) {
  const std::size_t w = rows.empty() ? 0 : rows.front().size();
  if (w > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      rows.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("OccupancyGrid2D::from_rows: too large");
  }
  std::vector<std::uint8_t> cells;
  cells.reserve(w * rows.size());
  for (const std::string& row : rows) {
    if (row.size() != w) throw std::invalid_argument("OccupancyGrid2D::from_rows: rows of different lengths");
    for (char c : row) cells.push_back(is_passable_char(c) ? 1 : 0);
  }
  return OccupancyGrid2D(static_cast<std::int32_t>(w), static_cast<std::int32_t>(rows.size()), std::move(cells));
}

std::size_t OccupancyGrid2D::passable_count() const noexcept {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{1}));
}

bool move_allowed(const OccupancyGrid2D& grid, Cell2 from, const GridMove& m) noexcept {
  if (!grid.passable(from) || !grid.passable(from.x + m.dx, from.y + m.dy)) return false;
  if (m.dx != 0 && m.dy != 0) {
    return grid.passable(from.x + m.dx, from.y) && grid.passable(from.x, from.y + m.dy);
  }
  return true;
}

bool move_between(const OccupancyGrid2D& grid, Cell2 from, Cell2 to, Connectivity connectivity, double* cost) noexcept {
  const std::int64_t dx = static_cast<std::int64_t>(to.x) - from.x;
  const std::int64_t dy = static_cast<std::int64_t>(to.y) - from.y;
  for (std::size_t k = 0; k < move_count(connectivity); ++k) {
    const GridMove& m = kGridMoves[k];
    if (m.dx == dx && m.dy == dy) {
      if (!move_allowed(grid, from, m)) return false;
      if (cost != nullptr) *cost = m.cost;
      return true;
    }
  }
  return false;
}

}  // namespace mrmha::heuristics
