#include "plan_track.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/fullbody/tunnel.h"
#include "mrmha/macro/snap.h"

#include "macro_actions.h"
#include "trajectory_output.h"

namespace mrmha::cli {
namespace {

using fullbody::SegmentMotion;
using fullbody::TrackStatus;

/// Robots drawn per tracked segment in the plan's SVG.
constexpr std::size_t kRobotsPerSegment = 3;

/// The tracking outcome of segment k, when it was tracked (nullptr: a ladder or crawl segment).
struct Found {
  const ChainTracking* chain = nullptr;
  std::size_t at = 0;
};
Found find_segment(const RunTracking& t, std::size_t k) {
  for (const ChainTracking& c : t.chains)
    for (std::size_t j = 0; j < c.segments.size(); ++j)
      if (c.segments[j] == k) return {&c, j};
  return {};
}

/// The ladder segment k's full-body motion, when the phase ran its model (nullptr: none).
const adaptive::LadderTracking* find_ladder(const RunTracking& t, std::size_t k) {
  for (const adaptive::LadderTracking& l : t.ladders)
    if (l.segment == k) return &l;
  return nullptr;
}

/// "tracked" (with its dismount), "climbed" (mount and climb, no dismount), "not_tracked".
const char* ladder_status(const adaptive::LadderTracking& l) {
  return !l.tracked ? "not_tracked" : l.dismount ? "tracked" : "climbed";
}

/// The crawl segment k's full-body motion, when the phase ran its model (nullptr: none).
const adaptive::CrawlTracking* find_crawl(const RunTracking& t, std::size_t k) {
  for (const adaptive::CrawlTracking& c : t.crawls)
    if (c.segment == k) return &c;
  return nullptr;
}

/// "tracked" (with its transitions), "crawled" (the crawl, no transitions), "not_tracked".
const char* crawl_status(const adaptive::CrawlTracking& c) {
  return !c.tracked ? "not_tracked" : c.transitions ? "tracked" : "crawled";
}

std::string report_text(const std::optional<fullbody::TrajectoryReport>& r) {
  return r ? (r->ok() ? "ok" : std::to_string(r->violations.size()) + " violations") : "-";
}

}  // namespace

fullbody::TrackRequest track_request(const PlanSetup& setup) {
  fullbody::TrackRequest q;
  q.search.parallel.threads = setup.track_threads;
  q.max_expansions = setup.track_max_expansions;
  q.time_limit = setup.track_time_limit;
  q.window_max_expansions = setup.track_window_expansions;
  if (setup.macro) macro::add_macro_actions(q, setup.macro);
  return q;
}

void print_tracking(const RunTracking& t, const multirep::MultiPlanReport& r) {
  double cost = 0.0;
  std::size_t waypoints = 0;
  double duration = 0.0;
  for (const ChainTracking& c : t.chains) {
    cost += c.result.cost;
    waypoints += c.result.trajectory.waypoints.size();
    if (!c.result.trajectory.waypoints.empty()) duration += c.result.trajectory.waypoints.back().time;
  }
  for (const adaptive::LadderTracking& l : t.ladders) {
    if (!l.tracked) continue;
    cost += l.cost;
    waypoints += l.trajectory.waypoints.size();
    if (!l.trajectory.waypoints.empty()) duration += l.trajectory.waypoints.back().time;
  }
  for (const adaptive::CrawlTracking& c : t.crawls) {
    if (!c.tracked) continue;
    cost += c.cost;
    waypoints += c.trajectory.waypoints.size();
    if (!c.trajectory.waypoints.empty()) duration += c.trajectory.waypoints.back().time;
  }
  std::printf("tracking     %s in %.3f s, %llu expansions%s%s\n", t.status.c_str(), t.seconds,
              static_cast<unsigned long long>(t.expansions), t.message.empty() ? "" : ": ", t.message.c_str());
  std::printf("  %-7s %-8s %-24s %5s %-10s %-16s %8s %10s  %s\n", "segment", "rep", "element", "steps", "motion",
              "status", "seconds", "expansions", "validator");
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const multirep::Segment& s = r.segments[k];
    const Found f = find_segment(t, k);
    if (const adaptive::LadderTracking* l = find_ladder(t, k)) {
      std::printf("  %-7zu %-8s %-24s %5zu %-10s %-16s %8.3f %10d  %s\n", k, multirep::to_string(s.rep),
                  s.element.c_str(), s.last - s.first, "controller", ladder_status(*l), l->seconds, 0,
                  report_text(l->report).c_str());
      if (!l->tracked) std::printf("          %s\n", l->message.c_str());
      if (l->tracked && !l->dismount) std::printf("          no dismount: %s\n", l->dismount_message.c_str());
      if (l->report && !l->report->ok())
        std::printf("          validator %s\n", validator_text(*l->report, "            ").c_str());
      continue;
    }
    if (const adaptive::CrawlTracking* c = find_crawl(t, k)) {
      std::printf("  %-7zu %-8s %-24s %5zu %-10s %-16s %8.3f %10d  %s\n", k, multirep::to_string(s.rep),
                  s.element.c_str(), s.last - s.first, "controller", crawl_status(*c), c->seconds, 0,
                  report_text(c->report).c_str());
      if (!c->tracked) std::printf("          %s\n", c->message.c_str());
      if (c->tracked && !c->transitions) std::printf("          no transitions: %s\n", c->transition_message.c_str());
      if (c->report && !c->report->ok())
        std::printf("          validator %s\n", validator_text(*c->report, "            ").c_str());
      continue;
    }
    if (f.chain == nullptr) {
      const bool reached = s.rep != multirep::Rep::Bipedal;
      std::printf("  %-7zu %-8s %-24s %5zu %-10s %-16s\n", k, multirep::to_string(s.rep), s.element.c_str(),
                  s.last - s.first, reached ? "none" : "-", reached ? "not_built" : "not_run");
      continue;
    }
    const fullbody::SegmentTrack& st = f.chain->result.segments[f.at];
    const std::optional<fullbody::TrajectoryReport>& rep = f.chain->reports[f.at];
    std::printf("  %-7zu %-8s %-24s %5zu %-10s %-16s %8.3f %10llu  %s\n", k, multirep::to_string(s.rep),
                s.element.c_str(), s.last - s.first, fullbody::to_string(st.motion),
                fullbody::to_string(st.result.status), st.seconds,
                static_cast<unsigned long long>(st.result.search.expansions),
                rep ? (rep->ok() ? "ok" : std::to_string(rep->violations.size()) + " violations").c_str() : "-");
    for (const std::string& why : st.result.controller_failures)
      std::printf("          searched in full body: the controller model cannot execute %s\n", why.c_str());
    if (!st.controller_message.empty())
      std::printf("          the controller model failed, so it was tracked: %s\n", st.controller_message.c_str());
    if (st.restarted) std::printf("          made again from the previous segment's end (the join failed)\n");
    if (const MacroUse u = macro_use(st.result); u.used)
      std::printf("          macro-actions: pursuit queue %llu expansions, %s\n",
                  static_cast<unsigned long long>(u.pursuit_expansions),
                  st.result.status == TrackStatus::Tracked
                      ? (std::to_string(u.snap_edges) + " snap edges in the motion").c_str()
                      : "no motion");
    if (st.result.status != TrackStatus::Tracked && !st.result.message.empty())
      std::printf("          %s\n", st.result.message.c_str());
    if (rep && !rep->ok()) std::printf("          validator %s\n", validator_text(*rep, "            ").c_str());
  }
  if (waypoints > 0)
    std::printf("trajectory   %zu waypoints, %.2f s of motion, cost %.4f (full body)\n", waypoints, duration, cost);
}

