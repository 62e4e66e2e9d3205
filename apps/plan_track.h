#pragma once
// The output of the tracking phase of `mrmha plan` (docs/plan.md, "The tracking phase"): every solved plan of
// the default mode (--representations all) gets a full-body motion unless --no-track, by
// adaptive::track_multiplan inside the adaptive-dimensionality loop (adaptive::adaptive_plan).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/adaptive/plan_tracking.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/svg.h"

#include "plan.h"

namespace mrmha::cli {

using ChainTracking = adaptive::ChainTracking;
using RunTracking = adaptive::PlanTracking;

/// The tracking request of `mrmha plan` (setup: threads, track budget).
[[nodiscard]] fullbody::TrackRequest track_request(const PlanSetup& setup);
/// "tracking" lines: the outcome, one line per segment (controller or tracked, time, expansions, validator).
void print_tracking(const RunTracking& t, const multirep::MultiPlanReport& r);
/// The "tracking" object of a run's JSON (null: not run).
void write_tracking(JsonWriter& w, const std::optional<RunTracking>& t, const multirep::MultiPlanReport& r,
                    const std::vector<std::string>& joint_names);
/// The tracked motions over the scene (robots at a few waypoints per segment, the soles' and COM's paths).
void draw_tracking(world::SvgOverlay& overlay, const robot::Robot& robot, const RunTracking& t);

}  // namespace mrmha::cli
