#pragma once
// Configuration: a whole-body configuration of a humanoid, the floating base
// pose (the root link's frame in the world) plus one value per active joint in
// RobotModel order (RobotModel::dof_names()). A value type; copies freely.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mrmha::robot {

struct Configuration {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd joints;
};

}  // namespace mrmha::robot
