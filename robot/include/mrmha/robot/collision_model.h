#pragma once
// RobotCollisionModel: the collision geometry of a robot in two fidelities,
// built once at load time and immutable (shared by every thread).
//
//  * exact: one FCL geometry per URDF <collision> element: meshes as
//    BVHModel<OBBRSSd> (validated first: FCL 0.7 crashes on empty meshes),
//    boxes, cylinders and spheres as FCL primitives. For validating plans.
//  * fast: capsules fitted automatically to every shape (fit_capsules(): each
//    capsule contains whole triangles, so the capsules contain every vertex and
//    every triangle of the mesh; cylinders and spheres get their exact
//    bounding capsule). Conservative: the fast mode never reports "free" where
//    the exact mode reports a collision. For search.
//  * spheres: sphere sets covering every shape (spheres.h: primitives through their capsules,
//    meshes triangle by triangle around centres on their capsules' axes), each link's spheres
//    inside one bounding sphere; conservative in the same sense. For the sphere mode on a
//    world::DistanceField (robot.h, CollisionMode::Spheres).
//
// Self-collision pairs: every pair of links that both have geometry, minus
// links of one rigid body (joined by fixed joints), minus adjacent bodies
// (joined by one moving joint), minus the pairs the robot description lists.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/narrowphase/collision_object.h>

#include "mrmha/robot/capsule.h"
#include "mrmha/robot/robot_description.h"
#include "mrmha/robot/robot_model.h"
#include "mrmha/robot/spheres.h"

namespace mrmha::robot {

// Thread safety: constructing an fcl::CollisionObject calls computeLocalAABB()
// on its geometry, a write that races with other threads' queries reading the
// same (shared) geometry. So the model builds one prototype object per shape
// at load time, and RobotContexts copy the prototypes (a copy only shares the
// geometry): after construction nothing ever writes a shared geometry.

struct ExactShape {
  std::size_t link = kNone;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;         // never modified after construction
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  std::shared_ptr<const fcl::CollisionObjectd> prototype;    // copied into each context
};

struct LinkCapsule {
  std::size_t link = kNone;
  Capsule capsule;                                          // in the link frame
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // FCL capsule frame (z = axis, centred) in the link frame
  std::shared_ptr<fcl::CollisionGeometryd> geometry;        // fcl::Capsuled (or Sphered when a == b)
  std::shared_ptr<const fcl::CollisionObjectd> prototype;   // copied into each context
};

/// A pair of capsules to test in fast self-collision checks, of link pair `pair`.
struct CapsulePair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t pair = 0;
};

struct LinkSphere {
  std::size_t link = kNone;
  Sphere sphere;  // in the link frame
};

/// A checked link pair of the sphere mode with the sum of the two links' bounding radii.
struct SpherePair {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  double reach = 0.0;
};

class RobotCollisionModel {
 public:
  RobotCollisionModel() = default;
  RobotCollisionModel(const RobotModel& model, const RobotDescription& description);

  [[nodiscard]] const std::vector<ExactShape>& exact_shapes() const noexcept { return exact_; }
  [[nodiscard]] const std::vector<LinkCapsule>& capsules() const noexcept { return capsules_; }
  /// exact_shapes() / capsules() indices of link i: [first, last).
  [[nodiscard]] std::pair<std::size_t, std::size_t> exact_range(std::size_t link) const;
  [[nodiscard]] std::pair<std::size_t, std::size_t> capsule_range(std::size_t link) const;
  [[nodiscard]] bool has_geometry(std::size_t link) const {
    return capsule_range(link).first != capsule_range(link).second;
  }

  /// The sphere sets, link by link, and link l's spheres: spheres()[sphere_range(l)].
  [[nodiscard]] const std::vector<LinkSphere>& spheres() const noexcept { return spheres_; }
  [[nodiscard]] std::pair<std::size_t, std::size_t> sphere_range(std::size_t link) const;
  /// A ball (link frame) containing every sphere of the link; radius < 0 when it has none.
  [[nodiscard]] const Sphere& link_bound(std::size_t link) const { return link_bounds_.at(link); }
  /// checked_pairs() for the sphere mode, with their bounding radii summed.
  [[nodiscard]] const std::vector<SpherePair>& sphere_pairs() const noexcept { return sphere_pairs_; }
  /// The links with spheres, ascending; with at most 64 of them, partner_masks()[i] has bit j set
  /// when the pair (sphere_links()[i], sphere_links()[j]) is checked (j > i); empty otherwise.
  [[nodiscard]] const std::vector<std::size_t>& sphere_links() const noexcept { return sphere_links_; }
  [[nodiscard]] const std::vector<std::uint64_t>& partner_masks() const noexcept { return partner_masks_; }

  /// Link pairs (a < b) checked for self-collision.
  [[nodiscard]] const std::vector<std::pair<std::size_t, std::size_t>>& checked_pairs() const noexcept {
    return pairs_;
  }
  /// All capsule pairs of the checked link pairs.
  [[nodiscard]] const std::vector<CapsulePair>& capsule_pairs() const noexcept { return capsule_pairs_; }
  [[nodiscard]] bool pair_checked(std::size_t a, std::size_t b) const;
  /// Pairs disabled because the links are in one body or adjacent bodies.
  [[nodiscard]] std::size_t adjacent_pair_count() const noexcept { return adjacent_count_; }
  /// Pairs disabled by the description (and not already adjacent).
  [[nodiscard]] std::size_t listed_pair_count() const noexcept { return listed_count_; }

 private:
  void index_sphere_links();

  std::size_t link_count_ = 0;
  std::vector<ExactShape> exact_;
  std::vector<std::size_t> exact_begin_;  // per link + 1
  std::vector<LinkCapsule> capsules_;
  std::vector<std::size_t> capsule_begin_;
  std::vector<LinkSphere> spheres_;
  std::vector<std::size_t> sphere_begin_;
  std::vector<Sphere> link_bounds_;
  std::vector<SpherePair> sphere_pairs_;
  std::vector<std::size_t> sphere_links_;
  std::vector<std::uint64_t> partner_masks_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<CapsulePair> capsule_pairs_;
  std::vector<bool> checked_;  // link_count^2
  std::size_t adjacent_count_ = 0;
  std::size_t listed_count_ = 0;
};

}  // namespace mrmha::robot
