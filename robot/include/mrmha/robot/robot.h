#pragma once
// Robot: a humanoid ready for planning, the immutable model (kinematic tree,
// inertials, limits; RobotModel), its description (limbs, end effectors,
// disabled collision pairs; RobotDescription) and its collision geometry in
// two fidelities (RobotCollisionModel), plus the queries planners make:
// forward kinematics, centre of mass, collision checks against itself and a
// world::CollisionWorld (fast capsules or exact meshes), world distance.
// Inverse kinematics per limb: inverse_kinematics.h; support polygon and
// quasi-static stability: stability.h.
//
// Threads: a Robot is immutable after construction; every const member is
// thread-safe. Everything mutable (link poses, FCL objects with their
// transforms, IK workspaces, the world's query context) lives in a
// RobotContext: one per thread, made by make_context(), never shared. A context
// belongs to the robot that made it (using another robot's throws
// std::invalid_argument) and borrows the world it was made for, which must
// outlive it.
//
// Collision checks (check_collision, in_collision):
//  * Fast: forward kinematics, the capsules of every link in the world, then
//    self-collision over the checked capsule pairs (axis-aligned box test,
//    then segment distance), then the world: one query with a box around all
//    capsules of the links checked against the world (free: done), then one
//    query per capsule.
//  * Exact: the same order, but a capsule test only filters (capsules contain
//    the meshes: capsules apart means meshes apart); pairs whose capsules
//    touch are decided with the FCL meshes and primitives.
//  * Spheres: forward kinematics, then self-collision over the same checked link pairs on the
//    sphere sets (collision_model.h, spheres.h): the two links' bounding spheres apart, done;
//    else every sphere pair. Then the world on the context's world::DistanceField: each link's
//    bounding sphere, and when the field cannot show it free, the link's spheres. No FCL at all.
//    Conservative like Fast (the spheres contain the meshes, the field never says free where a
//    solid is within its margin); tests/robot/test_spheres.cpp measures it against Exact. Needs
//    a context made with a field for the world part (std::invalid_argument otherwise).
//    Reported world pairs name the link whose spheres the field could not show free.
// world_exempt_links leaves links out of the world check only (feet standing
// on the floor touch it by design); self-collision still checks them.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/collision_model.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot_description.h"
#include "mrmha/robot/robot_model.h"

namespace mrmha::world {
class CollisionWorld;
class DistanceField;
class WorldQueryContext;
}  // namespace mrmha::world

namespace mrmha::robot {

enum class CollisionMode { Fast, Exact, Spheres };

struct CollisionQuery {
  CollisionMode mode = CollisionMode::Fast;
  bool self = true;                             // check self-collision
  bool world = true;                            // check against the context's world (if it has one)
  std::vector<std::size_t> world_exempt_links;  // links not checked against the world
  bool all = false;                             // report every colliding pair (slower) instead of stopping at the first
};

/// link_b == kNone: link_a collides with the world.
struct CollisionPair {
  std::size_t link_a = kNone;
  std::size_t link_b = kNone;
  friend bool operator==(const CollisionPair&, const CollisionPair&) = default;
};

struct CollisionReport {
  bool collision = false;
  std::vector<CollisionPair> pairs;  // the first one, or all with CollisionQuery::all
};

class Robot;

namespace detail {
struct KinematicStep;  // robot.cpp: one joint of the sphere mode's forward kinematics
}  // namespace detail

/// Per-thread scratch of one robot (and optionally one world). Not copyable.
class RobotContext {
 public:
  RobotContext(const RobotContext&) = delete;
  RobotContext& operator=(const RobotContext&) = delete;
  ~RobotContext();

  /// Link poses of the last forward kinematics computed with this context.
  [[nodiscard]] const std::vector<Eigen::Isometry3d>& link_poses() const noexcept;
  [[nodiscard]] const world::CollisionWorld* world() const noexcept;
  [[nodiscard]] const world::DistanceField* field() const noexcept;

  struct Scratch;  // defined in the library's sources
  [[nodiscard]] Scratch& scratch() noexcept { return *scratch_; }

 private:
  friend class Robot;
  RobotContext(const Robot& robot, const world::CollisionWorld* world, const world::DistanceField* field);
  std::unique_ptr<Scratch> scratch_;
};

class Robot {
 public:
  /// Builds the collision geometry (fits the capsules, builds the BVHs).
  Robot(RobotModel model, RobotDescription description);
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;
  Robot(Robot&&) = default;
  Robot& operator=(Robot&&) = default;
  ~Robot() = default;

  [[nodiscard]] const RobotModel& model() const noexcept { return model_; }
  [[nodiscard]] const RobotDescription& description() const noexcept { return description_; }
  [[nodiscard]] const RobotCollisionModel& collision_model() const noexcept { return collision_; }
  [[nodiscard]] std::size_t dof_count() const noexcept { return model_.dof_count(); }

