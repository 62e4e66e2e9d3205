#pragma once
// The humanoid inputs of `mrmha plan`, bench_footsteps and bench_industrial,
// loaded from the options --scene, --robot and --footsteps (data_files.h finds
// the defaults), with the scene file's digest (digest.h). Throws the loaders'
// errors (file and line).

#include <string>

#include "mrmha/cli/args.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

namespace mrmha::cli {

struct HumanoidInputs {
  world::Scene scene;
  std::string scene_digest;  // of the scene file's bytes (digest.h): written by `mrmha plan --json`, checked by track
  std::string robot_file;    // as given, or the default found
  robot::Robot robot;
  footstep::FootstepSet steps;  // --footsteps, or derived from the robot's legs

  /// "NAME (FILE, N primitives)", "(unnamed)" and "derived from the robot" where they are missing.
  [[nodiscard]] std::string steps_text() const;
};

/// Checks the command's output options first (check_outputs(), outputs.h: before any input is loaded
/// and any work starts), then loads the scene, the robot and the footstep set.
[[nodiscard]] HumanoidInputs load_humanoid(const Args& args);

}  // namespace mrmha::cli
