#include "mrmha/world/distance_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/world/collision_world.h"

namespace mrmha::world {

namespace distance_field_detail {

/// The largest float <= x (x finite or +-infinity).
float float_below(double x) {
  if (x >= static_cast<double>(std::numeric_limits<float>::max())) return std::numeric_limits<float>::max();
  if (x <= -static_cast<double>(std::numeric_limits<float>::max())) return -std::numeric_limits<float>::infinity();
  auto f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

void check_options(const DistanceFieldOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("DistanceField: " + what); };
  if (!std::isfinite(o.cell) || !(o.cell > 0.0)) bad("cell must be finite and > 0");
  if (!std::isfinite(o.near) || o.near < 0.0) bad("near must be finite and >= 0");
  if (!std::isfinite(o.padding) || o.padding < 0.0) bad("padding must be finite and >= 0");
  if (!std::isfinite(o.margin) || o.margin < 0.0) bad("margin must be finite and >= 0");
  if (!std::isfinite(o.reach) || o.reach < o.near + 0.5 * std::sqrt(3.0) * o.cell)
    bad("reach must be finite and at least near + the cell's half diagonal");
}

DistanceField::FieldSolid field_solid(const Solid& s) {
  DistanceField::FieldSolid f;
  f.to_local = s.pose.linear().transpose();
  f.centre = s.pose.translation();
  if (s.shape == SolidShape::Box) {
    f.half = 0.5 * s.size;
  } else {
    f.half = Eigen::Vector3d(s.radius(), s.radius(), 0.5 * s.length());
    f.cylinder = 1;
  }
  return f;
}

/// The index of brick (bx, by, bz) of a brick grid of `dims`, x fastest.
std::size_t brick_index(const Eigen::Vector3i& dims, int bx, int by, int bz) {
  return static_cast<std::size_t>(bx) +
         static_cast<std::size_t>(dims.x()) *
             (static_cast<std::size_t>(by) + static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(bz));
}

/// Distance from p to the box (0 inside).
double box_distance(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (b.min() - p).cwiseMax(p - b.max()).cwiseMax(0.0);
  return d.norm();
}

}  // namespace distance_field_detail

using distance_field_detail::float_below;

double DistanceField::FieldSolid::signed_distance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d q = to_local * (p - centre);
  if (cylinder == 0) {
    const Eigen::Vector3d d = q.cwiseAbs() - half;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
  }
  const double dr = std::sqrt(q.x() * q.x() + q.y() * q.y()) - half.x();
  const double da = std::abs(q.z()) - half.z();
  const double ox = std::max(dr, 0.0);
  const double oz = std::max(da, 0.0);
  return std::sqrt(ox * ox + oz * oz) + std::min(std::max(dr, da), 0.0);
}

DistanceField::DistanceField(const CollisionWorld& world, const DistanceFieldOptions& options)
    : DistanceField(std::span<const Solid>(world.solids()), options) {}

