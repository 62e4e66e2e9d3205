#include "mrmha/multirep/heuristics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "mrmha/engine/termination.h"
#include "mrmha/footstep/planner.h"

namespace mrmha::multirep {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The walk field options of footstep::make_goal_fields for this graph's robot and footstep set.
heuristics::WalkFieldOptions walk_options(const MultiGraph& graph) {
  return footstep::walk_field_options(graph.bipedal());
}

double feet_sum(const heuristics::WalkField& w, const footstep::FootstepState& s) {
  return w.at(s.left.position()) + w.at(s.right.position());
}

footstep::FootstepState stance(const footstep::FootPose& l, const footstep::FootPose& r) {
  footstep::FootstepState s;
  s.left = l;
  s.right = r;
  return s;
}

}  // namespace

RouteFields make_route_fields(const MultiGraph& graph, const RouteFieldLimits& limits) {
  const auto t0 = std::chrono::steady_clock::now();
  RouteFields f;
  heuristics::WalkFieldOptions wo = walk_options(graph);
  wo.deadline = limits.deadline;
  wo.progress = limits.progress;
  const world::Scene& scene = graph.scene();
  ladder::FreeSpaceFieldOptions ladder_options;
  ladder_options.deadline = limits.deadline;
  ladder_options.progress = limits.progress;
  crawl::CrawlFieldOptions crawl_options;
  crawl_options.deadline = limits.deadline;
  crawl_options.progress = limits.progress;
  for (const LadderPortal& p : graph.ladder_portals()) {
    f.approach.push_back(
        p.mount ? std::make_unique<heuristics::WalkField>(scene, graph.bipedal().surfaces(), p.approach, wo) : nullptr);
    std::unique_ptr<ladder::LadderGoalFields> top;
    double climb = kInf;
    if (p.dismount) {
      top = std::make_unique<ladder::LadderGoalFields>(
          ladder::make_ladder_goal_fields(graph.ladder(p.ladder), p.top_region, ladder_options));
      if (p.mount && !p.mount_states.empty()) {
        const ladder::LadderHeuristic h(graph.ladder(p.ladder), *top, ladder::LadderHeuristicKind::Dijkstra);
        JointState a;
        a.bipedal = stance(p.approach_left, p.approach_right);
        JointState b;
        b.rep = Rep::Ladder;
        b.ladder = p.ladder;
        b.climb = p.mount_states.front();
        climb = graph.transition_cost(a, b, TransitionKind::MountLadder) + h.evaluate(p.mount_states.front());
      }
    }
    f.ladder_top.push_back(std::move(top));
    f.ladder_climb.push_back(climb);
  }
  for (const PassagePortal& p : graph.passage_portals()) {
    f.stand.push_back(std::make_unique<heuristics::WalkField>(scene, graph.bipedal().surfaces(), p.point, wo));
    crawl::CrawlGoal g;
    g.point = p.crawl_in.position();
    g.yaw = p.crawl_in.yaw;
    f.crawl_to.push_back(crawl::make_crawl_goal_fields(graph.crawl(), g, crawl_options));
  }
  // The reachability analysis' fields: from every portal point, steps between support cells (obstacles ignored).
  heuristics::AnchorFieldOptions ao = footstep::anchor_field_options(graph.bipedal().footsteps(), 0.0);
  ao.deadline = limits.deadline;
  ao.progress = limits.progress;
  const auto add_point = [&](ReachPoint::Kind kind, std::size_t portal, const Eigen::Vector3d& at) {
    ReachPoint r;
    r.kind = kind;
    r.portal = portal;
    r.point = at;
    r.field = std::make_unique<heuristics::AnchorField>(scene, graph.bipedal().surfaces(), at, ao);
    f.reach.push_back(std::move(r));
  };
  try {
    for (std::size_t j = 0; j < graph.ladder_portals().size(); ++j) {
      const LadderPortal& p = graph.ladder_portals()[j];
      if (p.mount) add_point(ReachPoint::Kind::LadderFoot, j, p.approach);
      if (p.dismount) add_point(ReachPoint::Kind::LadderTop, j, p.top);
    }
    for (std::size_t e = 0; e < graph.passage_portals().size(); ++e)
      add_point(ReachPoint::Kind::Passage, e, graph.passage_portals()[e].point);
    f.reach_complete = true;
  } catch (const std::invalid_argument&) {
    // A portal point off the support cells: no reachability analysis (the joint anchor is never infinite).
    f.reach.clear();
    f.reach_complete = false;
  }
  f.build_seconds = seconds_since(t0);
  return f;
}

