#pragma once
// The multi-representation planner of `mrmha plan` and bench_industrial, with its route fields (a whole-scene
// walk field to every ladder and passage portal, the ladders' free-space fields and the passages' crawl fields:
// on a large scene this took minutes) built within a time limit, their progress on standard error.

#include <string>

#include "mrmha/cli/humanoid.h"
#include "mrmha/multirep/planner.h"

namespace mrmha::cli {

/// The planner of `in` (its graph, portals and route fields), the route fields built within `time_limit`
/// seconds (+infinity: no limit; a build over heuristics::kFieldProgressSeconds reports its progress).
/// Past the limit: TimeLimitError (exit status 3) "FILE: the route fields (...): FIELD: not built within the
/// time limit (OPTION TIME_LIMIT s)", OPTION naming the option that set the limit. Throws what
/// multirep::MultiPlanner throws. `params`: the graph's parameters (bench_industrial's --footstep-checks).
[[nodiscard]] multirep::MultiPlanner make_multi_planner(const HumanoidInputs& in, double time_limit,
                                                        const std::string& option,
                                                        const multirep::MultiGraphParams& params = {});

}  // namespace mrmha::cli
