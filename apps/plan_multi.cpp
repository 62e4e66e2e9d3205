// `mrmha plan --representations all` (the default): any planner of make_planner
// that runs on several representations (astar, wastar, mrmha) over the bipedal,
// ladder and crawl representations with transitions (multirep::MultiPlanner,
// docs/multirep.md, docs/plan.md).
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/cli/multi_planner.h"
#include "mrmha/cli/stats.h"
#include "mrmha/crawl/lift.h"
#include "mrmha/engine/termination.h"
#include "mrmha/footstep/heuristics.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/text.h"

#include "plan.h"
#include "plan_colours.h"
#include "plan_track.h"
#include "viewer_html.h"

namespace mrmha::cli {
namespace {

using multirep::JointState;
using multirep::MultiPlanReport;
using multirep::Rep;

struct MultiRun {
  Start start;
  MultiPlanReport report;
  std::optional<RunTracking> tracking;  // the last tracking phase (solved, without --no-track)
  /// The adaptive-dimensionality loop (without --no-track); report and tracking are its last iteration's
  /// (moved out of it).
  std::optional<adaptive::AdaptiveResult> adaptive;
  [[nodiscard]] bool solved() const { return report.status == footstep::PlanStatus::Solved; }
  /// Solved, and tracked (within --eps-track) unless the phase did not run.
  [[nodiscard]] bool complete() const {
    return solved() && (!tracking || tracking->ok()) &&
           (!adaptive || adaptive->status == adaptive::AdaptiveStatus::Solved ||
            adaptive->status == adaptive::AdaptiveStatus::Partial);
  }
  [[nodiscard]] double total_seconds() const {
    if (adaptive) return adaptive->plan_seconds + adaptive->track_seconds;
    return report.plan_seconds + (tracking ? tracking->seconds : 0.0);
  }
};

/// Lifts every state of a plan to the full body (exact mode).
struct MultiLift {
  std::size_t ok = 0;
  std::size_t total = 0;
  std::string first_failure;
  std::vector<robot::Configuration> drawn;
};

MultiLift lift_all(const multirep::MultiGraph& g, const MultiPlanReport& r) {
  MultiLift out;
  auto ctx = g.robot().make_context(&g.world().collision());
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    const JointState& s = r.states[i];
    bool ok = false;
    std::string why;
    robot::Configuration q;
    switch (s.rep) {
      case Rep::Bipedal: {
        const footstep::LiftResult l = footstep::lift_stance(g.robot(), s.bipedal.left, s.bipedal.right, *ctx);
        ok = l.ok();
        why = l.message;
        q = l.q;
        break;
      }
      case Rep::Ladder: {
        const ladder::LadderSpace& sp = g.ladder(s.ladder).space();
        auto lctx = g.robot().make_context(&sp.world().collision());
        const ladder::LadderLiftResult l = ladder::lift_ladder_state(g.robot(), sp.contacts(s.climb), *lctx);
        ok = l.ok();
        why = l.message;
        q = l.q;
        break;
      }
      case Rep::Crawl: {
        const crawl::CrawlLiftResult l = crawl::lift_crawl_state(g.robot(), g.posture(), s.crawl.pose, *ctx);
        ok = l.ok();
        why = l.message;
        q = l.q;
        break;
      }
    }
    ++out.total;
    const bool at_transition =
        (i > 0 && r.states[i - 1].rep != s.rep) || (i + 1 < r.states.size() && r.states[i + 1].rep != s.rep);
    if (ok) {
      ++out.ok;
      if (i == 0 || i + 1 == r.states.size() || i % 10 == 0 || at_transition) out.drawn.push_back(q);
    } else if (out.first_failure.empty()) {
      out.first_failure = "state " + std::to_string(i) + " (" + to_string(s.rep) + "): " + why;
    }
  }
  return out;
}

void write_svg(const std::string& path, const world::Scene& scene, const multirep::MultiGraph& g, const MultiRun& run,
               double ppm, const MultiLift& lifted) {
  const MultiPlanReport& r = run.report;
  world::SvgOverlay overlay;
  if (run.tracking && !run.tracking->chains.empty()) {
    draw_tracking(overlay, g.robot(), *run.tracking);  // the tracked motion instead of the lifted states
  } else {
    auto ctx = g.robot().make_context();
    for (const robot::Configuration& q : lifted.drawn) draw_robot(overlay, g.robot(), q, *ctx);
  }
  (void)draw_expanded(overlay, r.expanded);
  if (run.adaptive) {  // the full-dimensional regions of adaptive dimensionality, as circles at their height
    for (std::size_t k = 0; k < run.adaptive->regions.size(); ++k) {
      const adaptive::Region& region = run.adaptive->regions[k];
      world::OverlayPolyline circle;
      constexpr int kSides = 36;
      for (int i = 0; i <= kSides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSides;
        circle.points.push_back(region.center + region.radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
      }
      circle.style.stroke = kRegion;
      circle.style.stroke_width = 2.5;
      overlay.polylines.push_back(circle);
      world::OverlayPoint label;
      label.position = region.center;
      label.radius_px = 1.5;
      label.style.stroke = kRegion;
      label.label = "region " + std::to_string(k);
      overlay.points.push_back(label);
    }
  }
  world::OverlayPolyline line;
  for (const JointState& s : r.states) line.points.push_back(g.anchor_point(s));
  line.style.stroke = kPath;
  line.style.stroke_width = 1.0;
  if (line.points.size() > 1) overlay.polylines.push_back(line);
  const std::vector<Eigen::Vector2d>& outline = g.bipedal().volumes().sole;
  const auto executable_at = [&](std::size_t i) {
    for (const multirep::Segment& s : r.segments)
      if (s.first < i && i <= s.last) return s.executable;
    return true;
  };
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    const JointState& s = r.states[i];
    switch (s.rep) {
      case Rep::Bipedal: {
        const bool exec = executable_at(i);
        overlay.polylines.push_back(sole_outline(s.bipedal.left, outline, exec ? kLeft : kTracking));
        overlay.polylines.push_back(sole_outline(s.bipedal.right, outline, exec ? kRight : kTracking));
        break;
      }
      case Rep::Ladder: {
        const ladder::LadderSpace& sp = g.ladder(s.ladder).space();
        for (const ladder::Limb l : ladder::kAllLimbs) {
          world::OverlayPoint p;
          p.position = sp.contact_point(l, s.climb[l]);
          p.radius_px = ladder::is_arm(l) ? 3.0 : 4.0;
          p.style.stroke = kLadder;
          p.style.fill = ladder::is_arm(l) ? "none" : kLadder;
          overlay.points.push_back(p);
        }
        break;
      }
      case Rep::Crawl: {
        world::OverlayBox b;
        const crawl::CrawlPosture& post = g.posture();
        b.size = post.body_max - post.body_min;
        b.pose = s.crawl.pose.transform();
        b.pose.translate(0.5 * (post.body_max + post.body_min));
        b.style.stroke = kCrawl;
        b.style.stroke_width = 0.8;
        overlay.boxes.push_back(b);
        break;
      }
    }
  }
  for (const multirep::TransitionRecord& t : r.transitions) {
    world::OverlayPoint p;
    p.position = g.anchor_point(r.states[t.from + 1]);
    p.radius_px = 5.0;
    p.style.stroke = kTransition;
    p.style.stroke_width = 2.0;
    p.label = multirep::to_string(t.kind);
    overlay.points.push_back(p);
  }
  world::SvgOptions o;
  o.pixels_per_metre = ppm;
  o.title =
      scene.name + ": " + r.planner + ", " + footstep::to_string(r.status) + ", route " +
      (r.route.empty() ? "-" : r.route) + (run.tracking ? ", tracking " + run.tracking->status : std::string()) +
      " (bipedal blue/green, stairs orange, ladder purple, crawl brown" +
      (run.adaptive && !run.adaptive->regions.empty() ? std::string(", full-dimensional regions olive")
                                                      : std::string()) +
      (run.tracking && !run.tracking->chains.empty() ? "; full body: the soles' paths thin, the COM's red)" : ")");
  world::write_svg(path, scene, overlay, o);
}

void write_state(JsonWriter& w, const multirep::MultiGraph& g, const JointState& s) {
  w.begin_object().field("rep", multirep::to_string(s.rep));
  const Eigen::Vector3d p = g.anchor_point(s);
  w.key("point").begin_array().value(p.x()).value(p.y()).value(p.z()).end_array();
  switch (s.rep) {
    case Rep::Bipedal:
      for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
        const footstep::FootPose& fp = s.bipedal.foot(f);
        w.key(footstep::to_string(f)).begin_array().value(fp.x).value(fp.y).value(fp.z).value(fp.yaw).end_array();
      }
      break;
    case Rep::Ladder:
      w.field("ladder", g.scene().ladders.at(s.ladder).name).field("contacts", ladder::to_string(s.climb));
      w.key("contact_points").begin_array();  // where each limb holds, in the world (the 3D viewer draws them)
      for (const ladder::Limb l : ladder::kAllLimbs) {
        const Eigen::Vector3d c = g.ladder(s.ladder).space().contact_point(l, s.climb[l]);
        w.begin_object().field("limb", ladder::short_name(l)).field("arm", ladder::is_arm(l));
        w.key("point").begin_array().value(c.x()).value(c.y()).value(c.z()).end_array().end_object();
      }
      w.end_array();
      break;
    case Rep::Crawl: {
      const crawl::CrawlPose& c = s.crawl.pose;
      w.key("com").begin_array().value(c.x).value(c.y).value(c.z).value(c.yaw).end_array();
      break;
    }
  }
  w.end_object();
}

