#pragma once
// DistanceField: a conservative clearance field of a scene's solids (geometry.h), built once per
// scene, immutable, shared read-only by every thread (no per-thread scratch: every query is const
// and allocation-free). It answers "is the ball (centre, radius) clear of every solid?" for the
// sphere models of the robot layer (robot.h, CollisionMode::Spheres) far faster than FCL.
//
// Layout. The bounds of all solids, grown by `padding` on every side, are cut into cubic cells of
// edge `cell` (default 0.2 m), in x-fastest order. Each cell stores
//   lower   a lower bound of the unsigned distance to the solids of every point in the cell,
//   rest    the same bound for the solids not in the cell's list (>= near),
//   list    the solids that may come within `near` of the cell (the near list).
// Near geometry the answer is then exact (analytic point-to-box and point-to-cylinder distances
// of the listed solids), away from it one comparison decides.
//
// The distance function. d(x) = min_i sd_i(x), sd_i the exact signed distance to solid i (negative
// inside). Every sd_i is 1-Lipschitz (|sd_i(x) - sd_i(y)| <= |x - y|), hence so is d, and outside
// every solid d(x) is the Euclidean distance from x to their union.
//
// Build. For the centre c of each cell, h = sqrt(3) cell / 2 its half diagonal (every point p of the
// cell has |p - c| <= h): only solids whose bounds come within `reach` of c are evaluated (any other
// has sd_i(c) >= dist(c, bounds_i) > reach); solid i joins the near list when sd_i(c) <= h + near.
//   lower = min(reach, min_i sd_i(c)) - h,   rest = min(reach, min_{i not listed} sd_i(c)) - h,
// stored as float rounded towards -infinity.
//
// Conservative margin (the proof). For p in the cell and any solid i: sd_i(p) >= sd_i(c) - |p - c|
// >= sd_i(c) - h (Lipschitz), so d(p) >= lower and, for the unlisted solids, sd_i(p) >= rest >= near.
// sphere_free(p, r) with R = r + margin:
//   1. lower > R:                        d(p) > R: the ball of radius R is clear of every solid.
//   2. else, every listed solid has the exact sd_i(p) > R, and rest > R: clear as well.
//   3. otherwise "not shown free" (false).
// So sphere_free() never answers true where a solid intersects or touches the ball of radius
// r + margin. When R < near, case 2's `rest > R` always holds (rest >= near), and the answer is
// exact: false means some solid truly comes within R of p. For larger balls a false may be
// conservative. `margin` (1 mm) keeps the answer conservative against FCL, which reports
// touching boxes (and contacts within its GJK tolerance) as colliding.
// Outside the grid: d(p) >= dist(p, bounds of all solids) (every solid lies inside them), which
// exceeds `padding`; when that does not decide (R >= padding), every solid is evaluated exactly.
//
// Boxes (box_free(pose, half): the footstep and crawl volumes, docs/footsteps.md). B is the box of
// half extents `half` at `pose` (a rigid transform), m = margin; box_free() is true only when every
// solid is farther than m from B. In order:
//   1. the cell of B's centre c: lower > |half| + m clears B (every p in B has |p - c| <= |half|, so
//      d(p) >= d(c) - |half| >= lower - |half| > m);
//   2. B's world bounds wholly outside the grid along an axis: every point of B is outside the grid,
//      hence farther than padding from every solid (padding > m; else every solid is tested, 4.);
//   3. the cells under B's world bounds (grown by m + 1e-9 so that rounding in the indexing cannot
//      drop a cell), in bricks of 4 x 4 x 1 cells that store their cells' least `lower`: a brick
//      whose least lower > m is skipped (each of its cells would be); a cell with lower > m is
//      skipped; a cell with rest <= m answers false; the listed solids of the others, each once,
//      go to 4.;
//   4. solid i against B by separating axes: B is clear of it when, along some unit axis u, their
//      projections are more than m + 1e-9 apart (then so is every point pair: |x - y| >= |u.(x - y)|;
//      the 1e-9 covers the rounding of the projections). Axes tried: box vs box, the 15 axes of the
//      separating axis theorem (both boxes' face normals, their pairwise crosses when not parallel);
//      box vs cylinder (axis a, radius r, half length h; its projection radius h |u.a| +
//      r sqrt(1 - (u.a)^2)), B's face normals, a, the crosses of a with B's axes, the directions from
//      the cylinder's centre to c (whole and perpendicular to a), and the direction between the
//      nearest points of B and of the axis segment (four rounds of alternating projections). Any
//      separating axis found is a proof; an axis missed only costs a false rejection (measured in
//      docs/footsteps.md: nearly all of them are boxes within m of a solid).
// Why 3. and 4. are conservative: suppose some solid S_i comes within m of B: there are p in B and
// x in S_i with |p - x| <= m, so sd_i(p) <= m. p lies in B's bounds and (by 2.) in a visited cell C
// (outside the grid sd_i(p) >= padding > m). lower(C) <= sd_i(p) <= m (the bound, stored rounded
// down), so neither C nor its brick (least lower <= lower(C)) is skipped; if i is not in C's list,
// rest(C) <= sd_i(p) <= m and the answer is false; if it is, no axis separates B and S_i by more
// than m (|p - x| <= m) and the answer is false. So box_free() is true only when every solid is
// farther than m from B, and FCL (which reports touching as a contact) finds no contact there.
// A non-finite pose or half extent is never free; a half extent <= 0 on some axis is an empty box
// (the callers' convention: footstep boxes with no extent hit nothing) and is free.
//
// Memory: 16 bytes a cell plus 4 bytes a near-list entry plus the solids, and 4 bytes a brick (16
// cells); memory_bytes() says how much (industrial.yaml at 0.2 m: docs/robot.md).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/geometry.h"

