#include "mrmha/robot/capsule.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace mrmha::robot {

double Capsule::volume() const {
  const double r = radius;
  return std::numbers::pi * r * r * length() + 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

namespace {

double point_segment_distance_squared(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

}  // namespace

bool Capsule::contains(const Eigen::Vector3d& p, double tolerance) const {
  const double r = radius + tolerance;
  return point_segment_distance_squared(p, a, b) <= r * r;
}

Capsule transformed(const Capsule& c, const Eigen::Isometry3d& pose) {
  return Capsule{pose * c.a, pose * c.b, c.radius};
}

// Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
double segment_distance_squared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) {
  constexpr double kEps = 1e-18;
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a <= kEps && e <= kEps) return r.squaredNorm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > kEps * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

double capsule_distance(const Capsule& c, const Capsule& d) {
  return std::sqrt(segment_distance_squared(c.a, c.b, d.a, d.b)) - c.radius - d.radius;
}

namespace {

struct Circle {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double r2 = -1.0;  // squared radius; < 0: empty
  [[nodiscard]] bool holds(const Eigen::Vector2d& p) const {
    return (p - c).squaredNorm() <= r2 * (1.0 + 1e-12) + 1e-24;
  }
};

Circle circle_of(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d c = 0.5 * (a + b);
  return {c, (a - c).squaredNorm()};
}

Circle circle_of(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-300) {  // collinear: the circle of the two farthest
    Circle best = circle_of(a, b);
    for (const Circle& k : {circle_of(a, c), circle_of(b, c)}) {
      if (k.r2 > best.r2) best = k;
    }
    return best;
  }
  const double ab2 = ab.squaredNorm();
  const double ac2 = ac.squaredNorm();
  const Eigen::Vector2d off((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
  return {a + off, off.squaredNorm()};
}

// Smallest enclosing circle (Welzl's algorithm, iterative, expected linear time
// after a deterministic shuffle).
Circle enclosing_circle(std::vector<Eigen::Vector2d> pts) {
  std::mt19937 rng(12345);
  std::shuffle(pts.begin(), pts.end(), rng);
  Circle c;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (c.holds(pts[i])) continue;
    c = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (c.holds(pts[j])) continue;
      c = circle_of(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!c.holds(pts[k])) c = circle_of(pts[i], pts[j], pts[k]);
      }
    }
  }
  return c;
}

/// `points` without repeats (bit-for-bit equal coordinates). The minima and maxima fit_along()
/// takes over the points are the same over the distinct ones, and a mesh's triangle list repeats
/// every vertex (about six times on a closed mesh): the fit ran over six times the work it needs.
std::vector<Eigen::Vector3d> distinct_points(std::span<const Eigen::Vector3d> points) {
  const auto bits = [](const Eigen::Vector3d& p) {
    return std::array{std::bit_cast<std::uint64_t>(p.x()), std::bit_cast<std::uint64_t>(p.y()),
                      std::bit_cast<std::uint64_t>(p.z())};
  };
  std::vector<Eigen::Vector3d> out(points.begin(), points.end());
  std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return bits(a) < bits(b); });
  out.erase(std::unique(out.begin(), out.end(), [&](const auto& a, const auto& b) { return bits(a) == bits(b); }),
            out.end());
  return out;
}

/// The capsule around `axis` (unit) with the smallest volume among a few radii. `points` (in
/// their order, with repeats) give the enclosing circle; `distinct` (the same points without
/// repeats) the extents and the radius, which are minima and maxima over the points.
Capsule fit_along(std::span<const Eigen::Vector3d> points, std::span<const Eigen::Vector3d> distinct,
                  const Eigen::Vector3d& axis) {
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);
  std::vector<Eigen::Vector2d> all_flat;
  all_flat.reserve(points.size());
  for (const Eigen::Vector3d& p : points) all_flat.emplace_back(p.dot(u), p.dot(v));
  const Circle circle = enclosing_circle(std::move(all_flat));
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(distinct.size());
  for (const Eigen::Vector3d& p : distinct) flat.emplace_back(p.dot(u), p.dot(v));
  const double r0 = std::sqrt(std::max(circle.r2, 0.0));
  Capsule best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (const double factor : {1.0, 1.05, 1.1, 1.2, 1.35, 1.5, 1.75, 2.0}) {
    const double r = r0 * factor;
    double t_lo = std::numeric_limits<double>::infinity();   // min of t + s
    double t_hi = -std::numeric_limits<double>::infinity();  // max of t - s
    for (std::size_t i = 0; i < distinct.size(); ++i) {
      const double t = distinct[i].dot(axis);
      const double d2 = (flat[i] - circle.c).squaredNorm();
      const double s = std::sqrt(std::max(r * r - d2, 0.0));
      t_lo = std::min(t_lo, t + s);
      t_hi = std::max(t_hi, t - s);
    }
    double t0 = t_lo;
    double t1 = t_hi;
    if (t0 > t1) t0 = t1 = 0.5 * (t_lo + t_hi);
    const Eigen::Vector3d centre = circle.c.x() * u + circle.c.y() * v;
    Capsule c{centre + t0 * axis, centre + t1 * axis, r};
    // The exact radius this segment needs (rounding, the clamp above).
    double need2 = 0.0;
    for (const Eigen::Vector3d& p : distinct) need2 = std::max(need2, point_segment_distance_squared(p, c.a, c.b));
    c.radius = std::sqrt(need2);
    const double vol = c.volume();
    if (vol < best_volume) {
      best_volume = vol;
      best = c;
    }
  }
  return best;
}

