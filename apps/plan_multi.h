#pragma once
// `mrmha plan --representations all` (the default): MR-MHA* or weighted A*
// over the bipedal, ladder and crawl representations with transitions
// (multirep::MultiPlanner, docs/multirep.md).
#include <cstdint>
#include <optional>
#include <string>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/scene.h"

#include "cli_args.h"
#include "plan_common.h"

namespace mrmha::cli {

/// What plan_command parsed and loaded.
struct MultiInputs {
  const Args& args;
  const footstep::PlanRequest& request;  // goal, planner, weights, sharing, scheduler, threads, budgets
  const world::Scene& scene;
  const humanoid::Robot& robot;
  const std::string& steps_name;
  const std::optional<Start>& given;
  std::uint64_t random_starts = 0;
  std::uint64_t seed = 1;
  double ppm = 50.0;
  bool quiet = false;
};

/// Plans, prints, writes --json and --svg; returns the exit code (0 all solved, 3 some not).
int plan_multi(const MultiInputs& in, footstep::FootstepSet steps);

}  // namespace mrmha::cli
