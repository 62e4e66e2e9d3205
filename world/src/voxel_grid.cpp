#include "mrmha/world/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include "mrmha/world/geometry.h"

#include "fcl_shapes.h"
#include "world_util.h"

namespace mrmha::world {

namespace {

using detail::cat;
using Eigen::Vector3d;

/// Relative slack (of the resolution) below which a shared face does not occupy a voxel.
constexpr double kFaceSlack = 1e-5;

bool axis_aligned(const Eigen::Matrix3d& r, Vector3d& half, const Vector3d& size) {
  // Each column a signed unit axis: then the box is an axis-aligned box.
  Vector3d h = Vector3d::Zero();
  for (int c = 0; c < 3; ++c) {
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(r(k, c)) - 1.0) < 1e-12) axis = k;
    }
    if (axis < 0) return false;
    h[axis] = 0.5 * size[c];
  }
  half = h;
  return true;
}

struct IndexRange {
  std::array<int, 3> lo{};
  std::array<int, 3> hi{};  // inclusive
  [[nodiscard]] bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

/// Voxels whose open cube meets the open interval box (a, b), clamped to the grid.
IndexRange range_of(const VoxelGrid& g, const Vector3d& a, const Vector3d& b) {
  IndexRange r;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    const double ta = (a[e] - g.origin()[e]) / g.resolution();
    const double tb = (b[e] - g.origin()[e]) / g.resolution();
    const double lo = std::floor(ta + kFaceSlack);
    const double hi = std::ceil(tb - kFaceSlack) - 1.0;
    r.lo[k] = static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(g.dims()[k])));
    r.hi[k] = static_cast<int>(std::clamp(hi, -1.0, static_cast<double>(g.dims()[k] - 1)));
  }
  return r;
}

void fill_solid(VoxelGrid& g, const Solid& s) {
  const Eigen::AlignedBox3d bb = s.aabb();
  const IndexRange r = range_of(g, bb.min(), bb.max());
  if (r.empty()) return;
  const double res = g.resolution();
  const double slack = kFaceSlack * res;
  Vector3d half;
  if (s.shape == SolidShape::Box && axis_aligned(s.pose.linear(), half, s.size)) {
    // The bounds are the box: every voxel of the range is occupied.
    for (int iz = r.lo[2]; iz <= r.hi[2]; ++iz) {
      for (int iy = r.lo[1]; iy <= r.hi[1]; ++iy) {
        for (int ix = r.lo[0]; ix <= r.hi[0]; ++ix) g.set_occupied(ix, iy, iz, true);
      }
    }
    return;
  }
  // Cylinders: the voxel's bounding sphere decides when it is clearly inside
  // or clearly outside; FCL decides the voxels the surface crosses.
  std::shared_ptr<fcl::CollisionGeometryd> cyl;
  std::shared_ptr<fcl::CollisionGeometryd> cube;
  if (s.shape == SolidShape::Cylinder) {
    cyl = detail::make_geometry(s);
    cube = std::make_shared<fcl::Boxd>(res - 2.0 * slack, res - 2.0 * slack, res - 2.0 * slack);
  }
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  const double sphere = 0.5 * std::sqrt(3.0) * res;
  for (int iz = r.lo[2]; iz <= r.hi[2]; ++iz) {
    for (int iy = r.lo[1]; iy <= r.hi[1]; ++iy) {
      for (int ix = r.lo[0]; ix <= r.hi[0]; ++ix) {
        if (g.occupied(ix, iy, iz)) continue;
        const VoxelIndex v{ix, iy, iz};
        bool hit = false;
        if (s.shape == SolidShape::Box) {
          hit = box_intersects_aabb(s, g.voxel_box(v), slack);
        } else {
          const Vector3d c = g.centre(v);
          const double d = s.signed_distance(c);
          if (d <= -sphere) {
            hit = true;
          } else if (d < sphere) {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = c;
            result.clear();
            fcl::collide(cube.get(), tf, cyl.get(), s.pose, request, result);
            hit = result.isCollision();
          }
        }
        if (hit) g.set_occupied(ix, iy, iz, true);
      }
    }
  }
}

