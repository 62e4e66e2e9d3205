#pragma once
// Seeded random starts in a scene's start region, the same draws for
// `mrmha plan --random-starts`, bench_footsteps and bench_industrial: uniform
// in the region (x, y), yaw uniform in [-pi, pi), from a std::mt19937_64 seeded
// with the seed (x, y, yaw per draw); an invalid draw is redrawn up to
// kMaxRedraws times (then kept: it is planned and reported invalid).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/engine/planner_config.h"
#include "mrmha/heuristics/distance_field.h"
#include "mrmha/world/scene.h"

namespace mrmha::cli {

/// The most random starts one command runs (mrmha plan --random-starts, mrmha multi --starts):
/// each is a plan, and their records are held until the summary (10^11 starts ran out of memory).
constexpr std::uint64_t kMaxStarts = 100000;

/// Invalid random starts are redrawn up to this many times each.
constexpr int kMaxRedraws = 100;

struct Start {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  int redrawn = 0;  // invalid draws thrown away before this one
};

/// The starts drawn, with the count of invalid draws.
struct Starts {
  std::vector<Start> starts;
  int redrawn = 0;              // invalid draws thrown away, over all starts
  std::size_t never_valid = 0;  // starts still invalid after kMaxRedraws redraws
};

/// The budgets of one plan.
struct Budget {
  std::uint64_t max_expansions = 0;
  double time_limit = 0.0;  // seconds
};

/// Fields that take long show it: "WHOSE: building the walk field, 4.0 s so far (time limit 60 s)" on standard
/// error, every heuristics::kFieldProgressSeconds (WHOSE: "goal 'G'", the first plan of a goal on a large scene).
[[nodiscard]] heuristics::FieldProgress field_progress_printer(const std::string& whose, double time_limit);

/// The request of a planner façade (footstep::PlanRequest, multirep::MultiPlanRequest) from `start` to `goal`.
template <class Request>
[[nodiscard]] Request make_request(const std::string& goal, const Start& start, const PlannerConfig& search,
                                   const Budget& budget) {
  Request r;
  r.goal = goal;
  r.x = start.x;
  r.y = start.y;
  r.z = start.z;
  r.yaw = start.yaw;
  r.search = search;
  r.max_expansions = budget.max_expansions;
  r.time_limit = budget.time_limit;
  r.field_progress = field_progress_printer("goal '" + goal + "'", budget.time_limit);
  return r;
}

/// Throws std::runtime_error ("FILE: scene 'NAME' has no goal 'G' (goals: ...)") unless the scene has goal `name`.
void require_goal(const world::Scene& scene, const std::string& name);

/// "X,Y,THETA" or "X,Y,THETA,Z" (option --start); z is NaN when not given. Throws UsageError.
[[nodiscard]] Start parse_start(const std::string& text);

/// The one start given (its z defaulting to the start region's, or 0), or n
/// starts drawn from the scene's start region (see the header comment);
/// `valid` says whether a draw is a valid start.
[[nodiscard]] Starts make_starts(const world::Scene& scene, const std::optional<Start>& given, std::uint64_t n,
                                 std::uint64_t seed, const std::function<bool(const Start&)>& valid);

}  // namespace mrmha::cli
