#pragma once
// The climbing posture model shared by the ladder graph (reach limits, torso
// box) and the full-body lift (where the pelvis goes): the ladder's frame, the
// robot's limb roots, reaches and torso measured at its nominal pose, and the
// placement of the body for given contacts.
//
// Ladder frame (ClimbFrame): origin at the ladder's foot (world::Ladder::pose),
// `forward` = the horizontal direction the climber faces (yaw), `left` =
// +90 degrees from it, `axis` u = the ladder's axis (up, leaning forward by
// the incline: sin i forward + cos i up), `normal` n = cos i forward - sin i
// up, the normal of the rung plane (the plane of all rung axes, through the
// foot) pointing away from the climber. Plane coordinates of a point p:
// lateral = (p - foot).left, along = (p - foot).u, depth = (p - foot).n
// (negative: behind the rungs, on the climber's side).
//
// Body frame (the robot's base, the root link): rotation Rz(yaw)
// Ry(incline + lean): facing the rungs, leaning back from the ladder's axis by
// -lean (PostureParams::lean, -0.3 rad: Atlas's hips then flex enough for a
// foot one rung above the other); origin = foot + along u + lateral left -
// distance n. For the four end-effector targets of a state (place_body()):
//  * lateral = the mean lateral coordinate of the four targets;
//  * distance = the mean depth of the two sole targets behind the rung plane
//    + hip_fraction * the legs' summed segment length (0.5: Atlas's pelvis
//    0.56 m behind the rungs with the balls of the feet on them);
//  * along: limb l's root joint (its first joint's origin, fixed in the body
//    frame at nominal torso joints) is root_l(along) = root_l(0) + along u.
//    It reaches its contact c_l when r_min,l <= |root_l - c_l| <= r_max,l,
//    with the root above the contact for a leg (the hip above its sole) and
//    below it for an arm (the shoulder below its hand): one interval of
//    `along` per limb (a line through a spherical shell). The body can be
//    placed when the four intervals meet; `along` is the middle of their
//    intersection (the most slack for every limb).
// r_max = max fraction * the sum of the distances between consecutive joint
// origins of the limb, root joint to end-effector frame, at the nominal pose
// ("segment length"; Atlas: legs 0.964 m, arms 0.955 m, which random sampling
// of the joint limits confirms as the true maxima: 0.964 / 0.954 m); r_min =
// min fraction * the same. The fractions are measured (docs/ladder.md): at the
// posture above, Atlas's leg IK with the sole flat on a rung succeeds for
// hip-sole distances of 0.65..0.98 of the segment length (closer: the hip's
// flexion limit; farther: straight), its arm IK for 0.64..0.82 (closer: the
// elbow cannot fold the hand onto a rung beside the shoulder).
//
// Everything here is immutable after construction and thread-safe.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/humanoid/robot.h"
#include "mrmha/ladder/types.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

/// The numbers of the posture model (see the header comment).
struct PostureParams {
  double lean = -0.3;         // radians, the body's pitch relative to the ladder's axis (< 0: leaning back)
  double hip_fraction = 0.5;  // pelvis behind the soles by this fraction of the legs' segment length
  double leg_min = 0.66;      // fractions of a limb's segment length
  double leg_max = 0.97;
  double arm_min = 0.65;
  double arm_max = 0.82;
  double torso_margin = 0.02;  // metres added to the torso box on every side

  /// Throws std::invalid_argument unless every value is finite, 0 < min < max <= 1, |lean| < pi/2,
  /// hip_fraction >= 0 and torso_margin >= 0.
  void validate() const;
};

struct ClimbFrame {
  Eigen::Vector3d foot{0.0, 0.0, 0.0};
  double yaw = 0.0;
  double incline = 0.0;
  Eigen::Vector3d forward{1.0, 0.0, 0.0};
  Eigen::Vector3d left{0.0, 1.0, 0.0};
  Eigen::Vector3d axis{0.0, 0.0, 1.0};    // u
  Eigen::Vector3d normal{1.0, 0.0, 0.0};  // n

