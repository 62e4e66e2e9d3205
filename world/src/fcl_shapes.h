#pragma once
// Internal: solids as FCL geometries, and the exact overlap test of two solids
// used by the scene validation. Only call these on validated solids.

#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "mrmha/world/geometry.h"

namespace mrmha::world::detail {

/// The solid's shape made smaller by `shrink` on every side (box extents,
/// cylinder radius and length). Precondition: the result has positive sizes.
[[nodiscard]] std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Solid& solid, double shrink = 0.0);

/// Whether the two solids overlap after each is shrunk by `shrink` on every side.
/// Box-box pairs by separating axes, pairs with a cylinder by FCL.
[[nodiscard]] bool solids_intersect(const Solid& a, const Solid& b, double shrink);

}  // namespace mrmha::world::detail
