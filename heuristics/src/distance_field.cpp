#include "mrmha/heuristics/distance_field.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/engine/termination.h"
#include "mrmha/world/text.h"
#include "mrmha/world/voxel_grid.h"

namespace mrmha::heuristics {

FieldClock::FieldClock(const char* what, Clock::time_point deadline, const FieldProgress& progress, double every)
    : what_(what),
      deadline_(deadline),
      progress_(progress),
      every_(std::max(0.0, every)),
      start_(Clock::now()),
      next_report_(start_ + std::chrono::duration_cast<Clock::duration>(every_)) {}

void FieldClock::check() {
  if (deadline_ == kNoFieldDeadline && !progress_) return;
  const Clock::time_point now = Clock::now();
  if (deadline_ != kNoFieldDeadline && now > deadline_) {
    throw FieldTimeout(std::string(what_) + ": not built within the time limit");
  }
  if (progress_ && now >= next_report_) {
    progress_(what_, std::chrono::duration<double>(now - start_).count());
    next_report_ = now + std::chrono::duration_cast<Clock::duration>(every_);
  }
}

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

std::string num(double v) { return world::shortest_text(v); }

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

/// The cell of a point (origin and resolution of a field); false when it is not finite or too far.
bool cell_of(const Vector3d& p, const Vector3d& origin, double r, int& ix, int& iy, int& iz) {
  return floor_index((p.x() - origin.x()) / r, ix) && floor_index((p.y() - origin.y()) / r, iy) &&
         floor_index((p.z() - origin.z()) / r, iz);
}

using Clock = std::chrono::steady_clock;

std::uint64_t key_of(std::size_t column, int row) {
  return (static_cast<std::uint64_t>(column) << 32U) | static_cast<std::uint64_t>(static_cast<std::uint32_t>(row));
}

/// Nodes given as (column, row) keys, sorted by column (rows ascending within one): fills the column index and the
/// rows of `nodes` and returns the column of each node.
std::vector<std::uint32_t> build_columns(const std::vector<std::uint64_t>& keys, detail::ColumnNodes& nodes) {
  const std::size_t columns = static_cast<std::size_t>(nodes.nx) * static_cast<std::size_t>(nodes.ny);
  std::vector<std::uint32_t> node_column(keys.size());
  nodes.column_begin.assign(columns + 1, 0);
  nodes.row.resize(keys.size());
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const auto c = static_cast<std::uint32_t>(keys[n] >> 32U);
    node_column[n] = c;
    nodes.row[n] = static_cast<std::int32_t>(keys[n] & 0xffffffffU);
    ++nodes.column_begin[c + 1U];
  }
  for (std::size_t c = 0; c < columns; ++c) nodes.column_begin[c + 1] += nodes.column_begin[c];
  nodes.dist.assign(nodes.row.size(), kInf);
  return node_column;
}

using HeapEntry = std::pair<double, std::uint32_t>;

struct HeapGreater {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const noexcept { return a.first > b.first; }
};

/// A planar move between columns.
struct Offset {
  int dx;
  int dy;
};

