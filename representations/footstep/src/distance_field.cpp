#include "mrmha/footstep/distance_field.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "mrmha/world/voxel_grid.h"

namespace mrmha::footstep {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Largest number of x-y columns a field may have (64 Mi: 256 MB of column index).
constexpr double kMaxColumns = static_cast<double>(std::size_t{1} << 26);
/// Largest |cell index| along any axis (keeps every index arithmetic inside int).
constexpr double kMaxIndex = static_cast<double>(1 << 29);
/// Largest number of neighbour offsets (times heights) of the anchor field.
constexpr double kMaxOffsets = static_cast<double>(1 << 24);

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc{}) return "?";
  return std::string(buf.data(), end);
}

std::string point(const Vector3d& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ")"; }

void require_positive(const char* field, const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    throw std::invalid_argument(std::string(field) + ": " + name + " must be finite and > 0, got " + num(v));
  }
}

/// floor(t) as an int, or nullopt-like `ok = false` when t is not finite or too large.
bool floor_index(double t, int& out) {
  if (!std::isfinite(t) || std::abs(t) > kMaxIndex) return false;
  out = static_cast<int>(std::floor(t));
  return true;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Nodes given as (column, row) keys, sorted and unique: the column index and the rows.
void build_columns(const std::vector<std::uint64_t>& keys, std::size_t columns, std::vector<std::uint32_t>& begin,
                   std::vector<std::int32_t>& row, std::vector<std::uint32_t>& node_column) {
  begin.assign(columns + 1, 0);
  row.resize(keys.size());
  node_column.resize(keys.size());
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const auto c = static_cast<std::uint32_t>(keys[n] >> 32U);
    node_column[n] = c;
    row[n] = static_cast<std::int32_t>(keys[n] & 0xffffffffU);
    ++begin[c + 1U];
  }
  for (std::size_t c = 0; c < columns; ++c) begin[c + 1] += begin[c];
}

std::uint64_t key_of(std::size_t column, int row) {
  return (static_cast<std::uint64_t>(column) << 32U) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(row));
}

using HeapEntry = std::pair<double, std::uint32_t>;

struct HeapGreater {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const noexcept { return a.first > b.first; }
};

/// Binary-heap Dijkstra with lazy deletion. relax(u, d, push) calls push(v, d') for improved nodes.
template <class Relax>
void dijkstra(std::vector<double>& dist, std::vector<HeapEntry> heap, Relax&& relax) {
  std::make_heap(heap.begin(), heap.end(), HeapGreater{});
  auto push = [&](std::uint32_t v, double d) {
    dist[v] = d;
    heap.emplace_back(d, v);
    std::push_heap(heap.begin(), heap.end(), HeapGreater{});
  };
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), HeapGreater{});
    const HeapEntry top = heap.back();
    heap.pop_back();
    if (top.first > dist[top.second]) continue;  // stale
    relax(top.second, top.first, push);
  }
}

