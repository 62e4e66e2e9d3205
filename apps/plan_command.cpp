// `mrmha plan`: planning on a humanoid scene (scenes/*.yaml) for a robot
// (robots/*.yaml) with any planner of the engine (make_planner), over all
// low-dimensional representations with transitions (--representations all,
// the default: plan_multi.cpp) or over the bipedal representation alone
// (plan_bipedal.cpp, docs/plan.md): from one start or from seeded random
// starts in the scene's start region, to a named goal; prints the plan (or one
// line per start and a summary), and writes JSON and an SVG of the plan with
// the expanded states (thesis Fig. 2.10). This file: parse, load, dispatch.
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "commands.h"
#include "macro_actions.h"
#include "plan.h"

namespace mrmha::cli {
namespace {

const Kinds kBipedalKinds = {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha,
                             PlannerKind::MrMha};
const Kinds kAllKinds = {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::MrMha};

void declare_plan_options(Args& args) {
  const std::vector<const Preset*> modes = {&preset("plan"), &preset("plan/bipedal")};
  args.option("scene", "FILE", "humanoid scene (scenes/*.yaml, format in docs/scenes.md)", "scenes/industrial.yaml");
  args.option("goal", "NAME", "goal of the scene to plan to (required)");
  args.option("start", "X,Y,THETA",
              "one start: midway between the feet, facing THETA (rad); ',Z' picks the height "
              "(default: the start region's z, or 0)");
  args.option("random-starts", "N",
              "N valid random starts in the scene's start region instead of --start (at most " +
                  std::to_string(kMaxStarts) + ")");
  args.option("seed", "S", "seed of the random starts", "1");
  declare_planner_option(args, "planner",
                         kinds_text(kBipedalKinds) + " (all representations: " + kinds_text(kAllKinds) + ")", modes);
  declare_planner_option(args, "sharing", "always | never | on_demand (mrmha)", modes);
  declare_planner_option(args, "scheduler", "round_robin (rr) | dts (dynamic Thompson sampling) (mrmha)", modes);
  declare_planner_option(args, "threads", "worker threads of the search", modes);
  args.flag("reproducible", kReproducibleHelp);
  args.option("representations", "SET", "all (bipedal, ladder and crawl with transitions) | bipedal (footsteps only)",
              "all");
  declare_planner_option(args, "w", "weight of wastar, its bound", modes);
  declare_planner_option(args, "w1", "heuristic inflation of the MHA* planners", modes);
  declare_planner_option(args, "w2", "anchor factor of the MHA* planners, bound w1*w2", modes);
  args.option("footsteps", "FILE", "footstep set (YAML; default: derived from the robot's legs)");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("max-expansions", "N", "expansion budget of each plan", "200000");
  args.option("time-limit", "SEC", "time limit of each plan (seconds)", "60");
  args.option("json", "FILE", "write every run and the summary as JSON to FILE ('-': standard output)");
  args.option("svg", "FILE", "draw the (first) plan with its expanded states over the scene as SVG");
  args.option("html", "FILE",
              "write the (first) plan as a 3D page: scene, plan, expanded states, full-body motion (docs/viewer.md)");
  args.option("ppm", "N", "SVG scale in pixels per metre", "50");
  args.flag("quiet", "no step table (one start) or no line per start (several)");
  args.flag("no-track",
            "stop after the planning phase (default: every solved plan of --representations all is tracked in full "
            "body)");
  args.option(
      "track-threads", "T",
      "threads of the tracking phase: segments tracked at once and workers of each search (default: --threads)");
  args.option("track-max-expansions", "N", "expansion budget of each segment's tracking search", "200000");
  args.option("track-time-limit", "SEC", "time limit of each segment's tracking search (seconds)", "60");
  args.option("track-window-expansions", "N",
              "expansion budget of one window (one step) of a tracking search: past it the step is not tracked and "
              "adaptive dimensionality plans again (0: the segment's budget)",
              "2000");
  args.option("macro-actions", "LEFT,RIGHT",
              "the tracking phase with the macro-actions of these two models (`mrmha macro learn`): their "
              "pure-pursuit heuristic and snap actions in every tracking search (docs/macro_actions.md)");
  args.option("iterations", "N",
              "adaptive dimensionality: plans at most (each not tracked adds or grows a full-dimensional region and "
              "plans again)",
              "4");
  args.option("eps-track", "E",
              "adaptive dimensionality: a tracked cost (plan + full body) above E x the planned cost adds a region "
              "(> 1; inf: none)",
              "inf");
  args.option("region-radius", "M", "adaptive dimensionality: radius of a new region (metres)", "0.25");
  args.option("region-growth", "M", "adaptive dimensionality: metres a region grows by", "0.25");
  args.option("start-goal-region", "M", "adaptive dimensionality: regions of radius M at the start and goal (0: none)",
              "0");
  args.option("region-step-expansions", "N",
              "adaptive dimensionality: expansion budget of the full-body search of one step in a region", "150");
  args.flag("help", "this help");
}

/// The options, checked before any file is read; `bipedal` gets the mode.
PlanSetup parse(const Args& args, bool& bipedal) {
  if (!args.has("goal")) throw UsageError("option --goal is required");
  if (args.has("start") && args.has("random-starts")) {
    throw UsageError("options --start and --random-starts exclude each other");
  }
  if (!args.has("start") && !args.has("random-starts")) throw UsageError("give --start X,Y,THETA or --random-starts N");
  const std::string reps = args.str("representations");
  if (reps != "all" && reps != "bipedal")
    throw UsageError("option --representations: expected all or bipedal, got '" + reps + "'");
  bipedal = reps == "bipedal";
  PlanSetup s;
  s.goal = args.str("goal");
  s.search = bipedal
                 ? planner_config(args, preset("plan/bipedal"), kBipedalKinds, "mrmha plan --representations bipedal")
                 : planner_config(args, preset("plan"), kAllKinds, "mrmha plan --representations all");
  s.budget = {args.integer("max-expansions"), args.number("time-limit")};
  if (s.budget.max_expansions == 0) throw UsageError("option --max-expansions: must be at least 1");
  if (!(s.budget.time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  s.ppm = args.number("ppm");
  if (s.ppm < 1.0 || s.ppm > 1000.0) throw UsageError("option --ppm: must be in [1, 1000]");
  if (args.has("random-starts")) {
    s.random_starts = args.integer("random-starts", 1, kMaxStarts);
  }
  s.seed = args.integer("seed");
  if (args.has("start")) s.given = parse_start(args.str("start"));
  if (args.has("json")) s.json = args.str("json");
  if (args.has("svg")) s.svg = args.str("svg");
  if (args.has("html")) {
    if (bipedal) throw UsageError("option --html: needs --representations all (the 3D page draws its plan document)");
    s.html = args.str("html");
  }
  s.quiet = args.has("quiet");
  s.track = !args.has("no-track") && !bipedal;
  s.track_threads = args.has("track-threads")
                        ? static_cast<unsigned>(args.integer("track-threads", 1, kMaxPlannerThreads))
                        : s.search.parallel.threads;
  s.track_max_expansions = args.integer("track-max-expansions");
  if (s.track_max_expansions == 0) throw UsageError("option --track-max-expansions: must be at least 1");
  s.track_time_limit = args.number("track-time-limit");
  if (!(s.track_time_limit > 0.0)) throw UsageError("option --track-time-limit: must be > 0");
  s.track_window_expansions = args.integer("track-window-expansions");
  if (args.has("macro-actions")) {
    if (bipedal)
      throw UsageError(
          "option --macro-actions: needs the tracking phase (--representations all; bipedal plans are "
          "not tracked)");
    if (args.has("no-track")) throw UsageError("option --macro-actions: needs the tracking phase (not --no-track)");
    (void)macro_action_files(args.str("macro-actions"));
    s.macro_actions = args.str("macro-actions");
  }
  adaptive::AdaptiveParams& a = s.adaptive;
  a.max_iterations = args.integer("iterations", 1, 1000);
  a.eps_track = args.str("eps-track") == "inf" ? std::numeric_limits<double>::infinity() : args.number("eps-track");
  if (!(a.eps_track > 1.0)) throw UsageError("option --eps-track: must be > 1 (inf: no bound)");
  a.region_radius = args.number("region-radius");
  if (!(a.region_radius > 0.0) || a.region_radius > 100.0)
    throw UsageError("option --region-radius: must lie in (0, 100] metres");
  a.region_growth = args.number("region-growth");
  if (!(a.region_growth > 0.0) || a.region_growth > 100.0)
    throw UsageError("option --region-growth: must lie in (0, 100] metres");
  a.start_goal_radius = args.number("start-goal-region");
  if (!(a.start_goal_radius >= 0.0) || a.start_goal_radius > 100.0)
    throw UsageError("option --start-goal-region: must lie in [0, 100] metres");
  a.step_expansions = args.integer("region-step-expansions", 1, 10000000);
  return s;
}

}  // namespace

Starts plan_starts(const PlanSetup& setup, const world::Scene& scene, const std::function<bool(const Start&)>& valid) {
  return make_starts(scene, setup.given, setup.random_starts, setup.seed, valid);
}

void print_scene_and_robot(const HumanoidInputs& in) {
  std::printf("scene        %s (%s)\n", in.scene.name.empty() ? "(unnamed)" : in.scene.name.c_str(),
              in.scene.file.c_str());
  std::printf("robot        %s; footsteps %s\n", in.robot_file.c_str(), in.steps_text().c_str());
}

int plan_command(int argc, char** argv) {
  Args args;
  declare_plan_options(args);
  if (args.parse_help(argc, argv, 2,
                      "usage: mrmha plan --goal NAME (--start X,Y,THETA | --random-starts N [--seed S]) [options]",
                      "Plans, then tracks every solved plan in full body (the tracking phase; --no-track: plan only;\n"
                      "--representations bipedal plans are not tracked).\n"
                      "exit status: 0 every plan solved (and tracked, its motions validated), 3 some plan not solved,\n"
                      "4 every plan solved but some not tracked or a motion refused by the validator (status in the\n"
                      "output), 1 error, 2 usage\n"))
    return 0;
  bool bipedal = false;
  PlanSetup setup = parse(args, bipedal);                        // usage errors before any file is read
  if (setup.html) setup.viewer_scripts = load_viewer_scripts();  // a missing libjs-three before any work

  const HumanoidInputs in = load_humanoid(args);
  require_goal(in.scene, setup.goal);
  if (setup.macro_actions) setup.macro = load_macro_actions(*setup.macro_actions, in.robot);
  if (setup.random_starts > 0 && !in.scene.start) {
    throw std::runtime_error(in.scene.file + ": the scene has no start region (needed by --random-starts)");
  }
  return bipedal ? plan_bipedal(setup, in) : plan_multi(setup, in);
}

}  // namespace mrmha::cli
