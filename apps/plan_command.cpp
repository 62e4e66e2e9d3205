// `mrmha plan`: planning on a humanoid scene (scenes/*.yaml) for a robot
// (robots/*.yaml) with weighted A* or MR-MHA*, over all low-dimensional
// representations with transitions (--representations all, the default:
// plan_multi.cpp) or over the bipedal representation alone
// (FootstepPlanner, docs/plan.md): from one start or from
// seeded random starts in the scene's start region, to a named goal; prints
// the steps (or one line per start and a summary), and writes JSON and an SVG
// of the plan with the expanded states (thesis Fig. 2.10).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/svg.h"

#include "cli_args.h"
#include "commands.h"
#include "json_writer.h"
#include "plan_common.h"
#include "plan_multi.h"

namespace mrmha::cli {
namespace {

struct Run {
  Start start;
  footstep::PlanReport report;
};

/// "X,Y,THETA" or "X,Y,THETA,Z"; z is NaN when not given.
Start parse_start(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(d)) {
      throw UsageError("option --start: '" + item + "' in '" + text + "' is not a finite number");
    }
    v.push_back(d);
  }
  if (v.size() != 3 && v.size() != 4) {
    throw UsageError("option --start: expected X,Y,THETA or X,Y,THETA,Z (metres, radians), got '" + text + "'");
  }
  Start s;
  s.x = v[0];
  s.y = v[1];
  s.yaw = v[2];
  s.z = v.size() == 4 ? v[3] : std::nan("");
  return s;
}

QueueScheduler parse_scheduler(const std::string& s) {
  if (s == "rr" || s == "round_robin") return QueueScheduler::RoundRobin;
  if (s == "dts") return QueueScheduler::Thompson;
  throw UsageError("option --scheduler: unknown scheduler '" + s + "' (expected rr, round_robin or dts)");
}

bool unsolved(const Run& r) { return r.report.status != footstep::PlanStatus::Solved; }

void write_pose(JsonWriter& w, const footstep::FootPose& p) {
  w.begin_object().field("x", p.x).field("y", p.y).field("z", p.z).field("yaw", p.yaw).end_object();
}

void write_run(JsonWriter& w, std::size_t index, const Run& run) {
  const footstep::PlanReport& r = run.report;
  w.begin_object().field("run", static_cast<std::uint64_t>(index));
  w.key("start").begin_object();
  w.field("x", run.start.x).field("y", run.start.y).field("z", run.start.z).field("yaw", run.start.yaw);
  w.field("redrawn", run.start.redrawn);
  w.key("left");
  write_pose(w, r.start.left);
  w.key("right");
  write_pose(w, r.start.right);
  w.end_object();
  w.field("status", footstep::to_string(r.status)).field("message", r.message);
  w.field("cost", r.status == footstep::PlanStatus::Solved ? r.cost : std::nan(""));
  w.field("bound", r.bound).field("start_h", r.start_h);
  w.field("expansions", r.search.expansions).field("generated", r.search.generated);
  w.field("seconds", r.plan_seconds).field("field_seconds", r.field_seconds);
  w.field("threads_used", r.search.threads_used).field("peak_concurrency", r.search.peak_concurrency);
  w.key("steps").begin_array();
  for (const footstep::PlannedStep& s : r.steps) {
    w.begin_object().field("foot", footstep::to_string(s.foot)).key("pose");
    write_pose(w, s.pose);
    w.field("surface", s.surface).field("executable", s.executable).field("cost", s.cost).end_object();
  }
  w.end_array();
  w.key("queues").begin_array();
  for (const QueueStats& q : r.search.queues) {
    w.begin_object().field("name", q.name).field("expansions", q.expansions).field("generated", q.generated);
    w.field("insertions", q.insertions).field("skipped_by_sharing", q.skipped_by_sharing).field("seconds", q.seconds);
    w.end_object();
  }
  w.end_array().end_object();
}

