#pragma once
// Distance fields to a goal for the footstep heuristics (thesis 2.5.3): the
// distance a foot still has to travel from a foot point to the goal.
//
// A foot point is the sole centre of a foot standing on a support surface:
// (x, y, z) with z the height of that surface (FootPose::position()).
//
// AnchorField: the basis of the anchor (admissible, consistent) heuristic.
//   Nodes are the cells of edge r (options.resolution) over the support
//   surfaces' bounds: cell(p) = floor((p + (0, 0, r/2) - origin) / r), so a
//   point on a surface lands in the cell just above it. A cell is a node when
//   some point of some support surface rectangle (world::SupportSurfaces::
//   surfaces(), including parts covered by other solids: a superset) maps to
//   it. Two nodes u, v are joined when |c(u) - c(v)| <= max_hop + sqrt(3) r
//   and |c(u).z - c(v).z| <= max_rise + r (c = cell centre), with weight
//   |c(u) - c(v)|. Obstacles between nodes are ignored on purpose: a step may
//   pass over them (a pipe, a low crate edge), and ignoring them keeps the
//   field a lower bound of any path of steps. Ladders are not part of the
//   graph: it only joins support surfaces by steps. D = Dijkstra from the
//   goal's node (D = 0 there).
//
//   Guarantee (proved, and checked by tests/footstep/test_distance_field.cpp):
//   for any two foot points p, q on support surfaces with |p - q| <= max_hop
//   and |p.z - q.z| <= max_rise,
//       at(p) <= at(q) + |p - q| + quantization(),   quantization() = sqrt(3) r,
//   because each point is within sqrt(3)/2 r of its cell's centre and the two
//   cells are joined by an edge. So a heuristic h = at(p) is consistent for
//   step costs c(p -> q) >= |p - q| + quantization(); and at(p) >=
//   |p - goal| - quantization() (paths are made of straight segments).
//
// WalkField: informed, NOT proven admissible (for the inadmissible
//   heuristics). A 3D grid Dijkstra over the voxel grid of the scene
//   (world::make_voxel_grid, resolution r) that routes around obstacles.
//   Nodes are standable voxels (free, occupied below) with `headroom` of free
//   voxels above (from the voxel itself up, ceil(headroom / r) voxels; space
//   above the grid counts as free) and, when clearance > 0, no occupied voxel
//   whose centre is within `clearance` horizontally, in the layers between
//   max_rise and knee_height above the node's floor: obstacles a step cannot
//   climb (crates, a pipe, a wall) are kept at that distance, while a step it
//   can climb (the next stair tread, a pallet) is not an obstacle. Moves go
//   between horizontally 8-adjacent columns to a node at most max_rise higher
//   or lower (max_rise rounded up to whole voxels, since voxel heights
//   quantise surfaces by up to r), with cost = the 3D distance between the
//   voxel centres. D = Dijkstra from the goal.
//   A foot point maps to the voxel containing p + (0, 0, r/2), or the one
//   above it when that voxel is not a node (a surface inside a voxel, e.g. a
//   0.16 m tread at r = 0.05, occupies that voxel, and the free voxel above is
//   the standable one). When neither is a node (removed by the clearance, say),
//   at() is the least D(n) + |p + (0, 0, r/2) - c(n)| over the nodes n within
//   2 voxels (in x, y and z) of the mapped voxel, +inf when there is none. The
//   goal is mapped the same way (the nodes within 2 voxels are then seeded with
//   their distance to it).
//
// Both: at() is +inf outside the grid, off the nodes (AnchorField) and where
// the goal cannot be reached; a non-finite point gives +inf. The constructors
// throw std::invalid_argument for invalid options (each must be finite and
// > 0; WalkField's clearance >= 0), for a scene that does not validate
// (WalkField; AnchorField reads only the surfaces, already validated by
// SupportSurfaces), for a grid that would be too large, and for a goal that is
// not on a node: "anchor field: goal (x, y, z) is not on a support surface of
// the field" ("walk field: ..." likewise).
//
// Storage: nodes are kept per x-y column (a column index over the grid's x-y
// cells and the nodes' z indices), not as a dense 3D index; the Dijkstra is a
// binary heap with lazy deletion over precomputed neighbour offsets.
//
// Thread safety: immutable after construction; every const member may be
// called from any number of threads at once. Copyable and movable.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::footstep {

