// `mrmha plan --representations bipedal`: footsteps only (footstep::FootstepPlanner, docs/plan.md).
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/cli/stats.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/planner.h"

#include "plan.h"

namespace mrmha::cli {
namespace {

struct Run {
  Start start;
  footstep::PlanReport report;
  [[nodiscard]] bool solved() const { return report.status == footstep::PlanStatus::Solved; }
};

/// Every stance of a solved plan lifted to the full body (exact mode): how many
/// are collision-free and stable, the first failure, and the configurations to
/// draw (start, every 10th, goal).
struct LiftSummary {
  std::size_t ok = 0;
  std::size_t total = 0;
  std::string first_failure;
  std::vector<robot::Configuration> drawn;
};

LiftSummary lift_plan(const robot::Robot& robot, const world::CollisionWorld& world, const footstep::PlanReport& r) {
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

/// The plan over the scene (top and side views): expanded states red, left
/// soles blue, right soles green, steps that need tracking orange, the start
/// stance black, a grey line through the step centres, the lifted robot grey.
std::size_t write_plan_svg(const std::string& path, const world::Scene& scene, const footstep::FootstepGraph& graph,
                           const footstep::PlanReport& r, double ppm, const LiftSummary& lifted) {
  world::SvgOverlay overlay;
  {
    auto ctx = graph.robot().make_context();
    for (const robot::Configuration& q : lifted.drawn) draw_robot(overlay, graph.robot(), q, *ctx);
  }
  std::vector<Eigen::Vector3d> expanded;
  for (const footstep::FootPose& f : r.expanded_feet) expanded.push_back(f.position());
  const std::size_t drawn = draw_expanded(overlay, expanded);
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
    overlay.polylines.push_back(sole_outline(s.pose, sole, colour));
  }
  overlay.polylines.push_back(sole_outline(r.start.left, sole, "#000000", "start"));
  overlay.polylines.push_back(sole_outline(r.start.right, sole, "#000000"));
  world::SvgOptions o;
  o.pixels_per_metre = ppm;
  o.title = scene.name + ": " + r.planner + ", " + footstep::to_string(r.status) + ", " +
            std::to_string(r.steps.size()) + " steps";
  world::write_svg(path, scene, overlay, o);
  return drawn;
}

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
  w.field("cost", run.solved() ? r.cost : std::nan("")).field("bound", r.bound).field("start_h", r.start_h);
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
  write_queues(w, r.search, true);
  w.end_object();
}

void print_header(const PlanSetup& setup, const HumanoidInputs& in, const Starts& starts) {
  const world::Goal& goal = *in.scene.find_goal(setup.goal);
  print_scene_and_robot(in);
  std::printf("planner      %s\n", setup.search.describe().c_str());
  std::printf("goal         '%s' at (%.3f, %.3f, %.3f), yaw %.3f (within %.3f m, %.3f rad)\n", goal.name.c_str(),
              goal.pose.x, goal.pose.y, goal.pose.z, goal.pose.yaw, goal.tolerance_xy, goal.tolerance_yaw);
  if (starts.starts.size() > 1) {
    const std::string never = starts.never_valid == 0
                                  ? ""
                                  : ", " + std::to_string(starts.never_valid) + " still invalid after " +
                                        std::to_string(kMaxRedraws) + " redraws";
    std::printf("starts       %zu random in '%s', seed %llu; %d invalid draws redrawn%s\n\n", starts.starts.size(),
                in.scene.start->name.c_str(), static_cast<unsigned long long>(setup.seed), starts.redrawn,
                never.c_str());
    if (!setup.quiet) {
      std::printf("%4s %8s %8s %7s %-19s %9s %7s %10s %10s %9s %7s\n", "run", "x", "y", "yaw", "status", "cost",
                  "steps", "expansions", "plan ms", "field ms", "redrawn");
    }
  }
  std::fflush(stdout);
}

std::vector<Run> run_plans(const PlanSetup& setup, footstep::FootstepPlanner& planner,
                           const std::vector<Start>& starts) {
  std::vector<Run> runs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    auto r = make_request<footstep::PlanRequest>(setup.goal, starts[i], setup.search, setup.budget);
    r.record_expansions = i == 0 && setup.svg;
    Run run{starts[i], planner.plan(r)};
    const footstep::PlanReport& p = run.report;
    if (setup.text() && starts.size() > 1 && !setup.quiet) {
      std::printf("%4zu %8.3f %8.3f %7.3f %-19s %9.3f %7zu %10llu %10.1f %9.1f %7d\n", i, run.start.x, run.start.y,
                  run.start.yaw, footstep::to_string(p.status), run.solved() ? p.cost : std::nan(""), p.steps.size(),
                  static_cast<unsigned long long>(p.search.expansions), p.plan_seconds * 1e3, p.field_seconds * 1e3,
                  run.start.redrawn);
      std::fflush(stdout);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

void print_steps(const footstep::PlanReport& p, bool quiet) {
  std::size_t tracking = 0;
  for (const footstep::PlannedStep& s : p.steps)
    if (!s.executable) ++tracking;
  std::printf("steps        %zu (%zu need tracking: not executable by the walking controller)\n", p.steps.size(),
              tracking);
  if (quiet) return;
  std::printf("  %5s %-5s %8s %8s %7s %7s  %-28s %7s %s\n", "index", "foot", "x", "y", "z", "yaw", "surface", "cost",
              "executable");
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    const footstep::PlannedStep& s = p.steps[k];
    std::printf("  %5zu %-5s %8.3f %8.3f %7.3f %7.3f  %-28s %7.3f %s\n", k + 1, footstep::to_string(s.foot), s.pose.x,
                s.pose.y, s.pose.z, s.pose.yaw, s.surface.c_str(), s.cost, s.executable ? "yes" : "no");
  }
}

void print_single(const Run& run, bool quiet) {
  const footstep::PlanReport& p = run.report;
  std::printf(
      "start        (%.3f, %.3f, %.3f), yaw %.3f: left (%.3f, %.3f, %.3f, %.3f), right (%.3f, %.3f, %.3f, %.3f)\n",
      run.start.x, run.start.y, run.start.z, run.start.yaw, p.start.left.x, p.start.left.y, p.start.left.z,
      p.start.left.yaw, p.start.right.x, p.start.right.y, p.start.right.z, p.start.right.yaw);
  std::printf("status       %s\n", footstep::to_string(p.status));
  if (!p.message.empty()) std::printf("message      %s\n", p.message.c_str());
  if (!p.steps.empty()) print_steps(p, quiet);
  if (run.solved()) std::printf("total cost   %.4f\n", p.cost);
  if (std::isfinite(p.bound) && p.bound > 0.0)
    std::printf("bound        %.6g (proven: cost <= bound x optimal)\n", p.bound);
  std::printf("expansions   %llu\n", static_cast<unsigned long long>(p.search.expansions));
  std::printf("generated    %llu\n", static_cast<unsigned long long>(p.search.generated));
  std::printf("plan time    %.3f s\n", p.plan_seconds);
  std::printf("field time   %.3f s%s\n", p.field_seconds, p.field_seconds == 0.0 ? " (cached or not built)" : "");
  print_queues(p.search);
  std::printf("threads      %u used, peak concurrency %u%s\n", p.search.threads_used, p.search.peak_concurrency,
              p.search.edge_parallel ? ", edges checked in parallel" : "");
}

/// The solved runs' numbers and the count of each status.
struct BipedalSummary {
  std::size_t solved = 0;
  std::map<std::string, std::size_t> by_status;
  std::vector<double> ms, exps, costs;
};

BipedalSummary summarise(const std::vector<Run>& runs) {
  BipedalSummary s;
  for (const Run& r : runs) {
    ++s.by_status[footstep::to_string(r.report.status)];
    if (!r.solved()) continue;
    ++s.solved;
    s.ms.push_back(r.report.plan_seconds * 1e3);
    s.exps.push_back(static_cast<double>(r.report.search.expansions));
    s.costs.push_back(r.report.cost);
  }
  return s;
}

void print_summary(const std::vector<Run>& runs, const BipedalSummary& s) {
  std::string status_text;
  for (const auto& [name, n] : s.by_status)
    status_text += (status_text.empty() ? "" : ", ") + name + " " + std::to_string(n);
  std::printf("\nsolved       %zu/%zu (%s)\n", s.solved, runs.size(), status_text.c_str());
  if (s.solved > 0) {
    std::printf("plan time    median %.1f ms, mean %.1f ms (solved runs)\n", median(s.ms), mean(s.ms));
    std::printf("expansions   median %.0f, mean %.1f (solved runs)\n", median(s.exps), mean(s.exps));
    std::printf("cost         mean %.4f (solved runs)\n", mean(s.costs));
  }
  std::printf("field time   %.3f s (the goal's fields, built once)\n", runs.front().report.field_seconds);
}

void write_json(const PlanSetup& setup, const HumanoidInputs& in, const Starts& starts, const std::vector<Run>& runs,
                const BipedalSummary& s) {
  OutputStream out(*setup.json == "-" ? std::nullopt : setup.json);
  std::ostream& os = out.stream();
  JsonWriter w(os);
  w.begin_object().field("scene", in.scene.file).field("scene_digest", in.scene_digest);
  w.field("goal", setup.goal).field("robot", in.robot_file);
  w.field("footsteps", in.steps_text());
  write_planner_fields(w, setup);
  if (setup.random_starts > 0) w.field("seed", setup.seed).field("redrawn", starts.redrawn);
  w.key("runs").begin_array();
  for (std::size_t i = 0; i < runs.size(); ++i) write_run(w, i, runs[i]);
  w.end_array();
  w.key("summary").begin_object();
  w.field("runs", static_cast<std::uint64_t>(runs.size())).field("solved", static_cast<std::uint64_t>(s.solved));
  w.field("median_ms", median(s.ms)).field("mean_ms", mean(s.ms));
  w.field("median_expansions", median(s.exps)).field("mean_expansions", mean(s.exps));
  w.field("mean_cost", s.costs.empty() ? std::nan("") : mean(s.costs));
  w.key("statuses").begin_object();
  for (const auto& [name, n] : s.by_status) w.field(name, static_cast<std::uint64_t>(n));
  w.end_object().end_object().end_object();
  os << "\n";
  out.commit();
}

}  // namespace

int plan_bipedal(const PlanSetup& setup, const HumanoidInputs& in) {
  footstep::FootstepPlanner planner(in.scene, in.robot, in.steps);
  const Starts starts = plan_starts(setup, in.scene, [&](const Start& s) {
    return planner.graph().add_start(s.x, s.y, s.z, s.yaw).status == footstep::StartStatus::Ok;
  });
  if (setup.text()) print_header(setup, in, starts);
  const std::vector<Run> runs = run_plans(setup, planner, starts.starts);
  if (setup.text() && runs.size() == 1) print_single(runs.front(), setup.quiet);
  // A single solved plan: every stance lifted to the full body (exact mode).
  LiftSummary lifted;
  if (runs.size() == 1 && runs.front().solved()) {
    lifted = lift_plan(in.robot, planner.world().collision(), runs.front().report);
    if (setup.text()) {
      std::printf("full body    %zu/%zu stances lift collision-free and stable (exact mode)%s%s\n", lifted.ok,
                  lifted.total, lifted.first_failure.empty() ? "" : "; first failure: ", lifted.first_failure.c_str());
    }
  }
  const BipedalSummary summary = summarise(runs);
  if (setup.text() && runs.size() > 1) print_summary(runs, summary);
  OutputBatch outputs;  // one failed output does not prevent the other
  if (setup.svg) {
    outputs.attempt([&] {
      const footstep::PlanReport& first = runs.front().report;
      const std::size_t drawn = write_plan_svg(*setup.svg, in.scene, planner.graph(), first, setup.ppm, lifted);
      if (setup.text()) {
        std::printf("svg          %s (%s; %zu of %zu expanded states drawn)\n", setup.svg->c_str(),
                    runs.size() > 1 ? "the first start" : "the plan", drawn, first.expanded_feet.size());
      }
    });
  }
  if (setup.json) outputs.attempt([&] { write_json(setup, in, starts, runs, summary); });
  outputs.finish();
  return summary.solved == runs.size() ? 0 : 3;
}

}  // namespace mrmha::cli