/// The "adaptive" object of a run's JSON (null: --no-track).
void write_adaptive(JsonWriter& w, const MultiRun& run) {
  if (!run.adaptive) {
    w.value(std::nan(""));
    return;
  }
  const adaptive::AdaptiveResult& a = *run.adaptive;
  const auto u = [](std::size_t n) { return static_cast<std::uint64_t>(n); };
  w.begin_object().field("status", adaptive::to_string(a.status)).field("message", a.message);
  w.field("seconds", a.seconds).field("plan_seconds", a.plan_seconds).field("track_seconds", a.track_seconds);
  w.key("iterations").begin_array();
  for (std::size_t i = 0; i < a.iterations.size(); ++i) {
    const adaptive::AdaptiveIteration& it = a.iterations[i];
    const bool last = i + 1 == a.iterations.size();
    const MultiPlanReport& p = last ? run.report : it.plan;
    const std::optional<RunTracking>& t = last ? run.tracking : it.tracking;
    const bool solved = p.status == footstep::PlanStatus::Solved;
    w.begin_object().field("plan_status", footstep::to_string(p.status)).field("plan_message", p.message);
    w.field("cost", solved ? p.cost : std::nan("")).field("route", p.route);
    w.field("expansions", p.search.expansions).field("plan_seconds", p.plan_seconds);
    w.field("tracking_status", t ? t->status : std::string()).field("tracking_message", t ? t->message : "");
    w.field("tracking_seconds", t ? t->seconds : 0.0).field("tracking_expansions", t ? t->expansions : 0);
    w.field("ad_cost", it.ad_cost);
    w.key("failure");
    if (it.failure) {
      w.begin_object().field("segment", u(it.failure->segment)).field("from", u(it.failure->from));
      w.field("to", u(it.failure->to)).field("message", it.failure->message).end_object();
    } else {
      w.value(std::nan(""));
    }
    w.field("region_change", it.region_change);
    w.key("region_checks").begin_object().field("checked", it.region_checks.checked);
    w.field("kept", it.region_checks.kept).field("cached", it.region_checks.cached);
    w.field("seconds", it.region_checks.seconds).end_object();
    w.end_object();
  }
  w.end_array().key("regions").begin_array();
  for (const adaptive::Region& g : a.regions) {
    w.begin_object().key("center").begin_array().value(g.center.x()).value(g.center.y()).value(g.center.z());
    w.end_array().field("radius", g.radius).field("iteration", u(g.iteration)).field("reason", g.reason);
    w.end_object();
  }
  w.end_array().end_object();
}

