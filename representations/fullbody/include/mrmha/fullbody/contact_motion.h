#pragma once
// The controller model of contact changes (docs/fullbody.md, "Ladder segments"): the full-body motion from a
// configuration q0 to a configuration q1 whose contacts differ, one limb after another, as a climbing or
// mounting controller would move them. Used for ladder segments and their transitions (mount, dismount).
//
// Each limb of `moves`, in order: its end effector retracts from its contact (up by `lift` and by `retract`
// along `away`, or towards the base), travels to the same offset from its new contact, and approaches it; a limb that
// is free at q0 (a hand hanging by the body) goes by joint interpolation to the offset pose first, one that is free at
// q1 leaves by joint interpolation to q1's joints. Meanwhile the base and every joint of no limb move linearly from q0
// to q1 over the whole motion, and every limb not moving holds its end effector where it is by inverse kinematics, at
// every sample (samples at most `max_step` apart in the moving end effector's and the base's paths). Every sample is
// checked in exact mode: no self-collision, no link but the end effectors touching the world, and an end effector
// touching only the solids it touches at q0 (before it moved) or at q1 (after), feet checked `sole_clearance` above
// their soles. With `snap`, the last waypoint is q1 itself (see ContactMotionOptions::snap); without, the last sample,
// which holds q1's contacts. A limb may make its contact with a point of one of its links instead of its end
// effector (ContactMotionOptions::contact_points: a crawling robot's knees, docs/crawl.md): that point is then
// the limb's "end effector" (moved and held by position-only IK, robot::solve_points_ik, which may also adjust
// the base's height and tilt), and the links resting there are checked as the limb's instead of its end-effector
// link (which joins the rest of the body).
// Threads: a pure function of its arguments and the caller's context.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/fullbody/trajectory.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"

namespace mrmha::fullbody {

struct LimbMove {
  robot::Limb limb = robot::Limb::LeftArm;
  bool from_free = false;  // no contact at q0
  bool to_free = false;    // no contact at q1
};

/// A limb's contact made by a point of one of its links rather than by its end effector (see the header comment).
struct ContactPoint {
  std::size_t link = 0;                  // the link carrying the point
  Eigen::Vector3d point{0.0, 0.0, 0.0};  // in that link's frame
  std::vector<std::size_t> dofs;         // the joints that place it (Configuration::joints indices)
  std::vector<std::size_t> links;        // the links that rest on the world there (checked as the limb's)
};

/// The base's path from q0 to q1 over the motion: a straight line, or its height first (the first half) and
/// then its position, or the other way round; its orientation turns linearly in every case.
enum class BasePath { Linear, HeightFirst, PositionFirst };

struct ContactMotionOptions {
  BasePath base_path = BasePath::Linear;
  /// The fraction of the motion (in (0, 1]) over which the base moves (then it stays at q1's).
  double base_share = 1.0;
  double max_step = 0.03;      // metres between samples of the moving end effector and of the base
  double retract = 0.08;       // metres towards the base, before the transfer and after it (hands)
  double foot_retract = 0.15;  // the same for feet (a sole reaches past its contact point)
  /// The retract direction (horizontal, world frame; a ladder's: away from its rungs); zero: towards the base.
  Eigen::Vector3d away = Eigen::Vector3d::Zero();
  double lift = 0.06;            // metres up, likewise
  double speed = 0.25;           // metres per second of the moving end effector and the base (waypoint times)
  double max_joint_step = 0.05;  // radians per sample of a joint interpolation
  double max_joint_jump = 0.15;  // radians: two samples further apart in a joint are sampled at halves
  double ik_tolerance = 0.01;    // metres: an end effector further from its target fails the motion
  double via_tolerance = 0.04;   // ... the moving one between its contacts (its path there is a guide)
  double sole_clearance = 0.002;
  /// Metres: an end effector this close to one of its contacts (its frame at q0 or q1) may touch the world
  /// (rigid hands with closed fingers overlap a rung before the grasp; the validator's contact_radius).
  double grasp_radius = 0.10;
  /// Whether the motion ends at q1 itself: after the last sample, a joint interpolation to q1, which the
  /// limbs in contact must be within snap_joint radians of (the base within snap_base metres); free limbs
  /// and the joints of no limb go any distance. false: it ends at its last sample (q1's contacts and base,
  /// its own IK branch), from which the next motion starts.
  bool snap = true;
  double snap_joint = 0.15;
  double snap_base = 0.03;
  robot::IkOptions ik;
  /// The IK of the arms that hold their contacts (not the moving one), when given (else `ik`): e.g. position
  /// only (orientation_weight 0: the grasp turns about the bar it holds), as the ladder lifts place hands
  /// (ladder::default_ladder_arm_ik()).
  std::optional<robot::IkOptions> arm_ik;
  bool arm_ik_moving = false;  // arm_ik for the moving arm too
  /// Per limb (robot::Limb order): its contact point when not its end effector (a knee), else nullopt.
  std::array<std::optional<ContactPoint>, robot::kLimbCount> contact_points{};
  /// The IK of those points: all of them at once (the held ones at weight 1, the moving one at
  /// moving_point_weight), over their joints and, with point_ik.base_height / base_tilt, the base's height and
  /// tilt (a knee is a point of the thigh, at a fixed distance from the hip: the base must follow it).
  robot::PointIkOptions point_ik;
  double moving_point_weight = 0.3;
};

struct ContactMotion {
  bool ok = false;
  std::string message;            // why not (the sample, the limb, what failed)
  FullBodyTrajectory trajectory;  // q0 excluded; times from 0 (the caller offsets them)
  std::size_t samples = 0;        // configurations checked
};

/// See the header comment. `world`: the scene's collision world (ctx's world is not used). Throws
/// std::invalid_argument for a robot without an end effector on a moved limb, or invalid options.
[[nodiscard]] ContactMotion contact_motion(const robot::Robot& robot, const world::CollisionWorld& world,
                                           const robot::Configuration& q0, const robot::Configuration& q1,
                                           const std::vector<LimbMove>& moves, robot::RobotContext& ctx,
                                           const ContactMotionOptions& options = {});

}  // namespace mrmha::fullbody