/// Binary-heap Dijkstra with lazy deletion from `heap` (whose distances are already in nodes.dist) over the moves
/// from a node to the nodes of the column (ix + dx, iy + dy) at most kz rows higher or lower, at cost
/// weights[k * (2 kz + 1) + kz + dz] for move k and row difference dz (+inf: no edge). The clock is read every
/// 4096 steps (FieldClock::check()).
void dijkstra(detail::ColumnNodes& nodes, const std::vector<std::uint32_t>& node_column, std::vector<HeapEntry> heap,
              std::span<const Offset> moves, const std::vector<double>& weights, int kz, FieldClock& clock) {
  const auto zspan = 2 * static_cast<std::size_t>(kz) + 1;
  const auto nx = static_cast<std::uint32_t>(nodes.nx);
  std::make_heap(heap.begin(), heap.end(), HeapGreater{});
  std::uint32_t steps = 0;
  while (!heap.empty()) {
    if ((++steps & 4095U) == 0) clock.check();
    std::pop_heap(heap.begin(), heap.end(), HeapGreater{});
    const auto [du, u] = heap.back();
    heap.pop_back();
    if (du > nodes.dist[u]) continue;  // stale
    const int ix = static_cast<int>(node_column[u] % nx);
    const int iy = static_cast<int>(node_column[u] / nx);
    const std::int32_t zu = nodes.row[u];
    for (std::size_t k = 0; k < moves.size(); ++k) {
      const int jx = ix + moves[k].dx;
      const int jy = iy + moves[k].dy;
      if (jx < 0 || jy < 0 || jx >= nodes.nx || jy >= nodes.ny) continue;
      const std::size_t c = nodes.column(jx, jy);
      const double* w = weights.data() + k * zspan + static_cast<std::size_t>(kz);
      for (std::uint32_t n = nodes.column_begin[c]; n < nodes.column_begin[c + 1]; ++n) {
        const int dz = nodes.row[n] - zu;
        if (dz < -kz) continue;
        if (dz > kz) break;
        const double nd = du + w[dz];
        if (nd < nodes.dist[n]) {
          nodes.dist[n] = nd;
          heap.emplace_back(nd, n);
          std::push_heap(heap.begin(), heap.end(), HeapGreater{});
        }
      }
    }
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

std::ptrdiff_t detail::ColumnNodes::find(int ix, int iy, int iz) const noexcept {
  if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return -1;
  const std::size_t c = column(ix, iy);
  for (std::uint32_t n = column_begin[c]; n < column_begin[c + 1]; ++n) {
    if (row[n] == iz) return static_cast<std::ptrdiff_t>(n);
    if (row[n] > iz) break;
  }
  return -1;
}

std::size_t detail::ColumnNodes::reachable() const noexcept {
  return static_cast<std::size_t>(std::count_if(dist.begin(), dist.end(), [](double d) { return d < kInf; }));
}

// ---------------------------------------------------------------------------
// AnchorField
// ---------------------------------------------------------------------------

namespace {

/// The anchor field's grid: the surfaces' bounds, snapped outwards to multiples of r, one cell of margin.
/// Sets origin (the corner of cell (0, 0, 0)) and the columns of `nodes`.
void anchor_grid(const std::vector<world::SupportSurface>& all, const Vector3d& goal, double r, Vector3d& origin,
                 detail::ColumnNodes& nodes) {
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
  origin = Vector3d((std::floor(xy.min().x() / r) - 1.0) * r, (std::floor(xy.min().y() / r) - 1.0) * r,
                    (std::floor(zmin / r) - 1.0) * r);
  nodes.nx = static_cast<int>(nxd);
  nodes.ny = static_cast<int>(nyd);
}

/// The cells each surface rectangle covers, at the row of height + r/2 (both rows when that falls within
/// rounding of a cell boundary, so either rounding finds a node), as sorted unique keys.
std::vector<std::uint64_t> surface_cells(const std::vector<world::SupportSurface>& all, const Vector3d& origin,
                                         double r, const detail::ColumnNodes& nodes, FieldClock& clock) {
  std::vector<std::uint64_t> keys;
  const double tol = 1e-9;
  for (const world::SupportSurface& s : all) {
    const double t = (s.height + 0.5 * r - origin.z()) / r;
    const int row_lo = static_cast<int>(std::floor(t - 1e-6));
    const int row_hi = static_cast<int>(std::floor(t + 1e-6));
    Eigen::AlignedBox2d b;
    for (const Vector2d& c : s.corners()) b.extend(c);
    const int x0 = std::max(0, static_cast<int>(std::floor((b.min().x() - tol - origin.x()) / r)));
    const int x1 = std::min(nodes.nx - 1, static_cast<int>(std::floor((b.max().x() + tol - origin.x()) / r)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.min().y() - tol - origin.y()) / r)));
    const int y1 = std::min(nodes.ny - 1, static_cast<int>(std::floor((b.max().y() + tol - origin.y()) / r)));
    for (int iy = y0; iy <= y1; ++iy) {
      if ((iy & 63) == 0) clock.check();
      for (int ix = x0; ix <= x1; ++ix) {
        if (!rectangle_meets_square(s, origin.x() + ix * r, origin.y() + iy * r, r, tol)) continue;
        const std::size_t c = nodes.column(ix, iy);
        keys.push_back(key_of(c, row_lo));
        if (row_hi != row_lo) keys.push_back(key_of(c, row_hi));
      }
    }
  }
  // The comparison reads the clock every 2^20 calls: sorting 16 M cells (a 400 m hall) takes a second.
  std::uint32_t compares = 0;
  std::sort(keys.begin(), keys.end(), [&](std::uint64_t a, std::uint64_t b) {
    if ((++compares & 0xFFFFFU) == 0) clock.check();
    return a < b;
  });
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.size() > std::numeric_limits<std::uint32_t>::max() / 2U) {
    throw std::invalid_argument("anchor field: too many nodes at resolution " + num(r));
  }
  return keys;
}