/// Whether the rectangle (centre, half sizes, yaw) and the closed square [x0, x0+r] x [y0, y0+r]
/// meet, to `tol` (separating axes).
bool rectangle_meets_square(const world::SupportSurface& s, double x0, double y0, double r, double tol) {
  const Vector2d u(std::cos(s.yaw), std::sin(s.yaw));
  const Vector2d v(-u.y(), u.x());
  const Vector2d d = Vector2d(x0 + 0.5 * r, y0 + 0.5 * r) - s.centre;
  const double h = 0.5 * r;
  // World axes.
  const double ex = s.half_size.x() * std::abs(u.x()) + s.half_size.y() * std::abs(v.x());
  const double ey = s.half_size.x() * std::abs(u.y()) + s.half_size.y() * std::abs(v.y());
  if (std::abs(d.x()) > ex + h + tol || std::abs(d.y()) > ey + h + tol) return false;
  // The rectangle's axes.
  if (std::abs(d.dot(u)) > s.half_size.x() + h * (std::abs(u.x()) + std::abs(u.y())) + tol) return false;
  if (std::abs(d.dot(v)) > s.half_size.y() + h * (std::abs(v.x()) + std::abs(v.y())) + tol) return false;
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------
// AnchorField
// ---------------------------------------------------------------------------

AnchorField::AnchorField(const world::Scene& /*scene*/, const world::SupportSurfaces& surfaces,
                         const Eigen::Vector3d& goal, const AnchorFieldOptions& options)
    : options_(options), goal_(goal) {
  const Clock::time_point t0 = Clock::now();
  require_positive("anchor field", "resolution", options.resolution);
  require_positive("anchor field", "max_hop", options.max_hop);
  require_positive("anchor field", "max_rise", options.max_rise);
  if (!goal.allFinite()) throw std::invalid_argument("anchor field: the goal must be finite, got " + point(goal));
  const double r = options.resolution;
  quantization_ = std::sqrt(3.0) * r;
  const std::vector<world::SupportSurface>& all = surfaces.surfaces();

  // The grid: the surfaces' bounds, snapped outwards to multiples of r, one cell of margin.
  Eigen::AlignedBox2d xy;
  double zmin = kInf;
  double zmax = -kInf;
  for (const world::SupportSurface& s : all) {
    for (const Vector2d& c : s.corners()) xy.extend(c);
    zmin = std::min(zmin, s.height);
    zmax = std::max(zmax, s.height);
  }
  if (all.empty()) {
    xy.extend(goal.head<2>());
    zmin = zmax = goal.z();
  }
  const double nxd = std::floor(xy.max().x() / r) - std::floor(xy.min().x() / r) + 3.0;
  const double nyd = std::floor(xy.max().y() / r) - std::floor(xy.min().y() / r) + 3.0;
  const double nzd = (zmax - zmin) / r + 3.0;
  if (!(nxd * nyd <= kMaxColumns) || !(nzd <= kMaxIndex) || !(std::abs(xy.min().x() / r) < kMaxIndex) ||
      !(std::abs(xy.min().y() / r) < kMaxIndex)) {
    throw std::invalid_argument("anchor field: resolution " + num(r) + " gives too many cells over the surfaces (" +
                                num(nxd) + " x " + num(nyd) + " columns, limit " + num(kMaxColumns) + ")");
  }
  origin_ = Vector3d((std::floor(xy.min().x() / r) - 1.0) * r, (std::floor(xy.min().y() / r) - 1.0) * r,
                     (std::floor(zmin / r) - 1.0) * r);
  nx_ = static_cast<int>(nxd);
  ny_ = static_cast<int>(nyd);
  const std::size_t columns = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

  // Nodes: the cells each surface rectangle covers, at the row of height + r/2 (both rows
  // when that falls within rounding of a cell boundary, so either rounding finds a node).
  std::vector<std::uint64_t> keys;
  const double tol = 1e-9;
  for (const world::SupportSurface& s : all) {
    const double t = (s.height + 0.5 * r - origin_.z()) / r;
    const int row_lo = static_cast<int>(std::floor(t - 1e-6));
    const int row_hi = static_cast<int>(std::floor(t + 1e-6));
    Eigen::AlignedBox2d b;
    for (const Vector2d& c : s.corners()) b.extend(c);
    const int x0 = std::max(0, static_cast<int>(std::floor((b.min().x() - tol - origin_.x()) / r)));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.max().x() + tol - origin_.x()) / r)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.min().y() - tol - origin_.y()) / r)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.max().y() + tol - origin_.y()) / r)));
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        if (!rectangle_meets_square(s, origin_.x() + ix * r, origin_.y() + iy * r, r, tol)) continue;
        const std::size_t c =
            static_cast<std::size_t>(ix) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(iy);
        keys.push_back(key_of(c, row_lo));
        if (row_hi != row_lo) keys.push_back(key_of(c, row_hi));
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.size() > std::numeric_limits<std::uint32_t>::max() / 2U) {
    throw std::invalid_argument("anchor field: too many nodes at resolution " + num(r));
  }
  std::vector<std::uint32_t> node_column;
  build_columns(keys, columns, column_begin_, row_, node_column);
  keys = {};
  dist_.assign(row_.size(), kInf);

  // The goal's node.
  int gx = 0;
  int gy = 0;
  int gz = 0;
  const std::ptrdiff_t g = floor_index((goal.x() - origin_.x()) / r, gx) &&
                                   floor_index((goal.y() - origin_.y()) / r, gy) &&
                                   floor_index((goal.z() + 0.5 * r - origin_.z()) / r, gz)
                               ? find_node(gx, gy, gz)
                               : -1;
  if (g < 0) {
    throw std::invalid_argument("anchor field: goal " + point(goal) + " is not on a support surface of the field");
  }

  // Neighbour offsets: planar (dx, dy) with a weight for each dz in [-kz, kz]
  // (+inf where the centre distance exceeds max_hop + sqrt(3) r).
  const double reach = options.max_hop + quantization_;
  const double reach_tol = reach + 1e-9;
  const int kz = static_cast<int>(std::floor(options.max_rise / r + 1.0 + 1e-9));
  const int m = static_cast<int>(std::floor(reach / r + 1e-9));
  const auto zspan = 2 * static_cast<std::size_t>(kz) + 1;
  if (static_cast<double>(2 * m + 1) * static_cast<double>(2 * m + 1) * static_cast<double>(zspan) > kMaxOffsets) {
    throw std::invalid_argument("anchor field: max_hop " + num(options.max_hop) + " and max_rise " +
                                num(options.max_rise) + " span too many cells of " + num(r) + " (more than " +
                                num(kMaxOffsets) + " neighbour offsets)");
  }
  struct Offset {
    int dx;
    int dy;
  };
  std::vector<Offset> offsets;
  std::vector<double> weights;
  for (int dy = -m; dy <= m; ++dy) {
    for (int dx = -m; dx <= m; ++dx) {
      const double planar = r * std::sqrt(static_cast<double>(dx * dx + dy * dy));
      if (planar > reach_tol) continue;
      offsets.push_back({dx, dy});
      for (int dz = -kz; dz <= kz; ++dz) {
        const double w = r * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
        weights.push_back((dx == 0 && dy == 0 && dz == 0) || w > reach_tol ? kInf : w);
      }
    }
  }

  std::vector<HeapEntry> heap;
  heap.reserve(row_.size());
  dist_[static_cast<std::size_t>(g)] = 0.0;
  heap.emplace_back(0.0, static_cast<std::uint32_t>(g));
  dijkstra(dist_, std::move(heap), [&](std::uint32_t u, double du, auto& push) {
    const std::uint32_t cu = node_column[u];
    const int ix = static_cast<int>(cu % static_cast<std::uint32_t>(nx_));
    const int iy = static_cast<int>(cu / static_cast<std::uint32_t>(nx_));
    const std::int32_t zu = row_[u];
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const int jx = ix + offsets[k].dx;
      const int jy = iy + offsets[k].dy;
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const std::size_t c = static_cast<std::size_t>(jx) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(jy);
      const double* w = weights.data() + k * zspan + static_cast<std::size_t>(kz);
      for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
        const int dz = row_[n] - zu;
        if (dz < -kz) continue;
        if (dz > kz) break;
        const double nd = du + w[dz];
        if (nd < dist_[n]) push(n, nd);
      }
    }
  });
  build_seconds_ = seconds_since(t0);
}

