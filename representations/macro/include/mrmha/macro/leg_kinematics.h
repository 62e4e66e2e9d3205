#pragma once
// LegKinematics: the 12 leg joints of a biped (left leg then right leg, each root to tip as the robot
// description lists them) and what the macro-actions need of them (docs/macro_actions.md):
//  * the swing sole's position in the stance sole's frame (x forward, y left, z up) from the leg joints
//    alone (the base cancels: both chains hang from the same root link), with its 3 x 12 Jacobian (analytic:
//    a revolute joint of the swing chain moves it by axis x (p_swing - o), one of the stance chain by minus
//    that, both in the stance sole frame);
//  * the joint limits of the 12;
//  * a whole-body configuration from leg joints and the stance sole's world pose (the other joints at the
//    nominal posture), which is how a macro-action is applied to a pose.
// Forward kinematics here is the chains' own (joint transforms along LimbChain::path), no RobotContext:
// a LegKinematics is immutable after construction and every member is thread-safe.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mrmha/footstep/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"

namespace mrmha::macro {

/// Leg joints of a biped: 6 a leg (Atlas: hpz, hpx, hpy, kny, aky, akx).
inline constexpr std::size_t kLegJointsPerLeg = 6;
inline constexpr std::size_t kLegJoints = 2 * kLegJointsPerLeg;

class LegKinematics {
 public:
  /// Throws std::invalid_argument unless both legs have 6 revolute joints hanging from the model's root link
  /// and end at a foot.
  explicit LegKinematics(const robot::Robot& robot);

  [[nodiscard]] const robot::Robot& robot() const noexcept { return *robot_; }
  /// The 12 Configuration::joints indices (left leg, then right leg).
  [[nodiscard]] const std::array<std::size_t, kLegJoints>& dofs() const noexcept { return dofs_; }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  [[nodiscard]] const Eigen::VectorXd& lower() const noexcept { return lower_; }
  [[nodiscard]] const Eigen::VectorXd& upper() const noexcept { return upper_; }

  /// The leg joints of q (12).
  [[nodiscard]] Eigen::VectorXd legs(const robot::Configuration& q) const;
  /// The sole frame of `foot` in the root link's frame, from the 12 leg joints.
  [[nodiscard]] Eigen::Isometry3d sole_in_root(footstep::Foot foot, const Eigen::VectorXd& legs) const;
  /// The swing sole's origin in the stance sole's frame; `jacobian` (3 x 12, optional) its derivative.
  [[nodiscard]] Eigen::Vector3d swing_in_stance(footstep::Foot swing, const Eigen::VectorXd& legs,
                                                Eigen::Matrix<double, 3, Eigen::Dynamic>* jacobian = nullptr) const;
  /// The whole body: nominal joints with `legs` set, the base placed so that the stance sole is at
  /// `stance_world` (its pose in the world).
  [[nodiscard]] robot::Configuration configuration(footstep::Foot stance, const Eigen::VectorXd& legs,
                                                   const Eigen::Isometry3d& stance_world) const;

 private:
  /// Sole in root and, per joint of the chain, its axis and origin in the root frame.
  void chain(footstep::Foot foot, const Eigen::VectorXd& legs, Eigen::Isometry3d& sole,
             std::array<Eigen::Vector3d, kLegJointsPerLeg>* axes,
             std::array<Eigen::Vector3d, kLegJointsPerLeg>* origins) const;

  const robot::Robot* robot_;
  std::array<std::size_t, kLegJoints> dofs_{};
  std::vector<std::string> names_;
  Eigen::VectorXd lower_, upper_;
  Eigen::VectorXd nominal_;  // the nominal joints (all dofs)
};

}  // namespace mrmha::macro
