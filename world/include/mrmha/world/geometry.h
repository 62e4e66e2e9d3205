#pragma once
// The geometry of a scene: every element expanded into primitive solids
// (boxes and cylinders), the one description that the collision world, the
// voxel grid, the support surfaces and the SVG drawing all share.
//
//   ground        one box (the slab below z)
//   box           one box;            obstacle   one box or one cylinder
//   platform      the slab, then its legs (if any)
//   staircase     treads 1..steps, then the handrail posts and rails (if any)
//   ladder        rungs 1..rungs (cylinders across the ladder), then the rails
//   handrail      posts, then the rail
//   low passage   the ceiling, then the two walls (if any)
//
// Nothing here validates: call these on a validated Scene (validate_scene()).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/scene.h"

namespace mrmha::world {

enum class SolidShape { Box, Cylinder };

/// What a solid is part of; the SVG colours and the support rules use it.
enum class SolidRole {
  Ground,
  Box,
  Obstacle,
  Platform,
  Leg,
  Step,
  HandrailPost,
  HandrailRail,
  Rung,
  Rail,
  Ceiling,
  Wall
};

[[nodiscard]] const char* to_string(SolidRole role) noexcept;

struct Solid {
  SolidShape shape = SolidShape::Box;
  /// Box: full extents along the local axes. Cylinder: (radius, radius, length);
  /// the axis is the local z axis.
  Eigen::Vector3d size{0.0, 0.0, 0.0};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and orientation
  ElementRef element;
  std::size_t part = 0;  // index among the element's solids, from 0
  SolidRole role = SolidRole::Box;

  [[nodiscard]] double radius() const { return size.x(); }
  [[nodiscard]] double length() const { return size.z(); }
  /// Tight axis-aligned bounds (exact for boxes and for cylinders).
  [[nodiscard]] Eigen::AlignedBox3d aabb() const;
  /// True when the point is inside or on the surface (within `tolerance`).
  [[nodiscard]] bool contains(const Eigen::Vector3d& p, double tolerance = 0.0) const;
  /// Signed distance of a point to the solid (negative inside); exact.
  [[nodiscard]] double signed_distance(const Eigen::Vector3d& p) const;
};

/// All solids of the scene, in the element order of Scene::elements().
[[nodiscard]] std::vector<Solid> scene_solids(const Scene& scene);
/// The solids of one element.
[[nodiscard]] std::vector<Solid> element_solids(const Scene& scene, ElementRef element);
/// How many solids element_solids() makes, without making them (for the kMaxSolids limit).
/// The element must pass its own checks (a handrail's post count within kMaxHandrailPosts).
[[nodiscard]] std::size_t element_solid_count(const Scene& scene, ElementRef element);
/// A handrail's number of post intervals: its horizontal length over post_spacing, rounded up
/// (at least 1); as a double, so that a hostile post_spacing cannot overflow an integer.
[[nodiscard]] double handrail_intervals(const Handrail& handrail);

/// For messages: "staircase 'stairs_a' step 3", "ladder 'l' rung 2", "platform 'p' leg 1".
[[nodiscard]] std::string describe(const Scene& scene, const Solid& solid);

/// Bounds of all solids (empty when there are none).
[[nodiscard]] Eigen::AlignedBox3d solids_bounds(const std::vector<Solid>& solids);

/// The 8 corners of a box solid in the world frame.
[[nodiscard]] std::array<Eigen::Vector3d, 8> box_corners(const Solid& box);

/// A convex polytope covering the solid: the box's corners, or for a cylinder
/// the corners of a circumscribed prism with `sides` sides (conservative:
/// it contains the cylinder). Used for projections (drawings, support probes).
[[nodiscard]] std::vector<Eigen::Vector3d> hull_points(const Solid& solid, int sides = 16);

/// Whether box solid `box` and the axis-aligned box `aabb` share interior
/// points: separating-axis test (15 axes), exact up to `shrink`, by which both
/// are made smaller on every side first (so touching faces do not count).
[[nodiscard]] bool box_intersects_aabb(const Solid& box, const Eigen::AlignedBox3d& aabb, double shrink);

/// Whether two box solids share interior points, after shrinking each by `shrink` on every side.
[[nodiscard]] bool boxes_intersect(const Solid& a, const Solid& b, double shrink);

// --- planar helpers (x-y) ---

/// Convex hull, counter-clockwise, no repeated or collinear points. Fewer
/// than 3 distinct points give the distinct points themselves.
[[nodiscard]] std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Whether two convex polygons (counter-clockwise or clockwise, as from
/// convex_hull) overlap by more than `tolerance` (separating axes): touching
/// edges do not count. Points and segments are handled as degenerate polygons.
[[nodiscard]] bool convex_polygons_overlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b,
                                           double tolerance);

/// The x-y outline of the part of `solid` between heights z0 < z1 (convex;
/// empty when the solid does not reach into the band). Exact for boxes, the
/// circumscribed prism for cylinders.
[[nodiscard]] std::vector<Eigen::Vector2d> footprint_in_band(const Solid& solid, double z0, double z1);

}  // namespace mrmha::world