struct AnchorFieldOptions {
  double resolution = 0.1;  // cell edge r, metres
  double max_hop = 1.0;     // longest foot displacement the guarantee covers, metres
  double max_rise = 0.25;   // largest height change the guarantee covers, metres
};

class AnchorField {
 public:
  /// Builds the graph over `surfaces` (those of `scene`; the scene itself is not read
  /// again) and runs Dijkstra from the goal's cell. Throws std::invalid_argument (see the header comment).
  AnchorField(const world::Scene& scene, const world::SupportSurfaces& surfaces, const Eigen::Vector3d& goal,
              const AnchorFieldOptions& options = {});

  /// D(cell(foot_point)); +inf outside the grid, off the nodes, or unreachable.
  [[nodiscard]] double at(const Eigen::Vector3d& foot_point) const noexcept;
  /// sqrt(3) * resolution: the slack of the guarantee (a step cost must be at least this).
  [[nodiscard]] double quantization() const noexcept { return quantization_; }

  [[nodiscard]] const AnchorFieldOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Eigen::Vector3d& goal() const noexcept { return goal_; }
  /// Number of nodes (cells on support surfaces).
  [[nodiscard]] std::size_t node_count() const noexcept { return row_.size(); }
  /// Number of nodes with a finite distance.
  [[nodiscard]] std::size_t reachable_count() const noexcept;
  /// Wall-clock time the constructor took (graph and Dijkstra), seconds.
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }

 private:
  [[nodiscard]] std::ptrdiff_t find_node(int ix, int iy, int iz) const noexcept;

  AnchorFieldOptions options_;
  Eigen::Vector3d goal_;
  Eigen::Vector3d origin_;  // corner of cell (0, 0, 0)
  double quantization_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint32_t> column_begin_;  // nodes of column ix + nx*iy: [begin[c], begin[c+1])
  std::vector<std::int32_t> row_;            // z index of each node, ascending within a column
  std::vector<double> dist_;                 // D of each node
  double build_seconds_ = 0.0;
};

struct WalkFieldOptions {
  double resolution = 0.05;  // voxel edge, metres
  double headroom = 1.0;     // free height needed above a node, metres
  double max_rise = 0.25;    // largest height change of one move, metres
  double clearance = 0.15;   // horizontal distance kept from obstacles, metres (0: none)
  double knee_height = 0.5;  // obstacles are looked for up to this above the node's floor, metres
};

class WalkField {
 public:
  /// Voxelises `scene` and runs Dijkstra from the goal. `surfaces` is not used
  /// (the voxel grid decides what is standable); it keeps the signature of
  /// AnchorField. Throws std::invalid_argument (see the header comment).
  WalkField(const world::Scene& scene, const world::SupportSurfaces& surfaces, const Eigen::Vector3d& goal,
            const WalkFieldOptions& options = {});

  /// The walking distance from the foot point to the goal (see the header comment); +inf when none.
  [[nodiscard]] double at(const Eigen::Vector3d& foot_point) const noexcept;

  [[nodiscard]] const WalkFieldOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Eigen::Vector3d& goal() const noexcept { return goal_; }
  /// Number of nodes (standable voxels with headroom and clearance).
  [[nodiscard]] std::size_t node_count() const noexcept { return row_.size(); }
  /// Number of nodes with a finite distance.
  [[nodiscard]] std::size_t reachable_count() const noexcept;
  /// Wall-clock time the constructor took (voxel grid, nodes and Dijkstra), seconds.
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }

 private:
  [[nodiscard]] std::ptrdiff_t find_node(int ix, int iy, int iz) const noexcept;
  /// D(n) + |point - c(n)| minimised over the nodes within 2 voxels of (ix, iy, iz); +inf when none.
  [[nodiscard]] double nearby(const Eigen::Vector3d& point, int ix, int iy, int iz) const noexcept;

  WalkFieldOptions options_;
  Eigen::Vector3d goal_;
  Eigen::Vector3d origin_;  // corner of voxel (0, 0, 0)
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint32_t> column_begin_;  // as in AnchorField
  std::vector<std::int32_t> row_;
  std::vector<double> dist_;
  double build_seconds_ = 0.0;
};

}  // namespace mrmha::footstep
