// `mrmha track`: the tracking phase (thesis Fig. 2.2) for one segment of a
// saved plan. Reads the JSON of `mrmha plan --json` (plan_file.h), checks it
// was planned on the scene given (its scene digest, digest.h), builds the
// segment's tunnel (fullbody::make_bipedal_tunnel) and tracks it with a
// full-body search (fullbody::track_segment), then checks the trajectory with
// the independent validator (fullbody::validate_trajectory, exact mode).
// Prints the outcome, writes it as JSON (the whole trajectory) and draws it
// over the scene as SVG. docs/plan.md, "mrmha track".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/digest.h"
#include "mrmha/cli/humanoid.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/cli/stats.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/macro/snap.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/svg.h"
#include "mrmha/world/world.h"

#include "commands.h"
#include "macro_actions.h"
#include "plan.h"
#include "plan_file.h"
#include "trajectory_output.h"

namespace mrmha::cli {
namespace track_detail {
namespace {

using fullbody::PrimitiveKind;
using fullbody::TrackResult;
using fullbody::TrackStatus;

/// Colours of the drawing (docs/plan.md, "mrmha track").
constexpr const char* kTrackPlan = "#7f7f7f";      // the plan's states, other segments
constexpr const char* kTrackBlocked = "#ff7f0e";   // a foothold the exact check refused
constexpr const char* kTrackFurthest = "#9467bd";  // X_end of a segment not tracked

/// At most this many full-body configurations are drawn as robots (evenly thinned).
constexpr std::size_t kMaxDrawnRobots = 5;

struct TrackSetup {
  std::string plan;
  std::size_t run = 0;
  std::size_t segment = 0;
  unsigned threads = 1;
  std::uint64_t max_expansions = 0;
  std::size_t window = 0;
  double time_limit = 0.0;
  std::optional<std::string> json;  // "-": standard output (and no text)
  std::optional<std::string> svg;
  double ppm = 100.0;
  [[nodiscard]] bool text() const { return !(json && *json == "-"); }
};

void declare_track_options(Args& args) {
  const fullbody::TrackRequest defaults;
  args.option("scene", "FILE", "the humanoid scene the plan was made on (its digest must match the plan's; required)");
  args.option("plan", "FILE", "the plan: the JSON of `mrmha plan --json` (required)");
  args.option("segment", "K", "index of the segment to track in the run's segments (required)");
  args.option("run", "R", "index of the plan's run (several with --random-starts)", "0");
  declare_planner_option(args, "threads", "worker threads of the tracking search (edge-parallel)", {&preset("plan")});
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("max-expansions", "N", "expansion budget of the tracking search",
              std::to_string(defaults.max_expansions));
  args.option("time-limit", "SEC", "time limit of the tracking search (seconds)", number_text(defaults.time_limit));
  args.option("window", "W",
              "steps per search: a fresh search every W steps, from a fresh lift of its first stance (0: one search)",
              std::to_string(defaults.window));
  args.option("json", "FILE", "write the outcome and the trajectory as JSON to FILE ('-': standard output, no text)");
  args.option("macro-actions", "LEFT,RIGHT",
              "add the macro-actions of these two models (`mrmha macro learn`): their pure-pursuit heuristic "
              "and snap actions (docs/macro_actions.md)");
  args.option("svg", "FILE", "draw the segment's footholds and the tracked motion over the scene as SVG");
  args.option("ppm", "N", "SVG scale in pixels per metre", "100");
  args.flag("help", "this help");
}

TrackSetup parse(const Args& args) {
  if (!args.has("scene")) throw UsageError("option --scene is required (the scene the plan was made on)");
  if (!args.has("plan")) throw UsageError("option --plan is required");
  if (!args.has("segment")) throw UsageError("option --segment is required");
  TrackSetup s;
  s.plan = args.str("plan");
  s.segment = static_cast<std::size_t>(args.integer("segment"));
  s.run = static_cast<std::size_t>(args.integer("run"));
  const std::uint64_t threads =
      args.has("threads") ? args.integer("threads") : preset("plan").config.parallel.threads;  // validated below
  // Refused here, before the narrowing to unsigned (the clamp reported "got 1048576" for 4294967297).
  if (threads > kMaxPlannerThreads)
    throw UsageError("option --threads: threads must lie in [1, " + std::to_string(kMaxPlannerThreads) + "], got " +
                     std::to_string(threads));
  s.threads = static_cast<unsigned>(threads);
  s.max_expansions = args.integer("max-expansions");
  if (s.max_expansions == 0) throw UsageError("option --max-expansions: must be at least 1");
  s.time_limit = args.number("time-limit");
  if (!(s.time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  s.window = static_cast<std::size_t>(args.integer("window"));
  s.ppm = args.number("ppm");
  if (s.ppm < 1.0 || s.ppm > 1000.0) throw UsageError("option --ppm: must be in [1, 1000]");
  if (args.has("json")) s.json = args.str("json");
  if (args.has("svg")) s.svg = args.str("svg");
  if (args.has("macro-actions")) (void)macro_action_files(args.str("macro-actions"));
  return s;
}

/// "bipedal on flight".
std::string segment_text(const PlanFileSegment& s) { return s.rep + " on " + s.element; }

/// "1 (flight), 3 (stairs_b)": the segments a track can be asked for.
std::string trackable_text(const PlanFileRun& run) {
  std::string out;
  for (std::size_t k = 0; k < run.segments.size(); ++k) {
    const PlanFileSegment& s = run.segments[k];
    if (s.rep != "bipedal" || s.executable || s.first == s.last) continue;
    out += (out.empty() ? "" : ", ") + std::to_string(k) + " (" + s.element + ")";
  }
  return out.empty() ? "the plan has no segment to track" : "the segments to track: " + out;
}

/// The scene given must be the one planned on (usage error otherwise).
void check_digest(const PlanFile& plan, const std::string& scene_file, const std::string& digest) {
  if (!plan.scene_digest) {
    throw UsageError(plan.path + " has no scene_digest (written before `mrmha plan --json` recorded it): cannot " +
                     "check that it was planned on " + scene_file + "; plan again to track it");
  }
  if (*plan.scene_digest != digest) {
    throw UsageError(plan.path + " was planned on scene '" + plan.scene + "' (digest " + *plan.scene_digest +
                     "), not on " + scene_file + " (digest " + digest + ")");
  }
}

/// The run and segment asked for, checked (usage errors name the option).
const PlanFileSegment& pick_segment(const PlanFile& plan, const TrackSetup& setup) {
  if (plan.runs.empty()) throw UsageError("--run " + std::to_string(setup.run) + ": " + plan.path + " has no runs");
  if (setup.run >= plan.runs.size()) {
    throw UsageError("--run " + std::to_string(setup.run) + ": the plan has " + std::to_string(plan.runs.size()) +
                     (plan.runs.size() == 1 ? " run" : " runs") + " (0.." + std::to_string(plan.runs.size() - 1) + ")");
  }
  const PlanFileRun& run = plan.runs[setup.run];
  const std::string r = std::to_string(setup.run);
  if (!run.solved()) {
    throw UsageError("--run " + r + ": the plan's run " + r + " is not solved (status " + run.status +
                     (run.message.empty() ? "" : ": " + run.message) + "): it has no segments to track");
  }
  const std::string k = std::to_string(setup.segment);
  if (setup.segment >= run.segments.size()) {
    throw UsageError("--segment " + k + ": the plan's run " + r + " has " + std::to_string(run.segments.size()) +
                     " segments" +
                     (run.segments.empty() ? "" : " (0.." + std::to_string(run.segments.size() - 1) + ")"));
  }
  const PlanFileSegment& seg = run.segments[setup.segment];
  if (seg.rep != "bipedal") {
    throw UsageError("segment " + k + " (" + seg.element + ") is a " + seg.rep +
                     " segment: tracking it is not built (ladder and crawl segments are executed by their "
                     "controllers)");
  }
  if (seg.executable) {
    throw UsageError("segment " + k + " (" + segment_text(seg) +
                     ") is executable by the walking controller: nothing to track; " + trackable_text(run));
  }
  if (seg.first == seg.last) {
    throw UsageError("segment " + k + " (" + segment_text(seg) + ") has no step (state " + std::to_string(seg.first) +
                     " only): nothing to track; " + trackable_text(run));
  }
  return seg;
}

/// The plan's states first..last as stances.
std::vector<footstep::FootstepState> segment_states(const PlanFile& plan, const TrackSetup& setup,
                                                    const PlanFileSegment& seg) {
  const PlanFileRun& run = plan.runs[setup.run];
  std::vector<footstep::FootstepState> out;
  for (std::size_t i = seg.first; i <= seg.last; ++i) {
    const PlanFileState& s = run.states[i];
    if (!s.bipedal) {
      throw std::runtime_error(plan.path + ": runs[" + std::to_string(setup.run) + "].states[" + std::to_string(i) +
                               "]: a " + s.rep + " state inside bipedal segment " + std::to_string(setup.segment));
    }
    out.push_back(*s.bipedal);
  }
  return out;
}

/// "stance 4 of 10 (plan state 10), swinging the left foot, 9 contact events left".
std::string furthest_text(const fullbody::TrackedState& f, const fullbody::Tunnel& tunnel) {
  std::string s = "stance " + std::to_string(f.stance) + " of " + std::to_string(tunnel.steps()) + " (plan state " +
                  std::to_string(tunnel.plan_first + f.stance) + ")";
  if (f.swinging && f.stance < tunnel.steps())
    s += std::string(", swinging the ") + footstep::to_string(tunnel.moving[f.stance]) + " foot";
  else
    s += ", double support";
  return s + ", " + std::to_string(f.events_left) + " contact events left";
}

struct Inputs {
  const HumanoidInputs& in;
  const PlanFile& plan;
  const TrackSetup& setup;
  const PlanFileSegment& seg;
  const fullbody::Tunnel& tunnel;
  const fullbody::TrackRequest& request;
};

void print_header(const Inputs& x) {
  std::printf("scene        %s (%s), digest %s\n", x.in.scene.name.empty() ? "(unnamed)" : x.in.scene.name.c_str(),
              x.in.scene.file.c_str(), x.in.scene_digest.c_str());
  std::printf("robot        %s (%zu joints)%s%s\n", x.in.robot_file.c_str(), x.in.robot.dof_count(),
              x.plan.robot.empty() || x.plan.robot == x.in.robot_file ? "" : "; the plan was made with ",
              x.plan.robot.empty() || x.plan.robot == x.in.robot_file ? "" : x.plan.robot.c_str());
  std::printf("plan         %s, run %zu of %zu, goal '%s'\n", x.plan.path.c_str(), x.setup.run, x.plan.runs.size(),
              x.plan.goal.c_str());
  std::printf("segment      %zu: %s, plan states %zu..%zu, %zu steps (%zu contact events)\n", x.setup.segment,
              segment_text(x.seg).c_str(), x.seg.first, x.seg.last, x.tunnel.steps(),
              x.tunnel.remaining_events(0, false));
  std::string heuristics;
  for (const fullbody::FullBodyHeuristicKind k : x.request.heuristics)
    heuristics += (heuristics.empty() ? "" : ", ") + std::string(fullbody::to_string(k));
  std::printf("planner      %s; fullbody_anchor + %s\n", x.request.search.describe().c_str(), heuristics.c_str());
  std::fflush(stdout);
}

void print_result(const Inputs& x, const TrackResult& r, const std::optional<fullbody::TrajectoryReport>& report) {
  std::printf("status       %s\n", fullbody::to_string(r.status));
  if (!r.message.empty()) std::printf("message      %s\n", r.message.c_str());
  if (r.status == TrackStatus::Tracked) std::printf("cost         %.4f\n", r.cost);
  if (std::isfinite(r.bound) && r.bound > 0.0) {
    if (r.windows.size() > 1)
      std::printf("bound        %.6g per window (proven: each window's cost <= bound x its optimal from its start)\n",
                  r.bound);
    else
      std::printf("bound        %.6g (proven: cost <= bound x optimal in the tunnel)\n", r.bound);
  }
  std::printf("expansions   %llu (%llu generated)\n", static_cast<unsigned long long>(r.search.expansions),
              static_cast<unsigned long long>(r.search.generated));
  std::printf("time         setup %.3f s (footholds, start, fields), search %.3f s\n", r.setup_seconds,
              r.search_seconds);
  print_queues(r.search);
  if (const MacroUse u = macro_use(r); u.used)
    std::printf("macro        pursuit queue %llu expansions; %s\n",
                static_cast<unsigned long long>(u.pursuit_expansions),
                r.status == TrackStatus::Tracked ? (std::to_string(u.snap_edges) + " snap edges in the motion").c_str()
                                                 : "no motion");
  if (r.windows.size() > 1) {
    for (const fullbody::TrackWindow& win : r.windows)
      std::printf("window       stances %zu-%zu: %llu expansions, setup %.3f s, search %.3f s, %s%s\n", win.first,
                  win.last, static_cast<unsigned long long>(win.expansions), win.setup_seconds, win.search_seconds,
                  std::string(to_string(win.status)).c_str(),
                  win.first == 0               ? ""
                  : win.transfer_waypoints > 0 ? (", transfer of " + std::to_string(win.transfer_waypoints)).c_str()
                                               : ", no transfer");
  }
  std::printf("threads      %u used, peak concurrency %u%s\n", r.search.threads_used, r.search.peak_concurrency,
              r.search.edge_parallel ? ", edge-parallel" : "");
  for (std::size_t i = 0; i < r.search.thread_stats.size(); ++i) {
    const ThreadStats& t = r.search.thread_stats[i];
    std::printf("thread %-5zu %10llu expansions %8.3f s busy\n", i, static_cast<unsigned long long>(t.expansions),
                t.busy_seconds);
  }
  if (r.blocked_stance) {
    std::printf("blocked      stance %zu (plan state %zu): its foothold fails the exact check\n", *r.blocked_stance,
                x.tunnel.plan_first + *r.blocked_stance);
  }
  if (r.status != TrackStatus::Tracked && r.furthest)
    std::printf("furthest     %s\n", furthest_text(*r.furthest, x.tunnel).c_str());
  if (r.status == TrackStatus::Tracked) {
    const std::vector<fullbody::Waypoint>& w = r.trajectory.waypoints;
    std::printf("trajectory   %zu waypoints, %.2f s\n", w.size(), w.empty() ? 0.0 : w.back().time);
    std::printf("edges        %s\n", edge_text(r.edge_kinds).c_str());
  }
  if (report) std::printf("validator    %s\n", validator_text(*report, "  ").c_str());
}

void write_json(const Inputs& x, const TrackResult& r, const std::optional<fullbody::TrajectoryReport>& report) {
  OutputStream out(*x.setup.json == "-" ? std::nullopt : x.setup.json);
  std::ostream& os = out.stream();
  JsonWriter w(os);
  const std::vector<std::string> names = x.in.robot.model().dof_names();
  const auto u = [](std::size_t n) { return static_cast<std::uint64_t>(n); };
  w.begin_object().field("scene", x.in.scene.file).field("scene_digest", x.in.scene_digest);
  w.field("robot", x.in.robot_file).field("plan", x.plan.path).field("run", u(x.setup.run));
  w.key("segment").begin_object().field("index", u(x.setup.segment)).field("rep", x.seg.rep);
  w.field("element", x.seg.element).field("first", u(x.seg.first)).field("last", u(x.seg.last));
  w.field("steps", u(x.tunnel.steps())).end_object();
  const PlannerConfig& c = x.request.search;
  w.field("planner", to_string(c.kind)).field("sharing", to_string(c.sharing));
  w.field("scheduler", to_string(c.scheduler)).field("w1", c.w1).field("w2", c.w2);
  w.field("threads", c.parallel.threads).field("max_expansions", x.request.max_expansions);
  w.field("time_limit", x.request.time_limit).field("window", u(x.request.window));
  w.field("status", fullbody::to_string(r.status)).field("message", r.message);
  w.field("cost", r.status == TrackStatus::Tracked ? r.cost : std::nan("")).field("bound", r.bound);
  w.field("start_h", r.start_h).field("expansions", r.search.expansions).field("generated", r.search.generated);
  w.field("seconds", r.setup_seconds + r.search_seconds).field("setup_seconds", r.setup_seconds);
  w.field("search_seconds", r.search_seconds);
  write_queues(w, r.search, true);
  w.key("windows").begin_array();
  for (const fullbody::TrackWindow& win : r.windows) {
    w.begin_object().field("first", u(win.first)).field("last", u(win.last)).field("expansions", win.expansions);
    w.field("setup_seconds", win.setup_seconds).field("search_seconds", win.search_seconds);
    w.field("status", std::string(to_string(win.status))).field("transfer_waypoints", u(win.transfer_waypoints));
    w.field("transfer_message", win.transfer_message).end_object();
  }
  w.end_array();
  w.field("threads_used", r.search.threads_used).field("peak_concurrency", r.search.peak_concurrency);
  w.field("edge_parallel", r.search.edge_parallel).key("thread_stats").begin_array();
  for (const ThreadStats& t : r.search.thread_stats)
    w.begin_object().field("expansions", t.expansions).field("busy_seconds", t.busy_seconds).end_object();
  w.end_array();
  w.key("blocked_stance");
  if (r.blocked_stance)
    w.value(u(*r.blocked_stance));
  else
    w.value(std::nan(""));  // null
  w.key("furthest");
  if (r.furthest) {
    const fullbody::TrackedState& f = *r.furthest;
    w.begin_object().field("stance", u(f.stance)).field("plan_state", u(x.tunnel.plan_first + f.stance));
    w.field("swinging", f.swinging).field("events_left", u(f.events_left));
    write_configuration(w, f.q, names);
    w.end_object();
  } else {
    w.value(std::nan(""));
  }
  w.key("validator");
  write_validator(w, report);
  w.key("trajectory");
  if (r.status == TrackStatus::Tracked) {
    write_trajectory(w, r.trajectory, r.edge_kinds, r.edge_costs, names);
  } else {
    w.value(std::nan(""));
  }
  w.end_object();
  os << "\n";
  out.commit();
}

void write_svg(const Inputs& x, const TrackResult& r) {
  const robot::Robot& robot = x.in.robot;
  world::SvgOverlay overlay;
  const std::vector<fullbody::Waypoint>& way = r.trajectory.waypoints;
  if (r.status == TrackStatus::Tracked) {
    draw_motion(overlay, robot, way, kMaxDrawnRobots);
  } else if (r.furthest) {
    auto ctx = robot.make_context();
    draw_robot(overlay, robot, r.furthest->q, *ctx);
    for (world::OverlayCapsule& c : overlay.capsules) c.style.stroke = kTrackFurthest;
    if (!overlay.capsules.empty()) overlay.capsules.front().label = "furthest";
  }
  // The plan's states (every segment), for where the segment lies in it.
  std::vector<Eigen::Vector3d> plan_points;
  for (const PlanFileState& s : x.plan.runs[x.setup.run].states) plan_points.emplace_back(s.point);
  if (plan_points.size() > 1) overlay.polylines.push_back(path_line(plan_points, kTrackPlan, 1.0));
  // The footholds of the tunnel's stances.
  const std::vector<Eigen::Vector2d>& left_sole =
      robot.description().end_effector(robot::Limb::LeftLeg).contact_polygon;
  const std::vector<Eigen::Vector2d>& right_sole =
      robot.description().end_effector(robot::Limb::RightLeg).contact_polygon;
  for (std::size_t i = 0; i < x.tunnel.stances.size(); ++i) {
    const fullbody::TunnelStance& s = x.tunnel.stances[i];
    const bool blocked = r.blocked_stance && i >= *r.blocked_stance;
    const std::string label =
        i == 0 || i + 1 == x.tunnel.stances.size() ? "plan state " + std::to_string(x.tunnel.plan_first + i) : "";
    overlay.polylines.push_back(sole_outline(s.left, left_sole, blocked ? kTrackBlocked : kTrackLeft, label));
    overlay.polylines.push_back(sole_outline(s.right, right_sole, blocked ? kTrackBlocked : kTrackRight));
  }
  world::SvgOptions o;
  o.pixels_per_metre = x.setup.ppm;
  o.title = x.in.scene.name + ": segment " + std::to_string(x.setup.segment) + " (" + segment_text(x.seg) + "), " +
            fullbody::to_string(r.status) +
            (r.status == TrackStatus::Tracked ? ", " + std::to_string(way.size()) + " waypoints" : std::string()) +
            (r.status == TrackStatus::Tracked ? " (footholds blue/green, the soles' paths thin, the COM's red)"
                                              : " (footholds blue/green, blocked orange, the furthest state purple)");
  world::write_svg(*x.setup.svg, x.in.scene, overlay, o);
}

}  // namespace
}  // namespace track_detail

int track_command(int argc, char** argv) {
  using namespace track_detail;
  Args args;
  declare_track_options(args);
  if (args.parse_help(argc, argv, 2, "usage: mrmha track --scene FILE --plan PLAN.json --segment K [options]",
                      "Tracks segment K of the plan's run with a full-body search inside the segment's tunnel, then\n"
                      "checks the trajectory with the validator (exact mode). Only bipedal segments that the walking\n"
                      "controller cannot execute (stairs: 'no (tracking)' in the plan) are tracked.\n"
                      "exit status: 0 tracked and the validator found nothing; 1 not tracked (status in the output),\n"
                      "a validator violation or an error; 2 usage (also: a plan of another scene, a segment that\n"
                      "needs no tracking)\n"))
    return 0;
  const TrackSetup setup = parse(args);  // usage errors before any file is read

  // The plan and the scene's identity first: refusals come before the robot is loaded.
  const PlanFile plan = read_plan_file(setup.plan);
  const std::string scene_file = data_option(args, "scene");
  check_digest(plan, scene_file, file_digest(scene_file));
  const PlanFileSegment& seg = pick_segment(plan, setup);
  const std::vector<footstep::FootstepState> states = segment_states(plan, setup, seg);

  fullbody::TrackRequest request;
  request.search.parallel.threads = setup.threads;
  check_config(request.search);
  request.max_expansions = setup.max_expansions;
  request.time_limit = setup.time_limit;
  request.window = setup.window;

  const HumanoidInputs in = load_humanoid(args);
  const world::World world(in.scene);
  // The macro-actions (docs/macro_actions.md): one more inadmissible queue and the snap actions; the anchor and
  // the bound are unchanged.
  if (args.has("macro-actions"))
    macro::add_macro_actions(request, load_macro_actions(args.str("macro-actions"), in.robot));
  fullbody::Tunnel tunnel;
  try {
    tunnel = fullbody::make_bipedal_tunnel(world, states, {}, seg.first, seg.element);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(plan.path + ", run " + std::to_string(setup.run) + ", segment " +
                             std::to_string(setup.segment) + ": " + e.what());
  }
  const Inputs x{in, plan, setup, seg, tunnel, request};
  if (setup.text()) print_header(x);

  const TrackResult result = fullbody::track_segment(world, in.robot, tunnel, request);
  std::optional<fullbody::TrajectoryReport> report;
  if (result.status == TrackStatus::Tracked)
    report = fullbody::validate_trajectory(world, in.robot, tunnel, result.trajectory);

  if (setup.text()) print_result(x, result, report);
  OutputBatch outputs;  // one failed output does not prevent the other
  if (setup.svg) {
    outputs.attempt([&] {
      write_svg(x, result);
      if (setup.text()) std::printf("svg          %s\n", setup.svg->c_str());
    });
  }
  if (setup.json) outputs.attempt([&] { write_json(x, result, report); });
  outputs.finish();
  return result.status == TrackStatus::Tracked && report && report->ok() ? 0 : 1;
}

}  // namespace mrmha::cli
