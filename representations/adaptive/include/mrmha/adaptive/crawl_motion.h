#pragma once
// The crawl controller's full-body model (docs/fullbody.md, "Crawl segments"): a crawl segment of a plan is a
// sequence of COM poses of the rigid crawling posture (crawl/posture.h); the controller crawls between them in a
// quasi-static gait, as fullbody::contact_motion models contact changes:
//  - the keys: every crawl state lifted (crawl::lift_crawl_state: the posture placed, exact collisions,
//    stability over the four contacts), and between two states the intermediate poses of the gait cycles,
//    lifted the same way: a plan move is crawled in cycles of at most `max_cycle` of the fastest contact's travel;
//  - per cycle the four limbs one at a time in the order left knee, left hand, right knee, right hand (each
//    side's hind limb, then its fore limb: the lateral-sequence crawl), each lifted `lift` straight up from its
//    contact, carried at that height over its next contact and put down, while the base moves from the cycle's
//    first pose to its last over the four moves and the other three limbs hold their contacts by IK: the knees,
//    which are no end effectors, by position-only IK of their contact point (a point of the thigh) with the hip's
//    joints, solved together with the hands' positions and the base's height and tilt (robot::solve_points_ik:
//    a held knee keeps its hip on a sphere around it), then the hands' orientation (arm IK at 0.05 m/rad); the
//    knee and ankle joints keep the posture's angles; samples at most `max_step` apart; every sample checked in
//    exact mode (no self-collision; no link but the four contacts' links touching the world, those only near
//    their contacts; knees raised 2 mm); each cycle ends at its key itself through a joint interpolation the held
//    limbs must be within 0.15 rad of (contact_motion's snap);
//  - a pose the posture does not lift, or a move that fails, fails the segment with the plan states, the cycle,
//    the limb and why.
// Stability while a limb is in the air is the controller's (the keys are stable; not checked during the motion,
// as for the ladder model). The keys and the knees' contact points are returned for the validator
// (fullbody::validate_contact_trajectory with RestingContacts).
//
// Not built: the transitions (KneelDown: the standing stance at a passage portal to the posture at crawl_in;
// StandUp: back); docs/fullbody.md, "Crawl segments", says why.
// Threads: pure functions of their arguments and the caller's context.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/types.h"
#include "mrmha/fullbody/contact_motion.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/world.h"

namespace mrmha::adaptive {

struct CrawlGaitOptions {
  double lift = 0.04;          // metres a limb rises above its contact while it moves
  double max_step = 0.05;      // metres between samples of the moving limb and of the base
  double ik_tolerance = 0.01;  // metres: a held contact further from its place fails the motion
  /// Metres of the fastest contact's travel per gait cycle: a move longer than this is crawled in several
  /// cycles between intermediate poses (each lifted as a key). A knee holding its contact keeps the hip on a
  /// sphere of 0.36 m around it (Atlas: the contact is a point of the thigh), so the base travels only a few
  /// centimetres per cycle.
  double max_cycle = 0.03;
};

/// The knees of `posture` as contact points of the legs (left, right): the contact's point on its thigh link,
/// placed by the hip's joints.
struct CrawlKnees {
  std::array<fullbody::ContactPoint, 2> points;  // left leg, right leg
  std::array<robot::Limb, 2> legs{robot::Limb::LeftLeg, robot::Limb::RightLeg};
  std::vector<fullbody::RestingContact> resting;  // the same for the validator
};
/// Throws std::invalid_argument when a knee contact of the posture lies on no leg chain of the robot.
[[nodiscard]] CrawlKnees crawl_knees(const robot::Robot& robot, const crawl::CrawlPosture& posture);

struct CrawlMotion {
  bool ok = false;
  std::string message;                      // which state, which limb, why
  std::vector<robot::Configuration> keys;   // the lifted states
  fullbody::FullBodyTrajectory trajectory;  // the first key itself, then the motions; times from 0
  std::size_t samples = 0;                  // configurations checked
  double cost = 0.0;                        // metres: the moving limbs' and the base's paths
};

/// The crawl segment over `poses` (plan states first_state, first_state + 1, ...) in full body (see above).
[[nodiscard]] CrawlMotion crawl_segment_motion(const robot::Robot& robot, const world::World& world,
                                               const crawl::CrawlPosture& posture,
                                               const std::vector<crawl::CrawlPose>& poses, std::size_t first_state,
                                               robot::RobotContext& ctx, const CrawlGaitOptions& options = {});

/// The path length of a motion from `from`: per waypoint the largest end-effector displacement plus the base's
/// (metres).
[[nodiscard]] double motion_length(const robot::Robot& robot, const robot::Configuration& from,
                                   const fullbody::FullBodyTrajectory& t, robot::RobotContext& ctx);

}  // namespace mrmha::adaptive
