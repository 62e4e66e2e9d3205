#include "mrmha/world/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "world_util.h"

namespace mrmha::world {

namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

/// Handrail profile of staircases (side of the square posts and rail).
constexpr double kStairRailThickness = 0.05;
/// Staircase handrail posts are at most this far apart along the flight.
constexpr double kStairPostSpacing = 1.2;

Isometry3d frame(double x, double y, double z, double yaw) {
  Isometry3d t = Isometry3d::Identity();
  t.translate(Vector3d(x, y, z));
  t.rotate(AngleAxisd(yaw, Vector3d::UnitZ()));
  return t;
}

Isometry3d local(const Vector3d& centre, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Isometry3d t = Isometry3d::Identity();
  t.translate(centre);
  t.rotate(rotation);
  return t;
}

struct Builder {
  ElementRef element;
  std::vector<Solid>& out;
  std::size_t part = 0;

  void box(const Vector3d& size, const Isometry3d& pose, SolidRole role) {
    out.push_back(Solid{SolidShape::Box, size, pose, element, part++, role});
  }
  void cylinder(double radius, double length, const Isometry3d& pose, SolidRole role) {
    out.push_back(Solid{SolidShape::Cylinder, Vector3d(radius, radius, length), pose, element, part++, role});
  }
};

void ground_solids(const Ground& g, Builder& b) {
  const Vector3d size(g.max.x() - g.min.x(), g.max.y() - g.min.y(), g.thickness);
  const Vector3d centre(0.5 * (g.min.x() + g.max.x()), 0.5 * (g.min.y() + g.max.y()), g.z - 0.5 * g.thickness);
  b.box(size, local(centre), SolidRole::Ground);
}

void platform_solids(const Platform& p, Builder& b) {
  const Isometry3d f = frame(p.pose.x, p.pose.y, p.pose.z, p.pose.yaw);
  b.box(Vector3d(p.size.x(), p.size.y(), p.thickness), f * local(Vector3d(0, 0, -0.5 * p.thickness)),
        SolidRole::Platform);
  if (p.leg_size <= 0.0) return;
  const double h = (p.pose.z - p.thickness) - p.leg_base;
  const double ox = 0.5 * (p.size.x() - p.leg_size);
  const double oy = 0.5 * (p.size.y() - p.leg_size);
  const double cz = p.leg_base + 0.5 * h - p.pose.z;
  for (const auto& [sx, sy] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    b.box(Vector3d(p.leg_size, p.leg_size, h), f * local(Vector3d(sx * ox, sy * oy, cz)), SolidRole::Leg);
  }
}

/// The treads that carry handrail posts: the first, the last and enough in
/// between to keep posts at most kStairPostSpacing apart.
std::vector<int> post_steps(const Staircase& s) {
  if (s.steps == 1) return {1};
  const double span = (s.steps - 1) * s.run;
  const int intervals = std::max(1, static_cast<int>(std::ceil(span / kStairPostSpacing - 1e-9)));
  std::vector<int> out;
  for (int j = 0; j <= intervals; ++j) {
    const int i = 1 + static_cast<int>(std::lround(static_cast<double>(j) * (s.steps - 1) / intervals));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

void staircase_solids(const Staircase& s, Builder& b) {
  const Isometry3d f = frame(s.pose.x, s.pose.y, s.pose.z, s.pose.yaw);
  for (int i = 1; i <= s.steps; ++i) {
    const double u = (i - 0.5) * s.run;
    const double top = i * s.rise;
    const double h = s.tread > 0.0 ? s.tread : top;
    b.box(Vector3d(s.run, s.width, h), f * local(Vector3d(u, 0, top - 0.5 * h)), SolidRole::Step);
  }
  if (s.handrails == StairHandrails::None) return;
  const double t = kStairRailThickness;
  const double slope = s.rise / s.run;
  // Rail top above the pitch line (through the treads' front edges).
  auto rail_top = [&](double u) { return s.rise + u * slope + s.handrail_height; };
  std::vector<double> sides;
  if (s.handrails == StairHandrails::Left || s.handrails == StairHandrails::Both) sides.push_back(1.0);
  if (s.handrails == StairHandrails::Right || s.handrails == StairHandrails::Both) sides.push_back(-1.0);
  const std::vector<int> posts = post_steps(s);
  for (const double side : sides) {
    const double v = side * 0.5 * (s.width - t);
    for (const int i : posts) {
      const double u = (i - 0.5) * s.run;
      const double bottom = i * s.rise;
      const double h = rail_top(u) - bottom;
      b.box(Vector3d(t, t, h), f * local(Vector3d(u, v, bottom + 0.5 * h)), SolidRole::HandrailPost);
    }
    if (posts.size() < 2) continue;
    const double u0 = (posts.front() - 0.5) * s.run;
    const double u1 = (posts.back() - 0.5) * s.run;
    const Vector3d p0(u0, v, rail_top(u0) - 0.5 * t);
    const Vector3d p1(u1, v, rail_top(u1) - 0.5 * t);
    const double len = (p1 - p0).norm() + t;
    const Eigen::Matrix3d r = AngleAxisd(-std::atan(slope), Vector3d::UnitY()).toRotationMatrix();
    b.box(Vector3d(len, t, t), f * local(0.5 * (p0 + p1), r), SolidRole::HandrailRail);
  }
}

void ladder_solids(const Ladder& l, Builder& b) {
  const Isometry3d f = frame(l.pose.x, l.pose.y, l.pose.z, l.pose.yaw);
  const double tan_i = std::tan(l.incline);
  const Eigen::Matrix3d across = AngleAxisd(0.5 * std::numbers::pi, Vector3d::UnitX()).toRotationMatrix();
  for (int k = 1; k <= l.rungs; ++k) {
    const double h = l.rung_height(k);
    b.cylinder(l.rung_radius, l.width, f * local(Vector3d(h * tan_i, 0, h), across), SolidRole::Rung);
  }
  if (!l.rails.enabled) return;
  const double c = std::cos(l.incline);
  const double s = std::sin(l.incline);
  const double len = l.top_rung_height() / c + l.rails.extension;
  const Vector3d axis(s, 0, c);
  const Eigen::Matrix3d r = AngleAxisd(l.incline, Vector3d::UnitY()).toRotationMatrix();
  for (const double side : {1.0, -1.0}) {
    // Lifted so that the lowest corner of the leaning rail is on the floor.
    const Vector3d centre =
        axis * (0.5 * len) + Vector3d(0, side * 0.5 * (l.width + l.rails.width), 0.5 * s * l.rails.depth);
    b.box(Vector3d(l.rails.depth, l.rails.width, len), f * local(centre, r), SolidRole::Rail);
  }
}

void handrail_solids(const Handrail& h, Builder& b) {
  const Vector3d d = h.to - h.from;
  const double horizontal = std::hypot(d.x(), d.y());
  const double yaw = std::atan2(d.y(), d.x());
  const double t = h.thickness;
  // validate_scene() keeps this at most kMaxHandrailPosts - 1.
  const int intervals = static_cast<int>(std::min(handrail_intervals(h), static_cast<double>(kMaxHandrailPosts)));
  const Eigen::Matrix3d rz = AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
  for (int j = 0; j <= intervals; ++j) {
    const Vector3d p = h.from + d * (static_cast<double>(j) / intervals);
    const double post = h.height - t;
    b.box(Vector3d(t, t, post), local(p + Vector3d(0, 0, 0.5 * post), rz), SolidRole::HandrailPost);
  }
  const Eigen::Matrix3d r = rz * AngleAxisd(-std::atan2(d.z(), horizontal), Vector3d::UnitY()).toRotationMatrix();
  const Vector3d centre = 0.5 * (h.from + h.to) + Vector3d(0, 0, h.height - 0.5 * t);
  b.box(Vector3d(d.norm() + t, t, t), local(centre, r), SolidRole::HandrailRail);
}

void low_passage_solids(const LowPassage& p, Builder& b) {
  const Isometry3d f = frame(p.pose.x, p.pose.y, p.pose.z, p.pose.yaw);
  const double outer = p.width + (p.walls ? 2.0 * p.wall_thickness : 0.0);
  b.box(Vector3d(p.length, outer, p.ceiling_thickness),
        f * local(Vector3d(0, 0, p.clearance + 0.5 * p.ceiling_thickness)), SolidRole::Ceiling);
  if (!p.walls) return;
  for (const double side : {1.0, -1.0}) {
    b.box(Vector3d(p.length, p.wall_thickness, p.clearance),
          f * local(Vector3d(0, side * 0.5 * (p.width + p.wall_thickness), 0.5 * p.clearance)), SolidRole::Wall);
  }
}

/// Vertices of the covering polytope in the solid's local frame.
std::vector<Vector3d> local_hull(const Solid& s, int sides) {
  std::vector<Vector3d> out;
  if (s.shape == SolidShape::Box) {
    const Vector3d h = 0.5 * s.size;
    for (int i = 0; i < 8; ++i) {
      out.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    }
    return out;
  }
  const double r = s.radius() / std::cos(std::numbers::pi / sides);
  const double hz = 0.5 * s.length();
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 0.5) / sides;
    out.emplace_back(r * std::cos(a), r * std::sin(a), -hz);
    out.emplace_back(r * std::cos(a), r * std::sin(a), hz);
  }
  return out;
}

double cross2(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Axes to test for a planar convex set: edge normals (and for a segment, its direction too).
void add_axes(const std::vector<Vector2d>& p, std::vector<Vector2d>& axes) {
  if (p.size() < 2) return;
  const std::size_t n = p.size() == 2 ? 1 : p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d e = p[(i + 1) % p.size()] - p[i];
    const double len = e.norm();
    if (len < 1e-15) continue;
    axes.emplace_back(-e.y() / len, e.x() / len);
    if (p.size() == 2) axes.emplace_back(e / len);
  }
}

}  // namespace