bool JointReach::live(const JointState& s) const {
  switch (s.rep) {
    case Rep::Bipedal: {
      const Eigen::Vector3d l = s.bipedal.left.position();
      const Eigen::Vector3d r = s.bipedal.right.position();
      for (const heuristics::AnchorField* field : live_fields)
        if (field->at(l) < kInf || field->at(r) < kInf) return true;
      return false;
    }
    case Rep::Ladder: return s.ladder >= ladder_live.size() || ladder_live[s.ladder];
    case Rep::Crawl: return crawl_live;
  }
  return true;
}

namespace {

/// The live points and fields of the goal whose anchor field is `goal` (JointReach's definition: a fixpoint
/// over the portal points, each round marking the points a live field is finite at).
JointReach make_reach(const MultiGraph& graph, const RouteFields& routes, const heuristics::AnchorField& goal) {
  JointReach out;
  out.points = routes.reach.size();
  out.live_fields.push_back(&goal);
  out.ladder_live.assign(graph.scene().ladders.size(), false);
  std::vector<bool> live(routes.reach.size(), false);
  const auto same_group = [&](const ReachPoint& a, const ReachPoint& b) {
    if (a.kind == ReachPoint::Kind::Passage || b.kind == ReachPoint::Kind::Passage)
      return a.kind == b.kind;  // every passage point with every other: a crawl state may crawl to any
    return graph.ladder_portals()[a.portal].ladder == graph.ladder_portals()[b.portal].ladder;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < routes.reach.size(); ++i) {
      if (live[i]) continue;
      bool reached = false;
      for (const heuristics::AnchorField* field : out.live_fields)
        reached = reached || field->at(routes.reach[i].point) < kInf;
      if (!reached) continue;
      for (std::size_t k = 0; k < routes.reach.size(); ++k) {
        if (live[k] || !same_group(routes.reach[i], routes.reach[k])) continue;
        live[k] = true;
        out.live_fields.push_back(routes.reach[k].field.get());
        ++out.live_points;
      }
      changed = true;
    }
  }
  for (std::size_t k = 0; k < routes.reach.size(); ++k) {
    if (!live[k]) continue;
    const ReachPoint& p = routes.reach[k];
    if (p.kind == ReachPoint::Kind::Passage) {
      out.crawl_live = true;
    } else {
      out.ladder_live.at(graph.ladder_portals()[p.portal].ladder) = true;
    }
  }
  return out;
}

}  // namespace