void write_run(JsonWriter& w, const multirep::MultiGraph& g, std::size_t index, const MultiRun& run,
               const std::vector<std::string>& joint_names) {
  const MultiPlanReport& r = run.report;
  const bool solved = r.status == footstep::PlanStatus::Solved;
  w.begin_object().field("run", static_cast<std::uint64_t>(index));
  w.key("start").begin_object().field("x", run.start.x).field("y", run.start.y).field("z", run.start.z);
  w.field("yaw", run.start.yaw).field("redrawn", run.start.redrawn).end_object();
  w.field("status", footstep::to_string(r.status)).field("message", r.message);
  w.field("cost", solved ? r.cost : std::nan("")).field("bound", r.bound).field("start_h", r.start_h);
  w.field("route", r.route).field("expansions", r.search.expansions).field("generated", r.search.generated);
  w.field("seconds", r.plan_seconds).field("field_seconds", r.field_seconds);
  w.field("threads_used", r.search.threads_used).field("peak_concurrency", r.search.peak_concurrency);
  w.key("segments").begin_array();
  for (const multirep::Segment& s : r.segments) {
    w.begin_object().field("rep", multirep::to_string(s.rep)).field("element", s.element);
    w.field("first", static_cast<std::uint64_t>(s.first)).field("last", static_cast<std::uint64_t>(s.last));
    w.field("cost", s.cost).field("executable", s.executable).end_object();
  }
  w.end_array().key("transitions").begin_array();
  for (const multirep::TransitionRecord& t : r.transitions) {
    w.begin_object().field("kind", multirep::to_string(t.kind)).field("portal", t.portal);
    w.field("from", static_cast<std::uint64_t>(t.from)).field("cost", t.cost).end_object();
  }
  w.end_array().key("states").begin_array();
  if (solved)
    for (const JointState& s : r.states) write_state(w, g, s);
  w.end_array();
  write_queues(w, r.search, false);
  w.key("tracking");
  write_tracking(w, run.tracking, r, joint_names);
  w.key("adaptive");
  write_adaptive(w, run);
  w.end_object();
}