const char* to_string(SolidRole role) noexcept {
  switch (role) {
    case SolidRole::Ground: return "ground";
    case SolidRole::Box: return "box";
    case SolidRole::Obstacle: return "obstacle";
    case SolidRole::Platform: return "slab";
    case SolidRole::Leg: return "leg";
    case SolidRole::Step: return "step";
    case SolidRole::HandrailPost: return "post";
    case SolidRole::HandrailRail: return "rail";
    case SolidRole::Rung: return "rung";
    case SolidRole::Rail: return "rail";
    case SolidRole::Ceiling: return "ceiling";
    case SolidRole::Wall: return "wall";
  }
  return "?";
}

Eigen::AlignedBox3d Solid::aabb() const {
  const Eigen::Matrix3d r = pose.linear();
  Vector3d half;
  if (shape == SolidShape::Box) {
    half = r.cwiseAbs() * (0.5 * size);
  } else {
    // A disc of radius R with normal a spans R * sqrt(1 - a_i^2) along axis i.
    const Vector3d a = r.col(2);
    for (int i = 0; i < 3; ++i) {
      half[i] = 0.5 * length() * std::abs(a[i]) + radius() * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
    }
  }
  const Vector3d c = pose.translation();
  return {c - half, c + half};
}

double Solid::signed_distance(const Vector3d& p) const {
  const Vector3d q = pose.inverse() * p;
  if (shape == SolidShape::Box) {
    const Vector3d d = q.cwiseAbs() - 0.5 * size;
    return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
  }
  const double dr = std::hypot(q.x(), q.y()) - radius();
  const double da = std::abs(q.z()) - 0.5 * length();
  return std::hypot(std::max(dr, 0.0), std::max(da, 0.0)) + std::min(std::max(dr, da), 0.0);
}