/// Neighbour offsets: planar (dx, dy) with a weight for each dz in [-kz, kz]
/// (+inf where the centre distance exceeds max_hop + sqrt(3) r).
void anchor_moves(const AnchorFieldOptions& options, double quantization, std::vector<Offset>& offsets,
                  std::vector<double>& weights, int& kz) {
  const double r = options.resolution;
  const double reach = options.max_hop + quantization;
  const double reach_tol = reach + 1e-9;
  kz = static_cast<int>(std::floor(options.max_rise / r + 1.0 + 1e-9));
  const int m = static_cast<int>(std::floor(reach / r + 1e-9));
  const auto zspan = 2 * static_cast<std::size_t>(kz) + 1;
  if (static_cast<double>(2 * m + 1) * static_cast<double>(2 * m + 1) * static_cast<double>(zspan) > kMaxOffsets) {
    throw std::invalid_argument("anchor field: max_hop " + num(options.max_hop) + " and max_rise " +
                                num(options.max_rise) + " span too many cells of " + num(r) + " (more than " +
                                num(kMaxOffsets) + " neighbour offsets)");
  }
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
}

}  // namespace

AnchorField::AnchorField(const world::Scene& /*scene*/, const world::SupportSurfaces& surfaces,
                         const Eigen::Vector3d& goal, const AnchorFieldOptions& options)
    : options_(options), goal_(goal) {
  const Clock::time_point t0 = Clock::now();
  FieldClock clock("anchor field", options.deadline, options.progress, options.progress_seconds);
  options_.progress = {};  // used while building only (it may refer to the caller's locals)
  require_positive("anchor field", "resolution", options.resolution);
  require_positive("anchor field", "max_hop", options.max_hop);
  require_positive("anchor field", "max_rise", options.max_rise);
  if (!goal.allFinite()) throw std::invalid_argument("anchor field: the goal must be finite, got " + point(goal));
  const double r = options.resolution;
  quantization_ = std::sqrt(3.0) * r;
  const std::vector<world::SupportSurface>& all = surfaces.surfaces();
  anchor_grid(all, goal, r, origin_, nodes_);
  const std::vector<std::uint32_t> node_column = build_columns(surface_cells(all, origin_, r, nodes_, clock), nodes_);
  clock.check();

  // The goal's node.
  int gx = 0;
  int gy = 0;
  int gz = 0;
  const std::ptrdiff_t g =
      cell_of(goal + Vector3d(0.0, 0.0, 0.5 * r), origin_, r, gx, gy, gz) ? nodes_.find(gx, gy, gz) : -1;
  if (g < 0) {
    throw std::invalid_argument("anchor field: goal " + point(goal) + " is not on a support surface of the field");
  }

  std::vector<Offset> offsets;
  std::vector<double> weights;
  int kz = 0;
  anchor_moves(options, quantization_, offsets, weights, kz);
  std::vector<HeapEntry> heap;
  heap.reserve(nodes_.row.size());
  nodes_.dist[static_cast<std::size_t>(g)] = 0.0;
  heap.emplace_back(0.0, static_cast<std::uint32_t>(g));
  dijkstra(nodes_, node_column, std::move(heap), offsets, weights, kz, clock);
  build_seconds_ = seconds_since(t0);
}

