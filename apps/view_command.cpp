// `mrmha view PLAN.json --html FILE`: the 3D page (viewer_html.h, docs/viewer.md) of a saved plan, the JSON of
// `mrmha plan --json`: its scene (the plan's, or --scene; the scene digest must match), robot and run.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrmha/cli/args.h"
#include "mrmha/cli/digest.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "commands.h"
#include "plan_file.h"
#include "viewer_html.h"

namespace mrmha::cli {

int view_command(int argc, char** argv) {
  Args args;
  args.option("plan", "FILE", "the plan: the JSON of `mrmha plan --json` (also the first argument, PLAN.json)");
  args.option("html", "FILE", "write the 3D page to FILE (required)");
  args.option("scene", "FILE", "the scene (default: the plan's \"scene\"; its digest must match the plan's)");
  args.option("robot", "FILE", "robot description (default: the plan's \"robot\")");
  args.option("run", "R", "index of the plan's run (several with --random-starts)", "0");
  args.flag("help", "this help");
  // The plan may come first, without its option: `mrmha view plan.json --html plan.html`.
  std::vector<std::string> words(argv, argv + argc);
  if (words.size() > 2 && !words[2].empty() && words[2][0] != '-') words.insert(words.begin() + 2, "--plan");
  std::vector<char*> ptrs;
  ptrs.reserve(words.size());
  for (std::string& w : words) ptrs.push_back(w.data());
  if (args.parse_help(static_cast<int>(ptrs.size()), ptrs.data(), 2,
                      "usage: mrmha view PLAN.json --html FILE [--scene F] [--robot F] [--run R]"))
    return 0;
  if (!args.has("plan")) throw UsageError("give the plan: mrmha view PLAN.json --html FILE");
  if (!args.has("html")) throw UsageError("option --html is required");
  const std::size_t run = static_cast<std::size_t>(args.integer("run"));
  check_outputs(args);
  const ViewerScripts scripts = load_viewer_scripts();

  const PlanFile plan = read_plan_file(args.str("plan"));  // the checks of `mrmha track` (size, shape)
  if (run >= plan.runs.size())
    throw UsageError("option --run: " + plan.path + " has " + std::to_string(plan.runs.size()) + " run(s)");
  const std::string scene_file = args.has("scene") ? args.str("scene") : plan.scene;
  const std::string robot_file = args.has("robot") ? args.str("robot") : plan.robot;
  for (const auto& [what, input] : {std::pair{"scene", scene_file}, std::pair{"robot", robot_file}})
    if (same_file(input, args.str("html")))
      throw std::runtime_error("option --html: " + args.str("html") + ": is the plan's " + what +
                               "; writing it would destroy the input");
  const std::string digest = file_digest(scene_file);
  if (plan.scene_digest && *plan.scene_digest != digest)
    throw std::runtime_error(plan.path + " was planned on scene '" + plan.scene + "' (digest " + *plan.scene_digest +
                             "), not on " + scene_file + " (digest " + digest + ")");
  const world::Scene scene = world::load_scene(scene_file);
  const robot::Robot robot = robot::load_robot(robot_file);
  std::ifstream in(plan.path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str());

  ViewerInput v;
  v.scene = &scene;
  v.robot = &robot.model();
  v.plan = &doc;
  v.run = run;
  v.plan_name = plan.path;
  const ViewerSummary done = write_viewer_html(args.str("html"), v, scripts);
  std::printf("plan         %s, run %zu: %s\n", plan.path.c_str(), run, plan.runs[run].status.c_str());
  std::printf("html         %s (%s)\n", args.str("html").c_str(), done.text().c_str());
  return 0;
}

}  // namespace mrmha::cli
