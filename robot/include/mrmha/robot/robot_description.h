#pragma once
// RobotDescription: what the URDF does not say about a humanoid, in a small
// YAML file beside it (MoveIt users know the idea from SRDF): its four limbs
// and their joints, the end effectors (feet with their sole polygons, hands),
// the torso joints, the link pairs never checked for self-collision, a nominal
// standing pose and how the fast collision geometry is fitted. Format
// reference and examples: docs/robot.md; robots/atlas_v3.yaml is the default.
//
//   name: atlas_v3                       optional (default: the URDF's robot name)
//   urdf: path/to/robot.urdf             relative to this file; load_robot() may override it
//   torso_joints: [back_bkz, back_bky, back_bkx]
//   limbs:                               exactly left_leg, right_leg, left_arm, right_arm
//     left_leg: {joints: [l_leg_hpz, ...], end_effector: left_foot}   joints root to tip
//   end_effectors:
//     left_foot:
//       link: l_foot
//       kind: foot                       foot | hand
//       origin: {xyz: [x, y, z], rpy: [r, p, y]}   the end-effector frame in the link frame
//       sole: {length: 0.26, width: 0.13}          feet: a rectangle centred on the frame,
//                                                  or sole: {polygon: [[x, y], ...]} in frame x-y
//   disabled_collisions:                 besides adjacent links (always disabled)
//     - [l_uleg, r_uleg]
//   nominal_joints: {l_leg_kny: 0.5}     the rest stay at 0 (clamped into limits)
//   tracking_joints: {l_arm_elx: 1.5}    optional: the full-body tracking phase starts from the
//                                        nominal pose with these joints changed (docs/fullbody.md)
//   collision: {max_capsules_per_mesh: 3, capsule_padding: 0.0}
//
// Every error names the file and line (yaml-cpp marks): unknown keys, missing
// keys, unknown links or joints (with the URDF they are missing from), limb
// joints that do not form a chain, a joint in two limbs.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/capsule.h"
#include "mrmha/robot/robot_model.h"

namespace mrmha::robot {

/// Robot description files are at most 1 MiB.
inline constexpr std::uintmax_t kMaxDescriptionFileBytes = std::uintmax_t{1} << 20;

enum class Limb : std::size_t { LeftLeg = 0, RightLeg = 1, LeftArm = 2, RightArm = 3 };
inline constexpr std::size_t kLimbCount = 4;
inline constexpr std::array<Limb, kLimbCount> kAllLimbs = {Limb::LeftLeg, Limb::RightLeg, Limb::LeftArm,
                                                           Limb::RightArm};
/// "left_leg", "right_leg", "left_arm", "right_arm".
[[nodiscard]] const char* to_string(Limb l) noexcept;

enum class EndEffectorKind { Foot, Hand };

struct EndEffector {
  std::string name;
  EndEffectorKind kind = EndEffectorKind::Foot;
  std::size_t link = kNone;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // in the link frame
  /// Contact polygon in the frame's x-y plane: the sole of a foot (convex,
  /// counter-clockwise), a single point (the frame origin) for a hand.
  std::vector<Eigen::Vector2d> contact_polygon;
};

struct LimbChain {
  std::string name;
  std::vector<std::size_t> joints;   // the listed joints (RobotModel::joints() indices), root to tip
  std::vector<std::size_t> dofs;     // their Configuration::joints indices
  std::size_t end_effector = kNone;  // into RobotDescription::end_effectors
  std::size_t root_link = kNone;     // the parent link of the first joint
  std::vector<std::size_t> path;     // every joint (fixed ones too) from root_link down to the end effector's link
};

struct RobotDescription {
  std::string name;
  std::filesystem::path file;  // the YAML file
  std::filesystem::path urdf;  // the URDF it names (resolved against its directory); may be empty
  std::array<LimbChain, kLimbCount> limbs;
  std::vector<EndEffector> end_effectors;
  std::vector<std::size_t> torso_joints;
  std::vector<std::pair<std::size_t, std::size_t>> disabled_collisions;  // link pairs as listed
  std::vector<std::pair<std::size_t, double>> nominal_joints;            // (dof, value)
  std::vector<std::pair<std::size_t, double>> tracking_joints;           // (dof, value), may be empty
  CapsuleFitOptions capsule_fit;

  [[nodiscard]] const LimbChain& limb(Limb l) const { return limbs[static_cast<std::size_t>(l)]; }
  [[nodiscard]] const EndEffector& end_effector(Limb l) const { return end_effectors.at(limb(l).end_effector); }
  [[nodiscard]] std::optional<std::size_t> find_end_effector(std::string_view name) const;
};

/// The URDF named by a description file ("urdf:", resolved against the
/// file's directory), or an empty path when it names none. Throws RobotError.
[[nodiscard]] std::filesystem::path description_urdf(const std::filesystem::path& file);

/// Reads a description and checks every name against `model`. Throws RobotError.
[[nodiscard]] RobotDescription load_robot_description(const std::filesystem::path& file, const RobotModel& model);
/// The same from YAML text; `file` names it in errors and anchors the urdf path.
[[nodiscard]] RobotDescription parse_robot_description(const std::string& yaml, const std::filesystem::path& file,
                                                       const RobotModel& model);

}  // namespace mrmha::robot
