#pragma once
// The crawling posture of the robot (thesis section 2.5.3, crawl
// representation): one full-body configuration on hands and knees with the
// body low, which the crawl graph (crawl_graph.h) moves as a rigid whole over
// the support surfaces and the lift (lift.h) places at a state's pose.
//
// Shape (robots/atlas_v3.yaml; every joint name below is a default of
// CrawlPostureOptions): the pelvis pitched forward by about 90 degrees (the
// torso horizontal, chest down, backpack up), the thighs sloping back from the
// hips (hip pitch -0.6 rad), the knees bent 2.0 rad so the shins and feet
// point up and back, the knees on the ground; the hands flat (their length
// tilted down 0.25 rad, so the heels of the hands and the forearms clear the
// ground) a little ahead of the shoulders and as far apart as the shoulders.
//
// Contacts. The description has end effectors at the hands and feet only.
// Atlas's feet cannot reach the ground with the torso horizontal below 0.75 m
// (a foot flat on the ground needs the thigh forward of the hip beyond the hip
// pitch limit of 1.72 rad, or the shin tilted beyond the ankle's 1.0 rad), so
// the posture rests on the hands and the KNEES: each contact is the lowest
// vertex of its links' collision geometry (a hand: the hand link; a knee: the
// two links of the knee joint, thigh and shank), and the posture is built so
// that these four points are on the ground (z = 0) to within 1e-5 m. Because
// the knees are not end effectors, humanoid::static_stability (which takes end
// effectors) cannot be used: stability is computed here with the same
// functions (humanoid::convex_hull, humanoid::signed_distance_to_polygon) over
// the four contact points: the COM's projection at least
// `stability_margin` inside their convex hull.
//
// Construction (make_crawl_posture, deterministic):
//  for each candidate, in the order of the options (base pitch outermost, then
//  leg angles, hand offsets, hand tilts):
//   1. the nominal configuration with the base pitched forward, the seed
//      joints (CrawlPostureOptions::joints) and the candidate's hip pitch and
//      knee angles set (the same for both legs);
//   2. the whole body lowered until the lower knee touches the ground; the
//      other knee (the thigh meshes of the two sides differ by a few mm) is
//      brought down by its hip pitch (secant iterations) to within 1e-5 m;
//   3. each hand solved with humanoid::solve_limb_ik (seeded, deterministic)
//      to a frame above the ground point `hand_forward` ahead of its shoulder
//      link's origin: its finger axis (the direction from the hand link's
//      origin to its end-effector frame) forward and tilted down by the tilt,
//      its palm normal down; the target is then lowered or raised by the
//      lowest hand vertex's height and solved again until that vertex is on
//      the ground (1e-5 m);
//   4. checked in EXACT mode on a flat ground (check_crawl_configuration in
//      lift.h): no self-collision, no link but the contact links touches the
//      ground, the contact links clear it when raised by 2 mm, every other
//      link's geometry at least link_clearance above the ground, the COM
//      inside the contacts' polygon by the margin, the highest capsule point
//      at most max_height above the ground and the capsules at most max_width
//      across;
//  the first candidate that passes is returned, expressed in its COM frame
//  (types.h: the COM's projection at the origin, the ground at z = 0, the
//  crawling direction +x). When none passes, std::runtime_error says how many
//  were tried and why each kind of failure happened, quoting the first of
//  each kind ("crawl posture: none of the 8 candidates fits robot 'atlas_v3':
//  8 too high (highest capsule point 0.730 m > max_height 0.500)"; the kinds:
//  IK, knees not level, hand not on the ground, too high, too wide, a link
//  too low, collision, unstable).
//  Missing names (a joint or link of the options, a hand end effector) throw
//  std::invalid_argument naming them.
//
// The body box: the axis-aligned box, in the COM frame, around every capsule
// of the fast collision model (capsules contain the meshes), grown by
// box_margin on every side, and cut at box_floor above the ground (below it
// only the contacts' links reach the ground, and the capsules of a hand or
// knee reach below the ground around the touching mesh). Everything below
// box_floor between the contacts is the lift's business (exact meshes).
//
// Thread safety: a CrawlPosture is a value; make_crawl_posture is a pure
// function of its arguments (it makes its own robot context).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/types.h"
#include "mrmha/humanoid/configuration.h"
#include "mrmha/humanoid/inverse_kinematics.h"
#include "mrmha/humanoid/robot.h"