std::ptrdiff_t AnchorField::find_node(int ix, int iy, int iz) const noexcept {
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return -1;
  const std::size_t c = static_cast<std::size_t>(ix) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(iy);
  for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
    if (row_[n] == iz) return static_cast<std::ptrdiff_t>(n);
    if (row_[n] > iz) break;
  }
  return -1;
}

double AnchorField::at(const Eigen::Vector3d& foot_point) const noexcept {
  const double r = options_.resolution;
  int ix = 0;
  int iy = 0;
  int iz = 0;
  if (!floor_index((foot_point.x() - origin_.x()) / r, ix) || !floor_index((foot_point.y() - origin_.y()) / r, iy) ||
      !floor_index((foot_point.z() + 0.5 * r - origin_.z()) / r, iz)) {
    return kInf;
  }
  const std::ptrdiff_t n = find_node(ix, iy, iz);
  return n < 0 ? kInf : dist_[static_cast<std::size_t>(n)];
}

std::size_t AnchorField::reachable_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(dist_.begin(), dist_.end(), [](double d) { return d < kInf; }));
}

// ---------------------------------------------------------------------------
// WalkField
// ---------------------------------------------------------------------------

namespace {

/// Whole voxels covering `length` (at least `min_count`); throws when absurdly many.
int voxel_count(const char* name, double length, double r, int min_count) {
  const double n = std::ceil(length / r - 1e-9);
  if (!(n <= 60000.0)) {
    throw std::invalid_argument(std::string("walk field: ") + name + " " + num(length) +
                                " is more than 60000 voxels of " + num(r));
  }
  return std::max(min_count, static_cast<int>(n));
}

}  // namespace

