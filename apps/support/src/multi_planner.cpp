#include "mrmha/cli/multi_planner.h"

#include <array>
#include <cstdio>

#include "mrmha/cli/args.h"
#include "mrmha/cli/starts.h"
#include "mrmha/engine/termination.h"
#include "mrmha/heuristics/distance_field.h"

namespace mrmha::cli {

multirep::MultiPlanner make_multi_planner(const HumanoidInputs& in, double time_limit, const std::string& option,
                                          const multirep::MultiGraphParams& params) {
  multirep::RouteFieldLimits limits;
  Termination t;
  t.with_time_limit(time_limit);
  if (t.has_deadline()) limits.deadline = t.deadline();
  limits.progress = field_progress_printer("route fields", time_limit);
  try {
    return multirep::MultiPlanner(in.scene, in.robot, in.steps, params, limits);
  } catch (const heuristics::FieldTimeout& e) {
    std::array<char, 32> limit{};
    std::snprintf(limit.data(), limit.size(), "%g", time_limit);  // as the goal fields' timeout says it
    throw TimeLimitError(in.scene.file + ": the route fields (one walk field to every ladder and passage portal): " +
                         e.what() + " (" + option + " " + limit.data() + " s)");
  }
}

}  // namespace mrmha::cli
