#pragma once
// A voxel occupancy grid of a scene, for the 3D grid-search (Dijkstra)
// heuristics of the thesis (section 2.5.3).
//
// Voxel (ix, iy, iz) is the cube origin + resolution * [ix, ix+1] x [iy, iy+1]
// x [iz, iz+1]. It is occupied when it shares interior points with a solid of
// the scene (conservative: a 2 cm rung occupies the voxels it passes through;
// a face that only touches a voxel's face does not occupy it; exact for boxes
// by separating axes, for cylinders by an exact FCL test on the voxels the
// cylinder's surface crosses). The default bounds are the scene's solids
// snapped outwards to multiples of the resolution, plus one free layer on top,
// so floors at multiples of the resolution (z = 0) fall on voxel faces.
//
// standable(ix, iy, iz): the voxel is free and the one below it is occupied.
// Outside the grid everything counts as occupied and nothing as standable.
//
// A value: copyable and movable; const members are safe from any number of threads.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/scene.h"

namespace mrmha::world {

namespace detail {

/// The grid's cells' allocator: zeroed memory from calloc, and value-initialisation left to it. A large block's
/// fresh pages are the kernel's zero pages, touched only when the fill writes them, so a 260 MB grid costs no
/// time before the fields' clocks next check their deadline (a memset of it ran for 0.15 s between two checks).
/// Sound only for a vector sized once, from empty (VoxelGrid's cells are): what it default-constructs is the
/// zero calloc left there.
template <class T>
struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <class U>
  explicit ZeroedAllocator(const ZeroedAllocator<U>& /*other*/) noexcept {}
  [[nodiscard]] T* allocate(std::size_t n) {
    void* p = std::calloc(n, sizeof(T));  // NOLINT(cppcoreguidelines-no-malloc): zero pages, see above
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t /*n*/) noexcept { std::free(p); }  // NOLINT(cppcoreguidelines-no-malloc)
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: the zero calloc wrote
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const ZeroedAllocator& /*a*/, const ZeroedAllocator& /*b*/) noexcept { return true; }
};

}  // namespace detail

struct VoxelIndex {
  int x = 0;
  int y = 0;
  int z = 0;

  friend bool operator==(const VoxelIndex&, const VoxelIndex&) = default;
};

class VoxelGrid {
 public:
  /// An all-free grid. Throws std::invalid_argument for a resolution that is
  /// not finite and > 0, a non-finite origin, non-positive dims or more than kMaxVoxels.
  VoxelGrid(const Eigen::Vector3d& origin, double resolution, const std::array<int, 3>& dims);

  [[nodiscard]] const Eigen::Vector3d& origin() const noexcept { return origin_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const std::array<int, 3>& dims() const noexcept { return dims_; }
  [[nodiscard]] int nx() const noexcept { return dims_[0]; }
  [[nodiscard]] int ny() const noexcept { return dims_[1]; }
  [[nodiscard]] int nz() const noexcept { return dims_[2]; }
  [[nodiscard]] std::size_t size() const noexcept { return cells_.size(); }
  [[nodiscard]] Eigen::AlignedBox3d bounds() const;

  [[nodiscard]] bool in_bounds(int ix, int iy, int iz) const noexcept {
    return ix >= 0 && iy >= 0 && iz >= 0 && ix < dims_[0] && iy < dims_[1] && iz < dims_[2];
  }
  /// Row-major index: x fastest, then y, then z. Precondition: in_bounds.
  [[nodiscard]] std::size_t linear(int ix, int iy, int iz) const noexcept {
    return static_cast<std::size_t>(ix) +
           static_cast<std::size_t>(dims_[0]) *
               (static_cast<std::size_t>(iy) + static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(iz));
  }
  [[nodiscard]] bool occupied(int ix, int iy, int iz) const noexcept {
    return !in_bounds(ix, iy, iz) || cells_[linear(ix, iy, iz)] != 0;
  }
  [[nodiscard]] bool occupied(const VoxelIndex& v) const noexcept { return occupied(v.x, v.y, v.z); }
  [[nodiscard]] bool standable(int ix, int iy, int iz) const noexcept {
    return in_bounds(ix, iy, iz) && iz > 0 && cells_[linear(ix, iy, iz)] == 0 && cells_[linear(ix, iy, iz - 1)] != 0;
  }
  [[nodiscard]] bool standable(const VoxelIndex& v) const noexcept { return standable(v.x, v.y, v.z); }
  /// Precondition: in_bounds.
  void set_occupied(int ix, int iy, int iz, bool occupied) noexcept;

  /// The voxel containing p (a point on a shared face goes to the higher index); nullopt outside.
  [[nodiscard]] std::optional<VoxelIndex> index_of(const Eigen::Vector3d& p) const;
  [[nodiscard]] Eigen::Vector3d centre(const VoxelIndex& v) const;
  [[nodiscard]] Eigen::AlignedBox3d voxel_box(const VoxelIndex& v) const;

  [[nodiscard]] std::size_t occupied_count() const noexcept;
  [[nodiscard]] std::size_t standable_count() const noexcept;

  /// Upper limit on the number of voxels (512 Mi, 512 MB).
  static constexpr std::size_t kMaxVoxels = std::size_t{1} << 29;

 private:
  Eigen::Vector3d origin_;
  double resolution_;
  std::array<int, 3> dims_;
  std::vector<std::uint8_t, detail::ZeroedAllocator<std::uint8_t>> cells_;  // sized once, in the constructor
};

/// The scene voxelised at `resolution` over its default bounds (see above).
/// Validates the scene (std::invalid_argument) and the resolution.
[[nodiscard]] VoxelGrid make_voxel_grid(const Scene& scene, double resolution);
/// The same over the given region (snapped outwards to multiples of the resolution).
[[nodiscard]] VoxelGrid make_voxel_grid(const Scene& scene, double resolution, const Eigen::AlignedBox3d& region);

}  // namespace mrmha::world