WalkField::WalkField(const world::Scene& scene, const world::SupportSurfaces& /*surfaces*/, const Eigen::Vector3d& goal,
                     const WalkFieldOptions& options)
    : options_(options), goal_(goal) {
  const Clock::time_point t0 = Clock::now();
  require_positive("walk field", "resolution", options.resolution);
  require_positive("walk field", "headroom", options.headroom);
  require_positive("walk field", "max_rise", options.max_rise);
  require_positive("walk field", "knee_height", options.knee_height);
  if (!std::isfinite(options.clearance) || options.clearance < 0.0) {
    throw std::invalid_argument("walk field: clearance must be finite and >= 0, got " + num(options.clearance));
  }
  if (!goal.allFinite()) throw std::invalid_argument("walk field: the goal must be finite, got " + point(goal));
  const double r = options.resolution;
  const int n_head = voxel_count("headroom", options.headroom, r, 1);
  const int k_rise = voxel_count("max_rise", options.max_rise, r, 1);
  const int j1 = voxel_count("knee_height", options.knee_height, r, 1);
  const int band = j1 - k_rise;  // layers [k_rise, j1) above the node's own layer
  if (options.clearance / r > 1000.0) {
    throw std::invalid_argument("walk field: clearance " + num(options.clearance) + " is more than 1000 voxels of " +
                                num(r));
  }

  const world::VoxelGrid grid = world::make_voxel_grid(scene, r);
  origin_ = grid.origin();
  nx_ = grid.nx();
  ny_ = grid.ny();
  const int nz = grid.nz();
  const std::size_t layer = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (static_cast<double>(layer) > kMaxColumns) {
    throw std::invalid_argument("walk field: resolution " + num(r) + " gives too many columns (" +
                                std::to_string(layer) + ", limit " + num(kMaxColumns) + ")");
  }

  // up[v]: free voxels from v upwards (saturating; the space above the grid is free).
  constexpr std::uint16_t kSky = std::numeric_limits<std::uint16_t>::max();
  std::vector<std::uint16_t> up(grid.size());
  for (int iz = nz - 1; iz >= 0; --iz) {
    for (int iy = 0; iy < ny_; ++iy) {
      std::size_t i = grid.linear(0, iy, iz);
      for (int ix = 0; ix < nx_; ++ix, ++i) {
        if (grid.occupied(ix, iy, iz)) {
          up[i] = 0;
        } else {
          const std::uint16_t above = iz + 1 < nz ? up[i + layer] : kSky;
          up[i] = above == kSky ? kSky : static_cast<std::uint16_t>(above + 1);
        }
      }
    }
  }

  // Clearance disk (voxel centres within `clearance` horizontally).
  struct Offset {
    int dx;
    int dy;
  };
  std::vector<Offset> disk;
  if (options.clearance > 0.0 && band > 0) {
    const int m = static_cast<int>(std::floor(options.clearance / r + 1e-9));
    for (int dy = -m; dy <= m; ++dy) {
      for (int dx = -m; dx <= m; ++dx) {
        if (r * r * static_cast<double>(dx * dx + dy * dy) <= options.clearance * options.clearance + 1e-12) {
          disk.push_back({dx, dy});
        }
      }
    }
  }
  const auto clear = [&](int ix, int iy, int iz) {
    const int z = iz + k_rise;
    if (z >= nz) return true;
    for (const Offset& o : disk) {
      const int x = ix + o.dx;
      const int y = iy + o.dy;
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;  // outside the grid: empty space
      if (up[grid.linear(x, y, z)] < band) return false;
    }
    return true;
  };

  // Nodes, found layer by layer (rows ascending), then sorted by column (stable).
  std::vector<std::uint64_t> keys;
  for (int iz = 1; iz < nz; ++iz) {
    for (int iy = 0; iy < ny_; ++iy) {
      std::size_t i = grid.linear(0, iy, iz);
      for (int ix = 0; ix < nx_; ++ix, ++i) {
        if (up[i] < n_head || up[i - layer] != 0) continue;  // needs headroom and an occupied voxel below
        if (!clear(ix, iy, iz)) continue;
        keys.push_back(key_of(i - static_cast<std::size_t>(iz) * layer, iz));
      }
    }
  }
  if (keys.size() > std::numeric_limits<std::uint32_t>::max() / 2U) {
    throw std::invalid_argument("walk field: too many nodes at resolution " + num(r));
  }
  std::stable_sort(keys.begin(), keys.end(), [](std::uint64_t a, std::uint64_t b) { return (a >> 32U) < (b >> 32U); });
  std::vector<std::uint32_t> node_column;
  build_columns(keys, layer, column_begin_, row_, node_column);
  keys = {};
  up = {};
  dist_.assign(row_.size(), kInf);

  // Seeds: the goal's node, else the nodes near it.
  std::vector<HeapEntry> heap;
  heap.reserve(row_.size());
  {
    const Vector3d lifted = goal + Vector3d(0.0, 0.0, 0.5 * r);
    int gx = 0;
    int gy = 0;
    int gz = 0;
    if (floor_index((lifted.x() - origin_.x()) / r, gx) && floor_index((lifted.y() - origin_.y()) / r, gy) &&
        floor_index((lifted.z() - origin_.z()) / r, gz)) {
      std::ptrdiff_t g = find_node(gx, gy, gz);
      if (g < 0) g = find_node(gx, gy, gz + 1);
      if (g >= 0) {
        heap.emplace_back(0.0, static_cast<std::uint32_t>(g));
      } else {
        for (int y = gy - 2; y <= gy + 2; ++y) {
          for (int x = gx - 2; x <= gx + 2; ++x) {
            if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
            const std::size_t c =
                static_cast<std::size_t>(x) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(y);
            for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
              if (row_[n] < gz - 2 || row_[n] > gz + 3) continue;
              const Vector3d centre = origin_ + r * Vector3d(x + 0.5, y + 0.5, row_[n] + 0.5);
              heap.emplace_back((lifted - centre).norm(), n);
            }
          }
        }
      }
    }
    if (heap.empty()) {
      throw std::invalid_argument("walk field: goal " + point(goal) + " is not on a support surface of the field");
    }
    for (const HeapEntry& e : heap) dist_[e.second] = std::min(dist_[e.second], e.first);
  }

  // Moves to the 8 neighbouring columns, dz in [-k_rise, k_rise].
  constexpr std::array<Offset, 8> kMoves{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  const auto zspan = 2 * static_cast<std::size_t>(k_rise) + 1;
  std::vector<double> weights;
  for (const Offset& o : kMoves) {
    for (int dz = -k_rise; dz <= k_rise; ++dz) {
      weights.push_back(r * std::sqrt(static_cast<double>(o.dx * o.dx + o.dy * o.dy + dz * dz)));
    }
  }
  dijkstra(dist_, std::move(heap), [&](std::uint32_t u, double du, auto& push) {
    const std::uint32_t cu = node_column[u];
    const int ix = static_cast<int>(cu % static_cast<std::uint32_t>(nx_));
    const int iy = static_cast<int>(cu / static_cast<std::uint32_t>(nx_));
    const std::int32_t zu = row_[u];
    for (std::size_t k = 0; k < kMoves.size(); ++k) {
      const int jx = ix + kMoves[k].dx;
      const int jy = iy + kMoves[k].dy;
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const std::size_t c = static_cast<std::size_t>(jx) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(jy);
      const double* w = weights.data() + k * zspan + static_cast<std::size_t>(k_rise);
      for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
        const int dz = row_[n] - zu;
        if (dz < -k_rise) continue;
        if (dz > k_rise) break;
        const double nd = du + w[dz];
        if (nd < dist_[n]) push(n, nd);
      }
    }
  });
  build_seconds_ = seconds_since(t0);
}