double AnchorField::at(const Eigen::Vector3d& foot_point) const noexcept {
  const double r = options_.resolution;
  int ix = 0;
  int iy = 0;
  int iz = 0;
  if (!cell_of(foot_point + Vector3d(0.0, 0.0, 0.5 * r), origin_, r, ix, iy, iz)) return kInf;
  const std::ptrdiff_t n = nodes_.find(ix, iy, iz);
  return n < 0 ? kInf : nodes_.dist[static_cast<std::size_t>(n)];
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

void check_walk_options(const WalkFieldOptions& options, const Vector3d& goal) {
  require_positive("walk field", "resolution", options.resolution);
  require_positive("walk field", "headroom", options.headroom);
  require_positive("walk field", "max_rise", options.max_rise);
  require_positive("walk field", "knee_height", options.knee_height);
  if (!std::isfinite(options.body_clearance) || options.body_clearance < 0.0) {
    throw std::invalid_argument("walk field: body_clearance must be finite and >= 0, got " +
                                num(options.body_clearance));
  }
  if (!std::isfinite(options.clearance) || options.clearance < 0.0) {
    throw std::invalid_argument("walk field: clearance must be finite and >= 0, got " + num(options.clearance));
  }
  if (!goal.allFinite()) throw std::invalid_argument("walk field: the goal must be finite, got " + point(goal));
}

/// The free voxels from each voxel upwards (saturating; the space above the grid is free).
constexpr std::uint16_t kSky = std::numeric_limits<std::uint16_t>::max();
std::unique_ptr<std::uint16_t[]> free_above(const world::VoxelGrid& grid, FieldClock& clock) {
  const std::size_t layer = static_cast<std::size_t>(grid.nx()) * static_cast<std::size_t>(grid.ny());
  // Not value-initialised: every element is written below, and zeroing the array first (520 MB on a 100 m hall)
  // ran for a second between two of the clock's checks.
  auto up = std::make_unique_for_overwrite<std::uint16_t[]>(grid.size());
  for (int iz = grid.nz() - 1; iz >= 0; --iz) {
    for (int iy = 0; iy < grid.ny(); ++iy) {
      if ((iy & 63) == 0) clock.check();
      std::size_t i = grid.linear(0, iy, iz);
      for (int ix = 0; ix < grid.nx(); ++ix, ++i) {
        if (grid.occupied(ix, iy, iz)) {
          up[i] = 0;
        } else {
          const std::uint16_t above = iz + 1 < grid.nz() ? up[i + layer] : kSky;
          up[i] = above == kSky ? kSky : static_cast<std::uint16_t>(above + 1);
        }
      }
    }
  }
  return up;
}

/// The voxel counts of the walk field's options.
struct WalkVoxels {
  int head = 0;  // headroom
  int rise = 0;  // max_rise
  int band = 0;  // layers [rise, knee) above a node's own layer where obstacles are looked for
  int knee = 0;  // layers [knee, head): the body's band (body_clearance)
};

/// The voxel offsets whose centres are within `radius` horizontally of a voxel's.
std::vector<Offset> clearance_disk(double radius, double r) {
  std::vector<Offset> disk;
  if (!(radius > 0.0)) return disk;
  const int m = static_cast<int>(std::floor(radius / r + 1e-9));
  for (int dy = -m; dy <= m; ++dy) {
    for (int dx = -m; dx <= m; ++dx) {
      if (r * r * static_cast<double>(dx * dx + dy * dy) <= radius * radius + 1e-12) disk.push_back({dx, dy});
    }
  }
  return disk;
}

/// The walk field's nodes as keys sorted by column (rows ascending): standable voxels with headroom and, with a
/// clearance, no obstacle a step cannot climb within it.
std::vector<std::uint64_t> walk_nodes(const world::VoxelGrid& grid, const std::uint16_t* up, const WalkVoxels& v,
                                      double clearance, double body_clearance, FieldClock& clock) {
  const double r = grid.resolution();
  const int nx = grid.nx();
  const int ny = grid.ny();
  const std::size_t layer = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  // Clearance disks (voxel centres within `clearance`, `body_clearance` horizontally).
  const std::vector<Offset> disk = v.band > 0 ? clearance_disk(clearance, r) : std::vector<Offset>{};
  const int body_band = v.head - v.knee;
  const std::vector<Offset> body_disk = body_band > 0 ? clearance_disk(body_clearance, r) : std::vector<Offset>{};
  // No obstacle in the layers [from, from + band) above iz within the disk.
  const auto clear_band = [&](const std::vector<Offset>& d, int ix, int iy, int iz, int from, int band) {
    const int z = iz + from;
    if (z >= grid.nz()) return true;
    for (const Offset& o : d) {
      const int x = ix + o.dx;
      const int y = iy + o.dy;
      if (x < 0 || y < 0 || x >= nx || y >= ny) continue;  // outside the grid: empty space
      if (up[grid.linear(x, y, z)] < band) return false;
    }
    return true;
  };
  const auto clear = [&](int ix, int iy, int iz) {
    return clear_band(disk, ix, iy, iz, v.rise, v.band) && clear_band(body_disk, ix, iy, iz, v.knee, body_band);
  };
  // Nodes, found layer by layer (rows ascending), then sorted by column (stable).
  std::vector<std::uint64_t> keys;
  for (int iz = 1; iz < grid.nz(); ++iz) {
    for (int iy = 0; iy < ny; ++iy) {
      if ((iy & 63) == 0) clock.check();
      std::size_t i = grid.linear(0, iy, iz);
      for (int ix = 0; ix < nx; ++ix, ++i) {
        if (up[i] < v.head || up[i - layer] != 0) continue;  // needs headroom and an occupied voxel below
        if (!clear(ix, iy, iz)) continue;
        keys.push_back(key_of(i - static_cast<std::size_t>(iz) * layer, iz));
      }
    }
  }
  if (keys.size() > std::numeric_limits<std::uint32_t>::max() / 2U) {
    throw std::invalid_argument("walk field: too many nodes at resolution " + num(r));
  }
  std::uint32_t compares = 0;  // the clock every 2^20 comparisons, as in surface_cells()
  std::stable_sort(keys.begin(), keys.end(), [&](std::uint64_t a, std::uint64_t b) {
    if ((++compares & 0xFFFFFU) == 0) clock.check();
    return (a >> 32U) < (b >> 32U);
  });
  return keys;
}

/// Visits the nodes of `nodes` in the columns within 2 of (ix, iy) whose rows are in [iz - 2, iz + 3]
/// (y, then x, then rows ascending): visit(x, y, n).
template <class Visit>
void for_nodes_near(const detail::ColumnNodes& nodes, int ix, int iy, int iz, Visit&& visit) {
  for (int y = iy - 2; y <= iy + 2; ++y) {
    for (int x = ix - 2; x <= ix + 2; ++x) {
      if (x < 0 || y < 0 || x >= nodes.nx || y >= nodes.ny) continue;
      const std::size_t c = nodes.column(x, y);
      for (std::uint32_t n = nodes.column_begin[c]; n < nodes.column_begin[c + 1]; ++n) {
        if (nodes.row[n] < iz - 2) continue;
        if (nodes.row[n] > iz + 3) break;
        visit(x, y, n);
      }
    }
  }
}

}  // namespace

