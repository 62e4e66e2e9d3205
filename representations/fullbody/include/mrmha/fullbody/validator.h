#pragma once
// An independent check of full-body trajectories (trajectory.h) against the
// tunnel they track (tunnel.h). It shares no code with FullBodyGraph or the
// tracker: the rules below are re-derived from the definitions, using only
// the robot layer (kinematics, COM, support polygon, exact collision), the
// world's support surfaces and the tunnel's and trajectory's data types (the
// interpolation rule of trajectory.h is re-implemented here). Checks, in
// this order (each violation names its waypoint, what broke and its numbers):
//  1 structure: waypoints, times from 0 strictly increasing, dof, finite base
//    and joints, a rotation for the base; a malformed waypoint is left out of
//    every check of its configuration;
//  2 joint limits at every waypoint (continuous joints exempt);
//  3 contacts follow the tunnel: the stance in range, the foot that does not
//    move always in contact, double support at stance 0 first and at the last
//    stance last, one contact event at a time in the tunnel's order (break
//    the contact of moving[i] at stance i, make it at stance i + 1);
//  4 every contact foot's sole frame within slide_tolerance (3-D) and
//    slide_angle of its foothold, at waypoints and interpolated configurations
//    (a foot in contact at both ends of a motion on the same foothold);
//  5 every foothold a contact uses stands on a support surface of the world
//    within surface_tolerance of its height, the one the tunnel names
//    (checked at the first waypoint standing on it);
//  6 the COM (x-y) over the support polygon of the contact feet by
//    stability_margin (the contacts of an interpolated configuration: those
//    in contact at both ends);
//  7 exact collision, self and world, at waypoints and (check_interpolated)
//    at the interpolated configurations: contact feet exempt from the world
//    but checked alone against it raised by sole_clearance (footstep/lift.h's
//    rule); a swinging foot whose sole frame is at most near_foothold_height
//    above its old or new foothold (no lower bound) with its x-y inside that
//    foothold's sole polygon (leaving or reaching it) is checked like a
//    contact foot, else with the rest of the body;
//  8 the projection inside the tunnel (TunnelParams, tunnel.h), at waypoints:
//    the swinging foot (radius, heading, swing_height) and the base
//    (base_radius, heading, base_tilt, base_height_min..max).
// Interpolated configurations: the interior sub-steps j / N, j = 1..N-1, of
// trajectory.interpolation's rule between consecutive well-formed waypoints
// whose contacts change legally; in each such motion only the first failing
// sub-step of each check is reported. Every bound has `tolerance` of slack.
// Errors: std::invalid_argument for bad options, a tunnel without steps (or
// with moving.size() != stances.size() - 1, non-finite params or footholds)
// or a robot without two feet with sole polygons.
// Threads: a pure function; it makes its own robot context.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "mrmha/footstep/planner.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/world.h"

namespace mrmha::fullbody {

struct TrajectoryValidatorOptions {
  /// Metres: the COM (x-y) inside the contacts' support polygon by this (passes at stability_margin - tolerance).
  double stability_margin = 0.02;
  double slide_tolerance = 0.003;  // metres: a contact foot's sole frame from its foothold (3-D)
  double slide_angle = 0.02;       // radians: ... and the angle between their orientations
  double sole_clearance = 0.002;   // metres: contact feet are checked against the world raised by this
  /// Metres: a swinging foot this close above its old or new foothold is checked like a contact foot.
  double near_foothold_height = 0.12;
  /// Metres: a foothold stands on a support surface whose height is within this of its z.
  double surface_tolerance = footstep::kGoalHeightTolerance;
  /// Check the interpolated configurations (rules 4, 6, 7) too.
  bool check_interpolated = true;
  /// A motion needing more sub-steps is reported, its interpolated configurations not checked.
  std::size_t max_substeps = 10000;
  /// Seconds: the first waypoint's time may be this far from 0.
  double time_epsilon = 1e-9;
  /// Slack on every other bound (joint limits, margins, distances, angles), metres or radians.
  double tolerance = 1e-9;
  /// Throws std::invalid_argument naming the first bad field (finite, >= 0; max_substeps >= 1).
  void validate() const;
};

struct TrajectoryViolation {
  std::size_t waypoint = 0;  // the waypoint; for an interpolated configuration, the motion's first waypoint
  std::size_t substep = 0;   // 0: the waypoint itself; j: sub-step j of the motion to waypoint + 1
  std::string message;       // "waypoint 12: joint 'l_leg_kny' = 2.4100 rad is outside its limits [0.0000, 2.3500]"
};

struct TrajectoryReport {
  std::vector<TrajectoryViolation> violations;  // sorted by (waypoint, substep), in the rules' order within
  std::size_t configurations_checked = 0;       // well-formed waypoints + interpolated configurations checked
  std::size_t interpolated_checked = 0;         // ... of which interpolated
  /// The smallest stability margin (metres, signed) over the configurations checked; +inf when none.
  double min_stability_margin = std::numeric_limits<double>::infinity();

