#pragma once
// The tracking phase of `mrmha plan` (docs/plan.md, "The tracking phase"): every solved plan of the default
// mode (--representations all) gets a full-body motion unless --no-track. The plan's bipedal segments, in
// maximal chains of consecutive ones, go to fullbody::track_plan (the controller model for executable
// segments, a tracking search in the tunnel for the others, joined by checked transfers); every segment's
// motion is then checked by the independent validator (fullbody::validate_trajectory, exact mode). Ladder and
// crawl segments get no full-body motion: their controllers' full-body models are not built (said in the
// output and the JSON, status `partial`).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/cli/json_writer.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/svg.h"

#include "plan.h"

namespace mrmha::cli {

/// One chain of consecutive bipedal segments of a plan, tracked as one.
struct ChainTracking {
  std::vector<std::size_t> segments;  // indices into the plan's segments
  std::vector<fullbody::Tunnel> tunnels;
  fullbody::PlanTrackResult result;
  std::vector<std::optional<fullbody::TrajectoryReport>> reports;  // per segment: the validator's (tracked only)
};

struct RunTracking {
  /// tracked: every segment has a validated motion; partial: every bipedal segment has one, ladder or crawl
  /// segments have none (not built); not_tracked: a segment has no motion or two do not join; invalid: the
  /// validator found a violation.
  std::string status = "not_tracked";
  std::string message;
  std::vector<ChainTracking> chains;
  std::vector<std::size_t> not_built;  // ladder and crawl segments
  double seconds = 0.0;
  std::uint64_t expansions = 0;
  [[nodiscard]] bool ok() const { return status == "tracked" || status == "partial"; }
};

/// The tracking phase of the solved plan `r` (setup: threads, track budget).
[[nodiscard]] RunTracking track_run(const world::World& world, const robot::Robot& robot,
                                    const multirep::MultiPlanReport& r, const PlanSetup& setup);
/// "tracking" lines: the outcome, one line per segment (controller or tracked, time, expansions, validator).
void print_tracking(const RunTracking& t, const multirep::MultiPlanReport& r);
/// The "tracking" object of a run's JSON (null: not run).
void write_tracking(JsonWriter& w, const std::optional<RunTracking>& t, const multirep::MultiPlanReport& r,
                    const std::vector<std::string>& joint_names);
/// The tracked motions over the scene (robots at a few waypoints per segment, the soles' and COM's paths).
void draw_tracking(world::SvgOverlay& overlay, const robot::Robot& robot, const RunTracking& t);

}  // namespace mrmha::cli
