#pragma once
// Exact narrow-phase tests of the primitive pairs the robot's fast mode asks
// for most (a link capsule or sphere against a box solid of the world), in
// closed form instead of FCL's GJK/MPR through libccd: the same geometry (the
// FCL objects' own sizes and poses), the same answer up to rounding where the
// shapes do not touch, about 10x cheaper (bench_micro: BM_CapsuleBox_*).
// Touching (distance == radius) counts as a collision, as in FCL.
// Threads: pure functions.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include <Eigen/Core>

namespace mrmha::world::detail {

/// Squared distance from point p to the axis-aligned box [-h, h].
[[nodiscard]] inline double point_box_distance_squared(const Eigen::Vector3d& p, const Eigen::Vector3d& h) noexcept {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = std::abs(p[i]) - h[i];
    if (e > 0.0) s += e * e;
  }
  return s;
}

/// Squared distance from the segment [a, b] to the axis-aligned box [-h, h] (all in the box's frame).
/// Exact: the squared distance along the segment, f(t) with p(t) = a + t (b - a), is convex and, between
/// the parameters where p(t) crosses a face plane (at most six), a quadratic in t with a fixed set of
/// clamped axes; its minimum on each piece is taken in closed form and the least of them returned.
[[nodiscard]] inline double segment_box_distance_squared(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                         const Eigen::Vector3d& h) noexcept {
  const Eigen::Vector3d d = b - a;
  std::array<double, 8> ts{};
  std::size_t n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double c : {-h[i], h[i]}) {
      const double t = (c - a[i]) / d[i];
      if (t > 0.0 && t < 1.0) ts[n++] = t;
    }
  }
  ts[n++] = 1.0;
  for (std::size_t i = 1; i < n; ++i)  // insertion sort of at most 8 parameters
    for (std::size_t j = i; j > 0 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  double best = std::min(point_box_distance_squared(a, h), point_box_distance_squared(b, h));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k];
    const double t1 = ts[k + 1];
    if (!(t1 > t0)) continue;
    const Eigen::Vector3d mid = a + 0.5 * (t0 + t1) * d;
    // On (t0, t1) each axis stays below -h, inside, or above +h: f(t) = sum over the outside axes of
    // (a_i + t d_i - c_i)^2, minimal at t = -sum d_i (a_i - c_i) / sum d_i^2.
    double num = 0.0;
    double den = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(mid[i]) <= h[i]) continue;
      const double c = mid[i] > 0.0 ? h[i] : -h[i];
      num -= d[i] * (a[i] - c);
      den += d[i] * d[i];
    }
    if (den <= 0.0) {  // inside the box on this piece, or parallel to it at a constant distance
      best = std::min(best, point_box_distance_squared(mid, h));
      continue;
    }
    const double t = std::clamp(num / den, t0, t1);
    best = std::min(best, point_box_distance_squared(a + t * d, h));
  }
  return best;
}

}  // namespace mrmha::world::detail
