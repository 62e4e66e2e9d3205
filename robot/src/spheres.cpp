#include "mrmha/robot/spheres.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrmha::robot {

namespace sphere_fit {

constexpr double kRelativePad = 1e-9;
// Against rounding of the poses (the sphere mode's kinematics differ from the exact mode's by rounding).
constexpr double kAbsolutePad = 1e-9;

double padded(double r, const SphereFitOptions& o) { return (r + o.padding) * (1.0 + kRelativePad) + kAbsolutePad; }

void check(const SphereFitOptions& o) {
  if (!std::isfinite(o.spacing) || !(o.spacing > 0.0) || o.spacing > 8.0)
    throw std::invalid_argument("SphereFitOptions: spacing must be in (0, 8]");
  if (!std::isfinite(o.padding) || o.padding < 0.0)
    throw std::invalid_argument("SphereFitOptions: padding must be finite and >= 0");
}

/// The centres along a capsule and the spacing between them (0 for one centre).
struct Centres {
  std::vector<Eigen::Vector3d> points;
  double step = 0.0;
};

Centres centres(const Capsule& c, const SphereFitOptions& o) {
  const double len = c.length();
  const double s = o.spacing * c.radius;
  Centres out;
  if (!(len > 0.0) || !(s > 0.0) || len <= 1e-12) {
    out.points.emplace_back(0.5 * (c.a + c.b));
    return out;
  }
  const double want = std::ceil(len / s - 1e-12);
  const int segments = static_cast<int>(std::clamp(want, 1.0, 64.0));
  out.step = len / segments;
  for (int k = 0; k <= segments; ++k) out.points.emplace_back(c.a + (c.b - c.a) * (static_cast<double>(k) / segments));
  return out;
}

double volume(std::span<const Sphere> s) {
  double v = 0.0;
  for (const Sphere& x : s) v += x.radius * x.radius * x.radius;
  return v;
}

using Triangle = std::array<Eigen::Vector3d, 3>;

/// Splits t at its longest edge until every edge is at most max_edge (pieces cover t).
void split(const Triangle& t, double max_edge, int depth, std::vector<Triangle>& out) {
  int longest = 0;
  double best = -1.0;
  for (int e = 0; e < 3; ++e) {
    const double l = (t[static_cast<std::size_t>((e + 1) % 3)] - t[static_cast<std::size_t>(e)]).squaredNorm();
    if (l > best) {
      best = l;
      longest = e;
    }
  }
  if (best <= max_edge * max_edge || depth >= 24) {
    out.push_back(t);
    return;
  }
  const auto i = static_cast<std::size_t>(longest);
  const auto j = static_cast<std::size_t>((longest + 1) % 3);
  const auto k = static_cast<std::size_t>((longest + 2) % 3);
  const Eigen::Vector3d m = 0.5 * (t[i] + t[j]);
  split({t[i], m, t[k]}, max_edge, depth + 1, out);
  split({m, t[j], t[k]}, max_edge, depth + 1, out);
}

}  // namespace sphere_fit

std::vector<Sphere> cover_capsule(const Capsule& capsule, const SphereFitOptions& options) {
  sphere_fit::check(options);
  const sphere_fit::Centres cs = sphere_fit::centres(capsule, options);
  const double r = cs.points.size() == 1 ? capsule.radius + 0.5 * capsule.length()
                                         : std::sqrt(capsule.radius * capsule.radius + 0.25 * cs.step * cs.step);
  std::vector<Sphere> out;
  for (const Eigen::Vector3d& c : cs.points) out.push_back({c, sphere_fit::padded(r, options)});
  return out;
}

std::vector<Sphere> cover_mesh(const TriangleMesh& mesh, std::span<const Capsule> capsules,
                               const SphereFitOptions& options) {
  sphere_fit::check(options);
  std::vector<Sphere> by_capsule;
  std::vector<Eigen::Vector3d> centres;
  double min_step = std::numeric_limits<double>::infinity();
  for (const Capsule& c : capsules) {
    for (const Sphere& s : cover_capsule(c, options)) by_capsule.push_back(s);
    const sphere_fit::Centres cs = sphere_fit::centres(c, options);
    centres.insert(centres.end(), cs.points.begin(), cs.points.end());
    min_step = std::min(min_step, cs.step > 0.0 ? cs.step : std::max(c.radius, 1e-3));
  }
  if (mesh.triangles.empty() || centres.empty()) return by_capsule;
  const double max_edge = 0.5 * min_step;
  std::vector<double> radius(centres.size(), -1.0);
  std::vector<sphere_fit::Triangle> pieces;
  for (const auto& tri : mesh.triangles) {
    pieces.clear();
    sphere_fit::split({mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]}, max_edge, 0, pieces);
    for (const sphere_fit::Triangle& t : pieces) {
      std::size_t best = 0;
      double best_r = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < centres.size(); ++k) {
        const double r = std::max(
            {(t[0] - centres[k]).squaredNorm(), (t[1] - centres[k]).squaredNorm(), (t[2] - centres[k]).squaredNorm()});
        if (r < best_r) {
          best_r = r;
          best = k;
        }
      }
      radius[best] = std::max(radius[best], std::sqrt(best_r));
    }
  }
  std::vector<Sphere> by_triangle;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    if (radius[k] >= 0.0) by_triangle.push_back({centres[k], sphere_fit::padded(radius[k], options)});
  }
  return sphere_fit::volume(by_triangle) < sphere_fit::volume(by_capsule) ? by_triangle : by_capsule;
}

Sphere bounding_sphere(std::span<const Sphere> spheres) {
  if (spheres.empty()) return {Eigen::Vector3d::Zero(), -1.0};
  auto reach = [&](const Eigen::Vector3d& c) {
    double r = 0.0;
    for (const Sphere& s : spheres) r = std::max(r, (s.centre - c).norm() + s.radius);
    return r;
  };
  // From the middle of the centres' box, a pattern search on the (convex) reach: the radius is
  // recomputed exactly at the end, so the search only makes the ball smaller, never wrong.
  Eigen::AlignedBox3d box;
  for (const Sphere& s : spheres) box.extend(s.centre);
  Eigen::Vector3d c = box.center();
  double best = reach(c);
  double step = 0.25 * std::max(best, 1e-6);
  for (int k = 0; k < 200 && step > 1e-7 * best; ++k) {
    bool moved = false;
    for (int a = 0; a < 3; ++a) {
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector3d t = c + sign * step * Eigen::Vector3d::Unit(a);
        const double r = reach(t);
        if (r < best) {
          best = r;
          c = t;
          moved = true;
        }
      }
    }
    if (!moved) step *= 0.5;
  }
  Sphere out{c, reach(c)};
  out.radius = out.radius * (1.0 + sphere_fit::kRelativePad) + sphere_fit::kAbsolutePad;
  return out;
}

}  // namespace mrmha::robot
