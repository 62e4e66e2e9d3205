#include "mrmha/fullbody/tracker.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "mrmha/engine/planner.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_observer.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {

void use_distance_field(const world::World& world, TrackRequest& request) {
  if (!request.distance_field || request.graph.field != nullptr) return;
  try {
    request.graph.field = &world.field();
  } catch (const std::invalid_argument&) {
    // A grid above DistanceFieldOptions::max_cells: no field, the checks go to exact mode directly.
  }
}

using footstep::Foot;

const char* to_string(TrackStatus s) noexcept {
  switch (s) {
    case TrackStatus::Tracked: return "tracked";
    case TrackStatus::TunnelExhausted: return "tunnel_exhausted";
    case TrackStatus::Timeout: return "timeout";
    case TrackStatus::ExpansionLimit: return "expansion_limit";
    case TrackStatus::Cancelled: return "cancelled";
    case TrackStatus::InvalidStart: return "invalid_start";
  }
  return "?";
}

const char* to_string(SegmentMotion m) noexcept { return m == SegmentMotion::Controller ? "controller" : "tracked"; }

PlannerConfig default_tracking_search() {
  PlannerConfig c = PlannerConfig::defaults(PlannerKind::MrMha);
  c.w1 = 10.0;
  c.w2 = 100.0;
  // One expansion at a time, its candidates (IK, collision checks) on every thread: a tracking expansion has
  // 40-90 costly candidates, and expanding other queues' states at once was measured to cost more expansions
  // than the second core saves (docs/fullbody.md).
  c.parallel.expansions_in_flight = 1;
  return c;
}