VoxelGrid empty_grid(const Eigen::AlignedBox3d& region, double resolution) {
  if (!std::isfinite(resolution) || !(resolution > 0.0)) {
    throw std::invalid_argument(cat("voxel grid: the resolution must be finite and > 0, got ", resolution));
  }
  if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite()) {
    throw std::invalid_argument("voxel grid: the region must be finite and not empty");
  }
  Vector3d origin;
  std::array<int, 3> dims{};
  for (int k = 0; k < 3; ++k) {
    const double lo = std::floor(region.min()[k] / resolution + kFaceSlack);
    const double hi = std::ceil(region.max()[k] / resolution - kFaceSlack);
    const double n = std::max(1.0, hi - lo);
    if (n > static_cast<double>(VoxelGrid::kMaxVoxels)) {
      throw std::invalid_argument(
          cat("voxel grid: resolution ", resolution, " gives too many voxels (limit ", VoxelGrid::kMaxVoxels, ')'));
    }
    origin[k] = lo * resolution;
    dims[static_cast<std::size_t>(k)] = static_cast<int>(n);
  }
  return VoxelGrid(origin, resolution, dims);
}

}  // namespace

VoxelGrid::VoxelGrid(const Eigen::Vector3d& origin, double resolution, const std::array<int, 3>& dims)
    : origin_(origin), resolution_(resolution), dims_(dims) {
  if (!std::isfinite(resolution) || !(resolution > 0.0)) {
    throw std::invalid_argument(cat("voxel grid: the resolution must be finite and > 0, got ", resolution));
  }
  if (!origin.allFinite()) throw std::invalid_argument("voxel grid: the origin must be finite");
  double total = 1.0;
  for (const int d : dims) {
    if (d <= 0) throw std::invalid_argument(cat("voxel grid: dimensions must be > 0, got ", d));
    total *= d;
  }
  if (total > static_cast<double>(kMaxVoxels)) {
    throw std::invalid_argument(
        cat("voxel grid: ", dims[0], " x ", dims[1], " x ", dims[2], " voxels exceed the limit ", kMaxVoxels));
  }
  cells_.resize(static_cast<std::size_t>(total));  // zero (ZeroedAllocator), pages touched when filled
}

void VoxelGrid::set_occupied(int ix, int iy, int iz, bool occupied) noexcept {
  cells_[linear(ix, iy, iz)] = occupied ? 1 : 0;
}

Eigen::AlignedBox3d VoxelGrid::bounds() const {
  const Vector3d n(dims_[0], dims_[1], dims_[2]);
  return {origin_, origin_ + resolution_ * n};
}

std::optional<VoxelIndex> VoxelGrid::index_of(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return std::nullopt;
  std::array<int, 3> i{};
  for (int k = 0; k < 3; ++k) {
    const double t = std::floor((p[k] - origin_[k]) / resolution_);
    if (t < 0.0 || t >= dims_[static_cast<std::size_t>(k)]) return std::nullopt;
    i[static_cast<std::size_t>(k)] = static_cast<int>(t);
  }
  return VoxelIndex{i[0], i[1], i[2]};
}

Eigen::Vector3d VoxelGrid::centre(const VoxelIndex& v) const {
  return origin_ + resolution_ * Vector3d(v.x + 0.5, v.y + 0.5, v.z + 0.5);
}

Eigen::AlignedBox3d VoxelGrid::voxel_box(const VoxelIndex& v) const {
  const Vector3d lo = origin_ + resolution_ * Vector3d(v.x, v.y, v.z);
  return {lo, lo + Vector3d::Constant(resolution_)};
}

std::size_t VoxelGrid::occupied_count() const noexcept {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{1}));
}

std::size_t VoxelGrid::standable_count() const noexcept {
  std::size_t n = 0;
  for (int iz = 1; iz < dims_[2]; ++iz) {
    for (int iy = 0; iy < dims_[1]; ++iy) {
      for (int ix = 0; ix < dims_[0]; ++ix) n += standable(ix, iy, iz) ? 1U : 0U;
    }
  }
  return n;
}

VoxelGrid make_voxel_grid(const Scene& scene, double resolution, const Eigen::AlignedBox3d& region) {
  validate_scene(scene);
  VoxelGrid g = empty_grid(region, resolution);
  for (const Solid& s : scene_solids(scene)) fill_solid(g, s);
  return g;
}

VoxelGrid make_voxel_grid(const Scene& scene, double resolution) {
  validate_scene(scene);
  const std::vector<Solid> solids = scene_solids(scene);
  Eigen::AlignedBox3d b = solids_bounds(solids);
  if (std::isfinite(resolution) && resolution > 0.0) b.max().z() += resolution;  // one free layer on top
  VoxelGrid g = empty_grid(b, resolution);
  for (const Solid& s : solids) fill_solid(g, s);
  return g;
}

}  // namespace mrmha::world