JointGoalFields make_joint_goal_fields(const MultiGraph& graph, const RouteFields& routes, const std::string& name,
                                       std::chrono::steady_clock::time_point deadline,
                                       const heuristics::FieldProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const world::Goal& g = footstep::find_goal(graph.scene(), name);
  JointGoalFields f;
  f.goal = name;
  f.point = g.pose.position();
  f.radius = std::hypot(g.tolerance_xy, footstep::kGoalHeightTolerance);
  const footstep::StepLimits& lim = graph.bipedal().footsteps().limits;
  const double foot_radius =
      g.tolerance_xy + 0.5 * std::hypot(lim.max_length, lim.max_width) + footstep::kGoalHeightTolerance;
  footstep::FieldOptions options;
  options.anchor.deadline = deadline;
  options.walk.deadline = deadline;
  options.anchor.progress = progress;
  options.walk.progress = progress;
  f.bipedal = footstep::make_goal_fields(graph.bipedal(), f.point, foot_radius, options);
  {
    heuristics::HeadingFieldOptions ho = footstep::heading_field_options(graph.bipedal());
    ho.tolerance_xy = g.tolerance_xy;
    ho.tolerance_yaw = g.tolerance_yaw;
    ho.deadline = deadline;
    ho.progress = progress;
    try {
      f.heading = std::make_unique<heuristics::HeadingField>(graph.scene(), graph.bipedal().surfaces(), f.point,
                                                             g.pose.yaw, ho);
    } catch (const std::invalid_argument&) {
      f.heading = nullptr;  // heading_field falls back to walk_heading
    }
  }
  const footstep::FootHeuristic walk(graph.bipedal(), f.bipedal, footstep::FootHeuristicKind::Walk);
  const TransitionParams& tp = graph.params().transitions;
  const double per_metre = graph.params().crawl.costs.distance;
  const auto& lp = graph.ladder_portals();
  const auto& pp = graph.passage_portals();
  // Routes through any sequence of portals (a crawl then a ladder, stairs then a ladder, ...): the cost from
  // each portal's exit stance to the goal, relaxed over the graph of portals (Bellman-Ford: every round may
  // add one portal to a route; portals + 1 rounds reach the fixed point, every cost being > 0). From an exit
  // stance the robot walks to the goal (the goal's walk field) or to another portal's entry (that portal's
  // route field: RouteFields::approach and ::stand) and takes it.
  std::vector<footstep::FootstepState> ladder_exit, passage_exit;
  for (const LadderPortal& p : lp) ladder_exit.push_back(stance(p.top_left, p.top_right));
  for (const PassagePortal& p : pp) passage_exit.push_back(stance(p.out_left, p.out_right));
  f.after_ladder.assign(lp.size(), kInf);
  f.after_passage.assign(pp.size(), kInf);
  f.via_passage.assign(pp.size(), kInf);
  // The cost of reaching the goal from `st`, the exit of ladder `from_ladder` or passage `from_passage`
  // (kNone: neither): walking, or through another portal at its current estimate. Not back into the element
  // just left: crawling back out of the room a passage led into is never a way on (with it, every hall start
  // got a finite via_passage that led into the duct and out again, and 16 of 220 goal1 plans more failed).
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const auto onward = [&](const footstep::FootstepState& st, std::size_t from_ladder, std::size_t from_passage) {
    double best = walk.evaluate(st);
    for (std::size_t j = 0; j < lp.size(); ++j)
      if (lp[j].ladder != from_ladder && routes.approach[j] && std::isfinite(routes.ladder_climb[j]) &&
          std::isfinite(f.after_ladder[j]))
        best = std::min(best, feet_sum(*routes.approach[j], st) + routes.ladder_climb[j] + f.after_ladder[j]);
    for (std::size_t e = 0; e < pp.size(); ++e)
      if (pp[e].passage != from_passage && routes.stand[e] && std::isfinite(f.via_passage[e]))
        best = std::min(best, feet_sum(*routes.stand[e], st) + f.via_passage[e]);
    return best;
  };
  for (std::size_t round = 0; round <= lp.size() + pp.size(); ++round) {
    bool changed = false;
    const auto lower = [&changed](double& v, double x) {
      if (x < v - 1e-12) {
        v = x;
        changed = true;
      }
    };
    for (std::size_t i = 0; i < lp.size(); ++i)
      if (lp[i].dismount) lower(f.after_ladder[i], tp.dismount_cost + onward(ladder_exit[i], lp[i].ladder, kNone));
    for (std::size_t o = 0; o < pp.size(); ++o)
      lower(f.after_passage[o], tp.stand_cost + onward(passage_exit[o], kNone, pp[o].passage));
    for (std::size_t e = 0; e < pp.size(); ++e) {
      for (std::size_t o = 0; o < pp.size(); ++o) {
        if (o == e || pp[o].passage != pp[e].passage || !std::isfinite(f.after_passage[o])) continue;
        const double crawl = routes.crawl_to[o].walk->at(pp[e].crawl_in.position());
        lower(f.via_passage[e], tp.kneel_cost + per_metre * crawl + f.after_passage[o]);
      }
    }
    if (!changed) break;
  }
  if (routes.reach_complete) f.reach = make_reach(graph, routes, *f.bipedal.anchor);
  f.build_seconds = seconds_since(t0);
  return f;
}

double JointAnchor::evaluate(const JointState& s) const {
  if (reach_ != nullptr && !reach_->live(s)) return kInf;
  return 2.0 * std::max(0.0, (graph_.anchor_point(s) - goal_).norm() - radius_);
}

const char* to_string(JointHeuristicKind k) noexcept {
  switch (k) {
    case JointHeuristicKind::Walk: return "walk";
    case JointHeuristicKind::WalkHeading: return "walk_heading";
    case JointHeuristicKind::WalkStairs: return "walk_stairs";
    case JointHeuristicKind::ViaLadder: return "via_ladder";
    case JointHeuristicKind::ViaPassage: return "via_passage";
    case JointHeuristicKind::LadderDijkstra: return "ladder_dijkstra";
    case JointHeuristicKind::CrawlDijkstra: return "crawl_dijkstra";
    case JointHeuristicKind::HeadingField: return "heading_field";
    case JointHeuristicKind::HeadingStairs: return "heading_stairs";
  }
  return "?";
}

Rep rep_of(JointHeuristicKind k) noexcept {
  switch (k) {
    case JointHeuristicKind::Walk:
    case JointHeuristicKind::WalkHeading:
    case JointHeuristicKind::HeadingField:
    case JointHeuristicKind::HeadingStairs:
    case JointHeuristicKind::WalkStairs:
    case JointHeuristicKind::ViaLadder:
    case JointHeuristicKind::ViaPassage: return Rep::Bipedal;
    case JointHeuristicKind::LadderDijkstra: return Rep::Ladder;
    case JointHeuristicKind::CrawlDijkstra: return Rep::Crawl;
  }
  return Rep::Bipedal;
}

