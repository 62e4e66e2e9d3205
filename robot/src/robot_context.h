#pragma once
// The per-thread scratch behind RobotContext (private to the library).

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include "mrmha/robot/capsule.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"

namespace mrmha::robot {

/// Inverse kinematics workspace: fixed-size storage, no allocation per solve.
struct IkScratch {
  static constexpr int kMaxJoints = 16;
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
  Jacobian jacobian;
  Square normal;
  Vec gradient, step, q, q_trial, best_q;
  std::vector<Eigen::Isometry3d> path_poses;  // pose after each joint of the limb path
};

struct RobotContext::Scratch {
  std::uint64_t robot_id = 0;
  const world::CollisionWorld* world = nullptr;
  std::unique_ptr<world::WorldQueryContext> world_ctx;
  std::vector<Eigen::Isometry3d> poses;  // link poses of the last forward kinematics

  // Fast geometry in the world.
  std::vector<Capsule> capsules;
  std::vector<Eigen::AlignedBox3d> capsule_boxes;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> capsule_objects;

  // Exact geometry: objects over the shared FCL geometries, transforms set lazily.
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> exact_objects;
  std::vector<std::uint64_t> exact_stamp;  // == stamp: transform is current
  std::uint64_t stamp = 0;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;

  // One box around all world-checked capsules.
  std::shared_ptr<fcl::Boxd> bound_box;
  std::unique_ptr<fcl::CollisionObjectd> bound_object;

  std::vector<char> exempt;  // per link: left out of the world check

  // Sphere mode: the field, the link bounding spheres' centres (world), the spheres placed lazily.
  const world::DistanceField* field = nullptr;
  std::vector<Eigen::Vector3d> bound_centres;
  std::vector<Eigen::Vector3d> sphere_centres;
  std::vector<std::uint64_t> sphere_stamp;  // per link: == stamp when its spheres are placed
  // Bounding spheres of collision_model().sphere_links() relative to the base, as floats, padded
  // to a multiple of 4 (the self-collision filter).
  std::vector<float> gx, gy, gz, gr;
  std::vector<std::size_t> sphere_links;  // collision_model().sphere_links()
  std::vector<double> bound_radii;        // their bounding radii
  std::vector<double> sincos;             // per joint value: sine, cosine (sphere kinematics)

  IkScratch ik;
};

}  // namespace mrmha::robot
