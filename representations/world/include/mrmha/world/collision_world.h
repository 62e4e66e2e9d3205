#pragma once
// CollisionWorld: the static solids of a scene (geometry.h) as FCL collision
// objects in a dynamic AABB tree broadphase, queried with a caller's object
// (a robot link, a foot, a test box): collides() and distance().
//
// Threading decision: ONE shared, immutable broadphase; per-thread contexts
// hold only the query scratch. Why this is safe (read in FCL 0.7.0's headers,
// /usr/include/fcl, Debian libfcl-dev 0.7.0-3):
//  * DynamicAABBTreeCollisionManager::collide(obj, ...) and distance(obj, ...)
//    (broadphase_dynamic_AABB_tree-inl.h, collisionRecurse/distanceRecurse)
//    only read the tree: node bounding boxes, children, leaf data. The
//    manager's mutable state, BroadPhaseCollisionManager::tested_set
//    (broadphase_collision_manager.h:127), is used only by the interval-tree,
//    spatial-hash and SaP managers (inTestedSet callers), never by the AABB
//    tree. Only setup()/update()/registerObject() write the tree; we call them
//    in the constructor and never again.
//  * fcl::collide()/fcl::distance() on two objects read both geometries and
//    transforms; the GJK solver is a local of each call (collision-inl.h:161,
//    distance-inl.h:207); the dispatch tables are function-local statics
//    (C++11 thread-safe initialisation; FCL issue #253 was a race in an older
//    version), which the constructor also initialises by running one query of
//    each kind before any thread can. Our static shapes are primitives (box,
//    cylinder), so the BVH-vs-BVH paths of FCL issue #224 never touch them.
//  * The mutable parts of a query are its CollisionRequest/Result and
//    DistanceRequest/Result, and our traversal stack: those live in the
//    WorldQueryContext, one per thread.
//  * The query's own AABB: CollisionObject::getAABB() is whatever the caller
//    last computed, a stale value silently misses collisions. We never read
//    it: the traversal computes the query's bounds itself on the calling
//    thread (query_bounds(): exact from the parameters of a primitive, FCL's
//    formula from the local AABB of a mesh or convex shape). The caller's
//    object is only read, so two threads may pass the same object (a caller
//    that moves it while another thread queries it races in its own code).
// We therefore walk the manager's tree ourselves (getTree(), const) instead of
// calling manager->collide(obj*, ...), which wants a non-const object and
// trusts its cached AABB. Debian's FCL is not ThreadSanitizer-instrumented;
// tests/world/test_world_threads.cpp checks our side (contexts per thread,
// nothing mutable shared) and that threaded answers equal serial ones.
// Caveat for callers: constructing a CollisionObject calls
// geometry->computeLocalAABB(), which writes the (maybe shared) geometry, so
// do not construct objects over one shared geometry on several threads at once.
//
// Query validation: every call checks the caller's object cheaply (geometry
// present and of a supported type, finite transform with a rotation matrix,
// primitive sizes finite and > 0, meshes built and non-empty) and throws
// std::invalid_argument otherwise: FCL 0.7 answers "no collision" for a NaN
// pose or a negative box and aborts in distance() on a NaN pose.
// validate_geometry() additionally checks every vertex of a mesh (call it
// once when a robot model is loaded).
//
// Distances: FCL's unsigned GJK distance (libccd, tolerance 1e-8: box-cylinder
// distances within 1e-8 m) per candidate, branch and bound over the tree.
// When a pair is in collision, distance() returns minus its penetration depth
// from FCL's contact computation (exact for box-box, MPR otherwise). We never
// use FCL 0.7's own signed distance (enable_signed_distance): its EPA aborts
// the process on some penetrating pairs (assertion isOutsidePolytopeFace in
// gjk_libccd-inl.h:1327; measured: random boxes and capsules against boxes
// and a rung-sized cylinder abort after about 2 000 colliding pairs, while
// 200 000 pairs, 98 000 of them colliding, go through the unsigned distance
// plus contact depth path).
//
// Contact convention: FCL reports boxes whose faces touch exactly as
// colliding, curved shapes within ~1e-9 m of contact either way. Plan with a
// clearance of a millimetre or more; do not rely on exact touching.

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
