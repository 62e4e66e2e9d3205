#include "mrmha/fullbody/tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/engine/planner.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_observer.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {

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

}  // namespace

TrackResult track_segment(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel_in,
                          const TrackRequest& req) {
  validate_request(req);
  tunnel_in.params.validate();
  if (tunnel_in.steps() == 0 || tunnel_in.stances.size() != tunnel_in.steps() + 1)
    throw std::invalid_argument("track: the tunnel needs stances 0..n and one moving foot per step, n >= 1");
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
  footstep::LiftOptions lo;
  lo.mode = robot::CollisionMode::Exact;
  lo.stability_margin = req.graph.stability_margin + 0.005;
  const footstep::LiftResult lift =
      footstep::lift_stance(robot, tunnel.stances[0].left, tunnel.stances[0].right, *rc, lo);
  if (!lift.ok()) {
    r.status = TrackStatus::InvalidStart;
    r.message = "stance 0 (plan state " + std::to_string(tunnel.plan_first) +
                ") does not lift to the full body: " + lift.message;
    r.setup_seconds = seconds_from(t0);
    return r;
  }
  const bool no_steps = tunnel.steps() == 0;  // blocked at stance 1: X_end is the start
  if (no_steps) {
    r.status = TrackStatus::TunnelExhausted;
    r.furthest = TrackedState{0, false, lift.q, 2 * tunnel_in.steps()};
    r.setup_seconds = seconds_from(t0);
    return r;
  }
  FullBodyGraph graph(world, robot, tunnel, req.graph);
  const FullBodyStart start = graph.add_start(with_tracking_posture(robot, lift.q));
  if (!start.ok) {
    r.status = TrackStatus::InvalidStart;
    r.message = "stance 0 (plan state " + std::to_string(tunnel.plan_first) + "): " + start.message;
    r.setup_seconds = seconds_from(t0);
    return r;
  }
  const FullBodyAnchor anchor(graph);
  const FullBodyFields fields(graph, req.heuristic);
  std::vector<std::unique_ptr<FullBodyHeuristic>> owned;
  std::vector<const Heuristic*> list;
  for (const FullBodyHeuristicKind k : req.heuristics) {
    owned.push_back(std::make_unique<FullBodyHeuristic>(graph, fields, k));
    list.push_back(owned.back().get());
  }
  const HeuristicLists lists = HeuristicLists::single(anchor, list);
  r.start_h = anchor.evaluate(start.id);
  const std::unique_ptr<Planner> planner = make_planner(graph, lists, req.search);
  PredicateGoal goal([&graph](StateId s) { return graph.is_goal(s); }, "double support at the last stance");
  Termination term = req.termination ? *req.termination : Termination{};
  term.with_expansion_budget(req.max_expansions);
  term.with_time_limit(req.time_limit);

  // X_end: the expanded state furthest along the tunnel (fewest events left, then the lowest anchor value).
  std::mutex furthest_mutex;
  StateId best = start.id;
  std::size_t best_events = tunnel.remaining_events(0, false);
  double best_h = r.start_h;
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
  r.setup_seconds = seconds_from(t0);
  const auto ts = std::chrono::steady_clock::now();
  r.search = planner->solve(Problem{start.id, &goal}, term);
  r.search_seconds = seconds_from(ts);
  r.bound = r.search.bound;
  const std::size_t extra_events = 2 * (tunnel_in.steps() - tunnel.steps());

  if (r.search.solved()) {
    const std::vector<StateId>& path = r.search.path;
    r.cost = r.search.cost;
    r.edge_costs = r.search.edge_costs;
    r.trajectory.interpolation = req.graph.interpolation;
    double time = 0.0;
    PackedBody prev;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const PackedBody p = graph.lattice_point(path[i]);
      Waypoint w;
      w.q = graph.decode(p);
      w.stance = p.stance;
      const bool sw = p.swinging != 0;
      const Foot mover = p.stance < tunnel.steps() ? tunnel.moving[p.stance] : Foot::Left;
      w.left_contact = !(sw && mover == Foot::Left);
      w.right_contact = !(sw && mover == Foot::Right);
      if (i > 0) {
        const robot::Configuration qa = graph.decode(prev);
        const double base = (w.q.base.translation() - qa.base.translation()).norm();
        double foot = 0.0;
        for (const std::size_t f : {std::size_t{0}, std::size_t{1}})
          foot = std::max(foot, (p.features.soles[f].head<3>() - prev.features.soles[f].head<3>()).norm());
        const double joint = (w.q.joints - qa.joints).cwiseAbs().maxCoeff();
        time += std::max({base / req.base_speed, foot / req.foot_speed, joint / req.joint_speed, req.min_dt});
        r.edge_kinds.push_back(edge_kind(prev, p));
      }
      w.time = time;
      r.trajectory.waypoints.push_back(std::move(w));
      prev = p;
    }
    const PackedBody last = graph.lattice_point(path.back());
    r.furthest = TrackedState{last.stance, false, graph.decode(last), extra_events};
    if (r.blocked_stance) {
      r.status = TrackStatus::TunnelExhausted;
      r.message = "the tunnel holds no solution: " + r.message + "; tracked up to stance " +
                  std::to_string(tunnel.stances.size() - 1) + " (X_end)";
    } else {
      r.status = TrackStatus::Tracked;
    }
    return r;
  }
  const PackedBody b = graph.lattice_point(best);
  r.furthest = TrackedState{b.stance, b.swinging != 0, graph.decode(b), best_events + extra_events};
  switch (r.search.status) {
    case SearchStatus::NoSolution:
      r.status = TrackStatus::TunnelExhausted;
      r.message = "the tunnel holds no solution: every state of it was searched (" +
                  std::to_string(r.search.expansions) + " expansions); furthest: " + graph.describe(best);
      break;
    case SearchStatus::Timeout: r.status = TrackStatus::Timeout; break;
    case SearchStatus::Cancelled: r.status = TrackStatus::Cancelled; break;
    case SearchStatus::ExpansionLimit: r.status = TrackStatus::ExpansionLimit; break;
    case SearchStatus::InvalidStart:
    case SearchStatus::InvalidGoal:
    case SearchStatus::Solved: r.status = TrackStatus::InvalidStart; break;
  }
  if (r.message.empty())
    r.message = r.search.message + "; furthest: " + graph.describe(best);
  else if (r.status != TrackStatus::TunnelExhausted)
    r.message = r.search.message + " (" + r.message + ")";
  return r;
}

}  // namespace mrmha::fullbody