namespace {

/// The expansions a window may use: what the segment has left, capped by window_max_expansions.
std::uint64_t window_budget(const TrackRequest& req, std::uint64_t left) {
  return req.window_max_expansions == 0 ? left : std::min(left, req.window_max_expansions);
}

std::string txt(double v) { return world::fixed_text(v, 3); }
double seconds_from(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void validate_request(const TrackRequest& r) {
  r.search.validate();
  r.graph.validate();
  if (std::isnan(r.time_limit) || r.time_limit <= 0.0)
    throw std::invalid_argument("track: time_limit must be > 0 seconds (or +infinity), got " + txt(r.time_limit));
  for (const double v : {r.base_speed, r.foot_speed, r.joint_speed})
    if (!std::isfinite(v) || v <= 0.0) throw std::invalid_argument("track: speeds must be finite and > 0");
  if (!std::isfinite(r.min_dt) || r.min_dt <= 0.0) throw std::invalid_argument("track: min_dt must be finite and > 0");
  if (r.heuristics.empty()) throw std::invalid_argument("track: no inadmissible heuristics");
}

PrimitiveKind edge_kind(const PackedBody& a, const PackedBody& b) {
  if (a.swinging != b.swinging) return a.swinging != 0 ? PrimitiveKind::Make : PrimitiveKind::Break;
  if (a.base != b.base) return PrimitiveKind::Base;
  int changed = 0;
  for (std::size_t i = 0; i < a.joints.size(); ++i) changed += a.joints[i] != b.joints[i] ? 1 : 0;
  return changed == 1 ? PrimitiveKind::Joint : PrimitiveKind::Swing;
}

/// The request and a segment's tunnel (std::invalid_argument, `what` naming the caller).
void validate_inputs(const TrackRequest& req, const Tunnel& tunnel, const char* what) {
  validate_request(req);
  tunnel.params.validate();
  if (tunnel.steps() == 0 || tunnel.stances.size() != tunnel.steps() + 1)
    throw std::invalid_argument(std::string(what) +
                                ": the tunnel needs stances 0..n and one moving foot per step, n >= 1");
}

/// The time stamp of `next` after `prev`: the longest of base travel / base_speed, foot travel / foot_speed
/// (`foot`: the larger of the soles' displacements, 0 when both feet stay) and the largest joint change /
/// joint_speed, at least min_dt (TrackRequest).
double step_time(const TrackRequest& req, const Waypoint& prev, const robot::Configuration& next, double foot = 0.0) {
  const double base = (next.base.translation() - prev.q.base.translation()).norm();
  const double joint = (next.joints - prev.q.joints).cwiseAbs().maxCoeff();
  return prev.time + std::max({base / req.base_speed, foot / req.foot_speed, joint / req.joint_speed, req.min_dt});
}

/// Appends a double-support transfer at `stance` (FullBodyGraph::transfer: the waypoints after the trajectory's
/// last, which is where it starts) to r: time stamps, edge kinds and costs. Returns the waypoints appended.
std::size_t append_transfer(TrackResult& r, FullBodyGraph::Transfer&& t, std::size_t stance, const TrackRequest& req) {
  for (std::size_t i = 0; i < t.waypoints.size(); ++i) {
    Waypoint wp;
    wp.time = step_time(req, r.trajectory.waypoints.back(), t.waypoints[i]);  // the feet stay
    wp.q = std::move(t.waypoints[i]);
    wp.stance = stance;
    r.trajectory.waypoints.push_back(std::move(wp));
    r.edge_kinds.push_back(PrimitiveKind::Transfer);
    r.edge_costs.push_back(t.costs[i]);
    r.cost += t.costs[i];
  }
  return t.waypoints.size();
}

/// Stance 0 of `tunnel` lifted in exact mode with the tracking phase's stability margin (track_segment and
/// execute_segment start there; a later window or step starts from a fresh lift of its stance).
footstep::LiftOptions exact_lift_options(const TrackRequest& req) {
  footstep::LiftOptions lo;
  lo.mode = robot::CollisionMode::Exact;
  lo.stability_margin = req.graph.stability_margin + 0.005;
  return lo;
}

/// A segment's start: request.start when given, else stance 0 lifted (exact mode; with the tracking posture
/// when `tracking`); nullopt, with r as invalid_start, when it does not lift.
std::optional<robot::Configuration> segment_start(TrackResult& r, const TrackRequest& req, const robot::Robot& robot,
                                                  const Tunnel& tunnel, robot::RobotContext& rc, bool tracking,
                                                  std::chrono::steady_clock::time_point t0) {
  if (req.start) return *req.start;
  const footstep::LiftResult lift =
      footstep::lift_stance(robot, tunnel.stances[0].left, tunnel.stances[0].right, rc, exact_lift_options(req));
  if (lift.ok()) return tracking ? with_tracking_posture(robot, lift.q) : lift.q;
  r.status = TrackStatus::InvalidStart;
  r.message =
      "stance 0 (plan state " + std::to_string(tunnel.plan_first) + ") does not lift to the full body: " + lift.message;
  r.setup_seconds = seconds_from(t0);
  return std::nullopt;
}

}  // namespace

namespace {

/// One search of the tracking phase over `tunnel` (a window of the segment) from configuration `q0` in
/// double support at its stance 0. Stances of the outcome are the window's; the caller offsets them.
struct WindowRun {
  SearchResult search;
  bool start_ok = false;
  std::string start_message;
  double start_h = 0.0;
  double setup_seconds = 0.0;
  double search_seconds = 0.0;
  std::vector<Waypoint> waypoints;  // solved: the path, time stamps from 0
  std::vector<PrimitiveKind> kinds;
  std::vector<double> costs;  // per edge between waypoints (a snap edge's motion: one per sub-edge)
  TrackedState last;          // solved: the goal state
  TrackedState furthest;      // not solved: X_end in the window
  std::string furthest_text;
  FullBodyGraph::Transfer transfer;  // from where the last window ended to the start (empty: none)
  std::string transfer_message;      // why there is none
};

WindowRun search_window(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
                        const robot::Configuration& q0, const robot::Configuration* arrived, const TrackRequest& req,
                        const Termination& term) {
  const auto t0 = std::chrono::steady_clock::now();
  WindowRun w;
  FullBodyGraph graph(world, robot, tunnel, req.graph);
  for (const ExtraCandidatesFactory& make : req.extra_candidates) graph.add_extra_candidates(make(graph, tunnel));
  FullBodyStart start = graph.add_start(q0);
  if (arrived != nullptr) {  // q0 is a fresh lift: reach it by a transfer, or start where the last window ended
    if (start.ok) {
      FullBodyGraph::Transfer t = graph.transfer(*arrived, start.q, &w.transfer_message);
      if (!t.waypoints.empty()) {
        w.transfer = std::move(t);
      } else {
        start = graph.add_start(*arrived);
      }
    } else {
      w.transfer_message = "the fresh lift fails: " + start.message;
      start = graph.add_start(*arrived);
    }
  }
  if (!start.ok) {
    w.start_message = start.message;
    w.setup_seconds = seconds_from(t0);
    return w;
  }
  w.start_ok = true;
  const FullBodyAnchor anchor(graph);
  const FullBodyFields fields(graph, req.heuristic);
  std::vector<std::unique_ptr<Heuristic>> owned;
  std::vector<const Heuristic*> list;
  for (const FullBodyHeuristicKind k : req.heuristics) {
    owned.push_back(std::make_unique<FullBodyHeuristic>(graph, fields, k));
    list.push_back(owned.back().get());
  }
  for (const ExtraHeuristicFactory& make : req.extra_heuristics) {
    owned.push_back(make(graph, tunnel));
    if (!owned.back()) throw std::invalid_argument("track: an extra heuristic factory made no heuristic");
    list.push_back(owned.back().get());
  }
  const HeuristicLists lists = HeuristicLists::single(anchor, list);
  w.start_h = anchor.evaluate(start.id);
  const std::unique_ptr<Planner> planner = make_planner(graph, lists, req.search);
  PredicateGoal goal([&graph](StateId s) { return graph.is_goal(s); }, "double support at the last stance");

  // X_end: the expanded state furthest along the tunnel (fewest events left, then the lowest anchor value).
  std::mutex furthest_mutex;
  StateId best = start.id;
  std::size_t best_events = tunnel.remaining_events(0, false);
  double best_h = w.start_h;
  CallbackObserver observer;
  observer.expand = [&](StateId s, std::size_t /*queue*/) {
    const PackedBody p = graph.lattice_point(s);
    const std::size_t e = tunnel.remaining_events(p.stance, p.swinging != 0);
    const double h = anchor.value(p.stance, p.swinging != 0, p.features);
    const std::lock_guard<std::mutex> lock(furthest_mutex);
    if (e < best_events || (e == best_events && h < best_h)) {
      best = s;
      best_events = e;
      best_h = h;
    }
  };
  planner->set_observer(&observer);
  w.setup_seconds = seconds_from(t0);
  const auto ts = std::chrono::steady_clock::now();
  w.search = planner->solve(Problem{start.id, &goal}, term);
  w.search_seconds = seconds_from(ts);

  if (w.search.solved()) {
    const std::vector<StateId>& path = w.search.path;
    double time = 0.0;
    PackedBody prev;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const PackedBody p = graph.lattice_point(path[i]);
      Waypoint wp;
      wp.q = graph.decode(p);
      wp.stance = p.stance;
      const bool sw = p.swinging != 0;
      const Foot mover = p.stance < tunnel.steps() ? tunnel.moving[p.stance] : Foot::Left;
      wp.left_contact = !(sw && mover == Foot::Left);
      wp.right_contact = !(sw && mover == Foot::Right);
      // A snap edge: its held motion's waypoints. (A lattice point that is a snap target whose motion fails was
      // reached by a primitive: an ordinary edge.)
      FullBodyGraph::Transfer m;
      if (i > 0 && graph.extra_edge(path[i - 1], path[i])) m = graph.extra_motion(path[i - 1], path[i]);
      if (!m.waypoints.empty()) {
        auto rc = robot.make_context();
        for (std::size_t k = 0; k < m.waypoints.size(); ++k) {
          Waypoint sub = wp;  // the phase's contacts
          if (k + 1 < m.waypoints.size()) sub.q = std::move(m.waypoints[k]);
          const Waypoint& before = w.waypoints.back();
          double foot = 0.0;
          for (const std::size_t f : {std::size_t{0}, std::size_t{1}}) {
            const std::size_t ee = graph.foot_effector(f == 0 ? Foot::Left : Foot::Right);
            foot = std::max(foot, (robot.end_effector_pose(sub.q, ee, *rc).translation() -
                                   robot.end_effector_pose(before.q, ee, *rc).translation())
                                      .norm());
          }
          time = step_time(req, before, sub.q, foot);
          sub.time = time;
          w.kinds.push_back(PrimitiveKind::Snap);
          w.costs.push_back(m.costs[k]);
          w.waypoints.push_back(std::move(sub));
        }
        prev = p;
        continue;
      }
      if (i > 0) {
        const robot::Configuration qa = graph.decode(prev);
        const double base = (wp.q.base.translation() - qa.base.translation()).norm();
        double foot = 0.0;
        for (const std::size_t f : {std::size_t{0}, std::size_t{1}})
          foot = std::max(foot, (p.features.soles[f].head<3>() - prev.features.soles[f].head<3>()).norm());
        const double joint = (wp.q.joints - qa.joints).cwiseAbs().maxCoeff();
        time += std::max({base / req.base_speed, foot / req.foot_speed, joint / req.joint_speed, req.min_dt});
        w.kinds.push_back(edge_kind(prev, p));
        w.costs.push_back(w.search.edge_costs.at(i - 1));
      }
      wp.time = time;
      w.waypoints.push_back(std::move(wp));
      prev = p;
    }
    const PackedBody last = graph.lattice_point(path.back());
    w.last = TrackedState{last.stance, false, graph.decode(last), 0};
    return w;
  }
  const PackedBody b = graph.lattice_point(best);
  w.furthest = TrackedState{b.stance, b.swinging != 0, graph.decode(b), best_events};
  w.furthest_text = graph.describe(best);
  return w;
}

/// Adds the statistics of one window's search to the segment's (expansions, generated, time, per queue, per
/// thread; the status is the last window's).
void accumulate(SearchResult& total, const SearchResult& w, bool first) {
  if (first) {
    total = w;
    total.path.clear();
    total.edge_costs.clear();
    return;
  }
  total.status = w.status;
  total.message = w.message;
  total.bound = std::max(total.bound, w.bound);
  total.expansions += w.expansions;
  total.generated += w.generated;
  total.seconds += w.seconds;
  for (std::size_t i = 0; i < std::min(total.queues.size(), w.queues.size()); ++i) {
    QueueStats& q = total.queues[i];
    q.expansions += w.queues[i].expansions;
    q.generated += w.queues[i].generated;
    q.insertions += w.queues[i].insertions;
    q.skipped_by_sharing += w.queues[i].skipped_by_sharing;
    q.seconds += w.queues[i].seconds;
  }
  for (std::size_t i = 0; i < std::min(total.representations.size(), w.representations.size()); ++i) {
    total.representations[i].expansions += w.representations[i].expansions;
    total.representations[i].generated += w.representations[i].generated;
  }
  if (total.thread_stats.size() < w.thread_stats.size()) total.thread_stats.resize(w.thread_stats.size());
  for (std::size_t i = 0; i < w.thread_stats.size(); ++i) {
    total.thread_stats[i].expansions += w.thread_stats[i].expansions;
    total.thread_stats[i].busy_seconds += w.thread_stats[i].busy_seconds;
  }
  total.threads_used = std::max(total.threads_used, w.threads_used);
  total.peak_concurrency = std::max(total.peak_concurrency, w.peak_concurrency);
  total.edge_parallel = total.edge_parallel || w.edge_parallel;
}

/// Appends a solved window starting at stance `first` to r: its transfer, then its path from the second
/// waypoint (the first is where the transfer ended, or r's last), stances and times offset.
void append_window(TrackResult& r, WindowRun& w, std::size_t first, const TrackRequest& req) {
  if (!w.transfer.waypoints.empty()) (void)append_transfer(r, std::move(w.transfer), first, req);
  const double t_offset = r.trajectory.waypoints.empty() ? 0.0 : r.trajectory.waypoints.back().time;
  for (std::size_t i = r.trajectory.waypoints.empty() ? 0 : 1; i < w.waypoints.size(); ++i) {
    Waypoint wp = std::move(w.waypoints[i]);
    wp.stance += first;
    wp.time += t_offset;
    r.trajectory.waypoints.push_back(std::move(wp));
  }
  r.edge_kinds.insert(r.edge_kinds.end(), w.kinds.begin(), w.kinds.end());
  r.edge_costs.insert(r.edge_costs.end(), w.costs.begin(), w.costs.end());
  r.cost += w.search.cost;
}

}  // namespace

