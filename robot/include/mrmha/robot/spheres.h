#pragma once
// Sphere sets: the geometry of the sphere collision mode (CollisionMode::Spheres, robot.h), fitted
// automatically to every collision shape of a link, conservative by construction:
//
//  * Primitive shapes (box, cylinder, sphere: solids for FCL) are covered through their bounding
//    capsule (capsule.h; it contains the solid): n centres evenly along the segment, spacing
//    s <= spacing * radius, each of radius sqrt(r^2 + (s/2)^2). Why the union contains the capsule:
//    a point x of the capsule is within r of a segment point p; the centre c nearest to p along
//    the segment is at most s/2 from it, and (x - p) is orthogonal to the segment unless p is an
//    end point (then c = p), so |x - c|^2 <= r^2 + (s/2)^2. One centre (a short capsule): radius
//    r + length / 2.
//  * Meshes (surfaces for FCL: mesh contacts are triangle contacts) get the same centres along
//    their capsules, and then radii from the triangles themselves: triangles are split at their
//    longest edge until every edge is at most half the spacing (the pieces cover the triangle),
//    each piece goes to the centre whose farthest piece corner is nearest, and a sphere's radius
//    is the farthest corner of its pieces. A ball contains a triangle when it contains its three
//    corners (balls are convex), so the union contains every triangle of the mesh. Of the two
//    sets (capsule cover, triangle cover) the one with the smaller total volume is kept.
// Every radius is padded by `padding` (the description's capsule padding), a relative 1e-9 and 1 nm.
//
// Whenever two meshes (or a mesh and a world solid) touch, some sphere of each contains the
// contact point: the sphere mode never reports "free" where the exact mode reports a collision.

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/capsule.h"
#include "mrmha/robot/mesh.h"

namespace mrmha::robot {

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct SphereFitOptions {
  double spacing = 1.0;  // centres along a capsule at most spacing * its radius apart; (0, 8]
  double padding = 0.0;  // metres added to every radius
};

/// Spheres whose union contains the capsule (the primitive-shape cover above).
[[nodiscard]] std::vector<Sphere> cover_capsule(const Capsule& capsule, const SphereFitOptions& options = {});

/// Spheres whose union contains every triangle of `mesh`, centred along `capsules` (which must
/// contain the mesh: fit_capsules()); the smaller of the capsule cover and the triangle cover.
[[nodiscard]] std::vector<Sphere> cover_mesh(const TriangleMesh& mesh, std::span<const Capsule> capsules,
                                             const SphereFitOptions& options = {});

/// A small ball containing every sphere (a pattern search for the centre from the middle of their
/// bounding box; the radius is the exact farthest reach from it). Empty input: radius -1.
[[nodiscard]] Sphere bounding_sphere(std::span<const Sphere> spheres);

}  // namespace mrmha::robot