JointHeuristic::JointHeuristic(const MultiGraph& graph, const RouteFields& routes, const JointGoalFields& goal,
                               JointHeuristicKind kind)
    : graph_(graph), routes_(routes), goal_(goal), kind_(kind) {
  if (routes.approach.size() != graph.ladder_portals().size() || routes.stand.size() != graph.passage_portals().size())
    throw std::invalid_argument("JointHeuristic: route fields of another graph");
  const bool stairs = kind == JointHeuristicKind::WalkStairs || kind == JointHeuristicKind::HeadingStairs;
  if (stairs || kind == JointHeuristicKind::Walk || kind == JointHeuristicKind::WalkHeading ||
      kind == JointHeuristicKind::HeadingField)
    walk_ = std::make_unique<footstep::FootHeuristic>(
        graph.bipedal(), goal.bipedal,
        stairs ? footstep::FootHeuristicKind::Stairs : footstep::FootHeuristicKind::Walk);
  if (kind == JointHeuristicKind::LadderDijkstra) {
    for (std::size_t i = 0; i < graph.ladder_portals().size(); ++i) {
      const LadderPortal& p = graph.ladder_portals()[i];
      ladder_.push_back(routes.ladder_top[i]
                            ? std::make_unique<ladder::LadderHeuristic>(graph.ladder(p.ladder), *routes.ladder_top[i],
                                                                        ladder::LadderHeuristicKind::Dijkstra)
                            : nullptr);
    }
  }
}

