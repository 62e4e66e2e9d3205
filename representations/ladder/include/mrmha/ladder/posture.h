#pragma once
// The climbing posture model shared by the ladder graph (reach limits, torso
// box) and the full-body lift (where the pelvis goes): the ladder's frame
// (ClimbFrame: foot, forward, left, the ladder's axis and the rung plane's
// normal), the robot's limb roots, reaches and torso measured at its nominal
// pose (ClimbingBody), and the placement of the body for given contacts
// (place_body()): facing the rungs and leaning back by PostureParams::lean, at
// the contacts' mean lateral position, body_distance() behind the rung plane,
// and in the middle of the positions along the ladder from which every limb's
// root joint is within its reach shell of its contact (`reachable` false when
// there is none). The frames, the placement and the measured reach fractions in
// full: docs/ladder.md, "Reach and the climbing posture".
// Everything here is immutable after construction and thread-safe.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/ladder/types.h"
#include "mrmha/robot/robot.h"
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
  std::array<Eigen::Vector3d, robot::kLimbCount> root{};   // first joint's origin, body (base) frame
  std::array<double, robot::kLimbCount> segment_length{};  // root joint .. end-effector frame, summed
  std::array<double, robot::kLimbCount> min_reach{};       // min fraction * segment_length
  std::array<double, robot::kLimbCount> max_reach{};       // max fraction * segment_length
  /// Box around the capsules of the links of no limb (pelvis, torso) at the
  /// nominal pose, body frame, grown by the margin.
  Eigen::Vector3d torso_min{0.0, 0.0, 0.0};
  Eigen::Vector3d torso_max{0.0, 0.0, 0.0};
  double sole_width = 0.0;    // lateral extent of the left foot's contact polygon
  double stance_width = 0.0;  // lateral distance between the soles at the nominal pose
};

/// Measures `robot` at its nominal configuration (std::invalid_argument for
/// invalid posture params or a limb without joints).
[[nodiscard]] ClimbingBody measure_climbing_body(const robot::Robot& robot, const PostureParams& posture);
/// The same with the caller's context (for forward kinematics; its last poses are overwritten).
[[nodiscard]] ClimbingBody measure_climbing_body(const robot::Robot& robot, robot::RobotContext& ctx,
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
  std::array<double, robot::kLimbCount> reach{};
  std::array<double, robot::kLimbCount> limb_lo{};
  std::array<double, robot::kLimbCount> limb_hi{};
  /// Who is out of reach when !reachable: a leg when the legs' own intervals do
  /// not meet (the feet too far apart for one hip height), else an arm (the
  /// hands' intervals do not meet, or the hands need the body higher or lower
  /// than the feet allow). Meaningless when reachable.
  Limb worst = Limb::LeftLeg;
};

/// The distance of the posture for these targets (mean sole depth + hip_fraction * leg length).
[[nodiscard]] double body_distance(const ClimbFrame& frame, const ClimbingBody& body,
                                   const std::array<Eigen::Vector3d, robot::kLimbCount>& contacts);

/// Places the body for the four end-effector target positions (see the header
/// comment) at `distance` behind the rung plane, leaning by `lean`.
[[nodiscard]] BodyPlacement place_body(const ClimbFrame& frame, const ClimbingBody& body,
                                       const std::array<Eigen::Vector3d, robot::kLimbCount>& contacts, double distance,
                                       double lean);

}  // namespace mrmha::ladder