bool Solid::contains(const Vector3d& p, double tolerance) const { return signed_distance(p) <= tolerance; }

std::vector<Solid> element_solids(const Scene& scene, ElementRef e) {
  std::vector<Solid> out;
  Builder b{e, out};
  switch (e.kind) {
    case ElementKind::Ground:
      if (scene.ground) ground_solids(*scene.ground, b);
      break;
    case ElementKind::Box: {
      const Box& x = scene.boxes.at(e.index);
      b.box(x.size, x.pose.transform(), SolidRole::Box);
      break;
    }
    case ElementKind::Obstacle: {
      const Obstacle& o = scene.obstacles.at(e.index);
      if (o.shape == ObstacleShape::Box) {
        b.box(o.size, o.pose.transform(), SolidRole::Obstacle);
      } else {
        b.cylinder(o.radius, o.length, o.pose.transform(), SolidRole::Obstacle);
      }
      break;
    }
    case ElementKind::Platform: platform_solids(scene.platforms.at(e.index), b); break;
    case ElementKind::Staircase: staircase_solids(scene.staircases.at(e.index), b); break;
    case ElementKind::Ladder: ladder_solids(scene.ladders.at(e.index), b); break;
    case ElementKind::Handrail: handrail_solids(scene.handrails.at(e.index), b); break;
    case ElementKind::LowPassage: low_passage_solids(scene.low_passages.at(e.index), b); break;
  }
  return out;
}