TrackResult track_segment(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel_in,
                          const TrackRequest& req) {
  validate_inputs(req, tunnel_in, "track");
  const auto t0 = std::chrono::steady_clock::now();
  TrackResult r;

  // Every foothold once, exact: the contacts of any tracked motion are exactly these.
  const auto wctx = world.collision().make_context();
  for (std::size_t i = 0; i < tunnel_in.stances.size() && !r.blocked_stance; ++i) {
    for (const Foot f : {Foot::Left, Foot::Right}) {
      if (i > 0 && f != tunnel_in.moving[i - 1]) continue;
      const std::string why =
          foothold_problem(world, robot, f, tunnel_in.stances[i].foot(f), req.graph.sole_clearance, *wctx);
      if (!why.empty()) {
        r.blocked_stance = i;
        r.message = "plan state " + std::to_string(tunnel_in.plan_first + i) + " (stance " + std::to_string(i) +
                    "): the " + footstep::to_string(f) + " foothold cannot hold the foot: " + why;
        break;
      }
    }
  }
  if (r.blocked_stance && *r.blocked_stance == 0) {
    r.status = TrackStatus::InvalidStart;
    r.setup_seconds = seconds_from(t0);
    return r;
  }
  Tunnel tunnel = tunnel_in;
  if (r.blocked_stance) {  // search to the stance before the blocked one: X_end
    tunnel.stances.resize(*r.blocked_stance);
    tunnel.moving.resize(*r.blocked_stance - 1);
  }

  // The start: stance 0 lifted (exact mode).
  auto rc = robot.make_context(&world.collision());
  const footstep::LiftOptions lo = exact_lift_options(req);
  const std::optional<robot::Configuration> q0 = segment_start(r, req, robot, tunnel, *rc, true, t0);
  if (!q0) return r;
  const std::size_t extra_events = 2 * (tunnel_in.steps() - tunnel.steps());
  if (tunnel.steps() == 0) {  // blocked at stance 1: X_end is the start
    r.status = TrackStatus::TunnelExhausted;
    r.furthest = TrackedState{0, false, *q0, 2 * tunnel_in.steps()};
    r.setup_seconds = seconds_from(t0);
    return r;
  }
  r.setup_seconds = seconds_from(t0);

  Termination term = req.termination ? *req.termination : Termination{};
  term.with_time_limit(req.time_limit);  // one deadline for every window
  const std::size_t n = tunnel.steps();
  const std::size_t width = req.window == 0 ? n : req.window;
  robot::Configuration q = *q0;
  r.trajectory.interpolation = req.graph.interpolation;
  std::uint64_t used = 0;
  for (std::size_t first = 0; first < n;) {
    const std::size_t last = std::min(first + width, n);
    const Tunnel part = tunnel.window(first, last);
    Termination wt = term;
    wt.with_expansion_budget(window_budget(req, req.max_expansions - used));
    // A later window starts from a fresh lift of its first stance when a checked double-support transfer
    // reaches it from where the previous window ended (docs/fullbody.md, "Windows"), else from there.
    std::optional<robot::Configuration> fresh;
    const auto tl = std::chrono::steady_clock::now();
    if (first > 0) {
      const footstep::LiftResult l =
          footstep::lift_stance(robot, tunnel.stances[first].left, tunnel.stances[first].right, *rc, lo);
      if (l.ok()) fresh = with_tracking_posture(robot, l.q);
    }
    const double lift_seconds = seconds_from(tl);
    WindowRun w = search_window(world, robot, part, fresh ? *fresh : q, first > 0 ? &q : nullptr, req, wt);
    bool retried = false;
    if (first == 0 && req.start && w.start_ok && !w.search.solved() && w.search.status != SearchStatus::Cancelled &&
        w.search.status != SearchStatus::Timeout) {
      // The first window from the given start (where the previous segment ended, its posture) failed: once more
      // from a fresh lift of stance 0 in the tracking posture, as a segment of its own starts (and as a region
      // check of adaptive dimensionality searches a step), reached from the given start's lattice state by a
      // checked transfer.
      const footstep::LiftResult l =
          footstep::lift_stance(robot, tunnel.stances[0].left, tunnel.stances[0].right, *rc, lo);
      FullBodyGraph g0(world, robot, part, req.graph);
      const FullBodyStart s0 = g0.add_start(q);
      if (l.ok() && s0.ok) {
        Termination wt2 = term;
        wt2.with_expansion_budget(
            window_budget(req, req.max_expansions - std::min(req.max_expansions, w.search.expansions)));
        WindowRun w2 = search_window(world, robot, part, with_tracking_posture(robot, l.q), &s0.q, req, wt2);
        if (w2.start_ok && w2.search.solved() && !w2.transfer.waypoints.empty()) {
          r.windows.push_back(TrackWindow{first, last, w.search.expansions, lift_seconds + w.setup_seconds,
                                          w.search_seconds, w.search.status, 0, "from the given start"});
          accumulate(r.search, w.search, true);
          used += w.search.expansions;
          r.start_h = w.start_h;
          r.setup_seconds += lift_seconds + w.setup_seconds;
          r.search_seconds += w.search_seconds;
          Waypoint start_wp;
          start_wp.q = s0.q;
          r.trajectory.waypoints.push_back(std::move(start_wp));  // the transfer's first waypoint
          w = std::move(w2);
          retried = true;
        }
      }
    }
    r.windows.push_back(TrackWindow{first, last, w.search.expansions, lift_seconds + w.setup_seconds, w.search_seconds,
                                    w.search.status, w.transfer.waypoints.size(), w.transfer_message});
    if (first == 0 && !retried) r.start_h = w.start_h;
    r.setup_seconds += lift_seconds + w.setup_seconds;
    r.search_seconds += w.search_seconds;
    if (!w.start_ok) {
      // Only the first window's start is a lifted stance; a later one is the previous window's goal state,
      // which the tunnel admitted there (its base polyline may differ: tunnel.h).
      r.status = TrackStatus::InvalidStart;
      r.message = "stance " + std::to_string(first) + " (plan state " + std::to_string(tunnel.plan_first + first) +
                  "): " + w.start_message;
      if (first > 0) {
        r.status = TrackStatus::TunnelExhausted;
        r.furthest = TrackedState{first, false, q, tunnel_in.remaining_events(first, false)};
        r.trajectory.waypoints.clear();
      }
      return r;
    }
    accumulate(r.search, w.search, first == 0 && !retried);
    used += w.search.expansions;
    if (!w.search.solved()) {
      r.furthest = TrackedState{first + w.furthest.stance, w.furthest.swinging, w.furthest.q,
                                w.furthest.events_left + 2 * (n - last) + extra_events};
      r.trajectory.waypoints.clear();
      r.edge_kinds.clear();
      r.edge_costs.clear();
      switch (w.search.status) {
        case SearchStatus::NoSolution:
          r.status = TrackStatus::TunnelExhausted;
          r.message =
              "the tunnel holds no solution: every state of it " +
              (first == 0 && last == n ? std::string()
                                       : "between stances " + std::to_string(first) + " and " + std::to_string(last) +
                                             " from where stance " + std::to_string(first) + " was reached ") +
              "was searched (" + std::to_string(w.search.expansions) + " expansions); furthest: " + w.furthest_text;
          break;
        case SearchStatus::Timeout: r.status = TrackStatus::Timeout; break;
        case SearchStatus::Cancelled: r.status = TrackStatus::Cancelled; break;
        case SearchStatus::ExpansionLimit: r.status = TrackStatus::ExpansionLimit; break;
        case SearchStatus::InvalidStart:
        case SearchStatus::InvalidGoal:
        case SearchStatus::Solved: r.status = TrackStatus::InvalidStart; break;
      }
      if (r.message.empty())
        r.message = w.search.message + "; furthest: " + w.furthest_text;
      else if (r.status != TrackStatus::TunnelExhausted)
        r.message = w.search.message + " (" + r.message + ")";
      return r;
    }
    // Stitch: the transfer, then the window from its second waypoint (the first is where the transfer ended,
    // or the previous window's last).
    append_window(r, w, first, req);
    q = w.last.q;
    first = last;
  }
  r.bound = r.search.bound;
  r.furthest = TrackedState{n, false, q, extra_events};
  if (r.blocked_stance) {
    r.status = TrackStatus::TunnelExhausted;
    r.message = "the tunnel holds no solution: " + r.message + "; tracked up to stance " +
                std::to_string(tunnel.stances.size() - 1) + " (X_end)";
  } else {
    r.status = TrackStatus::Tracked;
  }
  return r;
}

