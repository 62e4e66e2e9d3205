#include "mrmha/world/support.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "world_util.h"

namespace mrmha::world {

namespace {

using Eigen::Vector2d;

/// Upright: the solid's local z is the world's z (no roll, no pitch).
bool upright(const Solid& s) { return std::abs(s.pose.linear()(2, 2) - 1.0) < 1e-12; }

double yaw_of(const Solid& s) { return std::atan2(s.pose.linear()(1, 0), s.pose.linear()(0, 0)); }

SupportSurface top_face(const Solid& s, std::size_t part, std::string name) {
  SupportSurface f;
  f.element = s.element;
  f.part = part;
  f.name = std::move(name);
  f.height = s.pose.translation().z() + 0.5 * s.size.z();
  f.centre = s.pose.translation().head<2>();
  f.half_size = 0.5 * s.size.head<2>();
  f.yaw = yaw_of(s);
  return f;
}

/// The strip [u0, u1] x [-w/2, w/2] of a frame at (x, y) turned by yaw, as a polygon.
std::vector<Vector2d> strip(double x, double y, double yaw, double u0, double u1, double w) {
  const Vector2d o(x, y);
  const Vector2d u(std::cos(yaw), std::sin(yaw));
  const Vector2d v(-u.y(), u.x());
  return {o + u0 * u - 0.5 * w * v, o + u1 * u - 0.5 * w * v, o + u1 * u + 0.5 * w * v, o + u0 * u + 0.5 * w * v};
}

}  // namespace

bool SupportSurface::contains(const Vector2d& p, double tolerance) const {
  const Vector2d d = p - centre;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  return std::abs(lx) <= half_size.x() + tolerance && std::abs(ly) <= half_size.y() + tolerance;
}

std::vector<Vector2d> SupportSurface::corners() const {
  const Vector2d u(std::cos(yaw), std::sin(yaw));
  const Vector2d v(-u.y(), u.x());
  const Vector2d a = half_size.x() * u;
  const Vector2d b = half_size.y() * v;
  return {centre - a - b, centre + a - b, centre + a + b, centre - a + b};
}

SupportSurfaces::SupportSurfaces(const Scene& scene) : SupportSurfaces(scene, true) {}

SupportSurfaces::SupportSurfaces(const Scene& scene, bool validate) {
  if (validate) validate_scene(scene);
  solids_ = scene_solids(scene);
  for (const Solid& s : solids_) {
    const std::string base = scene.describe(s.element);
    switch (s.role) {
      case SolidRole::Ground:
      case SolidRole::Platform: surfaces_.push_back(top_face(s, 0, base)); break;
      case SolidRole::Box:
        if (upright(s)) surfaces_.push_back(top_face(s, 0, base));
        break;
      case SolidRole::Step: surfaces_.push_back(top_face(s, s.part, detail::cat(base, " step ", s.part + 1))); break;
      default: break;
    }
  }
  solid_boxes_.reserve(solids_.size());
  for (const Solid& s : solids_) solid_boxes_.push_back(s.aabb());
  by_height_.resize(surfaces_.size());
  for (std::size_t i = 0; i < by_height_.size(); ++i) by_height_[i] = i;
  std::stable_sort(by_height_.begin(), by_height_.end(),
                   [this](std::size_t a, std::size_t b) { return surfaces_[a].height > surfaces_[b].height; });
  surface_axes_.reserve(surfaces_.size());
  slab_cuts_.resize(surfaces_.size());
  for (std::size_t j = 0; j < surfaces_.size(); ++j) {
    surface_axes_.emplace_back(std::cos(surfaces_[j].yaw), std::sin(surfaces_[j].yaw));
    const double z0 = surfaces_[j].height + kEdgeTolerance;
    const double z1 = surfaces_[j].height + kProbeHeight;
    for (std::size_t i = 0; i < solids_.size(); ++i) {
      const Eigen::AlignedBox3d& b = solid_boxes_[i];
      if (b.max().z() <= z0 || b.min().z() >= z1) continue;
      slab_cuts_[j].push_back(
          {Eigen::AlignedBox2d(b.min().head<2>(), b.max().head<2>()), footprint_in_band(solids_[i], z0, z1)});
    }
  }
}

bool SupportSurfaces::clear_above(const std::vector<Vector2d>& hull, std::size_t surface) const {
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : hull) box.extend(p);
  for (const SlabCut& sc : slab_cuts_[surface]) {
    const Eigen::AlignedBox2d& b = sc.bounds;
    if (b.max().x() <= box.min().x() || b.min().x() >= box.max().x() || b.max().y() <= box.min().y() ||
        b.min().y() >= box.max().y()) {
      continue;
    }
    const std::vector<Vector2d>& cut = sc.cut;
    if (hull.size() < 3) {
      // A point or a segment: inside the cut's interior?
      bool inside = cut.size() >= 3;
      for (const Vector2d& p : hull) {
        for (std::size_t k = 0; inside && k < cut.size(); ++k) {
          const Vector2d& a = cut[k];
          const Vector2d& c = cut[(k + 1) % cut.size()];
          const double cross = (c.x() - a.x()) * (p.y() - a.y()) - (c.y() - a.y()) * (p.x() - a.x());
          inside = cross > kEdgeTolerance * (c - a).norm();
        }
      }
      if (inside) return false;
      continue;
    }
    if (convex_polygons_overlap(hull, cut, kEdgeTolerance)) return false;
  }
  return true;
}

