#include "fcl_shapes.h"

#include <algorithm>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>

namespace mrmha::world::detail {

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Solid& solid, double shrink) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  // Never more than a quarter of a size: thin parts stay positive.
  auto smaller = [shrink](double full) { return full - 2.0 * std::min(shrink, 0.25 * full); };
  if (solid.shape == SolidShape::Box) {
    g = std::make_shared<fcl::Boxd>(smaller(solid.size.x()), smaller(solid.size.y()), smaller(solid.size.z()));
  } else {
    g = std::make_shared<fcl::Cylinderd>(0.5 * smaller(2.0 * solid.radius()), smaller(solid.length()));
  }
  g->computeLocalAABB();
  return g;
}

bool solids_intersect(const Solid& a, const Solid& b, double shrink) {
  if (a.shape == SolidShape::Box && b.shape == SolidShape::Box) return boxes_intersect(a, b, shrink);
  const auto ga = make_geometry(a, shrink);
  const auto gb = make_geometry(b, shrink);
  const fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(ga.get(), a.pose, gb.get(), b.pose, request, result);
  return result.isCollision();
}

}  // namespace mrmha::world::detail