namespace {

/// The turn towards the direction in which `w` descends fastest from the stance's midpoint (16 directions, 0.3 m
/// out), at kTurnCostPerRadian per radian; 0 where it descends nowhere (at its source).
double descent_turn(const heuristics::WalkField& w, const footstep::FootstepState& s) {
  // The midpoint at the higher foot's height: between a floor and a tread the mean height lies inside the
  // step, where the field has no value, and the way up the flight would look like no way at all.
  Eigen::Vector3d mid = 0.5 * (s.left.position() + s.right.position());
  mid.z() = std::max(s.left.z, s.right.z);
  const double here = w.at(mid);
  double best = here;
  double best_dir = 0.0;
  constexpr int kDirections = 16;
  constexpr double kReach = 0.3;
  for (int k = 0; k < kDirections; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kDirections;
    const double v = w.at(mid + kReach * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    if (v < best) {
      best = v;
      best_dir = a;
    }
  }
  if (!(best < here)) return 0.0;
  return kTurnCostPerRadian * std::abs(footstep::wrap_angle(best_dir - s.heading()));
}

/// The turn a stance still makes to arrive at a portal (its standing point `point`, facing `yaw` within
/// `tolerance`, as MultiGraph::check_transition asks): within kPortalTurnRadius of the point, towards `yaw` (past
/// the tolerance), farther out towards the route field's descent, blended linearly in between. Without it every
/// stance near the point looks like the portal's (feet_sum ~ 0) whatever its heading, and a search that arrives
/// facing away fills that plateau (22 013 kneel_down checks refused for the heading in 30 000 expansions from
/// industrial.yaml's pump-room start (2.11, 0.95, -1.98)).
double portal_turn(const heuristics::WalkField& w, const footstep::FootstepState& s, const Eigen::Vector3d& point,
                   double yaw, double tolerance) {
  constexpr double kPortalTurnRadius = 0.6;
  const double d = (0.5 * (s.left.position() + s.right.position()) - point).head<2>().norm();
  const double near = std::clamp(1.0 - d / kPortalTurnRadius, 0.0, 1.0);
  const double facing =
      near > 0.0 ? kTurnCostPerRadian * std::max(0.0, std::abs(footstep::wrap_angle(yaw - s.heading())) - tolerance)
                 : 0.0;
  return near * facing + (1.0 - near) * (near < 1.0 ? descent_turn(w, s) : 0.0);
}

}  // namespace

double JointHeuristic::walk_heading(const footstep::FootstepState& s) const {
  const double h = walk_->evaluate(s);
  if (!std::isfinite(h)) return h;
  return h + descent_turn(*goal_.bipedal.walk, s);
}

std::optional<double> JointHeuristic::on_heading_floor(const footstep::FootstepState& b) const {
  if (!goal_.heading) return std::nullopt;
  const double mx = 0.5 * (b.left.x + b.right.x);
  const double my = 0.5 * (b.left.y + b.right.y);
  if (!goal_.heading->covers(Eigen::Vector3d(mx, my, std::max(b.left.z, b.right.z)))) return std::nullopt;
  const double heading = b.heading();
  // +inf where the field finds no way: the state leaves this queue (the anchor keeps it). Falling back to the walk
  // field's values there (a scale without the turns) made pits the queues sank into.
  return goal_.heading->at(mx, my, heading);
}

double JointHeuristic::evaluate(const JointState& s) const {
  if (s.rep != rep_of(kind_)) return kInf;
  const double region_yaw = graph_.params().transitions.region_yaw;
  switch (kind_) {
    case JointHeuristicKind::Walk:
    case JointHeuristicKind::WalkStairs: return walk_->evaluate(s.bipedal);
    case JointHeuristicKind::WalkHeading: return walk_heading(s.bipedal);
    case JointHeuristicKind::HeadingField: {
      const std::optional<double> v = on_heading_floor(s.bipedal);
      return v ? *v : walk_heading(s.bipedal);
    }
    case JointHeuristicKind::HeadingStairs: {
      const std::optional<double> v = on_heading_floor(s.bipedal);
      return v ? *v : walk_->evaluate(s.bipedal);
    }
    case JointHeuristicKind::ViaLadder: {
      double best = kInf;
      for (std::size_t i = 0; i < routes_.approach.size(); ++i) {
        if (!routes_.approach[i] || !std::isfinite(routes_.ladder_climb[i]) || !std::isfinite(goal_.after_ladder[i]))
          continue;
        const LadderPortal& p = graph_.ladder_portals()[i];
        best =
            std::min(best, feet_sum(*routes_.approach[i], s.bipedal) + routes_.ladder_climb[i] + goal_.after_ladder[i] +
                               portal_turn(*routes_.approach[i], s.bipedal, p.approach, p.yaw, region_yaw));
      }
      return best;
    }
    case JointHeuristicKind::ViaPassage: {
      double best = kInf;
      for (std::size_t e = 0; e < routes_.stand.size(); ++e) {
        if (!std::isfinite(goal_.via_passage[e])) continue;
        const PassagePortal& p = graph_.passage_portals()[e];
        best = std::min(best, feet_sum(*routes_.stand[e], s.bipedal) + goal_.via_passage[e] +
                                  portal_turn(*routes_.stand[e], s.bipedal, p.point, p.inward_yaw, region_yaw));
      }
      return best;
    }
    case JointHeuristicKind::LadderDijkstra: {
      double best = kInf;
      for (std::size_t i = 0; i < ladder_.size(); ++i) {
        if (!ladder_[i] || graph_.ladder_portals()[i].ladder != s.ladder) continue;
        best = std::min(best, ladder_[i]->evaluate(s.climb) + goal_.after_ladder[i]);
      }
      return best;
    }
    case JointHeuristicKind::CrawlDijkstra: {
      double best = kInf;
      const double per_metre = graph_.params().crawl.costs.distance;
      for (std::size_t e = 0; e < routes_.crawl_to.size(); ++e) {
        if (!std::isfinite(goal_.after_passage[e])) continue;
        best =
            std::min(best, per_metre * routes_.crawl_to[e].walk->at(s.crawl.pose.position()) + goal_.after_passage[e]);
      }
      return best;
    }
  }
  return kInf;
}

std::vector<std::vector<JointHeuristicKind>> default_heuristic_kinds(const MultiGraph& graph) {
  std::vector<std::vector<JointHeuristicKind>> k(kRepCount);
  const bool ladder = std::any_of(graph.ladder_portals().begin(), graph.ladder_portals().end(),
                                  [](const LadderPortal& p) { return p.mount && p.dismount; });
  const bool passage = !graph.passage_portals().empty();
  auto& b = k[static_cast<std::size_t>(Rep::Bipedal)];
  // The heading-aware field on the goal's floor (issue 16, point 5; docs/multirep.md, "The heading field"): both
  // walking queues take its value there, walk_heading's and walk_stairs' elsewhere.
  b.push_back(JointHeuristicKind::HeadingField);
  b.push_back(JointHeuristicKind::HeadingStairs);
  if (ladder) b.push_back(JointHeuristicKind::ViaLadder);
  if (passage) b.push_back(JointHeuristicKind::ViaPassage);
  if (ladder) k[static_cast<std::size_t>(Rep::Ladder)].push_back(JointHeuristicKind::LadderDijkstra);
  if (passage) k[static_cast<std::size_t>(Rep::Crawl)].push_back(JointHeuristicKind::CrawlDijkstra);
  return k;
}

}  // namespace mrmha::multirep