WalkField::WalkField(const world::Scene& scene, const world::SupportSurfaces& /*surfaces*/, const Eigen::Vector3d& goal,
                     const WalkFieldOptions& options)
    : options_(options), goal_(goal) {
  const Clock::time_point t0 = Clock::now();
  FieldClock clock("walk field", options.deadline, options.progress, options.progress_seconds);
  options_.progress = {};  // used while building only (it may refer to the caller's locals)
  check_walk_options(options, goal);
  const double r = options.resolution;
  WalkVoxels v;
  v.head = voxel_count("headroom", options.headroom, r, 1);
  v.rise = voxel_count("max_rise", options.max_rise, r, 1);
  v.knee = voxel_count("knee_height", options.knee_height, r, 1);
  v.band = v.knee - v.rise;
  for (const auto& [name, value] :
       {std::pair{"clearance", options.clearance}, {"body_clearance", options.body_clearance}}) {
    if (value / r > 1000.0)
      throw std::invalid_argument("walk field: " + std::string(name) + " " + num(value) +
                                  " is more than 1000 voxels of " + num(r));
  }

  clock.check();
  const world::VoxelGrid grid = world::make_voxel_grid(scene, r);
  clock.check();
  origin_ = grid.origin();
  nodes_.nx = grid.nx();
  nodes_.ny = grid.ny();
  const std::size_t layer = static_cast<std::size_t>(nodes_.nx) * static_cast<std::size_t>(nodes_.ny);
  if (static_cast<double>(layer) > kMaxColumns) {
    throw std::invalid_argument("walk field: resolution " + num(r) + " gives too many columns (" +
                                std::to_string(layer) + ", limit " + num(kMaxColumns) + ")");
  }
  const std::vector<std::uint32_t> node_column = build_columns(
      walk_nodes(grid, free_above(grid, clock).get(), v, options.clearance, options.body_clearance, clock), nodes_);
  clock.check();

  // Moves to the 8 neighbouring columns, dz in [-rise, rise].
  constexpr std::array<Offset, 8> kMoves{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  std::vector<double> weights;
  for (const Offset& o : kMoves) {
    for (int dz = -v.rise; dz <= v.rise; ++dz) {
      weights.push_back(r * std::sqrt(static_cast<double>(o.dx * o.dx + o.dy * o.dy + dz * dz)));
    }
  }
  dijkstra(nodes_, node_column, goal_seeds(goal), kMoves, weights, v.rise, clock);
  build_seconds_ = seconds_since(t0);
}

std::vector<std::pair<double, std::uint32_t>> WalkField::goal_seeds(const Eigen::Vector3d& goal) {
  // The goal's node, else the nodes near it, with their distance to it.
  const double r = options_.resolution;
  std::vector<HeapEntry> heap;
  heap.reserve(nodes_.row.size());
  const Vector3d lifted = goal + Vector3d(0.0, 0.0, 0.5 * r);
  int gx = 0;
  int gy = 0;
  int gz = 0;
  if (cell_of(lifted, origin_, r, gx, gy, gz)) {
    std::ptrdiff_t g = nodes_.find(gx, gy, gz);
    if (g < 0) g = nodes_.find(gx, gy, gz + 1);
    if (g >= 0) {
      heap.emplace_back(0.0, static_cast<std::uint32_t>(g));
    } else {
      for_nodes_near(nodes_, gx, gy, gz, [&](int x, int y, std::uint32_t n) {
        const Vector3d centre = origin_ + r * Vector3d(x + 0.5, y + 0.5, nodes_.row[n] + 0.5);
        heap.emplace_back((lifted - centre).norm(), n);
      });
    }
  }
  if (heap.empty()) {
    throw std::invalid_argument("walk field: goal " + point(goal) + " is not on a support surface of the field");
  }
  for (const HeapEntry& e : heap) nodes_.dist[e.second] = std::min(nodes_.dist[e.second], e.first);
  return heap;
}

double WalkField::nearby(const Eigen::Vector3d& point, int ix, int iy, int iz) const noexcept {
  const double r = options_.resolution;
  double best = kInf;
  for_nodes_near(nodes_, ix, iy, iz, [&](int x, int y, std::uint32_t n) {
    if (!(nodes_.dist[n] < kInf)) return;
    const Vector3d centre = origin_ + r * Vector3d(x + 0.5, y + 0.5, nodes_.row[n] + 0.5);
    best = std::min(best, nodes_.dist[n] + (point - centre).norm());
  });
  return best;
}

double WalkField::at(const Eigen::Vector3d& foot_point) const noexcept {
  const double r = options_.resolution;
  const Vector3d lifted = foot_point + Vector3d(0.0, 0.0, 0.5 * r);
  int ix = 0;
  int iy = 0;
  int iz = 0;
  if (!cell_of(lifted, origin_, r, ix, iy, iz)) return kInf;
  std::ptrdiff_t n = nodes_.find(ix, iy, iz);
  if (n < 0) n = nodes_.find(ix, iy, iz + 1);
  if (n >= 0) return nodes_.dist[static_cast<std::size_t>(n)];
  return nearby(lifted, ix, iy, iz);
}

}  // namespace mrmha::heuristics
