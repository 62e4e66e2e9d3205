#pragma once
// The crawling posture of the robot (thesis section 2.5.3, crawl
// representation): one full-body configuration on hands and knees with the
// body low, stored in its COM frame (types.h), which the crawl graph
// (crawl_graph.h) moves as a rigid whole over the support surfaces and the
// lift (lift.h) places at a state's pose. Its contacts are the lowest vertices
// of the hands' and knees' links (on the ground to 1e-5 m), its body box the
// box around the fast collision model that the graph checks against the world.
// make_crawl_posture() tries the candidates of CrawlPostureOptions in order and
// returns the first that passes the exact-mode checks on flat ground; the
// shape, the construction and the body box in full: docs/crawl.md, "The
// crawling posture".
// Errors: std::runtime_error when no candidate passes (counting the failures
// by kind, quoting the first of each); std::invalid_argument for a joint or
// link name the robot lacks, or an arm without a hand end effector.
// Threads: a CrawlPosture is a value; make_crawl_posture is a pure function of
// its arguments (it makes its own robot context).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"

namespace mrmha::crawl {

/// The arm IK options of the posture: tolerances tight enough to put a hand
/// vertex on the ground to 1e-5 m; seeded (deterministic).
[[nodiscard]] inline robot::IkOptions default_posture_ik() {
  robot::IkOptions o;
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
  robot::IkOptions ik = default_posture_ik();
};

/// One ground contact of the posture.
struct CrawlContact {
  std::string name;                      // "left_hand", "right_hand", "left_knee", "right_knee"
  std::vector<std::size_t> links;        // links that rest on the ground there (exempt from the world, checked raised)
  Eigen::Vector3d point{0.0, 0.0, 0.0};  // the lowest vertex of those links, COM frame (z = 0 up to 1e-5 m)
};

struct CrawlPosture {
  /// The full-body configuration in the COM frame (COM projection at the origin, ground z = 0, heading +x).
  robot::Configuration q;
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
  [[nodiscard]] robot::Configuration placed(const CrawlPose& pose) const;
  /// A contact point at `pose`, in the world.
  [[nodiscard]] Eigen::Vector3d contact_at(std::size_t contact, const CrawlPose& pose) const;
};

/// Finds the crawling posture (see the header comment). Throws
/// std::invalid_argument for unknown names and std::runtime_error when no
/// candidate passes.
[[nodiscard]] CrawlPosture make_crawl_posture(const robot::Robot& robot, const CrawlPostureOptions& options = {});

}  // namespace mrmha::crawl
