#include "mrmha/grid/grid_graph.h"

#include <array>
#include <bit>
#include <stdexcept>
#include <utility>

namespace mrmha::grid {

using heuristics::kGridMoves;

GridGraph::GridGraph(OccupancyGrid2D grid, Connectivity connectivity)
    : grid_(std::move(grid)),
      connectivity_(connectivity),
      width_u_(static_cast<StateId::value_type>(grid_.width() > 0 ? grid_.width() : 1)) {
  // OccupancyGrid2D already guarantees fewer than 2^32 - 1 cells, so every
  // cell index is a valid StateId.
  const std::int64_t w = grid_.width();
  for (std::size_t k = 0; k < kGridMoves.size(); ++k) {
    const std::int64_t delta = static_cast<std::int64_t>(kGridMoves[k].dy) * w + kGridMoves[k].dx;
    offsets_[k] = static_cast<StateId::value_type>(delta);  // modulo 2^32: s + offset wraps to s + delta
    costs_[k] = kGridMoves[k].cost;
  }
  const std::size_t moves = heuristics::move_count(connectivity_);
  masks_.assign(grid_.size(), 0);
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    if (!grid_.passable_at(i)) continue;
    const Cell2 c = grid_.cell(i);
    unsigned m = 0;
    for (std::size_t k = 0; k < moves; ++k) {
      if (heuristics::move_allowed(grid_, c, kGridMoves[k])) m |= 1u << k;
    }
    masks_[i] = static_cast<std::uint8_t>(m);
  }
}

void GridGraph::successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const {
  if (s.value() >= masks_.size()) return;
  unsigned m = masks_[s.value()];
  // One size change instead of a capacity check per edge.
  const std::size_t first = out.size();
  // Bit count from a table: std::popcount compiles to a libgcc call without -mpopcnt.
  static constexpr auto kBits = [] {
    std::array<std::uint8_t, 256> t{};
    for (unsigned i = 0; i < 256; ++i) t[i] = static_cast<std::uint8_t>(std::popcount(i));
    return t;
  }();
  out.resize(first + kBits[m]);
  Edge* e = out.data() + first;
  while (m != 0) {
    const auto k = static_cast<unsigned>(std::countr_zero(m));
    m &= m - 1;
    *e++ = Edge{StateId{s.value() + offsets_[k]}, costs_[k]};
  }
}

std::string GridGraph::describe(StateId s) const {
  if (s.value() >= grid_.size()) return "invalid grid state " + std::to_string(s.value());
  const Cell2 c = cell_of(s);
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict, PR 105329) on "(" + std::to_string(...).
  std::string out = "(";
  out += std::to_string(c.x);
  out += ", ";
  out += std::to_string(c.y);
  out += ')';
  return out;
}

}  // namespace mrmha::grid