DistanceField::DistanceField(std::span<const Solid> solids, const DistanceFieldOptions& options)
    : options_(options), inv_cell_(1.0 / options.cell) {
  distance_field_detail::check_options(options_);
  if (solids.empty()) return;
  if (solids.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("DistanceField: too many solids");
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(solids.size());
  solids_.reserve(solids.size());
  for (const Solid& s : solids) {
    solids_.push_back(distance_field_detail::field_solid(s));
    boxes.push_back(s.aabb());
    bounds_.extend(boxes.back());
  }
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(options_.padding);
  const Eigen::Vector3d lo = bounds_.min() - pad;
  const Eigen::Vector3d extent = bounds_.max() + pad - lo;
  double count = 1.0;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(std::ceil(extent[a] * inv_cell_ - 1e-9)));
    count *= dims_[a];
  }
  if (count > static_cast<double>(options_.max_cells)) {
    throw std::invalid_argument("DistanceField: " + std::to_string(static_cast<long long>(count)) + " cells at cell " +
                                std::to_string(options_.cell) + " m, more than the limit of " +
                                std::to_string(options_.max_cells));
  }
  grid_ = Eigen::AlignedBox3d(lo, lo + options_.cell * dims_.cast<double>());
  const auto n = static_cast<std::size_t>(count);
  const double h = 0.5 * std::sqrt(3.0) * options_.cell;
  const double list_limit = h + options_.near;
  std::vector<double> nearest(n, options_.reach);  // min over all solids of sd_i(c), capped at reach
  std::vector<double> unlisted(n, options_.reach);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;  // (cell, solid)
  const auto nx = static_cast<std::size_t>(dims_.x());
  const std::size_t nxy = nx * static_cast<std::size_t>(dims_.y());
  for (std::size_t i = 0; i < solids_.size(); ++i) {
    Eigen::Vector3i first;
    Eigen::Vector3i last;
    for (int a = 0; a < 3; ++a) {
      // Cells whose centre is within reach of the solid's bounds along this axis.
      const double c0 = (boxes[i].min()[a] - options_.reach - lo[a]) * inv_cell_ - 0.5;
      const double c1 = (boxes[i].max()[a] + options_.reach - lo[a]) * inv_cell_ - 0.5;
      first[a] = std::clamp(static_cast<int>(std::ceil(c0)), 0, dims_[a] - 1);
      last[a] = std::clamp(static_cast<int>(std::floor(c1)), 0, dims_[a] - 1);
    }
    for (int z = first.z(); z <= last.z(); ++z) {
      for (int y = first.y(); y <= last.y(); ++y) {
        for (int x = first.x(); x <= last.x(); ++x) {
          const Eigen::Vector3d c = lo + options_.cell * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
          const double d = solids_[i].signed_distance(c);
          const std::size_t k =
              static_cast<std::size_t>(x) + nx * static_cast<std::size_t>(y) + nxy * static_cast<std::size_t>(z);
          nearest[k] = std::min(nearest[k], d);
          if (d <= list_limit) {
            entries.emplace_back(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(i));
          } else {
            unlisted[k] = std::min(unlisted[k], d);
          }
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  if (entries.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("DistanceField: too many near-list entries");
  cells_.resize(n);
  lists_.reserve(entries.size());
  std::size_t e = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Cell& cell = cells_[k];
    cell.lower = float_below(nearest[k] - h);
    cell.rest = float_below(unlisted[k] - h);
    cell.first = static_cast<std::uint32_t>(lists_.size());
    while (e < entries.size() && entries[e].first == k) lists_.push_back(entries[e++].second);
    cell.count = static_cast<std::uint32_t>(lists_.size() - cell.first);
    if (cell.count > 0) ++near_cells_;
  }
  build_bricks();
}

void DistanceField::build_bricks() {
  brick_dims_ = Eigen::Vector3i((dims_.x() + kBrick - 1) / kBrick, (dims_.y() + kBrick - 1) / kBrick, dims_.z());
  brick_lower_.assign(static_cast<std::size_t>(brick_dims_.prod()), std::numeric_limits<float>::infinity());
  std::size_t k = 0;
  for (int z = 0; z < dims_.z(); ++z) {
    for (int y = 0; y < dims_.y(); ++y) {
      for (int x = 0; x < dims_.x(); ++x, ++k) {
        float& b = brick_lower_[distance_field_detail::brick_index(brick_dims_, x / kBrick, y / kBrick, z)];
        b = std::min(b, cells_[k].lower);
      }
    }
  }
}

DistanceField DistanceField::from_parts(const DistanceFieldOptions& options, const Eigen::AlignedBox3d& grid,
                                        const Eigen::Vector3i& dims, std::vector<FieldSolid> solids,
                                        std::vector<Cell> cells, std::vector<std::uint32_t> lists) {
  auto bad = [](const char* what) { throw std::invalid_argument(std::string("DistanceField parts: ") + what); };
  distance_field_detail::check_options(options);
  DistanceField f;
  f.options_ = options;
  f.inv_cell_ = 1.0 / options.cell;
  if (solids.empty()) {
    if (!cells.empty() || !lists.empty()) bad("cells without solids");
    return f;
  }
  double count = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 1) bad("dimension < 1");
    count *= dims[a];
  }
  if (count > static_cast<double>(options.max_cells) || static_cast<std::size_t>(count) != cells.size())
    bad("cell count does not match the dimensions");
  if (!grid.min().allFinite() || !grid.max().allFinite()) bad("grid bounds not finite");
  const Eigen::Vector3d expect = grid.min() + options.cell * dims.cast<double>();
  if (((grid.max() - expect).cwiseAbs().array() > 1e-9 * (1.0 + expect.cwiseAbs().array())).any())
    bad("grid bounds do not match the dimensions");
  for (const FieldSolid& s : solids) {
    if (!s.to_local.allFinite() || !s.centre.allFinite() || !s.half.allFinite() || (s.half.array() <= 0.0).any() ||
        s.cylinder > 1 || !(s.to_local.transpose() * s.to_local).isApprox(Eigen::Matrix3d::Identity(), 1e-9)) {
      bad("a solid is not valid");
    }
  }
  std::size_t near_cells = 0;
  for (const Cell& c : cells) {
    if (std::isnan(c.lower) || std::isnan(c.rest) || c.rest < c.lower) bad("a cell's bounds are not valid");
    if (static_cast<std::size_t>(c.first) + c.count > lists.size()) bad("a cell's list is out of range");
    if (c.count > 0) ++near_cells;
  }
  for (const std::uint32_t s : lists) {
    if (s >= solids.size()) bad("a list names no solid");
  }
  f.grid_ = grid;
  f.dims_ = dims;
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(options.padding);
  f.bounds_ = Eigen::AlignedBox3d(grid.min() + pad, (grid.min() + pad).cwiseMax(grid.max() - pad));
  f.solids_ = std::move(solids);
  f.cells_ = std::move(cells);
  f.lists_ = std::move(lists);
  f.near_cells_ = near_cells;
  f.build_bricks();
  return f;
}

std::size_t DistanceField::memory_bytes() const noexcept {
  return cells_.capacity() * sizeof(Cell) + lists_.capacity() * sizeof(std::uint32_t) +
         solids_.capacity() * sizeof(FieldSolid) + brick_lower_.capacity() * sizeof(float);
}

std::ptrdiff_t DistanceField::locate(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d u = (p - grid_.min()) * inv_cell_;
  // Written so that NaN fails every comparison and lands outside.
  if (!(u.x() >= 0.0 && u.y() >= 0.0 && u.z() >= 0.0 && u.x() < dims_.x() && u.y() < dims_.y() && u.z() < dims_.z())) {
    return -1;
  }
  const auto x = static_cast<std::ptrdiff_t>(u.x());
  const auto y = static_cast<std::ptrdiff_t>(u.y());
  const auto z = static_cast<std::ptrdiff_t>(u.z());
  return x + dims_.x() * (y + static_cast<std::ptrdiff_t>(dims_.y()) * z);
}

bool DistanceField::exterior_free(const Eigen::Vector3d& p, double r) const {
  if (!p.allFinite()) return false;
  if (distance_field_detail::box_distance(bounds_, p) > r) return true;
  for (const FieldSolid& s : solids_) {
    if (!(s.signed_distance(p) > r)) return false;
  }
  return true;
}

bool DistanceField::sphere_free(const Eigen::Vector3d& centre, double radius) const {
  const double r = radius + options_.margin;
  if (solids_.empty()) return centre.allFinite();
  const std::ptrdiff_t k = locate(centre);
  if (k < 0) return exterior_free(centre, r);
  const Cell& c = cells_[static_cast<std::size_t>(k)];
  if (static_cast<double>(c.lower) > r) return true;
  if (!(static_cast<double>(c.rest) > r)) return false;
  const std::uint32_t* list = lists_.data() + c.first;
  for (std::uint32_t i = 0; i < c.count; ++i) {
    if (!(solids_[list[i]].signed_distance(centre) > r)) return false;
  }
  return true;
}

namespace distance_field_detail {

/// The closest point of the box (world axes `axes`, centre, half extents) to `p`.
Eigen::Vector3d box_closest(const Eigen::Matrix3d& axes, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                            const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (axes.transpose() * (p - centre)).cwiseMax(-half).cwiseMin(half);
  return centre + axes * q;
}

/// The closest point of the segment centre +- h a (a unit) to `p`.
Eigen::Vector3d segment_closest(const Eigen::Vector3d& centre, const Eigen::Vector3d& a, double h,
                                const Eigen::Vector3d& p) {
  return centre + std::clamp(a.dot(p - centre), -h, h) * a;
}

}  // namespace distance_field_detail

bool DistanceField::box_separated(std::uint32_t i, const Eigen::Matrix3d& axes, const Eigen::Vector3d& centre,
                                  const Eigen::Vector3d& half, double m) const {
  const FieldSolid& s = solids_[i];
  const Eigen::Vector3d d = s.centre - centre;
  const double gap = m + 1e-9;  // rounding of the projections (coordinates of tens of metres: ~1e-13)
  // The query box's projection radius along unit u.
  const auto box_radius = [&](const Eigen::Vector3d& u) {
    return half.x() * std::abs(u.dot(axes.col(0))) + half.y() * std::abs(u.dot(axes.col(1))) +
           half.z() * std::abs(u.dot(axes.col(2)));
  };
  if (s.cylinder == 0) {
    // The solid's axes in the world: the rows of to_local.
    const auto solid_radius = [&](const Eigen::Vector3d& u) {
      return s.half.x() * std::abs(u.dot(s.to_local.row(0))) + s.half.y() * std::abs(u.dot(s.to_local.row(1))) +
             s.half.z() * std::abs(u.dot(s.to_local.row(2)));
    };
    const auto apart = [&](const Eigen::Vector3d& u) {
      return std::abs(u.dot(d)) > box_radius(u) + solid_radius(u) + gap;
    };
    for (int k = 0; k < 3; ++k)
      if (apart(s.to_local.row(k).transpose())) return true;
    for (int k = 0; k < 3; ++k)
      if (apart(axes.col(k))) return true;
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d u = axes.col(j).cross(s.to_local.row(k).transpose());
        const double n = u.norm();
        if (n > 1e-6 && apart(u / n)) return true;
      }
    }
    return false;
  }
  // Cylinder: radius r = half.x, half length h = half.z, axis a (local z).
  const Eigen::Vector3d a = s.to_local.row(2).transpose();
  const double r = s.half.x();
  const double h = s.half.z();
  const auto apart = [&](const Eigen::Vector3d& u) {
    const double ua = u.dot(a);
    const double cyl = h * std::abs(ua) + r * std::sqrt(std::max(0.0, 1.0 - ua * ua));
    return std::abs(u.dot(d)) > box_radius(u) + cyl + gap;
  };
  const auto try_axis = [&](const Eigen::Vector3d& v) {
    const double n = v.norm();
    return n > 1e-9 && apart(v / n);
  };
  if (apart(a)) return true;
  for (int k = 0; k < 3; ++k)
    if (apart(axes.col(k))) return true;
  for (int k = 0; k < 3; ++k)
    if (try_axis(a.cross(axes.col(k)))) return true;
  if (try_axis(d) || try_axis(d - d.dot(a) * a)) return true;
  // The direction between the nearest points of the box and the cylinder's axis segment
  // (alternating projections between the two convex sets: a few rounds come close).
  Eigen::Vector3d q = centre;
  Eigen::Vector3d p = distance_field_detail::segment_closest(s.centre, a, h, q);
  for (int it = 0; it < 4; ++it) {
    q = distance_field_detail::box_closest(axes, centre, half, p);
    p = distance_field_detail::segment_closest(s.centre, a, h, q);
  }
  return try_axis(p - q);
}

