#pragma once
// Capsules: the fast collision geometry of a robot link.
//
// A capsule is the set of points within `radius` of the segment [a, b] (a == b
// makes it a sphere). It is convex, so a capsule that contains every vertex of
// a triangle contains the triangle: fit_capsules() covers a mesh with capsules
// that each contain whole triangles, which makes the fast mode conservative
// (whenever two meshes touch, their capsules do). Capsule-capsule tests are the
// closest distance of two segments, a few dozen flops.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/mesh.h"

namespace mrmha::robot {

struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;

  [[nodiscard]] double length() const { return (b - a).norm(); }
  [[nodiscard]] double volume() const;
  /// Whether p lies within radius (+ tolerance) of the segment.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p, double tolerance = 0.0) const;
};

/// The capsule transformed by `pose` (a rigid motion).
[[nodiscard]] Capsule transformed(const Capsule& c, const Eigen::Isometry3d& pose);

/// Squared distance of the closest points of segments [p0, p1] and [q0, q1].
[[nodiscard]] double segment_distance_squared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// Distance between the surfaces of two capsules (negative: they overlap by that much).
[[nodiscard]] double capsule_distance(const Capsule& c, const Capsule& d);

/// Whether two capsules overlap or touch.
[[nodiscard]] inline bool capsules_overlap(const Capsule& c, const Capsule& d) {
  const double r = c.radius + d.radius;
  return segment_distance_squared(c.a, c.b, d.a, d.b) <= r * r;
}

/// A small-volume capsule containing every point (none may be non-finite; at
/// least one point). Tries several axes (principal axes, `extra_axes`) and
/// radii, keeps the smallest volume, and pads the radius by `padding` (and a
/// relative 1e-9 against rounding).
[[nodiscard]] Capsule fit_capsule(std::span<const Eigen::Vector3d> points,
                                  std::span<const Eigen::Vector3d> extra_axes = {}, double padding = 0.0);

struct CapsuleFitOptions {
  int max_capsules = 3;    // per mesh; 1..8
  double min_gain = 0.15;  // one more capsule only when it shrinks the total volume by this fraction
  double padding = 0.0;    // metres added to every radius
};

/// Capsules whose union covers every triangle of `mesh` (each triangle lies
/// inside one capsule): the mesh is cut into up to max_capsules slabs along
/// its best axis, each slab's triangles get their own capsule.
[[nodiscard]] std::vector<Capsule> fit_capsules(const TriangleMesh& mesh, std::span<const Eigen::Vector3d> extra_axes,
                                                const CapsuleFitOptions& options = {});

}  // namespace mrmha::robot
