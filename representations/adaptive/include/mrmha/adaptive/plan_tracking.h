#pragma once
// track_multiplan(): the tracking phase of one multi-representation plan (docs/plan.md, "The tracking
// phase"). The plan's bipedal segments, in maximal chains of consecutive ones, go to fullbody::track_plan
// (the controller model for executable segments, a tracking search in the tunnel for the others, joined by
// checked transfers); every segment's motion is then checked by the independent validator
// (fullbody::validate_trajectory, exact mode). With the plan's graph, ladder segments get the ladder
// controller's model (LadderTracking, validated by fullbody::validate_contact_trajectory), and crawl segments the
// crawl controller's (CrawlTracking: the gait of src/crawl_motion.h, validated by the same validator with the knees
// as resting contacts). A failed chain ends the phase.
// Threads: one call per caller thread; inside, up to `concurrency` segments at once (track_plan).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/fullbody/contact_motion.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/multirep/planner.h"

namespace mrmha::adaptive {

/// One chain of consecutive bipedal segments of a plan, tracked as one.
struct ChainTracking {
  std::vector<std::size_t> segments;  // indices into the plan's segments
  std::vector<fullbody::Tunnel> tunnels;
  fullbody::PlanTrackResult result;
  std::vector<std::optional<fullbody::TrajectoryReport>> reports;  // per segment: the validator's (tracked only)
};

/// A ladder segment in full body (the ladder controller's model, fullbody::contact_motion): the mount from
/// the chain before's last configuration, one contact change per plan edge between the lifted ladder states,
/// the dismount to the chain after's first configuration (the controller's sequence: src/ladder_dismount.h,
/// docs/fullbody.md "The dismount"); checked by fullbody::validate_contact_trajectory. A dismount the model
/// cannot execute leaves the segment partial: the motion ends at the last ladder state, the reason said.
struct LadderTracking {
  std::size_t segment = 0;                  // the plan's segment
  bool tracked = false;                     // the mount and the climb have a validated motion
  bool dismount = false;                    // ... and the dismount too (else the motion ends on the ladder)
  std::string message;                      // why not tracked
  std::string dismount_message;             // why no dismount
  fullbody::FullBodyTrajectory trajectory;  // the chain before's last configuration excluded, the next's included
  std::vector<robot::Configuration> keys;   // before, the lifted ladder states, the dismount's keys, after
  std::optional<fullbody::TrajectoryReport> report;
  std::size_t samples = 0;  // configurations the model checked
  double seconds = 0.0;
  double cost = 0.0;  // the end effectors' and the base's path length (metres), the motion's full-body cost
};

/// A crawl segment in full body (the crawl controller's model, src/crawl_motion.h): every crawl state lifted, the
/// quasi-static gait between consecutive ones (one limb at a time, the others holding their contacts by IK, exact
/// checks at every sample); checked by fullbody::validate_contact_trajectory (the knees as resting contacts). Its
/// transitions (KneelDown from the chain before, StandUp to the chain after) are reported apart: `transitions`.
struct CrawlTracking {
  std::size_t segment = 0;
  bool tracked = false;                           // the crawl between its states has a validated motion
  bool transitions = false;                       // ... and its KneelDown and StandUp too
  std::string message;                            // why not tracked
  std::string transition_message;                 // why the transitions have no motion
  fullbody::FullBodyTrajectory trajectory;        // the first crawl state's lift, then the gait; times from 0
  std::vector<robot::Configuration> keys;         // the lifted crawl states
  std::vector<fullbody::RestingContact> resting;  // the knees, for the validator
  std::optional<fullbody::TrajectoryReport> report;
  std::size_t samples = 0;  // configurations the model checked
  double seconds = 0.0;
  double cost = 0.0;  // the moving limbs' and the base's path length (metres)
};

struct PlanTracking {
  /// tracked: every segment has a validated motion; partial: every bipedal segment has one, but a ladder or
  /// crawl segment's model failed, a ladder's dismount or a crawl's transitions have none, or (without the plan's
  /// graph) the ladder and crawl models were not run; not_tracked: a bipedal segment has no motion or two do not
  /// join; invalid: the validator found a violation.
  std::string status = "not_tracked";
  std::string message;
  std::vector<ChainTracking> chains;
  std::vector<LadderTracking> ladders;  // ladder segments, in plan order (with a graph: track_multiplan)
  std::vector<CrawlTracking> crawls;    // crawl segments, in plan order (with a graph)
  std::vector<std::size_t> not_built;   // ladder and crawl segments without a graph
  double seconds = 0.0;
  std::uint64_t expansions = 0;
  [[nodiscard]] bool ok() const { return status == "tracked" || status == "partial"; }
  /// The full-body cost of every tracked chain (its trajectory's edges).
  [[nodiscard]] double fullbody_cost() const;
};

/// Ladder segment k of `plan` in full body (LadderTracking): `before` the configuration the robot stands in
/// before the mount (the chain before's last), `after` the one after the dismount (the next chain's first).
[[nodiscard]] LadderTracking track_ladder_segment(const multirep::MultiGraph& graph,
                                                  const multirep::MultiPlanReport& plan, std::size_t k,
                                                  const robot::Configuration& before,
                                                  const robot::Configuration& after);

/// Crawl segment k of `plan` in full body (CrawlTracking).
[[nodiscard]] CrawlTracking track_crawl_segment(const multirep::MultiGraph& graph,
                                                const multirep::MultiPlanReport& plan, std::size_t k);

/// The tunnel of bipedal segment k of `plan` (fullbody::make_bipedal_tunnel over its states).
[[nodiscard]] fullbody::Tunnel segment_tunnel(const world::World& world, const multirep::MultiPlanReport& plan,
                                              std::size_t k);

/// The tracking phase of the solved plan `plan` (see above); `request` per segment, `concurrency` segments at
/// once. A plan the phase cannot take (a malformed segment: std::invalid_argument from the tunnel or the
/// tracker) is `not_tracked` with the reason.
[[nodiscard]] PlanTracking track_multiplan(const world::World& world, const robot::Robot& robot,
                                           const multirep::MultiPlanReport& plan, const fullbody::TrackRequest& request,
                                           unsigned concurrency);
/// The same with the plan's graph: its ladder and crawl segments get their full-body motion too (LadderTracking,
/// CrawlTracking).
[[nodiscard]] PlanTracking track_multiplan(const multirep::MultiGraph& graph, const multirep::MultiPlanReport& plan,
                                           const fullbody::TrackRequest& request, unsigned concurrency);

/// Where the tracking phase stopped (X_end of Fig. 2.2): the plan states of the step it could not track.
struct TrackingFailure {
  std::size_t segment = 0;  // the plan's segment
  std::size_t from = 0;     // index into the plan's states of X_end
  std::size_t to = 0;       // ... and of the state after it (from + 1; from when the segment's start failed)
  std::string message;
};
/// The failure of a phase that is not ok() (nullopt when it is, or when no segment names one): the first
/// segment not tracked (and not cancelled by another's failure) at its X_end, or the segment whose join failed
/// (fullbody::PlanTrackResult::failed_join) at its stance 0.
[[nodiscard]] std::optional<TrackingFailure> tracking_failure(const PlanTracking& t);

}  // namespace mrmha::adaptive