bool DistanceField::box_free(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) const {
  if (!pose.matrix().allFinite() || !half.allFinite()) return false;
  if ((half.array() <= 0.0).any()) return true;
  if (solids_.empty()) return true;
  const double m = options_.margin;
  const Eigen::Matrix3d axes = pose.linear();
  const Eigen::Vector3d centre = pose.translation();
  // One cell's bound may clear the whole box: d(p) >= d(centre) - |half| (1-Lipschitz).
  if (const std::ptrdiff_t k = locate(centre);
      k >= 0 && static_cast<double>(cells_[static_cast<std::size_t>(k)].lower) > half.norm() + m) {
    return true;
  }
  if (!(options_.padding > m)) {  // the grid's outside does not clear the box: every solid exactly
    for (std::uint32_t i = 0; i < solids_.size(); ++i)
      if (!box_separated(i, axes, centre, half, m)) return false;
    return true;
  }
  const Eigen::Vector3d ext = axes.cwiseAbs() * half + Eigen::Vector3d::Constant(m + 1e-9);
  const Eigen::Vector3d u0 = (centre - ext - grid_.min()) * inv_cell_;
  const Eigen::Vector3d u1 = (centre + ext - grid_.min()) * inv_cell_;
  Eigen::Vector3i first;
  Eigen::Vector3i last;
  for (int a = 0; a < 3; ++a) {
    // Wholly outside the grid: every point is farther than padding (> m) from every solid.
    if (u1[a] < 0.0 || u0[a] >= dims_[a]) return true;
    first[a] = std::max(0, static_cast<int>(std::floor(u0[a])));
    last[a] = std::min(dims_[a] - 1, static_cast<int>(std::floor(u1[a])));
  }
  constexpr std::size_t kSeen = 32;
  std::array<std::uint32_t, kSeen> seen{};
  std::size_t seen_count = 0;
  const auto nx = static_cast<std::size_t>(dims_.x());
  const std::size_t nxy = nx * static_cast<std::size_t>(dims_.y());
  // The cells of one brick within [first, last].
  const auto visit = [&](const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
    for (int z = lo.z(); z <= hi.z(); ++z) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        const std::size_t row = nx * static_cast<std::size_t>(y) + nxy * static_cast<std::size_t>(z);
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Cell& c = cells_[row + static_cast<std::size_t>(x)];
          if (static_cast<double>(c.lower) > m) continue;
          if (!(static_cast<double>(c.rest) > m)) return false;
          const std::uint32_t* list = lists_.data() + c.first;
          for (std::uint32_t e = 0; e < c.count; ++e) {
            const std::uint32_t i = list[e];
            if (std::find(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(seen_count), i) !=
                seen.begin() + static_cast<std::ptrdiff_t>(seen_count))
              continue;
            if (!box_separated(i, axes, centre, half, m)) return false;
            if (seen_count < kSeen) seen[seen_count++] = i;  // else tested again: slower, still exact
          }
        }
      }
    }
    return true;
  };
  const Eigen::Vector3i brick_size(kBrick, kBrick, 1);
  const Eigen::Vector3i b0(first.x() / kBrick, first.y() / kBrick, first.z());
  const Eigen::Vector3i b1(last.x() / kBrick, last.y() / kBrick, last.z());
  for (int bz = b0.z(); bz <= b1.z(); ++bz) {
    for (int by = b0.y(); by <= b1.y(); ++by) {
      for (int bx = b0.x(); bx <= b1.x(); ++bx) {
        const float bl = brick_lower_[distance_field_detail::brick_index(brick_dims_, bx, by, bz)];
        if (static_cast<double>(bl) > m) continue;  // every cell of the brick has lower > m
        const Eigen::Vector3i at = Eigen::Vector3i(bx, by, bz).cwiseProduct(brick_size);
        if (!visit(at.cwiseMax(first), (at + brick_size - Eigen::Vector3i::Ones()).cwiseMin(last))) return false;
      }
    }
  }
  return true;
}

double DistanceField::distance_lower_bound(const Eigen::Vector3d& p) const {
  if (solids_.empty()) return std::numeric_limits<double>::infinity();
  const std::ptrdiff_t k = locate(p);
  if (k < 0) {
    if (!p.allFinite()) return -std::numeric_limits<double>::infinity();
    double best = std::numeric_limits<double>::infinity();
    for (const FieldSolid& s : solids_) best = std::min(best, s.signed_distance(p));
    return best;
  }
  const Cell& c = cells_[static_cast<std::size_t>(k)];
  double best = static_cast<double>(c.rest);
  const std::uint32_t* list = lists_.data() + c.first;
  for (std::uint32_t i = 0; i < c.count; ++i) best = std::min(best, solids_[list[i]].signed_distance(p));
  return std::max(best, static_cast<double>(c.lower));
}

}  // namespace mrmha::world
