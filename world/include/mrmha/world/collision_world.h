#pragma once
// CollisionWorld: the static solids of a scene (geometry.h) as FCL collision
// objects in one dynamic AABB tree broadphase, queried with a caller's object
// (a robot link, a foot, a test box): collides(), distance(), colliding_solids().
// Threads: the broadphase is built in the constructor and never changed; any
// number of threads may query at once, each with its own WorldQueryContext
// (make_context(): the query scratch). The caller's object is only read (its
// cached AABB is not trusted). Why this is safe in FCL 0.7: docs/scenes.md,
// "Collision world".
// Errors: every query checks the caller's object (geometry present and
// supported, finite rotation and translation, positive finite sizes, meshes
// built) and throws std::invalid_argument otherwise; validate_geometry() also
// checks every mesh vertex. The constructor validates the scene.
// distance(): FCL's unsigned GJK distance, or minus the penetration depth when
// in collision (+inf for an empty world). FCL reports boxes whose faces touch
// as colliding: plan with a clearance of a millimetre or more.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include "mrmha/world/geometry.h"
#include "mrmha/world/scene.h"

namespace mrmha::world {

class CollisionWorld;

/// Per-thread scratch of the collision queries, from CollisionWorld::make_context().
/// Never share one between threads; one per worker thread. Not copyable.
class WorldQueryContext {
 public:
  WorldQueryContext(const WorldQueryContext&) = delete;
  WorldQueryContext& operator=(const WorldQueryContext&) = delete;
  ~WorldQueryContext() = default;

  /// Narrow-phase tests run through this context so far (pairs of objects FCL compared).
  [[nodiscard]] std::uint64_t narrow_phase_tests() const noexcept { return narrow_tests_; }

 private:
  friend class CollisionWorld;
  WorldQueryContext();  // NOLINT(modernize-use-equals-delete): defined; only the world makes contexts

  fcl::CollisionRequestd collision_request_;
  fcl::CollisionResultd collision_result_;
  fcl::DistanceRequestd distance_request_;
  fcl::DistanceResultd distance_result_;
  fcl::CollisionRequestd depth_request_;  // with one contact: the penetration depth
  fcl::CollisionResultd depth_result_;
  std::vector<const void*> stack_;  // tree nodes still to visit
  std::uint64_t narrow_tests_ = 0;
};

class CollisionWorld {
 public:
  /// Validates the scene (std::invalid_argument, see validate_scene()) and
  /// builds one FCL object per solid, all in one broadphase tree.
  explicit CollisionWorld(const Scene& scene);
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  ~CollisionWorld();

  [[nodiscard]] std::unique_ptr<WorldQueryContext> make_context() const;

  /// true when `object` (geometry + transform set by the caller) intersects any static shape.
  [[nodiscard]] bool collides(const fcl::CollisionObjectd& object, WorldQueryContext& ctx) const;
  /// smallest distance from `object` to the world (0 or negative when in collision; +inf for an empty world).
  [[nodiscard]] double distance(const fcl::CollisionObjectd& object, WorldQueryContext& ctx) const;
  /// Indices into solids() of every static solid `object` intersects, ascending.
  [[nodiscard]] std::vector<std::size_t> colliding_solids(const fcl::CollisionObjectd& object,
                                                          WorldQueryContext& ctx) const;

  // Conveniences (tests, tools): a box of full extents `size` or a capsule
  // (radius, cylinder length along its local z) at `pose`.
  [[nodiscard]] bool box_collides(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                                  WorldQueryContext& ctx) const;
  [[nodiscard]] double box_distance(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                                    WorldQueryContext& ctx) const;
  [[nodiscard]] bool capsule_collides(double radius, double length, const Eigen::Isometry3d& pose,
                                      WorldQueryContext& ctx) const;
  [[nodiscard]] double capsule_distance(double radius, double length, const Eigen::Isometry3d& pose,
                                        WorldQueryContext& ctx) const;

  [[nodiscard]] const Scene& scene() const;
  /// Bounds of every static shape (empty for an empty world).
  [[nodiscard]] Eigen::AlignedBox3d bounds() const;
  [[nodiscard]] const std::vector<Solid>& solids() const noexcept { return solids_; }
  [[nodiscard]] std::size_t object_count() const noexcept { return objects_.size(); }

 private:
  /// Visits the leaves whose boxes overlap the query's bounds until `visit` returns true.
  template <class Visit>
  bool for_overlapping_leaves(const fcl::AABBd& query, WorldQueryContext& ctx, Visit&& visit) const;

  Scene scene_;
  std::vector<Solid> solids_;
  std::vector<std::size_t> ids_;  // ids_[i] == i: user data of object i
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
  Eigen::AlignedBox3d bounds_;
};

/// Checks a geometry fully (type supported, sizes finite and > 0, meshes built,
/// non-empty and with finite vertices). Throws std::invalid_argument.
void validate_geometry(const fcl::CollisionGeometryd& geometry);

/// World bounds of `geometry` at `tf`: for primitives (box, sphere, ellipsoid,
/// capsule, cone, cylinder) exact from their parameters, |R| * half extents;
/// for meshes and convex shapes CollisionObject::computeAABB's formula from
/// the geometry's local AABB (call computeLocalAABB() after changing a mesh).
[[nodiscard]] fcl::AABBd query_bounds(const fcl::CollisionGeometryd& geometry, const fcl::Transform3d& tf);

}  // namespace mrmha::world
