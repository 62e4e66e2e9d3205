#include "mrmha/cli/humanoid.h"

#include "mrmha/cli/data_files.h"
#include "mrmha/cli/digest.h"
#include "mrmha/cli/outputs.h"

namespace mrmha::cli {

std::string HumanoidInputs::steps_text() const {
  return (steps.name.empty() ? std::string("(unnamed)") : steps.name) + " (" +
         (steps.file.empty() ? std::string("derived from the robot") : steps.file) + ", " +
         std::to_string(steps.steps.size()) + " primitives)";
}

HumanoidInputs load_humanoid(const Args& args) {
  check_outputs(args);  // before the work starts (outputs.h)
  const std::string scene_file = data_option(args, "scene");
  world::Scene scene = world::load_scene(scene_file);
  std::string digest = file_digest(scene_file);
  std::string robot_file = data_option(args, "robot");
  robot::Robot robot = robot::load_robot(robot_file);
  footstep::FootstepSet steps = args.has("footsteps") ? footstep::load_footstep_set(args.str("footsteps"))
                                                      : footstep::default_footstep_set(robot);
  return HumanoidInputs{std::move(scene), std::move(digest), std::move(robot_file), std::move(robot), std::move(steps)};
}

}  // namespace mrmha::cli