/// "wastar (joint anchor), w 100, threads 1" or "mrmha, sharing always, ...".
std::string planner_text(const PlannerConfig& c) {
  std::string text = c.describe();
  if (c.kind == PlannerKind::AStar || c.kind == PlannerKind::WeightedAStar)
    text.insert(to_string(c.kind).size(), " (joint anchor)");
  return text;
}

void print_header(const PlanSetup& setup, const HumanoidInputs& in, const multirep::MultiPlanner& planner,
                  const Starts& starts) {
  const world::Goal& goal = footstep::find_goal(in.scene, setup.goal);
  print_scene_and_robot(in);
  std::printf("representations bipedal, ladder (%zu), crawl (%s); route fields %.2f s\n",
              planner.graph().ladder_count(), planner.graph().has_crawl() ? "yes" : "no scene passage",
              planner.route_seconds());
  for (const std::string& l : planner.graph().portal_log()) std::printf("portal       %s\n", l.c_str());
  const heuristics::WalkFieldOptions wf = footstep::walk_field_options(planner.graph().bipedal());
  std::printf("walk field   headroom %.2f m (from the robot's body), clearance %.2f m up to %.2f m, %.2f m above\n",
              wf.headroom, wf.clearance, wf.knee_height, wf.body_clearance);
  std::printf("planner      %s\n", planner_text(setup.search).c_str());
  std::printf("goal         '%s' at (%.3f, %.3f, %.3f), yaw %.3f\n", goal.name.c_str(), goal.pose.x, goal.pose.y,
              goal.pose.z, goal.pose.yaw);
  if (starts.starts.size() > 1) {
    std::printf("starts       %zu random, seed %llu; %d invalid draws redrawn, %zu never valid\n\n",
                starts.starts.size(), static_cast<unsigned long long>(setup.seed), starts.redrawn, starts.never_valid);
    if (!setup.quiet)
      std::printf("%4s %8s %8s %7s %-16s %9s %10s %9s  %-24s%s\n", "run", "x", "y", "yaw", "status", "cost",
                  "expansions", "plan ms", "route", setup.track ? " adaptive         track s  it" : "");
  }
  std::fflush(stdout);
}

