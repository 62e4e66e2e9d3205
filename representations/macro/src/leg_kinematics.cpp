#include "mrmha/macro/leg_kinematics.h"

#include <stdexcept>

namespace mrmha::macro {

namespace {
robot::Limb limb_of(footstep::Foot f) {
  return f == footstep::Foot::Left ? robot::Limb::LeftLeg : robot::Limb::RightLeg;
}
std::size_t offset_of(footstep::Foot f) { return f == footstep::Foot::Left ? 0 : kLegJointsPerLeg; }
}  // namespace

LegKinematics::LegKinematics(const robot::Robot& robot)
    : robot_(&robot), lower_(kLegJoints), upper_(kLegJoints), nominal_(robot.nominal_configuration().joints) {
  const robot::RobotModel& m = robot.model();
  for (footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
    const robot::LimbChain& c = robot.description().limb(limb_of(f));
    if (c.dofs.size() != kLegJointsPerLeg || c.joints.size() != kLegJointsPerLeg)
      throw std::invalid_argument("macro: the " + c.name + " has " + std::to_string(c.dofs.size()) +
                                  " joints; the macro-actions need 6 a leg");
    if (c.root_link != m.root())
      throw std::invalid_argument("macro: the " + c.name + " does not hang from the root link");
    if (robot.description().end_effectors.at(c.end_effector).kind != robot::EndEffectorKind::Foot)
      throw std::invalid_argument("macro: the " + c.name + " does not end at a foot");
    for (std::size_t i = 0; i < kLegJointsPerLeg; ++i) {
      const robot::Joint& j = m.joint(c.joints[i]);
      if (j.type != robot::JointType::Revolute && j.type != robot::JointType::Continuous)
        throw std::invalid_argument("macro: leg joint " + j.name + " is not revolute");
      const std::size_t k = offset_of(f) + i;
      dofs_[k] = c.dofs[i];
      names_.push_back(j.name);
      lower_[static_cast<Eigen::Index>(k)] = m.lower_limits()[static_cast<Eigen::Index>(c.dofs[i])];
      upper_[static_cast<Eigen::Index>(k)] = m.upper_limits()[static_cast<Eigen::Index>(c.dofs[i])];
    }
  }
}

Eigen::VectorXd LegKinematics::legs(const robot::Configuration& q) const {
  Eigen::VectorXd v(kLegJoints);
  for (std::size_t k = 0; k < kLegJoints; ++k)
    v[static_cast<Eigen::Index>(k)] = q.joints[static_cast<Eigen::Index>(dofs_[k])];
  return v;
}

void LegKinematics::chain(footstep::Foot foot, const Eigen::VectorXd& legs, Eigen::Isometry3d& sole,
                          std::array<Eigen::Vector3d, kLegJointsPerLeg>* axes,
                          std::array<Eigen::Vector3d, kLegJointsPerLeg>* origins) const {
  if (legs.size() != static_cast<Eigen::Index>(kLegJoints))
    throw std::invalid_argument("macro: expected 12 leg joints, got " + std::to_string(legs.size()));
  const robot::RobotModel& m = robot_->model();
  const robot::LimbChain& c = robot_->description().limb(limb_of(foot));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::size_t next = 0;  // next listed joint of the chain
  for (std::size_t ji : c.path) {
    const robot::Joint& j = m.joint(ji);
    double value = 0.0;
    if (j.active()) {
      if (next < kLegJointsPerLeg && c.joints[next] == ji) {
        value = legs[static_cast<Eigen::Index>(offset_of(foot) + next)];
      } else {
        value = nominal_[static_cast<Eigen::Index>(j.dof)];
      }
    }
    t = t * j.transform(value);  // the child link's frame = the joint's frame
    if (next < kLegJointsPerLeg && c.joints[next] == ji) {
      if (axes != nullptr) (*axes)[next] = t.linear() * j.axis;
      if (origins != nullptr) (*origins)[next] = t.translation();
      ++next;
    }
  }
  sole = t * robot_->description().end_effectors.at(c.end_effector).frame;
}

Eigen::Isometry3d LegKinematics::sole_in_root(footstep::Foot foot, const Eigen::VectorXd& legs) const {
  Eigen::Isometry3d sole;
  chain(foot, legs, sole, nullptr, nullptr);
  return sole;
}

Eigen::Vector3d LegKinematics::swing_in_stance(footstep::Foot swing, const Eigen::VectorXd& legs,
                                               Eigen::Matrix<double, 3, Eigen::Dynamic>* jacobian) const {
  const footstep::Foot stance = footstep::other(swing);
  Eigen::Isometry3d sw;
  Eigen::Isometry3d st;
  std::array<Eigen::Vector3d, kLegJointsPerLeg> sw_axes;
  std::array<Eigen::Vector3d, kLegJointsPerLeg> sw_origins;
  std::array<Eigen::Vector3d, kLegJointsPerLeg> st_axes;
  std::array<Eigen::Vector3d, kLegJointsPerLeg> st_origins;
  const bool grad = jacobian != nullptr;
  chain(swing, legs, sw, grad ? &sw_axes : nullptr, grad ? &sw_origins : nullptr);
  chain(stance, legs, st, grad ? &st_axes : nullptr, grad ? &st_origins : nullptr);
  const Eigen::Matrix3d rt = st.linear().transpose();
  const Eigen::Vector3d p = sw.translation();
  if (grad) {
    jacobian->setZero(3, static_cast<Eigen::Index>(kLegJoints));
    for (std::size_t i = 0; i < kLegJointsPerLeg; ++i) {
      jacobian->col(static_cast<Eigen::Index>(offset_of(swing) + i)) = rt * sw_axes[i].cross(p - sw_origins[i]);
      jacobian->col(static_cast<Eigen::Index>(offset_of(stance) + i)) = -(rt * st_axes[i].cross(p - st_origins[i]));
    }
  }
  return rt * (p - st.translation());
}

robot::Configuration LegKinematics::configuration(footstep::Foot stance, const Eigen::VectorXd& legs,
                                                  const Eigen::Isometry3d& stance_world) const {
  robot::Configuration q;
  q.joints = nominal_;
  for (std::size_t k = 0; k < kLegJoints; ++k)
    q.joints[static_cast<Eigen::Index>(dofs_[k])] = legs[static_cast<Eigen::Index>(k)];
  q.base = stance_world * sole_in_root(stance, legs).inverse();
  return q;
}

}  // namespace mrmha::macro