std::vector<Eigen::Vector3d> candidate_axes(std::span<const Eigen::Vector3d> points,
                                            std::span<const Eigen::Vector3d> extra_axes) {
  std::vector<Eigen::Vector3d> axes;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  for (int i = 2; i >= 0; --i) axes.push_back(eig.eigenvectors().col(i).normalized());
  // The axis through the two points farthest apart along the major axis.
  const Eigen::Vector3d major = axes.front();
  auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                      [&](const auto& x, const auto& y) { return x.dot(major) < y.dot(major); });
  if ((*hi - *lo).norm() > 0.0) axes.push_back((*hi - *lo).normalized());
  axes.emplace_back(Eigen::Vector3d::UnitX());
  axes.emplace_back(Eigen::Vector3d::UnitY());
  axes.emplace_back(Eigen::Vector3d::UnitZ());
  for (const Eigen::Vector3d& a : extra_axes) {
    if (a.allFinite() && a.norm() > 1e-12) axes.push_back(a.normalized());
  }
  for (Eigen::Vector3d& a : axes) {
    if (!a.allFinite()) a = Eigen::Vector3d::UnitZ();
  }
  return axes;
}

}  // namespace

Capsule fit_capsule(std::span<const Eigen::Vector3d> points, std::span<const Eigen::Vector3d> extra_axes,
                    double padding) {
  if (points.empty()) throw std::invalid_argument("fit_capsule: no points");
  double extent = 0.0;
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("fit_capsule: a point is not finite");
    extent = std::max(extent, p.cwiseAbs().maxCoeff());
  }
  const std::vector<Eigen::Vector3d> distinct = distinct_points(points);
  Capsule best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& axis : candidate_axes(points, extra_axes)) {
    const Capsule c = fit_along(points, distinct, axis);
    const double vol = c.volume();
    if (vol < best_volume) {
      best_volume = vol;
      best = c;
    }
  }
  // Rounding of the transforms applied later is ~1e-16 * extent; pad far above it.
  best.radius += padding + 1e-9 * std::max(1.0, extent);
  return best;
}

namespace {

/// The triangles split into `k` slabs along `axis` (by centroid), as point sets
/// (all vertices of each slab's triangles). mode 0: slabs of equal length;
/// mode 1: slabs of equal triangle count.
std::vector<std::vector<Eigen::Vector3d>> slabs(const TriangleMesh& mesh, const Eigen::Vector3d& axis, int k,
                                                int mode) {
  const std::size_t n = mesh.triangles.size();
  std::vector<double> key(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    key[t] = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]).dot(axis) / 3.0;
  }
  const auto kk = static_cast<std::size_t>(k);
  std::vector<std::size_t> slab_of(n, 0);
  if (mode == 0) {
    const auto [lo, hi] = std::minmax_element(key.begin(), key.end());
    const double width = (*hi - *lo) / static_cast<double>(k);
    for (std::size_t t = 0; t < n; ++t) {
      const double s = width > 0.0 ? std::floor((key[t] - *lo) / width) : 0.0;
      slab_of[t] = std::min(kk - 1, static_cast<std::size_t>(std::max(s, 0.0)));
    }
  } else {
    std::vector<std::size_t> order(n);
    for (std::size_t t = 0; t < n; ++t) order[t] = t;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
    for (std::size_t i = 0; i < n; ++i) slab_of[order[i]] = std::min(kk - 1, i * kk / n);
  }
  std::vector<std::vector<Eigen::Vector3d>> out(kk);
  for (std::size_t t = 0; t < n; ++t) {
    for (const std::uint32_t v : mesh.triangles[t]) out[slab_of[t]].push_back(mesh.vertices[v]);
  }
  std::erase_if(out, [](const auto& s) { return s.empty(); });
  return out;
}

double total_volume(const std::vector<Capsule>& cs) {
  double v = 0.0;
  for (const Capsule& c : cs) v += c.volume();
  return v;
}

}  // namespace

std::vector<Capsule> fit_capsules(const TriangleMesh& mesh, std::span<const Eigen::Vector3d> extra_axes,
                                  const CapsuleFitOptions& options) {
  if (options.max_capsules < 1 || options.max_capsules > 8) {
    throw std::invalid_argument("fit_capsules: max_capsules must be in 1..8");
  }
  validate_mesh(mesh, "fit_capsules");
  // Only the vertices of triangles matter.
  std::vector<Eigen::Vector3d> used;
  used.reserve(mesh.triangles.size() * 3);
  for (const auto& tri : mesh.triangles) {
    for (const std::uint32_t v : tri) used.push_back(mesh.vertices[v]);
  }
  std::vector<Capsule> best{fit_capsule(used, extra_axes, options.padding)};
  double best_volume = total_volume(best);
  Eigen::Vector3d axis = best.front().b - best.front().a;
  if (axis.norm() < 1e-12) return best;  // a sphere: nothing to split along
  axis.normalize();
  for (int k = 2; k <= options.max_capsules; ++k) {
    for (int mode = 0; mode < 2; ++mode) {
      std::vector<Capsule> trial;
      for (const auto& pts : slabs(mesh, axis, k, mode)) trial.push_back(fit_capsule(pts, extra_axes, options.padding));
      const double vol = total_volume(trial);
      if (vol < (1.0 - options.min_gain) * best_volume) {
        best = std::move(trial);
        best_volume = vol;
      }
    }
  }
  return best;
}

}  // namespace mrmha::robot