std::vector<MultiRun> run_plans(const PlanSetup& setup, multirep::MultiPlanner& planner,
                                const std::vector<Start>& starts) {
  std::vector<MultiRun> runs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    auto q = make_request<multirep::MultiPlanRequest>(setup.goal, starts[i], setup.search, setup.budget);
    q.record_expansions = i == 0 && (setup.svg || setup.html);
    MultiRun run{starts[i], {}, std::nullopt, std::nullopt};
    if (setup.track) {  // both phases in the adaptive-dimensionality loop (Fig. 2.2)
      adaptive::AdaptiveRequest a;
      a.plan = q;
      a.track = track_request(setup);
      a.track_concurrency = setup.track_threads;
      a.params = setup.adaptive;
      adaptive::AdaptiveResult ad = adaptive::adaptive_plan(planner, a);
      run.report = std::move(ad.iterations.back().plan);
      run.tracking = std::move(ad.iterations.back().tracking);
      run.adaptive = std::move(ad);
    } else {
      run.report = planner.plan(q);
    }
    const MultiPlanReport& p = run.report;
    if (setup.text() && starts.size() > 1 && !setup.quiet) {
      std::printf("%4zu %8.3f %8.3f %7.3f %-16s %9.3f %10llu %9.1f  %-24s", i, run.start.x, run.start.y, run.start.yaw,
                  footstep::to_string(p.status), run.solved() ? p.cost : std::nan(""),
                  static_cast<unsigned long long>(p.search.expansions), p.plan_seconds * 1e3,
                  run.solved() ? p.route.c_str() : "-");
      if (run.adaptive)
        std::printf(" %-16s %7.3f %3zu", adaptive::to_string(run.adaptive->status), run.adaptive->track_seconds,
                    run.adaptive->iterations.size());
      std::printf("\n");
      std::fflush(stdout);
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

void print_transition(const multirep::TransitionRecord& tr) {
  std::printf("  %-8s %-28s %6zu %6zu %9.3f\n", "->",
              (std::string(multirep::to_string(tr.kind)) + " " + tr.portal).c_str(), tr.from, tr.from + 1, tr.cost);
}

/// The segments of a solved plan with the transitions between them.
void print_segments(const MultiPlanReport& p) {
  std::printf("  %-8s %-28s %6s %6s %9s %s\n", "rep", "element", "first", "last", "cost", "executable");
  std::size_t t = 0;
  for (const multirep::Segment& s : p.segments) {
    while (t < p.transitions.size() && p.transitions[t].from <= s.first) print_transition(p.transitions[t++]);
    std::printf("  %-8s %-28s %6zu %6zu %9.3f %s\n", multirep::to_string(s.rep), s.element.c_str(), s.first, s.last,
                s.cost, s.executable ? "yes" : "no (tracking)");
  }
  for (; t < p.transitions.size(); ++t) print_transition(p.transitions[t]);
}

/// The adaptive-dimensionality loop: its outcome, one line per iteration, the regions.
void print_adaptive(const MultiRun& run) {
  const adaptive::AdaptiveResult& a = *run.adaptive;
  std::printf("adaptive     %s after %zu iteration%s, %zu region%s%s%s\n", adaptive::to_string(a.status),
              a.iterations.size(), a.iterations.size() == 1 ? "" : "s", a.regions.size(),
              a.regions.size() == 1 ? "" : "s", a.message.empty() ? "" : ": ", a.message.c_str());
  for (std::size_t i = 0; i < a.iterations.size(); ++i) {
    const adaptive::AdaptiveIteration& it = a.iterations[i];
    const bool last = i + 1 == a.iterations.size();
    const MultiPlanReport& p = last ? run.report : it.plan;
    const std::optional<RunTracking>& t = last ? run.tracking : it.tracking;
    std::printf("  iteration %zu: plan %s", i + 1, footstep::to_string(p.status));
    if (p.status == footstep::PlanStatus::Solved) std::printf(" (cost %.3f, route %s)", p.cost, p.route.c_str());
    std::printf(", %llu expansions, %.3f s", static_cast<unsigned long long>(p.search.expansions), p.plan_seconds);
    if (it.region_checks.checked + it.region_checks.cached > 0)
      std::printf(" (region edge checks %llu, %llu kept, %llu cached, %.3f s)",
                  static_cast<unsigned long long>(it.region_checks.checked),
                  static_cast<unsigned long long>(it.region_checks.kept),
                  static_cast<unsigned long long>(it.region_checks.cached), it.region_checks.seconds);
    if (t) std::printf("; tracking %s, %.3f s", t->status.c_str(), t->seconds);
    if (std::isfinite(it.ad_cost)) std::printf(", c_ad %.3f", it.ad_cost);
    std::printf("\n");
    if (!it.region_change.empty()) std::printf("    %s\n", it.region_change.c_str());
  }
}

void print_single(const MultiRun& run, const MultiLift& lifted, bool quiet) {
  const MultiPlanReport& p = run.report;
  std::printf("start        (%.3f, %.3f, %.3f), yaw %.3f\n", run.start.x, run.start.y, run.start.z, run.start.yaw);
  std::printf("status       %s\n", footstep::to_string(p.status));
  if (!p.message.empty()) std::printf("message      %s\n", p.message.c_str());
  if (run.solved()) {
    std::printf("route        %s\n", p.route.c_str());
    std::printf("segments     %zu, transitions %zu, states %zu\n", p.segments.size(), p.transitions.size(),
                p.states.size());
    if (!quiet) print_segments(p);
    std::printf("total cost   %.4f\n", p.cost);
  }
  if (std::isfinite(p.bound) && p.bound > 0.0)
    std::printf("bound        %.6g (proven: cost <= bound x optimal)\n", p.bound);
  std::printf("expansions   %llu\n", static_cast<unsigned long long>(p.search.expansions));
  std::printf("plan time    %.3f s (goal fields %.3f s)\n", p.plan_seconds, p.field_seconds);
  print_queues(p.search);
  std::printf("threads      %u used, peak concurrency %u\n", p.search.threads_used, p.search.peak_concurrency);
  if (run.solved())
    std::printf("full body    %zu/%zu states lift collision-free and stable (exact mode)%s%s\n", lifted.ok,
                lifted.total, lifted.first_failure.empty() ? "" : "; first failure: ", lifted.first_failure.c_str());
  if (run.tracking) print_tracking(*run.tracking, p);
  if (run.adaptive) {
    print_adaptive(run);
    std::printf("total time   %.3f s (planning %.3f s, tracking %.3f s; all iterations)\n", run.total_seconds(),
                run.adaptive->plan_seconds, run.adaptive->track_seconds);
  }
}

/// The solved runs' numbers and the count of each route.
struct MultiSummary {
  std::size_t solved = 0;
  std::size_t complete = 0;  // solved and tracked (or the phase not run)
  std::size_t tracked_runs = 0;
  std::map<std::string, std::size_t> routes;
  std::vector<double> ms, exps, track_s, total_s;
};

MultiSummary summarise(const std::vector<MultiRun>& runs) {
  MultiSummary s;
  for (const MultiRun& r : runs) {
    if (!r.solved()) continue;
    ++s.solved;
    ++s.routes[r.report.route];
    s.ms.push_back(r.report.plan_seconds * 1e3);
    s.exps.push_back(static_cast<double>(r.report.search.expansions));
    if (r.complete()) ++s.complete;
    if (r.tracking) {
      ++s.tracked_runs;
      if (r.tracking->ok()) {
        s.track_s.push_back(r.tracking->seconds);
        s.total_s.push_back(r.total_seconds());
      }
    }
  }
  return s;
}

void print_summary(const std::vector<MultiRun>& runs, const MultiSummary& s) {
  std::printf("\nsolved       %zu/%zu\n", s.solved, runs.size());
  if (s.solved == 0) return;
  std::printf("plan time    median %.1f ms, mean %.1f ms (solved runs)\n", median(s.ms), mean(s.ms));
  std::printf("expansions   median %.0f, mean %.1f (solved runs)\n", median(s.exps), mean(s.exps));
  for (const auto& [route, n] : s.routes) std::printf("route        %-24s %zu\n", route.c_str(), n);
  if (s.tracked_runs > 0) {
    std::printf("tracked      %zu/%zu solved runs (status tracked or partial, every motion validated)\n",
                s.track_s.size(), s.tracked_runs);
    if (!s.track_s.empty())
      std::printf("total time   median %.3f s (tracking median %.3f s; tracked runs)\n", median(s.total_s),
                  median(s.track_s));
  }
}

/// The plan document (docs/plan.md, "JSON"), to `os`.
void write_json(std::ostream& os, const PlanSetup& setup, const HumanoidInputs& in, const multirep::MultiGraph& g,
                const std::vector<MultiRun>& runs, const MultiSummary& s) {
  JsonWriter w(os);
  w.begin_object().field("scene", in.scene.file).field("scene_digest", in.scene_digest);
  w.field("goal", setup.goal).field("robot", in.robot_file);
  w.field("representations", "all").field("footsteps", in.steps_text());
  write_planner_fields(w, setup);
  w.key("sole").begin_array();  // the sole polygon in the foot frame (x, y)
  for (const Eigen::Vector2d& p : g.bipedal().volumes().sole) w.begin_array().value(p.x()).value(p.y()).end_array();
  w.end_array().key("crawl_body");  // the crawling posture's body box in its COM frame (null: no crawl)
  if (g.has_crawl()) {
    const crawl::CrawlPosture& c = g.posture();
    w.begin_object().key("min").begin_array().value(c.body_min.x()).value(c.body_min.y()).value(c.body_min.z());
    w.end_array().key("max").begin_array().value(c.body_max.x()).value(c.body_max.y()).value(c.body_max.z());
    w.end_array().end_object();
  } else {
    w.value(std::nan(""));
  }
  w.key("portals").begin_array();
  for (const std::string& l : g.portal_log()) w.value(l);
  w.end_array().key("runs").begin_array();
  const std::vector<std::string> names = g.robot().model().dof_names();
  for (std::size_t i = 0; i < runs.size(); ++i) write_run(w, g, i, runs[i], names);
  w.end_array().key("summary").begin_object();
  w.field("runs", static_cast<std::uint64_t>(runs.size())).field("solved", static_cast<std::uint64_t>(s.solved));
  w.field("median_ms", median(s.ms)).field("mean_ms", mean(s.ms));
  w.field("median_expansions", median(s.exps)).field("mean_expansions", mean(s.exps));
  w.field("tracked_runs", static_cast<std::uint64_t>(s.tracked_runs));
  w.field("tracked", static_cast<std::uint64_t>(s.track_s.size()));
  w.field("median_track_seconds", median(s.track_s)).field("median_total_seconds", median(s.total_s));
  w.key("routes").begin_object();
  for (const auto& [route, n] : s.routes) w.field(route, static_cast<std::uint64_t>(n));
  w.end_object().end_object().end_object();
  os << "\n";
}

void write_json(const PlanSetup& setup, const HumanoidInputs& in, const multirep::MultiGraph& g,
                const std::vector<MultiRun>& runs, const MultiSummary& s) {
  OutputStream out(*setup.json == "-" ? std::nullopt : setup.json);
  write_json(out.stream(), setup, in, g, runs, s);
  out.commit();
}

/// The 3D page of the first run: its plan document (the JSON above) through the viewer, as `mrmha view` of
/// the JSON would make it, plus the expanded states (not in the JSON).
void write_html(const PlanSetup& setup, const HumanoidInputs& in, const multirep::MultiGraph& g,
                const std::vector<MultiRun>& runs, const MultiSummary& s) {
  std::ostringstream text;
  write_json(text, setup, in, g, runs, s);
  const nlohmann::json doc = nlohmann::json::parse(text.str());
  ViewerInput v;
  v.scene = &in.scene;
  v.robot = &g.robot().model();
  v.plan = &doc;
  v.expanded = thin_points(runs.front().report.expanded, kMaxDrawnExpansions);
  v.expanded_total = runs.front().report.expanded.size();
  const ViewerSummary done = write_viewer_html(*setup.html, v, setup.viewer_scripts);
  if (setup.text()) std::printf("html         %s (%s)\n", setup.html->c_str(), done.text().c_str());
}

}  // namespace

int plan_multi(const PlanSetup& setup, const HumanoidInputs& in) {
  multirep::MultiPlanner planner = make_multi_planner(in, setup.budget.time_limit, "--time-limit");
  const Starts starts = plan_starts(setup, in.scene, [&](const Start& s) {
    return planner.graph().add_start(s.x, s.y, s.z, s.yaw).status == footstep::StartStatus::Ok;
  });
  if (setup.text()) print_header(setup, in, planner, starts);
  const std::vector<MultiRun> runs = run_plans(setup, planner, starts.starts);
  if (setup.text() && !runs.empty() && runs.front().report.status != footstep::PlanStatus::Timeout) {
    // The goal's fields are cached by now (built by the first plan).
    const multirep::JointGoalFields& f = planner.fields(setup.goal);
    if (f.heading) {
      const heuristics::HeadingField& h = *f.heading;
      std::printf(
          "heading field %.2f m x %d headings on the floor at z %.2f: %zu nodes (%zu free, %zu reach the goal), "
          "%.1f MB (%.1f MB while built), built in %.3f s\n",
          h.resolution(), h.options().headings, h.floor_z(), h.node_count(), h.free_count(), h.reachable_count(),
          static_cast<double>(h.memory_bytes()) / 1e6, static_cast<double>(h.build_peak_bytes()) / 1e6,
          h.build_seconds());
    }
  }
  MultiLift lifted;
  if (runs.size() == 1 && runs.front().solved()) lifted = lift_all(planner.graph(), runs.front().report);
  if (setup.text() && runs.size() == 1) print_single(runs.front(), lifted, setup.quiet);
  const MultiSummary summary = summarise(runs);
  if (setup.text() && runs.size() > 1) print_summary(runs, summary);
  OutputBatch outputs;  // one failed output does not prevent the other
  if (setup.svg) {
    outputs.attempt([&] {
      write_svg(*setup.svg, in.scene, planner.graph(), runs.front(), setup.ppm, lifted);
      if (setup.text()) std::printf("svg          %s\n", setup.svg->c_str());
    });
  }
  if (setup.json) outputs.attempt([&] { write_json(setup, in, planner.graph(), runs, summary); });
  if (setup.html) outputs.attempt([&] { write_html(setup, in, planner.graph(), runs, summary); });
  outputs.finish();
  if (summary.solved != runs.size()) return 3;
  return summary.complete == runs.size() ? 0 : 4;
}

}  // namespace mrmha::cli