double handrail_intervals(const Handrail& h) {
  const double horizontal = std::hypot(h.to.x() - h.from.x(), h.to.y() - h.from.y());
  const double n = std::ceil(horizontal / h.post_spacing - 1e-9);
  return std::isnan(n) ? std::numeric_limits<double>::infinity() : std::max(1.0, n);
}

std::size_t element_solid_count(const Scene& scene, ElementRef e) {
  switch (e.kind) {
    case ElementKind::Ground:
    case ElementKind::Box:
    case ElementKind::Obstacle: return 1;
    case ElementKind::Platform: return scene.platforms.at(e.index).leg_size > 0.0 ? 5 : 1;
    case ElementKind::Staircase: {
      const Staircase& s = scene.staircases.at(e.index);
      const auto steps = static_cast<std::size_t>(std::max(0, s.steps));
      if (s.handrails == StairHandrails::None || s.steps < 1) return steps;
      const std::size_t posts = post_steps(s).size();
      const std::size_t sides = s.handrails == StairHandrails::Both ? 2 : 1;
      return steps + sides * (posts + (posts >= 2 ? 1 : 0));
    }
    case ElementKind::Ladder: {
      const Ladder& l = scene.ladders.at(e.index);
      return static_cast<std::size_t>(std::max(0, l.rungs)) + (l.rails.enabled ? 2 : 0);
    }
    case ElementKind::Handrail:
      return static_cast<std::size_t>(
                 std::min(handrail_intervals(scene.handrails.at(e.index)), static_cast<double>(kMaxHandrailPosts))) +
             2;
    case ElementKind::LowPassage: return scene.low_passages.at(e.index).walls ? 3 : 1;
  }
  return 0;
}

