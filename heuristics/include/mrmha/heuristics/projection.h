#pragma once
// Projection2D: maps a search state onto a cell of a 2-D grid, so that grid
// heuristics (distance.h, grid_dijkstra.h, misleading.h) apply to any state
// space whose states have a planar position: a grid graph (the identity), the
// pelvis or a foot of a humanoid, a level of a multi-level map, ...
//
// project() is const and thread-safe. The heuristics borrow the projection
// (it must outlive them).

#include <algorithm>
#include <cstdint>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"
#include "mrmha/heuristics/occupancy_grid.h"

namespace mrmha::heuristics {

class Projection2D : private NonCopyable<Projection2D> {
 public:
  virtual ~Projection2D() = default;

  /// The cell state `s` lies in. May be out of the bounds of any grid.
  [[nodiscard]] virtual Cell2 project(StateId s) const = 0;

  /// A fast path: a value w > 0 promises project(s) == (s % w, s / w) for every
  /// state s, i.e. the state ids are the cell indices of a grid of width w
  /// (a grid graph). Heuristics then skip the virtual call and the grid lookup
  /// becomes a direct index. 0 (the default) promises nothing.
  [[nodiscard]] virtual std::int32_t dense_grid_width() const noexcept { return 0; }
};

/// A borrowed projection with the dense_grid_width() fast path resolved once
/// (what the heuristics store). Cheap to copy.
class ProjectionView {
 public:
  explicit ProjectionView(const Projection2D& projection)
      : projection_(&projection),
        dense_width_(static_cast<std::uint32_t>(std::max(projection.dense_grid_width(), 0))) {}

  [[nodiscard]] Cell2 operator()(StateId s) const {
    if (dense_width_ != 0) {
      return Cell2{static_cast<std::int32_t>(s.value() % dense_width_),
                   static_cast<std::int32_t>(s.value() / dense_width_)};
    }
    return projection_->project(s);
  }
  /// The promised dense width, 0 when there is none.
  [[nodiscard]] std::int32_t dense_width() const noexcept { return static_cast<std::int32_t>(dense_width_); }
  [[nodiscard]] const Projection2D& projection() const noexcept { return *projection_; }

 private:
  const Projection2D* projection_;
  std::uint32_t dense_width_;
};

}  // namespace mrmha::heuristics