world::OverlayPolyline sole_outline(const footstep::FootPose& pose, const std::vector<Eigen::Vector2d>& sole,
                                    const std::string& colour, const std::string& label) {
  world::OverlayPolyline p;
  for (const Eigen::Vector2d& q : footstep::sole_in_world(pose, sole)) p.points.emplace_back(q.x(), q.y(), pose.z);
  p.closed = true;
  p.style.stroke = colour;
  p.style.stroke_width = 1.2;
  p.label = label;
  return p;
}

/// The plan over the scene (top and side views): expanded states red, left
/// soles blue, right soles green, steps that need tracking orange, the start
/// stance black, a grey line through the step centres.
/// The robot's capsules at a configuration, drawn thin in `colour`.
void draw_robot(world::SvgOverlay& overlay, const humanoid::Robot& robot, const humanoid::Configuration& q,
                humanoid::RobotContext& ctx, const std::string& colour) {
  const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(q, ctx);
  for (const humanoid::LinkCapsule& c : robot.collision_model().capsules()) {
    world::OverlayCapsule oc;
    oc.a = poses[c.link] * c.capsule.a;
    oc.b = poses[c.link] * c.capsule.b;
    oc.radius = c.capsule.radius;
    oc.style.stroke = colour;
    oc.style.stroke_width = 0.6;
    oc.style.opacity = 0.7;
    overlay.capsules.push_back(oc);
  }
}

/// Lifts every stance of a solved plan to the full body (exact mode): how
/// many are collision-free and stable, the first failure, and the lifted
/// configurations of the stances to draw (start, every 10th, goal).
struct LiftSummary {
  std::size_t ok = 0;
  std::size_t total = 0;
  std::string first_failure;
  std::vector<humanoid::Configuration> drawn;
};

LiftSummary lift_plan(const humanoid::Robot& robot, const world::CollisionWorld& world, const footstep::PlanReport& r) {
  LiftSummary out;
  auto ctx = robot.make_context(&world);
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    const footstep::LiftResult l = footstep::lift_stance(robot, r.states[i].left, r.states[i].right, *ctx);
    ++out.total;
    if (l.ok()) {
      ++out.ok;
      if (i == 0 || i + 1 == r.states.size() || i % 10 == 0) out.drawn.push_back(l.q);
    } else if (out.first_failure.empty()) {
      out.first_failure = "stance " + std::to_string(i) + ": " + l.message;
    }
  }
  return out;
}

std::size_t write_plan_svg(const std::string& path, const world::Scene& scene, const footstep::FootstepGraph& graph,
                           const footstep::PlanReport& r, double ppm, const LiftSummary& lifted) {
  world::SvgOverlay overlay;
  {
    auto ctx = graph.robot().make_context();
    for (const humanoid::Configuration& q : lifted.drawn) draw_robot(overlay, graph.robot(), q, *ctx, "#555555");
  }
  const std::size_t stride = r.expanded_feet.size() / kMaxDrawnExpansions + 1;
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < r.expanded_feet.size(); i += stride) {
    world::OverlayPoint p;
    p.position = r.expanded_feet[i].position();
    p.radius_px = 1.0;
    p.style.stroke = "none";
    p.style.fill = "#d62728";
    p.style.opacity = 0.6;
    overlay.points.push_back(p);
    ++drawn;
  }
  const std::vector<Eigen::Vector2d>& sole = graph.volumes().sole;
  if (!r.steps.empty()) {
    world::OverlayPolyline line;
    line.points.push_back(r.steps.front().from.position());
    for (const footstep::PlannedStep& s : r.steps) line.points.push_back(s.pose.position());
    line.style.stroke = "#7f7f7f";
    line.style.stroke_width = 1.0;
    overlay.polylines.push_back(line);
  }
  for (const footstep::PlannedStep& s : r.steps) {
    const std::string colour = !s.executable ? "#ff7f0e" : s.foot == footstep::Foot::Left ? "#1f77b4" : "#2ca02c";
    overlay.polylines.push_back(sole_outline(s.pose, sole, colour, ""));
  }
  overlay.polylines.push_back(sole_outline(r.start.left, sole, "#000000", "start"));
  overlay.polylines.push_back(sole_outline(r.start.right, sole, "#000000", ""));
  world::SvgOptions o;
  o.pixels_per_metre = ppm;
  o.title = scene.name + ": " + r.planner + ", " + footstep::to_string(r.status) + ", " +
            std::to_string(r.steps.size()) + " steps";
  world::write_svg(path, scene, overlay, o);
  return drawn;
}

}  // namespace