TrackResult execute_segment(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
                            const TrackRequest& req) {
  validate_inputs(req, tunnel, "execute");
  const auto t0 = std::chrono::steady_clock::now();
  TrackResult r;
  auto rc = robot.make_context(&world.collision());
  const footstep::LiftOptions lo = exact_lift_options(req);
  const std::optional<robot::Configuration> q0 = segment_start(r, req, robot, tunnel, *rc, false, t0);
  if (!q0) return r;
  const FullBodyGraph graph(world, robot, tunnel, req.graph);
  robot::Configuration q = *q0;
  r.trajectory.interpolation = req.graph.interpolation;
  Waypoint first;
  first.q = q;
  r.trajectory.waypoints.push_back(first);
  r.setup_seconds = seconds_from(t0);
  const auto ts = std::chrono::steady_clock::now();
  Termination term = req.termination ? *req.termination : Termination{};
  term.with_time_limit(req.time_limit);  // the searches of steps the controller does not execute
  const auto sole = [&](const robot::Configuration& c, Foot f) -> Eigen::Vector3d {
    const Eigen::Isometry3d t = robot.end_effector_pose(c, graph.foot_effector(f), *rc);
    return t.translation();
  };
  // The segment stops at step i (q: where it stands): no motion, only how far it came.
  const auto stop_at = [&](std::size_t i, TrackStatus status, std::string message) {
    r.status = status;
    r.message = std::move(message);
    r.furthest = TrackedState{i, false, q, tunnel.remaining_events(i, false)};
    r.trajectory.waypoints.clear();
    r.edge_kinds.clear();
    r.edge_costs.clear();
    r.cost = 0.0;
    r.search_seconds = seconds_from(ts);
  };
  for (std::size_t i = 0; i < tunnel.steps(); ++i) {
    std::string why;
    // Each step from a fresh lift of its stance (as tracking windows do), reached by a transfer when it can be.
    if (i > 0) {
      const footstep::LiftResult l =
          footstep::lift_stance(robot, tunnel.stances[i].left, tunnel.stances[i].right, *rc, lo);
      if (l.ok()) {
        const robot::Configuration fresh = l.q;
        if (append_transfer(r, graph.transfer(q, fresh, i, nullptr), i, req) > 0) q = r.trajectory.waypoints.back().q;
      }
    }
    FullBodyGraph::Scripted s = graph.controller_step(q, i, &why);
    if (s.waypoints.empty()) {
      // Adaptive dimensionality within the segment: the step no controller executes is searched in full body
      // (one tracking window over Tunnel::window(i, i + 1), from where the controller stopped).
      const std::string step = "step " + std::to_string(i) + " (plan states " + std::to_string(tunnel.plan_first + i) +
                               " -> " + std::to_string(tunnel.plan_first + i + 1) + ")";
      r.controller_failures.push_back(step + ": " + why);
      const std::uint64_t budget =
          window_budget(req, req.max_expansions - std::min(req.max_expansions, r.search.expansions));
      if (budget == 0) {  // nothing left to search it with (max_expansions 0: the controller model alone)
        stop_at(i, TrackStatus::ExpansionLimit,
                "the controller model cannot execute " + step + ": " + why + "; no expansions left to search it");
        return r;
      }
      Termination wt = term;
      wt.with_expansion_budget(budget);
      WindowRun w = search_window(world, robot, tunnel.window(i, i + 1), q, &q, req, wt);
      r.windows.push_back(TrackWindow{i, i + 1, w.search.expansions, w.setup_seconds, w.search_seconds, w.search.status,
                                      w.transfer.waypoints.size(), w.transfer_message});
      if (w.start_ok) accumulate(r.search, w.search, r.windows.size() == 1);
      if (!w.start_ok || !w.search.solved()) {
        const TrackStatus st = !w.start_ok                                       ? TrackStatus::TunnelExhausted
                               : w.search.status == SearchStatus::Timeout        ? TrackStatus::Timeout
                               : w.search.status == SearchStatus::Cancelled      ? TrackStatus::Cancelled
                               : w.search.status == SearchStatus::ExpansionLimit ? TrackStatus::ExpansionLimit
                                                                                 : TrackStatus::TunnelExhausted;
        stop_at(i, st,
                "the controller model cannot execute " + step + ": " + why + "; the search of that step ends " +
                    (w.start_ok ? std::string(to_string(w.search.status)) + ": " + w.search.message
                                : "at its start: " + w.start_message));
        return r;
      }
      append_window(r, w, i, req);
      q = w.last.q;
      continue;
    }
    for (std::size_t k = 0; k < s.waypoints.size(); ++k) {
      const Waypoint& prev = r.trajectory.waypoints.back();
      Waypoint wp;
      wp.q = std::move(s.waypoints[k]);
      wp.stance = s.stances[k];
      wp.left_contact = !(s.swinging[k] && tunnel.moving[i] == Foot::Left);
      wp.right_contact = !(s.swinging[k] && tunnel.moving[i] == Foot::Right);
      const double foot = std::max((sole(wp.q, Foot::Left) - sole(prev.q, Foot::Left)).norm(),
                                   (sole(wp.q, Foot::Right) - sole(prev.q, Foot::Right)).norm());
      wp.time = step_time(req, prev, wp.q, foot);
      r.trajectory.waypoints.push_back(std::move(wp));
      r.edge_kinds.push_back(s.kinds[k]);
      r.edge_costs.push_back(s.costs[k]);
      r.cost += s.costs[k];
    }
    q = r.trajectory.waypoints.back().q;
  }
  r.search_seconds = seconds_from(ts);
  r.status = TrackStatus::Tracked;
  r.furthest = TrackedState{tunnel.steps(), false, q, 0};
  return r;
}