  /// A fresh per-thread context; `world` (may be null: self-collision only) must outlive it.
  [[nodiscard]] std::unique_ptr<RobotContext> make_context(const world::CollisionWorld* world = nullptr) const;
  /// The same with the world's distance field (world/distance_field.h) for CollisionMode::Spheres;
  /// both (either may be null) must outlive the context. The field should be built from `world`.
  [[nodiscard]] std::unique_ptr<RobotContext> make_context(const world::CollisionWorld* world,
                                                           const world::DistanceField* field) const;

  /// The description's nominal joints (others 0, clamped), base at the origin
  /// with identity orientation, raised so the lowest sole corner is at z = 0.
  [[nodiscard]] Configuration nominal_configuration() const;
  /// A uniformly random configuration within the joint limits (continuous
  /// joints in [-pi, pi]; the base is `base`). Rng: a standard uniform random bit generator.
  template <class Rng>
  [[nodiscard]] Configuration random_configuration(Rng& rng, const Eigen::Isometry3d& base) const;

  /// World poses of all links (also kept in ctx.link_poses()).
  const std::vector<Eigen::Isometry3d>& forward_kinematics(const Configuration& q, RobotContext& ctx) const;
  /// World pose of end effector `ee` (its frame, e.g. the sole centre).
  [[nodiscard]] Eigen::Isometry3d end_effector_pose(const Configuration& q, std::size_t ee, RobotContext& ctx) const;
  /// The same from poses computed by forward_kinematics().
  [[nodiscard]] Eigen::Isometry3d end_effector_pose(std::span<const Eigen::Isometry3d> poses, std::size_t ee) const;
  [[nodiscard]] Eigen::Vector3d center_of_mass(const Configuration& q, RobotContext& ctx) const;

  [[nodiscard]] bool in_collision(const Configuration& q, RobotContext& ctx, const CollisionQuery& query = {}) const;
  [[nodiscard]] CollisionReport check_collision(const Configuration& q, RobotContext& ctx,
                                                const CollisionQuery& query = {}) const;
  /// Smallest distance between a link (not exempt) and the world (Spheres: a lower bound from the
  /// sphere sets and the context's field, 0 when near; needs a field): 0 when any
  /// link touches or penetrates it (no penetration depth: FCL 0.7's is
  /// unreliable, and its EPA asserts on some capsule-box penetrations, so it is
  /// never asked); +infinity without a world.
  [[nodiscard]] double world_distance(const Configuration& q, RobotContext& ctx, CollisionMode mode,
                                      std::span<const std::size_t> exempt_links = {}) const;
  /// Smallest distance between the capsules of two checked link pairs (fast
  /// geometry only; negative: overlap depth along the segment distance).
  [[nodiscard]] double self_distance_fast(const Configuration& q, RobotContext& ctx) const;

  /// Throws std::invalid_argument unless ctx was made by this robot.
  void check_context(const RobotContext& ctx) const;

 private:
  bool collide(const Configuration& q, RobotContext& ctx, const CollisionQuery& query, CollisionReport* report) const;
  bool collide_spheres(const Configuration& q, RobotContext& ctx, const CollisionQuery& query,
                       CollisionReport* report) const;
  /// forward_kinematics() for the sphere mode (into ctx's link poses).
  void sphere_kinematics(const Configuration& q, RobotContext& ctx) const;

  RobotModel model_;
  RobotDescription description_;
  RobotCollisionModel collision_;
  // The kinematic tree precomputed for the sphere mode's forward kinematics (unit-axis joints
  // rotate two columns; poses equal model().forward_kinematics() up to rounding).
  std::shared_ptr<const std::vector<detail::KinematicStep>> steps_;
  std::uint64_t id_ = 0;  // identifies this robot's contexts (kept on move)
};

/// Loads a robot: the URDF (empty path: the one the description names), then
/// its description, then builds the collision geometry. Throws RobotError.
[[nodiscard]] Robot load_robot(const std::filesystem::path& urdf_file, const std::filesystem::path& description_file);
/// load_robot with the URDF the description names.
[[nodiscard]] Robot load_robot(const std::filesystem::path& description_file);

template <class Rng>
Configuration Robot::random_configuration(Rng& rng, const Eigen::Isometry3d& base) const {
  Configuration q;
  q.base = base;
  const auto n = static_cast<Eigen::Index>(dof_count());
  q.joints.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = std::max(model_.lower_limits()[i], -std::numbers::pi);  // continuous joints: one turn
    const double hi = std::min(model_.upper_limits()[i], std::numbers::pi);
    const double u = static_cast<double>(rng() - Rng::min()) / (static_cast<double>(Rng::max() - Rng::min()) + 1.0);
    q.joints[i] = lo + u * (hi - lo);
  }
  return q;
}

}  // namespace mrmha::robot