std::vector<Solid> scene_solids(const Scene& scene) {
  std::vector<Solid> out;
  for (const ElementRef e : scene.elements()) {
    std::vector<Solid> s = element_solids(scene, e);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

std::string describe(const Scene& scene, const Solid& solid) {
  std::string base = scene.describe(solid.element);
  switch (solid.element.kind) {
    case ElementKind::Ground:
    case ElementKind::Box:
    case ElementKind::Obstacle: return base;
    case ElementKind::Platform:
      return solid.role == SolidRole::Leg ? detail::cat(base, " leg ", solid.part) : detail::cat(base, " slab");
    case ElementKind::Staircase: {
      const auto& s = scene.staircases.at(solid.element.index);
      if (solid.role == SolidRole::Step) return detail::cat(base, " step ", solid.part + 1);
      return detail::cat(base, " handrail ", to_string(solid.role), ' ',
                         solid.part + 1 - static_cast<std::size_t>(s.steps));
    }
    case ElementKind::Ladder: {
      const auto& l = scene.ladders.at(solid.element.index);
      if (solid.role == SolidRole::Rung) return detail::cat(base, " rung ", solid.part + 1);
      return detail::cat(base, solid.part == static_cast<std::size_t>(l.rungs) ? " left rail" : " right rail");
    }
    case ElementKind::Handrail: return detail::cat(base, ' ', to_string(solid.role), ' ', solid.part + 1);
    case ElementKind::LowPassage:
      return solid.role == SolidRole::Ceiling ? detail::cat(base, " ceiling")
                                              : detail::cat(base, solid.part == 1 ? " left wall" : " right wall");
  }
  return base;
}

Eigen::AlignedBox3d solids_bounds(const std::vector<Solid>& solids) {
  Eigen::AlignedBox3d b;  // empty
  for (const Solid& s : solids) b.extend(s.aabb());
  return b;
}

std::array<Vector3d, 8> box_corners(const Solid& box) {
  std::array<Vector3d, 8> out;
  const std::vector<Vector3d> l = local_hull(box, 4);
  for (std::size_t i = 0; i < 8; ++i) out[i] = box.pose * l[i];
  return out;
}

std::vector<Vector3d> hull_points(const Solid& solid, int sides) {
  std::vector<Vector3d> out = local_hull(solid, std::max(3, sides));
  for (Vector3d& p : out) p = solid.pose * p;
  return out;
}

namespace {

struct Obb {
  Vector3d centre;
  Eigen::Matrix3d axes;  // columns
  Vector3d half;
};

bool obbs_intersect(const Obb& a, const Obb& b) {
  if ((a.half.array() <= 0.0).any() || (b.half.array() <= 0.0).any()) return false;
  const Vector3d t = b.centre - a.centre;
  auto separated = [&](const Vector3d& axis) {
    const double ra = a.half.x() * std::abs(a.axes.col(0).dot(axis)) + a.half.y() * std::abs(a.axes.col(1).dot(axis)) +
                      a.half.z() * std::abs(a.axes.col(2).dot(axis));
    const double rb = b.half.x() * std::abs(b.axes.col(0).dot(axis)) + b.half.y() * std::abs(b.axes.col(1).dot(axis)) +
                      b.half.z() * std::abs(b.axes.col(2).dot(axis));
    return std::abs(t.dot(axis)) >= ra + rb;
  };
  for (int i = 0; i < 3; ++i) {
    if (separated(a.axes.col(i)) || separated(b.axes.col(i))) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vector3d axis = a.axes.col(i).cross(b.axes.col(j));
      const double n = axis.norm();
      if (n < 1e-9) continue;  // parallel edges: the face axes decide
      if (separated(axis / n)) return false;
    }
  }
  return true;
}

Obb obb_of(const Solid& s, double shrink) {
  // Never more than half a half-extent: thin parts keep an interior.
  const Vector3d h = 0.5 * s.size;
  return Obb{s.pose.translation(), s.pose.linear(), h - (0.5 * h).cwiseMin(shrink)};
}

}  // namespace

bool box_intersects_aabb(const Solid& box, const Eigen::AlignedBox3d& aabb, double shrink) {
  const Obb v{aabb.center(), Eigen::Matrix3d::Identity(), 0.5 * aabb.sizes() - Vector3d::Constant(shrink)};
  return obbs_intersect(obb_of(box, shrink), v);
}

bool boxes_intersect(const Solid& a, const Solid& b, double shrink) {
  return obbs_intersect(obb_of(a, shrink), obb_of(b, shrink));
}

std::vector<Vector2d> convex_hull(std::vector<Vector2d> points) {
  std::vector<Vector2d>& pts = points;
  std::sort(pts.begin(), pts.end(),
            [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(
      std::unique(pts.begin(), pts.end(), [](const Vector2d& a, const Vector2d& b) { return (a - b).norm() < 1e-12; }),
      pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (const Vector2d& p : pts) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p) <= 1e-15) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(h[k - 2], h[k - 1], pts[i]) <= 1e-15) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

bool convex_polygons_overlap(const std::vector<Vector2d>& a, const std::vector<Vector2d>& b, double tolerance) {
  if (a.empty() || b.empty()) return false;
  if (a.size() < 3 && b.size() < 3) return false;  // no area on either side
  std::vector<Vector2d> axes;
  add_axes(a, axes);
  add_axes(b, axes);
  for (const Vector2d& axis : axes) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double amin = kInf;
    double amax = -kInf;
    double bmin = kInf;
    double bmax = -kInf;
    for (const Vector2d& p : a) {
      const double d = p.dot(axis);
      amin = std::min(amin, d);
      amax = std::max(amax, d);
    }
    for (const Vector2d& p : b) {
      const double d = p.dot(axis);
      bmin = std::min(bmin, d);
      bmax = std::max(bmax, d);
    }
    if (amax <= bmin + tolerance || bmax <= amin + tolerance) return false;
  }
  return true;
}

std::vector<Vector2d> footprint_in_band(const Solid& solid, double z0, double z1) {
  const std::vector<Vector3d> v = hull_points(solid, 16);
  std::vector<Vector2d> pts;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].z() >= z0 && v[i].z() <= z1) pts.emplace_back(v[i].x(), v[i].y());
    // Every segment between two vertices lies in the (convex) polytope, so its
    // crossings of the band's planes lie in the clipped polytope: the hull of
    // all of them is exactly the clipped outline.
    for (std::size_t j = i + 1; j < v.size(); ++j) {
      const double za = v[i].z();
      const double zb = v[j].z();
      for (const double zp : {z0, z1}) {
        if ((za - zp) * (zb - zp) < 0.0) {
          const double t = (zp - za) / (zb - za);
          const Vector3d p = v[i] + t * (v[j] - v[i]);
          pts.emplace_back(p.x(), p.y());
        }
      }
    }
  }
  return convex_hull(std::move(pts));
}

}  // namespace mrmha::world