namespace {

bool same_configuration(const robot::Configuration& a, const robot::Configuration& b) {
  return a.joints.size() == b.joints.size() && (a.joints - b.joints).cwiseAbs().maxCoeff() <= 1e-12 &&
         (a.base.matrix() - b.base.matrix()).cwiseAbs().maxCoeff() <= 1e-12;
}

/// "segment 2 (plan states 38..64)".
std::string segment_name(std::size_t k, const Tunnel& t) {
  return "segment " + std::to_string(k) + " (plan states " + std::to_string(t.plan_first) + ".." +
         std::to_string(t.plan_first + t.steps()) + ")";
}

/// Runs f(i) for i in `items`, up to `concurrency` at once (a task group in an arena of that many slots).
template <class F>
void run_concurrently(const std::vector<std::size_t>& items, unsigned concurrency, F&& f) {
  if (concurrency <= 1 || items.size() <= 1) {
    for (const std::size_t i : items) f(i);
    return;
  }
  tbb::task_arena arena(static_cast<int>(std::min<std::size_t>(concurrency, items.size())));
  arena.execute([&] {
    tbb::task_group group;
    // Spawned last to first: the calling thread takes its newest task first (LIFO) and a thief the oldest, so
    // the first item starts at once. In order, the caller ran the last one first whenever no worker was free
    // (a 2-core machine has one), and a first segment that fails at once could not stop it: the test
    // TrackSegments.ConcurrentEqualsSerialAndAFailureStopsTheOthers saw the second segment tracked.
    for (auto it = items.rbegin(); it != items.rend(); ++it) group.run([&f, i = *it] { f(i); });
    group.wait();
  });
}

}  // namespace

