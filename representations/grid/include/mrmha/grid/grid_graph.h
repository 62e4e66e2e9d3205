#pragma once
// GridGraph: the state space of 2-D grid path finding over an OccupancyGrid2D
// (4- or 8-connected, Moving AI move rules, see heuristics/occupancy_grid.h).
//
// States are cells: StateId = cell index y * width + x, for every cell, so ids
// are dense and state_capacity() = width * height. A grid is its own perfect
// registry: no StateRegistry, no hashing, and an id never needs looking up.
// Blocked cells have ids too but are not valid states and have no successors.
//
// Successor generation is table driven: the constructor stores, per cell, a
// bit mask of the moves allowed from it (both ends passable, no corner
// cutting for diagonals), and per move the id offset and cost. successors()
// walks the set bits; no bounds checks, no division, no allocation (beyond
// the caller's vector growing to 8 once).
//
// The graph is also its own Projection2D (identity; dense_grid_width() is the
// width), so the heuristics of mrmha::heuristics apply directly and take their
// fast path. Thread-safe: nothing is mutable after construction.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/state_id.h"
#include "mrmha/heuristics/occupancy_grid.h"
#include "mrmha/heuristics/projection.h"

namespace mrmha::grid {

using heuristics::Cell2;
using heuristics::Connectivity;
using heuristics::OccupancyGrid2D;

class GridGraph final : public Graph, public heuristics::Projection2D {
 public:
  explicit GridGraph(OccupancyGrid2D grid, Connectivity connectivity = Connectivity::Eight);

  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::size_t state_capacity() const override { return grid_.size(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override {
    return s.value() < grid_.size() && grid_.passable_at(s.value());
  }
  [[nodiscard]] double min_edge_cost() const override { return 1.0; }
  /// "(x, y)"; "invalid grid state N" for ids out of range.
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] Cell2 project(StateId s) const override { return cell_of(s); }
  [[nodiscard]] std::int32_t dense_grid_width() const noexcept override { return grid_.width(); }

  /// The id of cell (x, y), StateId::invalid() when out of bounds (blocked
  /// cells have ids; check is_valid_state).
  [[nodiscard]] StateId state_of(std::int32_t x, std::int32_t y) const noexcept {
    return grid_.in_bounds(x, y) ? StateId{static_cast<StateId::value_type>(grid_.index(x, y))} : StateId::invalid();
  }
  [[nodiscard]] StateId state_of(Cell2 c) const noexcept { return state_of(c.x, c.y); }
  /// The cell of `s`. Precondition: s.value() < state_capacity().
  [[nodiscard]] Cell2 cell_of(StateId s) const noexcept {
    return Cell2{static_cast<std::int32_t>(s.value() % width_u_), static_cast<std::int32_t>(s.value() / width_u_)};
  }

  /// The same successors as successors(), to a callable f(StateId to, double
  /// cost), for callers that know the concrete type (no virtual call, no vector).
  template <class F>
  void for_each_successor(StateId s, F&& f) const {
    if (s.value() >= masks_.size()) return;
    unsigned m = masks_[s.value()];
    while (m != 0) {
      const auto k = static_cast<unsigned>(std::countr_zero(m));
      m &= m - 1;
      f(StateId{s.value() + offsets_[k]}, costs_[k]);
    }
  }

  /// Bit k set: move heuristics::kGridMoves[k] is allowed from `s`. 0 for
  /// blocked cells and ids out of range.
  [[nodiscard]] std::uint8_t move_mask(StateId s) const noexcept {
    return s.value() < masks_.size() ? masks_[s.value()] : std::uint8_t{0};
  }

  [[nodiscard]] const OccupancyGrid2D& grid() const noexcept { return grid_; }
  [[nodiscard]] Connectivity connectivity() const noexcept { return connectivity_; }
  [[nodiscard]] std::int32_t width() const noexcept { return grid_.width(); }
  [[nodiscard]] std::int32_t height() const noexcept { return grid_.height(); }

 private:
  OccupancyGrid2D grid_;
  Connectivity connectivity_;
  StateId::value_type width_u_;
  std::vector<std::uint8_t> masks_;               // per cell
  std::array<StateId::value_type, 8> offsets_{};  // id delta of move k, modulo 2^32
  std::array<double, 8> costs_{};
};

}  // namespace mrmha::grid