namespace support_detail {

/// Whether a polygon of 3 or 4 vertices is strictly convex and counter-clockwise as convex_hull() sees it
/// (every turn above its 1e-15, no vertices within its 1e-12): then its hull is itself (the same edges;
/// with at most 4 left turns it cannot wind twice).
bool small_convex_ccw(std::span<const Vector2d> p) {
  const std::size_t n = p.size();
  if (n < 3 || n > 4) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& a = p[i];
    const Vector2d& b = p[(i + 1) % n];
    const Vector2d& c = p[(i + 2) % n];
    if ((b - a).norm() < 1e-12) return false;
    if ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()) <= 1e-15) return false;
  }
  return true;
}

}  // namespace support_detail

std::optional<SupportHit> SupportSurfaces::support(std::span<const Vector2d> polygon, double z_min,
                                                   double z_max) const {
  if (polygon.empty()) throw std::invalid_argument("support: the polygon has no vertices");
  for (const Vector2d& p : polygon) {
    if (!p.allFinite()) throw std::invalid_argument("support: polygon vertices must be finite");
  }
  if (!std::isfinite(z_min) || !std::isfinite(z_max) || z_min > z_max) {
    throw std::invalid_argument(detail::cat("support: need finite z_min <= z_max, got [", z_min, ", ", z_max, ']'));
  }
  std::vector<Vector2d> hull;  // made on first use
  for (const std::size_t i : by_height_) {
    const SupportSurface& s = surfaces_[i];
    if (s.height > z_max) continue;
    if (s.height < z_min) break;
    // SupportSurface::contains with the surface's precomputed cos/sin (the same values).
    const double c = surface_axes_[i].x();
    const double sn = surface_axes_[i].y();
    const bool inside = std::all_of(polygon.begin(), polygon.end(), [&](const Vector2d& p) {
      const Vector2d d = p - s.centre;
      return std::abs(c * d.x() + sn * d.y()) <= s.half_size.x() + kEdgeTolerance &&
             std::abs(-sn * d.x() + c * d.y()) <= s.half_size.y() + kEdgeTolerance;
    });
    if (!inside) continue;
    if (hull.empty()) {
      hull = support_detail::small_convex_ccw(polygon)
                 ? std::vector<Vector2d>(polygon.begin(), polygon.end())
                 : convex_hull(std::vector<Vector2d>(polygon.begin(), polygon.end()));
    }
    if (clear_above(hull, i)) return SupportHit{i, s.height};
  }
  return std::nullopt;
}

std::optional<SupportHit> SupportSurfaces::support_at(const Vector2d& point, double z_min, double z_max) const {
  return support(std::span<const Vector2d>(&point, 1), z_min, z_max);
}

std::optional<SupportHit> SupportSurfaces::staircase_top(const Staircase& s) const {
  const double u0 = s.length();
  const std::vector<Vector2d> p =
      strip(s.pose.x, s.pose.y, s.pose.yaw, u0 + kJoinTolerance, u0 + s.run, s.width - 2.0 * kJoinTolerance);
  const double h = s.pose.z + s.climb();
  return support(p, h - kLevelTolerance, h + kLevelTolerance);
}

std::optional<SupportHit> SupportSurfaces::staircase_bottom(const Staircase& s) const {
  const std::vector<Vector2d> p =
      strip(s.pose.x, s.pose.y, s.pose.yaw, -s.run, -kJoinTolerance, s.width - 2.0 * kJoinTolerance);
  return support(p, s.pose.z - kLevelTolerance, s.pose.z + kLevelTolerance);
}

std::optional<SupportHit> SupportSurfaces::ladder_top(const Ladder& l) const {
  const double h = l.top_rung_height();
  const double u = h * std::tan(l.incline) + kLadderReach;
  const std::vector<Vector2d> p = strip(l.pose.x, l.pose.y, l.pose.yaw, u, u + 0.2, l.width);
  return support(p, l.pose.z + h - l.spacing, l.pose.z + h + l.spacing);
}

std::optional<SupportHit> SupportSurfaces::ladder_bottom(const Ladder& l) const {
  const std::vector<Vector2d> p = strip(l.pose.x, l.pose.y, l.pose.yaw, -0.2 - l.rails.depth, -l.rails.depth, l.width);
  return support(p, l.pose.z - kLevelTolerance, l.pose.z + kLevelTolerance);
}

}  // namespace mrmha::world