namespace mrmha::crawl {

/// The arm IK options of the posture: tolerances tight enough to put a hand
/// vertex on the ground to 1e-5 m; seeded (deterministic).
[[nodiscard]] inline humanoid::IkOptions default_posture_ik() {
  humanoid::IkOptions o;
  o.position_tolerance = 1e-6;
  o.orientation_tolerance = 1e-4;
  o.max_restarts = 30;
  o.seed = 7;
  return o;
}

struct CrawlPostureOptions {
  /// Base (pelvis) pitch forward, radians, tried in this order.
  std::vector<double> base_pitches = {1.5707963267948966, 1.45, 1.70};
  /// Joint values set over the nominal configuration before anything else (by name).
  std::vector<std::pair<std::string, double>> joints = {{"back_bkz", 0.0},   {"back_bky", 0.0},  {"back_bkx", 0.0},
                                                        {"l_leg_hpz", 0.0},  {"r_leg_hpz", 0.0}, {"l_leg_hpx", 0.1},
                                                        {"r_leg_hpx", -0.1}, {"l_leg_aky", 0.3}, {"r_leg_aky", 0.3},
                                                        {"l_leg_akx", 0.0},  {"r_leg_akx", 0.0}};
  /// Hip pitch and knee joints of the left and right leg.
  std::array<std::string, 2> hip_pitch_joints = {"l_leg_hpy", "r_leg_hpy"};
  std::array<std::string, 2> knee_joints = {"l_leg_kny", "r_leg_kny"};
  /// (hip pitch, knee) candidates, radians, in this order.
  std::vector<Eigen::Vector2d> leg_angles = {{-0.6, 2.0}, {-0.45, 2.0}, {-0.6, 1.6}, {-0.3, 2.0}};
  /// The links whose origins the hands are placed under (left, right).
  std::array<std::string, 2> shoulder_links = {"l_uarm", "r_uarm"};
  /// How far ahead of the shoulder the hand's ground point is, metres, in this order.
  std::vector<double> hand_forward = {0.1, 0.2, 0.0, 0.3};
  /// How far the hand's finger axis points down, radians, in this order.
  std::vector<double> hand_tilts = {0.25, 0.5};
  /// Limits of an acceptable posture.
  double max_height = 0.75;          // highest capsule point above the ground, metres
  double max_width = 0.95;           // capsules across (y), metres
  double stability_margin = 0.05;    // COM projection inside the contacts' polygon by this, metres
  double link_clearance = 0.01;      // every link but the contacts' at least this above the ground, metres
  double contact_clearance = 0.002;  // the contact links are checked this far above the ground, metres
  /// The body box: capsules + box_margin on every side, from box_floor above the ground.
  double box_margin = 0.02;
  double box_floor = 0.03;
  humanoid::IkOptions ik = default_posture_ik();
};

/// One ground contact of the posture.
struct CrawlContact {
  std::string name;                      // "left_hand", "right_hand", "left_knee", "right_knee"
  std::vector<std::size_t> links;        // links that rest on the ground there (exempt from the world, checked raised)
  Eigen::Vector3d point{0.0, 0.0, 0.0};  // the lowest vertex of those links, COM frame (z = 0 up to 1e-5 m)
};

struct CrawlPosture {
  /// The full-body configuration in the COM frame (COM projection at the origin, ground z = 0, heading +x).
  humanoid::Configuration q;
  Eigen::Vector3d com{0.0, 0.0, 0.0};  // (0, 0, COM height)
  /// The body box in the COM frame (see the header comment).
  Eigen::Vector3d body_min{0.0, 0.0, 0.0};
  Eigen::Vector3d body_max{0.0, 0.0, 0.0};
  std::vector<CrawlContact> contacts;            // left hand, right hand, left knee, right knee
  std::vector<std::size_t> contact_links;        // every contact's links, ascending, once each
  std::vector<Eigen::Vector2d> support_polygon;  // convex hull of the contact points (x-y, counter-clockwise)
  double height = 0.0;                           // highest capsule point above the ground
  double mesh_height = 0.0;                      // highest point of the exact geometry above the ground
  double width = 0.0;                            // capsules across (y)
  double length = 0.0;                           // capsules along (x)
  double lowest_link = 0.0;                      // lowest point of any link but the contact links, above the ground
  double stability_margin = 0.0;
  /// The candidate chosen.
  double base_pitch = 0.0;
  Eigen::Vector2d leg_angles{0.0, 0.0};
  double hand_forward = 0.0;
  double hand_tilt = 0.0;
  std::size_t candidates_tried = 0;

  /// The configuration with its COM frame at `pose`.
  [[nodiscard]] humanoid::Configuration placed(const CrawlPose& pose) const;
  /// A contact point at `pose`, in the world.
  [[nodiscard]] Eigen::Vector3d contact_at(std::size_t contact, const CrawlPose& pose) const;
};

/// Finds the crawling posture (see the header comment). Throws
/// std::invalid_argument for unknown names and std::runtime_error when no
/// candidate passes.
[[nodiscard]] CrawlPosture make_crawl_posture(const humanoid::Robot& robot, const CrawlPostureOptions& options = {});

}  // namespace mrmha::crawl