int plan_command(int argc, char** argv) {
  Args args;
  args.option("scene", "FILE", "humanoid scene (scenes/*.yaml, format in docs/scenes.md)", "scenes/industrial.yaml");
  args.option("goal", "NAME", "goal of the scene to plan to (required)");
  args.option("start", "X,Y,THETA",
              "one start: midway between the feet, facing THETA (rad); ',Z' picks the height "
              "(default: the start region's z, or 0)");
  args.option("random-starts", "N", "N valid random starts in the scene's start region instead of --start");
  args.option("seed", "S", "seed of the random starts", "1");
  args.option("planner", "NAME", "wastar | mrmha", "mrmha");
  args.option("sharing", "MODE", "always | never | on_demand (mrmha)", "always");
  args.option("scheduler", "NAME", "rr (round robin) | dts (dynamic Thompson sampling) (mrmha)", "rr");
  args.option("threads", "T", "worker threads of the search", "1");
  args.option("representations", "SET", "all (bipedal, ladder and crawl with transitions) | bipedal (footsteps only)",
              "all");
  args.option("w", "W", "weight of wastar (default 100 with all representations, 5 bipedal)");
  args.option("w1", "W1", "heuristic inflation of mrmha (default 10 all, 5 bipedal)");
  args.option("w2", "W2", "anchor factor of mrmha, bound w1*w2 (default 100 all, 2 bipedal)");
  args.option("footsteps", "FILE", "footstep set (YAML; default: derived from the robot's legs)");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("max-expansions", "N", "expansion budget of each plan", "200000");
  args.option("time-limit", "SEC", "time limit of each plan (seconds)", "60");
  args.option("json", "FILE", "write every run and the summary as JSON to FILE ('-': standard output)");
  args.option("svg", "FILE", "draw the (first) plan with its expanded states over the scene as SVG");
  args.option("ppm", "N", "SVG scale in pixels per metre", "50");
  args.flag("quiet", "no step table (one start) or no line per start (several)");
  args.flag("help", "this help");
  args.parse(argc, argv, 2);
  if (args.has("help")) {
    std::cout << "usage: mrmha plan --goal NAME (--start X,Y,THETA | --random-starts N [--seed S]) [options]\n"
              << args.help()
              << "exit status: 0 every plan solved, 3 some plan not solved (status in the output), 1 error, 2 usage\n";
    return 0;
  }

  // Options first (usage errors before any file is read).
  if (!args.has("goal")) throw UsageError("option --goal is required");
  if (args.has("start") && args.has("random-starts")) {
    throw UsageError("options --start and --random-starts exclude each other");
  }
  if (!args.has("start") && !args.has("random-starts")) throw UsageError("give --start X,Y,THETA or --random-starts N");
  footstep::PlanRequest req;
  req.goal = args.str("goal");
  try {
    req.planner = footstep::parse_planner_kind(args.str("planner"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --planner: ") + e.what());
  }
  try {
    req.sharing = parse_sharing_mode(args.str("sharing"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --sharing: ") + e.what());
  }
  req.scheduler = parse_scheduler(args.str("scheduler"));
  const std::string reps = args.str("representations");
  if (reps != "all" && reps != "bipedal")
    throw UsageError("option --representations: expected all or bipedal, got '" + reps + "'");
  const bool all = reps == "all";
  req.w = args.has("w") ? args.number("w") : (all ? 100.0 : 5.0);
  req.w1 = args.has("w1") ? args.number("w1") : (all ? 10.0 : 5.0);
  req.w2 = args.has("w2") ? args.number("w2") : (all ? 100.0 : 2.0);
  for (const char* o : {"w", "w1", "w2"}) {
    if (args.has(o) && !(args.number(o) >= 1.0)) throw UsageError(std::string("option --") + o + ": must be >= 1");
  }
  const std::uint64_t threads = args.integer("threads");
  if (threads < 1 || threads > 256) throw UsageError("option --threads: must be in [1, 256]");
  req.threads = static_cast<int>(threads);
  req.max_expansions = args.integer("max-expansions");
  if (req.max_expansions == 0) throw UsageError("option --max-expansions: must be at least 1");
  req.time_limit = args.number("time-limit");
  if (!(req.time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  const double ppm = args.number("ppm");
  if (ppm < 1.0 || ppm > 1000.0) throw UsageError("option --ppm: must be in [1, 1000]");
  std::uint64_t n_random = 0;
  if (args.has("random-starts")) {
    n_random = args.integer("random-starts");
    if (n_random == 0) throw UsageError("option --random-starts: must be at least 1");
  }
  const std::uint64_t seed = args.integer("seed");
  const std::optional<Start> given = args.has("start") ? std::optional(parse_start(args.str("start"))) : std::nullopt;
  const std::optional<std::string> json_file = args.has("json") ? std::optional(args.str("json")) : std::nullopt;
  const bool json_stdout = json_file && *json_file == "-";
  const bool quiet = args.has("quiet");
  const bool text = !json_stdout;

  const world::Scene scene = world::load_scene(args.str("scene"));
  const world::Goal* goal = scene.find_goal(req.goal);
  if (goal == nullptr) {
    std::string names;
    for (const world::Goal& g : scene.goals) names += (names.empty() ? "" : ", ") + g.name;
    throw std::runtime_error(scene.file + ": scene '" + scene.name + "' has no goal '" + req.goal +
                             "' (goals: " + (names.empty() ? "none" : names) + ")");
  }
  if (n_random > 0 && !scene.start) {
    throw std::runtime_error(scene.file + ": the scene has no start region (needed by --random-starts)");
  }
  const humanoid::Robot robot = humanoid::load_robot(args.str("robot"));
  footstep::FootstepSet steps = args.has("footsteps") ? footstep::load_footstep_set(args.str("footsteps"))
                                                      : footstep::default_footstep_set(robot);
  const std::string steps_name = (steps.name.empty() ? std::string("(unnamed)") : steps.name) + " (" +
                                 (steps.file.empty() ? std::string("derived from the robot") : steps.file) + ", " +
                                 std::to_string(steps.steps.size()) + " primitives)";
  if (all) {
    const MultiInputs in{args, req, scene, robot, steps_name, given, n_random, seed, ppm, quiet};
    return plan_multi(in, std::move(steps));
  }
  footstep::FootstepPlanner planner(scene, robot, std::move(steps));

  // The starts: one given, or N valid ones drawn from the start region.
  int redrawn_total = 0;
  std::size_t never_valid = 0;
  const std::vector<Start> starts = make_starts(
      scene, given, n_random, seed,
      [&](const Start& s) {
        return planner.graph().add_start(s.x, s.y, s.z, s.yaw).status == footstep::StartStatus::Ok;
      },
      redrawn_total, never_valid);

  const std::string planner_text = req.planner == footstep::PlannerKind::WeightedAStar
                                       ? "wastar, w " + number_text(req.w) + ", threads " + std::to_string(req.threads)
                                       : "mrmha, sharing " + std::string(to_string(req.sharing)) + ", scheduler " +
                                             std::string(to_string(req.scheduler)) + ", w1 " + number_text(req.w1) +
                                             ", w2 " + number_text(req.w2) + " (bound " + number_text(req.w1 * req.w2) +
                                             "), threads " + std::to_string(req.threads);
  if (text) {
    std::printf("scene        %s (%s)\n", scene.name.empty() ? "(unnamed)" : scene.name.c_str(), scene.file.c_str());
    std::printf("robot        %s; footsteps %s\n", args.str("robot").c_str(), steps_name.c_str());
    std::printf("planner      %s\n", planner_text.c_str());
    std::printf("goal         '%s' at (%.3f, %.3f, %.3f), yaw %.3f (within %.3f m, %.3f rad)\n", goal->name.c_str(),
                goal->pose.x, goal->pose.y, goal->pose.z, goal->pose.yaw, goal->tolerance_xy, goal->tolerance_yaw);
    if (starts.size() > 1) {
      std::printf("starts       %zu random in '%s', seed %llu; %d invalid draws redrawn%s\n\n", starts.size(),
                  scene.start->name.c_str(), static_cast<unsigned long long>(seed), redrawn_total,
                  never_valid == 0 ? ""
                                   : (", " + std::to_string(never_valid) + " still invalid after " +
                                      std::to_string(kMaxRedraws) + " redraws")
                                         .c_str());
      if (!quiet) {
        std::printf("%4s %8s %8s %7s %-19s %9s %7s %10s %10s %9s %7s\n", "run", "x", "y", "yaw", "status", "cost",
                    "steps", "expansions", "plan ms", "field ms", "redrawn");
      }
    }
    std::fflush(stdout);
  }

  std::vector<Run> runs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    footstep::PlanRequest r = req;
    r.x = starts[i].x;
    r.y = starts[i].y;
    r.z = starts[i].z;
    r.yaw = starts[i].yaw;
    r.record_expansions = i == 0 && args.has("svg");
    Run run{starts[i], planner.plan(r)};
    const footstep::PlanReport& p = run.report;
    if (text && starts.size() > 1 && !quiet) {
      std::printf("%4zu %8.3f %8.3f %7.3f %-19s %9.3f %7zu %10llu %10.1f %9.1f %7d\n", i, run.start.x, run.start.y,
                  run.start.yaw, footstep::to_string(p.status), unsolved(run) ? std::nan("") : p.cost, p.steps.size(),
                  static_cast<unsigned long long>(p.search.expansions), p.plan_seconds * 1e3, p.field_seconds * 1e3,
                  run.start.redrawn);
      std::fflush(stdout);
    }
    runs.push_back(std::move(run));
  }

  if (text && runs.size() == 1) {
    const Run& run = runs.front();
    const footstep::PlanReport& p = run.report;
    std::printf(
        "start        (%.3f, %.3f, %.3f), yaw %.3f: left (%.3f, %.3f, %.3f, %.3f), right (%.3f, %.3f, %.3f, %.3f)\n",
        run.start.x, run.start.y, run.start.z, run.start.yaw, p.start.left.x, p.start.left.y, p.start.left.z,
        p.start.left.yaw, p.start.right.x, p.start.right.y, p.start.right.z, p.start.right.yaw);
    std::printf("status       %s\n", footstep::to_string(p.status));
    if (!p.message.empty()) std::printf("message      %s\n", p.message.c_str());
    if (!p.steps.empty()) {
      std::size_t tracking = 0;
      for (const footstep::PlannedStep& s : p.steps)
        if (!s.executable) ++tracking;
      std::printf("steps        %zu (%zu need tracking: not executable by the walking controller)\n", p.steps.size(),
                  tracking);
      if (!quiet) {
        std::printf("  %5s %-5s %8s %8s %7s %7s  %-28s %7s %s\n", "index", "foot", "x", "y", "z", "yaw", "surface",
                    "cost", "executable");
        for (std::size_t k = 0; k < p.steps.size(); ++k) {
          const footstep::PlannedStep& s = p.steps[k];
          std::printf("  %5zu %-5s %8.3f %8.3f %7.3f %7.3f  %-28s %7.3f %s\n", k + 1, footstep::to_string(s.foot),
                      s.pose.x, s.pose.y, s.pose.z, s.pose.yaw, s.surface.c_str(), s.cost, s.executable ? "yes" : "no");
        }
      }
    }
    if (p.status == footstep::PlanStatus::Solved) std::printf("total cost   %.4f\n", p.cost);
    if (std::isfinite(p.bound) && p.bound > 0.0)
      std::printf("bound        %.6g (proven: cost <= bound x optimal)\n", p.bound);
    std::printf("expansions   %llu\n", static_cast<unsigned long long>(p.search.expansions));
    std::printf("generated    %llu\n", static_cast<unsigned long long>(p.search.generated));
    std::printf("plan time    %.3f s\n", p.plan_seconds);
    std::printf("field time   %.3f s%s\n", p.field_seconds, p.field_seconds == 0.0 ? " (cached or not built)" : "");
    for (const QueueStats& q : p.search.queues) {
      std::printf("queue        %-24s %10llu expansions %10llu generated\n", q.name.c_str(),
                  static_cast<unsigned long long>(q.expansions), static_cast<unsigned long long>(q.generated));
    }
    std::printf("threads      %u used, peak concurrency %u%s\n", p.search.threads_used, p.search.peak_concurrency,
                p.search.edge_parallel ? ", edges checked in parallel" : "");
  }
  // A single solved plan: every stance lifted to the full body (exact mode).
  LiftSummary lifted;
  if (runs.size() == 1 && runs.front().report.status == footstep::PlanStatus::Solved) {
    lifted = lift_plan(robot, planner.graph().world(), runs.front().report);
    if (text) {
      std::printf("full body    %zu/%zu stances lift collision-free and stable (exact mode)%s%s\n", lifted.ok,
                  lifted.total, lifted.first_failure.empty() ? "" : "; first failure: ", lifted.first_failure.c_str());
    }
  }

  std::size_t solved = 0;
  std::map<std::string, std::size_t> by_status;
  std::vector<double> ms, exps, costs;
  for (const Run& r : runs) {
    ++by_status[footstep::to_string(r.report.status)];
    if (unsolved(r)) continue;
    ++solved;
    ms.push_back(r.report.plan_seconds * 1e3);
    exps.push_back(static_cast<double>(r.report.search.expansions));
    costs.push_back(r.report.cost);
  }
  std::string status_text;
  for (const auto& [name, n] : by_status)
    status_text += (status_text.empty() ? "" : ", ") + name + " " + std::to_string(n);
  if (text && runs.size() > 1) {
    std::printf("\nsolved       %zu/%zu (%s)\n", solved, runs.size(), status_text.c_str());
    if (solved > 0) {
      std::printf("plan time    median %.1f ms, mean %.1f ms (solved runs)\n", median(ms), mean(ms));
      std::printf("expansions   median %.0f, mean %.1f (solved runs)\n", median(exps), mean(exps));
      std::printf("cost         mean %.4f (solved runs)\n", mean(costs));
    }
    std::printf("field time   %.3f s (the goal's fields, built once)\n", runs.front().report.field_seconds);
  }

  if (args.has("svg")) {
    const std::size_t drawn = write_plan_svg(args.str("svg"), scene, planner.graph(), runs.front().report, ppm, lifted);
    if (text) {
      std::printf("svg          %s (%s; %zu of %zu expanded states drawn)\n", args.str("svg").c_str(),
                  runs.size() > 1 ? "the first start" : "the plan", drawn, runs.front().report.expanded_feet.size());
    }
  }

  if (json_file) {
    OutputStream out(json_stdout ? std::nullopt : json_file);
    std::ostream& os = out.stream();
    JsonWriter w(os);
    w.begin_object().field("scene", scene.file).field("goal", req.goal).field("robot", args.str("robot"));
    w.field("footsteps", steps_name).field("planner", footstep::to_string(req.planner));
    w.field("sharing", to_string(req.sharing)).field("scheduler", to_string(req.scheduler));
    w.field("w", req.w).field("w1", req.w1).field("w2", req.w2).field("threads", req.threads);
    w.field("max_expansions", req.max_expansions).field("time_limit", req.time_limit);
    if (n_random > 0) w.field("seed", seed).field("redrawn", redrawn_total);
    w.key("runs").begin_array();
    for (std::size_t i = 0; i < runs.size(); ++i) write_run(w, i, runs[i]);
    w.end_array();
    w.key("summary").begin_object();
    w.field("runs", static_cast<std::uint64_t>(runs.size())).field("solved", static_cast<std::uint64_t>(solved));
    w.field("median_ms", median(ms)).field("mean_ms", mean(ms));
    w.field("median_expansions", median(exps)).field("mean_expansions", mean(exps));
    w.field("mean_cost", costs.empty() ? std::nan("") : mean(costs));
    w.key("statuses").begin_object();
    for (const auto& [name, n] : by_status) w.field(name, static_cast<std::uint64_t>(n));
    w.end_object().end_object().end_object();
    os << "\n";
  }
  return solved == runs.size() ? 0 : 3;
}

}  // namespace mrmha::cli