  [[nodiscard]] bool ok() const noexcept { return violations.empty(); }
  /// Every violation, one per line ("" when ok).
  [[nodiscard]] std::string summary() const;
  /// The first violation's message ("" when ok).
  [[nodiscard]] std::string first_message() const;
  /// Whether some violation's message contains `text`.
  [[nodiscard]] bool has(const std::string& text) const;
};

/// Rules 1-8 of the header comment for `trajectory` tracking `tunnel` in `world`.
[[nodiscard]] TrajectoryReport validate_trajectory(const world::World& world, const robot::Robot& robot,
                                                   const Tunnel& tunnel, const FullBodyTrajectory& trajectory,
                                                   const TrajectoryValidatorOptions& options = {});

/// The independent check of a contact-change motion (contact_motion.h: ladder segments and their
/// transitions), written apart from its generator. `keys` are the configurations the motion is made to pass
/// through (its start, the lifted states, its end). Per waypoint, exact mode:
///  C1 joints within their limits (+ tolerance);
///  C2 no self-collision, and no link but the end effectors' and the resting contacts' touching the world;
///  C3 an end-effector link touches the world only where its end-effector frame is within `contact_radius`
///     of its pose in some key configuration (a contact of the motion), feet raised by sole_clearance; the
///     links of a resting contact (options.resting: a crawling robot's knees, which are no end effectors) the
///     same, their point standing for the frame, raised by sole_clearance;
///  C4 continuity: no joint moves more than `max_joint_jump` and the base no more than `max_base_jump`
///     between consecutive waypoints, the first waypoint being compared with keys.front();
///  C5 the last waypoint is keys.back() (exactly; unless end_at_last_key is false) and times increase.
/// Stability is not checked (the climbing and mounting controllers keep it; the lifted states are stable).
/// A contact the robot makes with links that carry no end effector (a crawling robot's knee: docs/crawl.md).
struct RestingContact {
  std::string name;                      // for the messages ("left_knee")
  std::vector<std::size_t> links;        // the links that rest on the world there
  std::size_t link = 0;                  // the link carrying its reference point
  Eigen::Vector3d point{0.0, 0.0, 0.0};  // that point, in the link's frame
};

struct ContactTrajectoryOptions {
  /// Metres. The robot's hands are rigid meshes with closed fingers, which overlap a rung well before the
  /// grasp frame reaches it (a real hand opens its fingers): within this of a contact is its grasp.
  double contact_radius = 0.10;
  double sole_clearance = 0.002;
  double max_joint_jump = 0.2;
  double max_base_jump = 0.06;
  bool end_at_last_key = true;  // C5's first half (false: a motion that ends where it ends, e.g. on a ladder)
  double tolerance = 1e-9;
  std::vector<RestingContact> resting;  // C3: contacts by links that are no end effectors (none by default)
};
[[nodiscard]] TrajectoryReport validate_contact_trajectory(const world::World& world, const robot::Robot& robot,
                                                           const std::vector<robot::Configuration>& keys,
                                                           const FullBodyTrajectory& trajectory,
                                                           const ContactTrajectoryOptions& options = {});

}  // namespace mrmha::fullbody
