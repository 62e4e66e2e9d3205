#pragma once
// The ladder controller's dismount (docs/fullbody.md, "Ladder segments"): from the last ladder state of a plan
// (hands on the top rungs, feet some rungs below) to the first configuration of the chain after it (double
// support on the top stance, hands free). The planner's DismountLadder is one edge; the controller executes it
// in contact changes, as a climber steps off a ladder whose rails run on past its top:
//  1. the hands go from the rungs to the rails, above the top rung (a hand on a rung's height at the rail would
//     meet the rung's end);
//  2. the feet climb, the lower one first, one or two rungs at a time, until both stand on the top rung; before
//     a foot moves, the hands slide up the rails to `hand_above` metres above the highest foot (at most
//     `rail_top_margin` below the rails' top, at least `rung_margin` above the top rung);
//  3. the feet step onto the top stance, then the hands let go: one contact_motion to the configuration after.
// Every key of 1-2 is a ladder lift (ladder::lift_ladder_state: IK, exact collisions, stability) of the contacts
// it holds; between keys, fullbody::contact_motion moves one limb (exact checks at every sample). The keys are
// returned so that the validator (fullbody::validate_contact_trajectory) knows the contacts.
// Threads: a pure function of its arguments and the caller's context.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/fullbody/contact_motion.h"
#include "mrmha/ladder/ladder_space.h"
#include "mrmha/ladder/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"

namespace mrmha::adaptive {

struct DismountOptions {
  double hand_above = 0.9;        // metres from the highest foot contact up to the hands on the rails
  double rung_margin = 0.15;      // the hands at least this far above the top rung's axis
  double rail_top_margin = 0.07;  // ... and this far below the rails' top
  double rail_retract = 0.14;     // metres a hand moving up a rail leaves it sideways
  /// Metres past the top rung's line where the feet step onto the top first (tried in order).
  std::vector<double> edge_distances = {0.30, 0.35, 0.25, 0.40};
  /// The key with the left foot on the edge: its base this fraction of the way from the one on the top rung
  /// to the edge stance's, tried in order until one holds its contacts and is reached.
  std::vector<double> step_blends = {0.5, 0.4, 0.6, 0.3, 0.7};
  /// The same for the key with both feet on the edge.
  std::vector<double> second_blends = {1.0, 0.8, 0.6, 0.4};
  /// Where the hands go when they let go of the rails: where they hang (relative to the base, as at the top
  /// stance) moved ahead, up and in (towards the body's middle), metres; tried in order.
  struct Release {
    double ahead = 0.0;
    double up = 0.0;
    double inward = 0.0;
  };
  std::vector<Release> release = {
      {0.25, 0.25, 0.08}, {0.2, 0.15, 0.05}, {0.3, 0.35, 0.1}, {0.05, 0.0, 0.1}, {0.15, 0.3, 0.15}};
  /// The walk from the edge to the top stance: contact_motion's base_share, tried in order (the feet step one
  /// after the other, then the free hands settle).
  std::vector<double> walk_base_shares = {0.5, 0.75, 1.0, 0.35, 0.6};
};

struct DismountMotion {
  bool ok = false;
  std::string message;                       // which key or move failed, and why
  std::vector<robot::Configuration> keys;    // the lifted intermediate keys, in order (not `from`, not `after`)
  fullbody::FullBodyTrajectory trajectory;   // from `from` (excluded) to `after` (included); times from 0
  std::vector<std::size_t> key_of_waypoint;  // per waypoint: the key its motion goes to (keys.size(): `after`)
  std::size_t samples = 0;
};

/// See the header comment. `last`: the plan's last ladder state on `space`'s ladder; `from`: the configuration
/// the robot is in there (the climb's last waypoint); `after`: the top stance's configuration; `away`: the
/// horizontal direction away from the rungs. Fails (ok false, the reason) on a ladder without rails.
[[nodiscard]] DismountMotion ladder_dismount(const robot::Robot& robot, const ladder::LadderSpace& space,
                                             const ladder::LadderState& last, const robot::Configuration& from,
                                             const robot::Configuration& after, const Eigen::Vector3d& away,
                                             robot::RobotContext& ctx, const DismountOptions& options = {});

}  // namespace mrmha::adaptive