namespace mrmha::world {

class CollisionWorld;

struct DistanceFieldOptions {
  double cell = 0.2;     // cell edge, metres
  double near = 0.25;    // balls below this radius (+ margin) are decided exactly near geometry
  double reach = 1.0;    // distances beyond this are only known to be beyond it; >= near + half diagonal
  double padding = 0.5;  // the grid extends this far beyond the solids' bounds
  double margin = 1e-3;  // a ball is free only with this much clearance
  std::size_t max_cells = std::size_t{1} << 23;  // 8.4 M cells (134 MB); larger grids throw std::invalid_argument
};

class DistanceField {
 public:
  /// An empty field (every ball free).
  DistanceField() = default;
  /// Builds the field of `solids` (validated ones: e.g. CollisionWorld::solids()). Throws
  /// std::invalid_argument for bad options (non-finite, cell <= 0, reach < near + half diagonal)
  /// or more than max_cells cells.
  explicit DistanceField(std::span<const Solid> solids, const DistanceFieldOptions& options = {});
  explicit DistanceField(const CollisionWorld& world, const DistanceFieldOptions& options = {});

  /// True only when the ball of radius `radius` + margin about `centre` is clear of every solid
  /// (see the header comment for the proof). `radius` >= 0; a non-finite centre is never free.
  [[nodiscard]] bool sphere_free(const Eigen::Vector3d& centre, double radius) const;
  /// True only when every solid is farther than margin from the box of half extents `half` at
  /// `pose` (proof in the header comment). A half extent <= 0: an empty box, free.
  [[nodiscard]] bool box_free(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) const;
  /// A lower bound of the distance from `p` to the solids (<= 0 inside or near one; exact
  /// evaluation of the listed solids near geometry).
  [[nodiscard]] double distance_lower_bound(const Eigen::Vector3d& p) const;

  [[nodiscard]] const DistanceFieldOptions& options() const noexcept { return options_; }
  [[nodiscard]] Eigen::Vector3i dims() const noexcept { return dims_; }
  [[nodiscard]] std::size_t cell_count() const noexcept { return cells_.size(); }
  /// Cells with a non-empty near list, and the total length of the lists.
  [[nodiscard]] std::size_t near_cell_count() const noexcept { return near_cells_; }
  [[nodiscard]] std::size_t list_entries() const noexcept { return lists_.size(); }
  [[nodiscard]] std::size_t solid_count() const noexcept { return solids_.size(); }
  /// Bytes held by the field's arrays.
  [[nodiscard]] std::size_t memory_bytes() const noexcept;
  /// The grid's box (the solids' bounds grown by padding; empty for an empty field).
  [[nodiscard]] Eigen::AlignedBox3d grid_bounds() const noexcept { return grid_; }

  /// One solid as the field evaluates it: world-to-local rotation and the centre, half extents
  /// (box) or (radius, radius, half length) (cylinder, axis local z).
  struct FieldSolid {
    Eigen::Matrix3d to_local = Eigen::Matrix3d::Identity();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    std::uint32_t cylinder = 0;  // 0: box, 1: cylinder
    [[nodiscard]] double signed_distance(const Eigen::Vector3d& p) const;
  };
  struct Cell {
    float lower = 0.0F;
    float rest = 0.0F;
    std::uint32_t first = 0;  // into lists_
    std::uint32_t count = 0;
  };

  // The raw arrays, for the cache (distance_field_cache.h) and tests.
  [[nodiscard]] std::span<const FieldSolid> field_solids() const noexcept { return solids_; }
  [[nodiscard]] std::span<const Cell> cells() const noexcept { return cells_; }
  [[nodiscard]] std::span<const std::uint32_t> lists() const noexcept { return lists_; }
  /// Reassembles a field from raw arrays (the cache); checks every index and size and throws
  /// std::invalid_argument when they do not fit together.
  static DistanceField from_parts(const DistanceFieldOptions& options, const Eigen::AlignedBox3d& grid,
                                  const Eigen::Vector3i& dims, std::vector<FieldSolid> solids, std::vector<Cell> cells,
                                  std::vector<std::uint32_t> lists);

 private:
  [[nodiscard]] bool exterior_free(const Eigen::Vector3d& p, double r) const;
  /// Whether solid `i` is shown farther than `m` from the box (rotation `axes` (columns: the
  /// box's axes in the world), centre, half extents) along one of the tested axes.
  [[nodiscard]] bool box_separated(std::uint32_t i, const Eigen::Matrix3d& axes, const Eigen::Vector3d& centre,
                                   const Eigen::Vector3d& half, double m) const;
  /// Index of the cell holding p, or -1 outside the grid.
  [[nodiscard]] std::ptrdiff_t locate(const Eigen::Vector3d& p) const;

  DistanceFieldOptions options_;
  Eigen::AlignedBox3d grid_;    // empty: no solids
  Eigen::AlignedBox3d bounds_;  // of the solids
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  double inv_cell_ = 0.0;
  std::vector<FieldSolid> solids_;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> lists_;
  std::size_t near_cells_ = 0;
  /// Bricks of kBrick x kBrick x 1 cells (x fastest): the least `lower` of their cells, so that box_free()
  /// skips a brick of cells clear by more than the margin in one comparison. One cell high: a brick
  /// reaching down to the floor would never be clear. Derived from cells_ (not cached).
  static constexpr int kBrick = 4;
  void build_bricks();
  Eigen::Vector3i brick_dims_ = Eigen::Vector3i::Zero();
  std::vector<float> brick_lower_;
};

}  // namespace mrmha::world
