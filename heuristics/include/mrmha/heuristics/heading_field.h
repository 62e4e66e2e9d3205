#pragma once
// HeadingField: a heading-aware guiding field for a walking robot on one floor (issue 16, point 5): the cost
// of walking from a stance pose (x, y, heading) to the goal pose, with the body's footprint at each heading.
// Definitions, the costs and the measurements: docs/heuristics.md, "HeadingField".
//
// Nodes: cells of edge `resolution` over the scene's x-y bounds (a cell centre on the goal's x-y) times
// `headings` headings (heading k = 2 pi k / headings). A node is free when the floor is under its cell
// centre (a standable voxel whose floor lies in [floor_z - voxel, floor_z + step_height], floor_z the goal's
// height) and the footprints at its heading are clear of the scene's voxels (edge `voxel`): the body
// rectangle (body_min..body_max in x-y, widened sideways by `sway` on both sides) of the occupied voxels in
// the height band [floor_z + body_min.z, floor_z + body_max.z], and the legs' rectangle of those in
// [floor_z + step_height, floor_z + body_min.z] (what a step cannot step over). A voxel counts by its
// centre, the rectangles grown by half a voxel (about exact along the rectangles' faces; an approximation,
// the field is a guide, not a proof). Voxels outside the scene's bounds are free (the body may reach over
// a floor's edge).
// Moves between free nodes: translations to the 16 cells around (the 8 neighbours and the 8 knight's moves),
// heading unchanged, costing |d| x c(a), a the angle between the move and the heading and c(a) =
// hypot(c_x cos a, sideways sin a) with c_x = forward when cos a >= 0, else backward; in-place turns to a
// neighbouring heading costing turn x 2 pi / headings, where the footprint at the half-way angle is clear too
// (the swept footprint, approximately). D = Dijkstra from the goal's nodes: its own cell and nearest heading
// (D = 0, even when its footprint is not shown clear) and the free nodes of the cells within tolerance_xy at
// headings within tolerance_yaw, seeded with forward x their distance to the goal + turn x their angle to its
// yaw, so that the field has no plateau about the goal and falls all the way to its pose.
// at(x, y, yaw): the trilinear interpolation of D over the 8 nodes around (two cells in x and y, two
// headings); when one of them is infinite, the least finite D + forward x the distance to the cell centre +
// turn x the angle to the heading over them; when none is finite, the least D + forward x the distance + turn x
// the angle over every heading of the nearest cell and the 8 around it (a pose whose footprint the field shows
// blocked: the cheapest turn to a free heading); +inf when none is finite (or off the grid).
// Informed, NOT admissible. Thread safety: immutable after construction, const members safe from any thread.
// Errors: std::invalid_argument for invalid options, a goal off the grid; FieldTimeout past the deadline.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mrmha/heuristics/distance_field.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::heuristics {

struct HeadingFieldOptions {
  double resolution = 0.1;  // x-y cell edge of the nodes, metres
  double voxel = 0.05;      // voxel edge of the obstacle grid, metres
  int headings = 16;        // headings per full turn (at most 32)
  // The body box in the stance frame (x forward, y left, origin between the soles on the floor; z above it).
  Eigen::Vector3d body_min{-0.45, -0.41, 0.5};
  Eigen::Vector3d body_max{0.45, 0.41, 1.9};
  double sway = 0.13;  // the body box widened by this to both sides (the weight shift onto either foot)
  // The legs' rectangle in the stance frame (x-y), from step_height up to body_min.z.
  Eigen::Vector2d legs_min{-0.13, -0.25};
  Eigen::Vector2d legs_max{0.13, 0.25};
  double step_height = 0.22;  // obstacles below this above the floor are stepped over or onto
  // Costs (per metre moved; turn: per radian turned).
  double forward = 2.0;
  double backward = 3.2;
  double sideways = 5.6;
  double turn = 1.0;
  double tolerance_xy = 0.25;  // the goal's nodes: cells within this of the goal ...
  double tolerance_yaw = 0.5;  // ... at headings within this of its yaw
  /// Largest number of nodes (cells x headings): past it the resolution is doubled until they fit.
  std::size_t max_nodes = std::size_t{1} << 23;
  std::chrono::steady_clock::time_point deadline = kNoFieldDeadline;  // FieldTimeout beyond it
  FieldProgress progress;                                             // reports of a long build
  double progress_seconds = kFieldProgressSeconds;                    // between two reports
};

class HeadingField {
 public:
  /// Builds the field of the goal pose (goal: a point on its floor, yaw its heading) in `scene`, whose support
  /// surfaces are `surfaces`.
  HeadingField(const world::Scene& scene, const world::SupportSurfaces& surfaces, const Eigen::Vector3d& goal,
               double goal_yaw, HeadingFieldOptions options = {});

  /// Whether a stance at `p` (its midpoint, z: the higher sole's height) is on the field's floor: inside the
  /// grid and at a height in [floor_z - voxel, floor_z + step_height].
  [[nodiscard]] bool covers(const Eigen::Vector3d& p) const noexcept;
  /// The interpolated cost to the goal (see the header comment); +inf when none.
  [[nodiscard]] double at(double x, double y, double yaw) const noexcept;
  /// D of a node (cell ix, iy; heading k); +inf when not free or unreachable.
  [[nodiscard]] double node(int ix, int iy, int k) const noexcept;
  /// Whether a node is free (its footprint clear, the floor under it).
  [[nodiscard]] bool free(int ix, int iy, int k) const noexcept;
  /// The cell holding (x, y); false outside the grid.
  [[nodiscard]] bool cell(double x, double y, int& ix, int& iy) const noexcept;

  [[nodiscard]] const HeadingFieldOptions& options() const noexcept { return options_; }
  /// The resolution used (options().resolution, doubled while the nodes exceeded max_nodes).
  [[nodiscard]] double resolution() const noexcept { return r_; }
  [[nodiscard]] double floor_z() const noexcept { return floor_z_; }
  [[nodiscard]] int nx() const noexcept { return nx_; }
  [[nodiscard]] int ny() const noexcept { return ny_; }
  [[nodiscard]] std::size_t node_count() const noexcept { return dist_.size(); }
  [[nodiscard]] std::size_t free_count() const noexcept;
  [[nodiscard]] std::size_t reachable_count() const noexcept;
  /// Bytes held by the field (the distances and the free masks).
  [[nodiscard]] std::size_t memory_bytes() const noexcept;
  /// The largest number of bytes the build held at once (the voxel grid, the maps, the heap included).
  [[nodiscard]] std::size_t build_peak_bytes() const noexcept { return peak_bytes_; }
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }

 private:
  [[nodiscard]] std::size_t index(int ix, int iy, int k) const noexcept {
    return (static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix)) *
               static_cast<std::size_t>(options_.headings) +
           static_cast<std::size_t>(k);
  }

  HeadingFieldOptions options_;
  double r_ = 0.1;
  double floor_z_ = 0.0;
  Eigen::Vector2d origin_{0.0, 0.0};  // corner of cell (0, 0)
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint64_t> blocked_;  // [cell] bit a: the footprint at angle a pi / headings is not clear
  std::vector<std::uint8_t> floor_;     // [cell] the floor is under its centre
  std::vector<float> dist_;             // [node]
  std::size_t peak_bytes_ = 0;
  double build_seconds_ = 0.0;
};

}  // namespace mrmha::heuristics