std::vector<TrackResult> track_segments(const world::World& world, const robot::Robot& robot,
                                        const std::vector<Tunnel>& tunnels, const TrackRequest& request,
                                        unsigned concurrency,
                                        const std::vector<std::optional<robot::Configuration>>& starts) {
  if (!starts.empty() && starts.size() != tunnels.size())
    throw std::invalid_argument("track_segments: starts must be empty or one per tunnel");
  if (concurrency == 0) throw std::invalid_argument("track_segments: concurrency must be at least 1");
  validate_request(request);
  std::vector<TrackResult> out(tunnels.size());
  TrackRequest shared = request;
  shared.termination = request.termination ? *request.termination : Termination{};  // one cancel flag for all
  const Termination stop = *shared.termination;
  std::atomic<std::size_t> failed{tunnels.size()};  // the first segment not tracked (by completion)
  auto run = [&](std::size_t i) {
    if (stop.cancel_requested() && failed.load() != tunnels.size()) {
      out[i].status = TrackStatus::Cancelled;
      out[i].message = "not run: segment " + std::to_string(failed.load()) + " was not tracked";
      return;
    }
    if (starts.empty() || !starts[i]) {
      out[i] = track_segment(world, robot, tunnels[i], shared);
    } else {
      TrackRequest from = shared;
      from.start = starts[i];
      out[i] = track_segment(world, robot, tunnels[i], from);
    }
    if (out[i].status != TrackStatus::Tracked && out[i].status != TrackStatus::Cancelled) {
      std::size_t none = tunnels.size();
      failed.compare_exchange_strong(none, i);
      stop.request_cancel();
    }
  };
  std::vector<std::size_t> all(tunnels.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  run_concurrently(all, concurrency, run);  // concurrency 1: in order
  return out;
}

PlanTrackResult track_plan(const world::World& world, const robot::Robot& robot,
                           const std::vector<PlanSegment>& segments, const TrackRequest& request,
                           unsigned concurrency) {
  if (concurrency == 0) throw std::invalid_argument("track_plan: concurrency must be at least 1");
  validate_request(request);
  for (std::size_t k = 1; k < segments.size(); ++k) {
    const TunnelStance& a = segments[k - 1].tunnel.stances.back();
    const TunnelStance& b = segments[k].tunnel.stances.front();
    if (segments[k - 1].tunnel.stances.empty() || !same_pose(a.left, b.left) || !same_pose(a.right, b.right)) {
      throw std::invalid_argument("track_plan: " + segment_name(k, segments[k].tunnel) +
                                  " does not start at the last stance of segment " + std::to_string(k - 1));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  PlanTrackResult out;
  out.segments.resize(segments.size());

  // The controller model first (no search: a tenth of a second per segment), then the searches.
  std::vector<std::size_t> controller;
  for (std::size_t k = 0; k < segments.size(); ++k)
    if (segments[k].executable) controller.push_back(k);
  run_concurrently(controller, concurrency, [&](std::size_t k) {
    const auto ts = std::chrono::steady_clock::now();
    SegmentTrack& st = out.segments[k];
    st.motion = SegmentMotion::Controller;
    st.result = execute_segment(world, robot, segments[k].tunnel, request);
    // Not executed and no step searched (its start does not lift): the whole segment is searched below. A
    // step already searched in vain is not searched again.
    if (st.result.status != TrackStatus::Tracked && st.result.windows.empty()) {
      st.motion = SegmentMotion::Tracked;
      st.controller_message = st.result.message;
    }
    st.seconds = seconds_from(ts);
  });
  // A search after a segment the controller model executed starts where that one ended (known now): its
  // join is then the snap onto the lattice, not a posture change beside whatever the stairs have there.
  std::vector<std::size_t> searched;
  std::vector<Tunnel> tunnels;
  std::vector<std::optional<robot::Configuration>> starts;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (out.segments[k].motion == SegmentMotion::Controller) continue;
    searched.push_back(k);
    tunnels.push_back(segments[k].tunnel);
    const SegmentTrack* prev = k > 0 ? &out.segments[k - 1] : nullptr;
    if (prev != nullptr && prev->motion == SegmentMotion::Controller && prev->result.status == TrackStatus::Tracked)
      starts.emplace_back(prev->result.trajectory.waypoints.back().q);
    else
      starts.emplace_back();
  }
  std::vector<TrackResult> tracked = track_segments(world, robot, tunnels, request, concurrency, starts);
  for (std::size_t j = 0; j < searched.size(); ++j) {
    SegmentTrack& st = out.segments[searched[j]];
    st.result = std::move(tracked[j]);
    st.seconds += st.result.setup_seconds + st.result.search_seconds;
  }
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const TrackResult& r = out.segments[k].result;
    if (r.status == TrackStatus::Tracked) continue;
    if (out.message.empty() || r.status != TrackStatus::Cancelled) {
      out.message = segment_name(k, segments[k].tunnel) + ": " + to_string(r.status) + ": " + r.message;
      if (r.status != TrackStatus::Cancelled) break;
    }
  }
  if (!out.message.empty()) {
    out.seconds = seconds_from(t0);
    return out;
  }

  // Join and stitch, in order.
  for (std::size_t k = 0; k < segments.size(); ++k) {
    SegmentTrack& st = out.segments[k];
    TrackResult& r = st.result;
    if (k > 0) {
      const Waypoint& end = out.trajectory.waypoints.back();
      const FullBodyGraph graph(world, robot, segments[k].tunnel, request.graph);
      std::string why;
      FullBodyGraph::Transfer t = graph.transfer(end.q, r.trajectory.waypoints.front().q, 0, &why);
      // The previous end is this segment's first waypoint once joined: it must lie in this segment's tunnel,
      // whose base path at stance 0 runs through its own neighbouring stances (the validator's rule 8).
      const Tunnel& tk = segments[k].tunnel;
      const double off = tk.base_path_distance(end.q.base.translation().head<2>(), 0);
      const bool outside = off > tk.params.base_radius;
      if (outside) {
        why = "the previous segment's end has its base " + txt(off) + " m from this segment's tunnel path (more than " +
              txt(tk.params.base_radius) + " m)";
        t = {};
      }
      if (t.waypoints.empty()) {
        // The segment again, from where the previous one ended (serial: it depends on that end); not when that
        // end lies outside this segment's tunnel (no motion from it can be in the tunnel).
        TrackRequest from_end = request;
        from_end.start = end.q;
        const auto tr = std::chrono::steady_clock::now();
        TrackResult again;
        again.message = "its end lies outside this segment's tunnel";
        if (!outside)
          again = st.motion == SegmentMotion::Controller ? execute_segment(world, robot, segments[k].tunnel, from_end)
                                                         : track_segment(world, robot, segments[k].tunnel, from_end);
        if (!outside && again.status != TrackStatus::Tracked && st.motion == SegmentMotion::Controller) {
          st.motion = SegmentMotion::Tracked;
          st.controller_message = "from the previous segment's end: " + again.message;
          again = track_segment(world, robot, segments[k].tunnel, from_end);
        }
        st.seconds += seconds_from(tr);
        std::string why_again;
        if (again.status == TrackStatus::Tracked) {
          t = graph.transfer(end.q, again.trajectory.waypoints.front().q, 0, &why_again);
          if (!t.waypoints.empty() || same_configuration(end.q, again.trajectory.waypoints.front().q)) {
            r = std::move(again);
            st.restarted = true;
          }
        } else {
          why_again = std::string(to_string(again.status)) + ": " + again.message;
        }
        if (!st.restarted) {
          out.failed_join = k;
          out.message = "segments " + std::to_string(k - 1) + " and " + std::to_string(k) +
                        " do not join: the double-support transfer at plan state " +
                        std::to_string(segments[k].tunnel.plan_first) + " fails (" + why + "), and segment " +
                        std::to_string(k) + " from the previous one's end fails: " + why_again;
          out.trajectory = {};
          out.edge_kinds.clear();
          out.edge_costs.clear();
          out.first_waypoint.clear();
          out.cost = 0.0;
          out.seconds = seconds_from(t0);
          return out;
        }
      }
      // The segment's trajectory from the previous end: the transfer (its last waypoint is the segment's
      // first), then the rest, times shifted.
      TrackResult joined;
      joined.trajectory.interpolation = r.trajectory.interpolation;
      Waypoint from = end;
      from.time = 0.0;
      from.stance = 0;
      joined.trajectory.waypoints.push_back(std::move(from));
      st.join_waypoints = append_transfer(joined, std::move(t), 0, request);
      const double shift = joined.trajectory.waypoints.back().time - r.trajectory.waypoints.front().time;
      for (std::size_t i = 1; i < r.trajectory.waypoints.size(); ++i) {
        Waypoint wp = std::move(r.trajectory.waypoints[i]);
        wp.time += shift;
        joined.trajectory.waypoints.push_back(std::move(wp));
      }
      joined.edge_kinds.insert(joined.edge_kinds.end(), r.edge_kinds.begin(), r.edge_kinds.end());
      joined.edge_costs.insert(joined.edge_costs.end(), r.edge_costs.begin(), r.edge_costs.end());
      r.trajectory = std::move(joined.trajectory);
      r.edge_kinds = std::move(joined.edge_kinds);
      r.edge_costs = std::move(joined.edge_costs);
      r.cost += joined.cost;
    }
    const double offset = out.trajectory.waypoints.empty() ? 0.0 : out.trajectory.waypoints.back().time;
    out.first_waypoint.push_back(out.trajectory.waypoints.empty() ? 0 : out.trajectory.waypoints.size() - 1);
    for (std::size_t i = k == 0 ? 0 : 1; i < r.trajectory.waypoints.size(); ++i) {
      Waypoint wp = r.trajectory.waypoints[i];
      wp.time += offset;
      out.trajectory.waypoints.push_back(std::move(wp));
    }
    out.edge_kinds.insert(out.edge_kinds.end(), r.edge_kinds.begin(), r.edge_kinds.end());
    out.edge_costs.insert(out.edge_costs.end(), r.edge_costs.begin(), r.edge_costs.end());
    out.cost += r.cost;
  }
  out.trajectory.interpolation = request.graph.interpolation;
  out.tracked = true;
  out.seconds = seconds_from(t0);
  return out;
}

}  // namespace mrmha::fullbody