void write_tracking(JsonWriter& w, const std::optional<RunTracking>& t, const multirep::MultiPlanReport& r,
                    const std::vector<std::string>& joint_names) {
  if (!t) {
    w.value(std::nan(""));  // null: --no-track, or the plan not solved
    return;
  }
  const auto u = [](std::size_t n) { return static_cast<std::uint64_t>(n); };
  w.begin_object().field("status", t->status).field("message", t->message).field("seconds", t->seconds);
  w.field("expansions", t->expansions).key("segments").begin_array();
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const Found f = find_segment(*t, k);
    w.begin_object().field("segment", u(k));
    if (const adaptive::LadderTracking* l = find_ladder(*t, k)) {
      w.field("motion", "controller").field("status", ladder_status(*l)).field("message", l->message);
      w.field("dismount", l->dismount).field("dismount_message", l->dismount_message);
      w.field("seconds", l->seconds).field("samples", u(l->samples));
      w.field("cost", l->tracked ? l->cost : std::nan("")).field("waypoints", u(l->trajectory.waypoints.size()));
      w.key("validator");
      write_validator(w, l->report);
      w.end_object();
      continue;
    }
    if (const adaptive::CrawlTracking* c = find_crawl(*t, k)) {
      w.field("motion", "controller").field("status", crawl_status(*c)).field("message", c->message);
      w.field("transitions", c->transitions).field("transition_message", c->transition_message);
      w.field("seconds", c->seconds).field("samples", u(c->samples));
      w.field("cost", c->tracked ? c->cost : std::nan("")).field("waypoints", u(c->trajectory.waypoints.size()));
      w.key("validator");
      write_validator(w, c->report);
      w.end_object();
      continue;
    }
    if (f.chain == nullptr) {
      w.field("motion", "none").field("status", r.segments[k].rep != multirep::Rep::Bipedal ? "not_built" : "not_run");
      w.end_object();
      continue;
    }
    const fullbody::SegmentTrack& st = f.chain->result.segments[f.at];
    const fullbody::TrackResult& tr = st.result;
    w.field("motion", fullbody::to_string(st.motion)).field("status", fullbody::to_string(tr.status));
    w.field("message", tr.message).field("controller_message", st.controller_message);
    w.field("seconds", st.seconds).field("expansions", tr.search.expansions);
    w.field("cost", tr.status == TrackStatus::Tracked ? tr.cost : std::nan("")).field("bound", tr.bound);
    w.field("join_waypoints", u(st.join_waypoints)).field("restarted", st.restarted);
    w.key("macro_actions");  // null: its searches ran without them (or none ran)
    if (const MacroUse m = macro_use(tr); m.used)
      w.begin_object()
          .field("pursuit_expansions", m.pursuit_expansions)
          .field("snap_edges", u(m.snap_edges))
          .end_object();
    else
      w.value(std::nan(""));
    w.key("controller_failures").begin_array();
    for (const std::string& why : tr.controller_failures) w.value(why);
    w.end_array();
    w.field("chain", u(static_cast<std::size_t>(f.chain - t->chains.data())));
    if (f.chain->result.tracked) {  // its waypoints in the chain's trajectory: first_waypoint, then waypoints - 1
      w.field("first_waypoint", u(f.chain->result.first_waypoint[f.at]));
      w.field("waypoints", u(tr.trajectory.waypoints.size()));
    }
    w.key("validator");
    write_validator(w, f.chain->reports[f.at]);
    w.end_object();
  }
  // The whole motion of each chain of consecutive bipedal segments (one chain unless a ladder or crawl segment
  // lies between): the segments' trajectories stitched, times continuous.
  w.end_array().key("chains").begin_array();
  for (const ChainTracking& c : t->chains) {
    w.begin_object().key("segments").begin_array();
    for (const std::size_t k : c.segments) w.value(u(k));
    w.end_array().field("tracked", c.result.tracked).field("cost", c.result.tracked ? c.result.cost : std::nan(""));
    w.key("trajectory");
    if (c.result.tracked)
      write_trajectory(w, c.result.trajectory, c.result.edge_kinds, c.result.edge_costs, joint_names);
    else
      w.value(std::nan(""));
    w.end_object();
  }
  // The ladder segments' motions (the ladder controller's model): from the chain before's last waypoint
  // (excluded) to the chain after's first (included), or to the last ladder state without the dismount.
  w.end_array().key("ladders").begin_array();
  for (const adaptive::LadderTracking& l : t->ladders) {
    w.begin_object().field("segment", u(l.segment)).field("status", ladder_status(l)).key("trajectory");
    if (l.tracked)
      write_trajectory(w, l.trajectory, {}, {}, joint_names);
    else
      w.value(std::nan(""));
    w.end_object();
  }
  // The crawl segments' motions (the crawl controller's model): from the first crawl state's lift to the last's.
  w.end_array().key("crawls").begin_array();
  for (const adaptive::CrawlTracking& c : t->crawls) {
    w.begin_object().field("segment", u(c.segment)).field("status", crawl_status(c)).key("trajectory");
    if (c.tracked)
      write_trajectory(w, c.trajectory, {}, {}, joint_names);
    else
      w.value(std::nan(""));
    w.end_object();
  }
  w.end_array().end_object();
}

void draw_tracking(world::SvgOverlay& overlay, const robot::Robot& robot, const RunTracking& t) {
  for (const ChainTracking& c : t.chains) {
    if (!c.result.tracked) continue;
    for (const fullbody::SegmentTrack& st : c.result.segments)
      draw_motion(overlay, robot, st.result.trajectory.waypoints, kRobotsPerSegment);
  }
  for (const adaptive::LadderTracking& l : t.ladders)
    if (l.tracked) draw_motion(overlay, robot, l.trajectory.waypoints, kRobotsPerSegment);
  for (const adaptive::CrawlTracking& c : t.crawls)
    if (c.tracked) draw_motion(overlay, robot, c.trajectory.waypoints, kRobotsPerSegment);
}

}  // namespace mrmha::cli