  [[nodiscard]] static ClimbFrame of(const world::Ladder& ladder);
  /// Rz(yaw) Ry(incline + lean): the body frame's rotation.
  [[nodiscard]] Eigen::Matrix3d body_rotation(double lean) const;
  [[nodiscard]] double lateral(const Eigen::Vector3d& p) const { return (p - foot).dot(left); }
  [[nodiscard]] double along(const Eigen::Vector3d& p) const { return (p - foot).dot(axis); }
  [[nodiscard]] double depth(const Eigen::Vector3d& p) const { return (p - foot).dot(normal); }
  /// The body frame at (along, lateral, distance behind the rung plane), leaning by `lean`.
  [[nodiscard]] Eigen::Isometry3d body_pose(double along, double lateral, double distance, double lean) const;
};

/// The robot's dimensions the posture needs, from its nominal configuration.
struct ClimbingBody {
  PostureParams posture;
  std::array<Eigen::Vector3d, humanoid::kLimbCount> root{};   // first joint's origin, body (base) frame
  std::array<double, humanoid::kLimbCount> segment_length{};  // root joint .. end-effector frame, summed
  std::array<double, humanoid::kLimbCount> min_reach{};       // min fraction * segment_length
  std::array<double, humanoid::kLimbCount> max_reach{};       // max fraction * segment_length
  /// Box around the capsules of the links of no limb (pelvis, torso) at the
  /// nominal pose, body frame, grown by the margin.
  Eigen::Vector3d torso_min{0.0, 0.0, 0.0};
  Eigen::Vector3d torso_max{0.0, 0.0, 0.0};
  double sole_width = 0.0;    // lateral extent of the left foot's contact polygon
  double stance_width = 0.0;  // lateral distance between the soles at the nominal pose
};

/// Measures `robot` at its nominal configuration (std::invalid_argument for
/// invalid posture params or a limb without joints).
[[nodiscard]] ClimbingBody measure_climbing_body(const humanoid::Robot& robot, const PostureParams& posture);
/// The same with the caller's context (for forward kinematics; its last poses are overwritten).
[[nodiscard]] ClimbingBody measure_climbing_body(const humanoid::Robot& robot, humanoid::RobotContext& ctx,
                                                 const PostureParams& posture);

struct BodyPlacement {
  bool reachable = false;
  double along_lo = 0.0;  // the intersection of the four reach intervals (empty: lo > hi)
  double along_hi = 0.0;
  double along = 0.0;  // the middle of [lo, hi] (when unreachable too, if both are finite)
  double lateral = 0.0;
  double distance = 0.0;
  double lean = 0.0;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  /// Per limb |root - contact| at the chosen placement, and its interval of `along` (empty: lo > hi).
  std::array<double, humanoid::kLimbCount> reach{};
  std::array<double, humanoid::kLimbCount> limb_lo{};
  std::array<double, humanoid::kLimbCount> limb_hi{};
  /// Who is out of reach when !reachable: a leg when the legs' own intervals do
  /// not meet (the feet too far apart for one hip height), else an arm (the
  /// hands' intervals do not meet, or the hands need the body higher or lower
  /// than the feet allow). Meaningless when reachable.
  Limb worst = Limb::LeftLeg;
};

/// The distance of the posture for these targets (mean sole depth + hip_fraction * leg length).
[[nodiscard]] double body_distance(const ClimbFrame& frame, const ClimbingBody& body,
                                   const std::array<Eigen::Vector3d, humanoid::kLimbCount>& contacts);

/// Places the body for the four end-effector target positions (see the header
/// comment) at `distance` behind the rung plane, leaning by `lean`.
[[nodiscard]] BodyPlacement place_body(const ClimbFrame& frame, const ClimbingBody& body,
                                       const std::array<Eigen::Vector3d, humanoid::kLimbCount>& contacts,
                                       double distance, double lean);

}  // namespace mrmha::ladder