std::ptrdiff_t WalkField::find_node(int ix, int iy, int iz) const noexcept {
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return -1;
  const std::size_t c = static_cast<std::size_t>(ix) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(iy);
  for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
    if (row_[n] == iz) return static_cast<std::ptrdiff_t>(n);
    if (row_[n] > iz) break;
  }
  return -1;
}

double WalkField::nearby(const Eigen::Vector3d& point, int ix, int iy, int iz) const noexcept {
  const double r = options_.resolution;
  double best = kInf;
  for (int y = iy - 2; y <= iy + 2; ++y) {
    for (int x = ix - 2; x <= ix + 2; ++x) {
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const std::size_t c = static_cast<std::size_t>(x) + static_cast<std::size_t>(nx_) * static_cast<std::size_t>(y);
      for (std::uint32_t n = column_begin_[c]; n < column_begin_[c + 1]; ++n) {
        if (row_[n] < iz - 2) continue;
        if (row_[n] > iz + 3) break;
        if (!(dist_[n] < kInf)) continue;
        const Vector3d centre = origin_ + r * Vector3d(x + 0.5, y + 0.5, row_[n] + 0.5);
        best = std::min(best, dist_[n] + (point - centre).norm());
      }
    }
  }
  return best;
}

double WalkField::at(const Eigen::Vector3d& foot_point) const noexcept {
  const double r = options_.resolution;
  const Vector3d lifted = foot_point + Vector3d(0.0, 0.0, 0.5 * r);
  int ix = 0;
  int iy = 0;
  int iz = 0;
  if (!floor_index((lifted.x() - origin_.x()) / r, ix) || !floor_index((lifted.y() - origin_.y()) / r, iy) ||
      !floor_index((lifted.z() - origin_.z()) / r, iz)) {
    return kInf;
  }
  std::ptrdiff_t n = find_node(ix, iy, iz);
  if (n < 0) n = find_node(ix, iy, iz + 1);
  if (n >= 0) return dist_[static_cast<std::size_t>(n)];
  return nearby(lifted, ix, iy, iz);
}

std::size_t WalkField::reachable_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(dist_.begin(), dist_.end(), [](double d) { return d < kInf; }));
}

}  // namespace mrmha::footstep
