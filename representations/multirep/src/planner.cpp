#include "mrmha/multirep/planner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "mrmha/engine/problem.h"
#include "mrmha/engine/termination.h"

namespace mrmha::multirep {

namespace {

TransitionKind kind_of(Rep from, Rep to) {
  if (from == Rep::Bipedal && to == Rep::Ladder) return TransitionKind::MountLadder;
  if (from == Rep::Ladder && to == Rep::Bipedal) return TransitionKind::DismountLadder;
  if (from == Rep::Bipedal && to == Rep::Crawl) return TransitionKind::KneelDown;
  if (from == Rep::Crawl && to == Rep::Bipedal) return TransitionKind::StandUp;
  throw std::logic_error(std::string("MultiPlanner: no transition from ") + to_string(from) + " to " + to_string(to));
}

/// The passage portal nearest to a crawl pose.
std::size_t nearest_passage_portal(const MultiGraph& g, const crawl::CrawlPose& p) {
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.passage_portals().size(); ++i) {
    const double e = (g.passage_portals()[i].crawl_in.planar() - p.planar()).norm();
    if (e < d) {
      d = e;
      best = i;
    }
  }
  return best;
}

}  // namespace

MultiPlanner::MultiPlanner(world::WorldHolder world, const robot::Robot& robot, footstep::FootstepSet steps,
                           MultiGraphParams params, const RouteFieldLimits& limits)
    : world_(std::move(world)),
      graph_(std::make_unique<MultiGraph>(world_.get(), robot, std::move(steps), std::move(params))),
      routes_(make_route_fields(*graph_, limits)) {}

const JointGoalFields& MultiPlanner::fields(const std::string& goal, std::chrono::steady_clock::time_point deadline,
                                            const heuristics::FieldProgress& progress) {
  auto it = fields_.find(goal);
  if (it == fields_.end()) {
    it = fields_
             .emplace(goal, std::make_unique<JointGoalFields>(
                                make_joint_goal_fields(*graph_, routes_, goal, deadline, progress)))
             .first;
  }
  return *it->second;
}

bool MultiPlanner::at_goal(const JointState& s, const world::Goal& goal) const {
  return s.rep == Rep::Bipedal && footstep::stance_at_goal(s.bipedal, goal);
}

MultiPlanReport MultiPlanner::plan(const MultiPlanRequest& req) {
  MultiPlanReport rep;
  const world::Goal& goal = footstep::find_goal(graph_->scene(), req.goal);
  req.search.validate();  // THE check of the configuration (make_planner repeats it), before any work
  // One budget for the plan: the goal's fields (when this plan builds them) and the search share the deadline.
  Termination term;
  term.with_expansion_budget(req.max_expansions);
  term.with_time_limit(req.time_limit);
  const auto tf = std::chrono::steady_clock::now();
  const bool cached = fields_.count(req.goal) != 0;
  const JointGoalFields* fp = nullptr;
  try {
    fp = &fields(req.goal, term.has_deadline() ? term.deadline() : heuristics::kNoFieldDeadline, req.field_progress);
  } catch (const heuristics::FieldTimeout& e) {
    rep.field_seconds = seconds_since(tf);
    rep.status = PlanStatus::Timeout;
    rep.message = footstep::field_timeout_message(req.goal, e, req.time_limit);
    graph_->clear_states();
    JointState js;  // the start, as every unsolved report has it
    js.bipedal = graph_->add_start(req.x, req.y, req.z, req.yaw).state;
    rep.states.push_back(js);
    return rep;
  }
  const JointGoalFields& f = *fp;
  rep.field_seconds = cached ? 0.0 : seconds_since(tf);

  graph_->clear_states();
  const footstep::StartResult start = graph_->add_start(req.x, req.y, req.z, req.yaw);
  if (start.status != footstep::StartStatus::Ok) {
    rep.status = start.status == footstep::StartStatus::InCollision ? PlanStatus::StartInCollision
                                                                    : PlanStatus::StartUnsupported;
    rep.message = start.message;
    JointState js;
    js.bipedal = start.state;
    rep.states.push_back(js);
    return rep;
  }

  const JointAnchor anchor(*graph_, f.point, f.radius, f.reach ? &*f.reach : nullptr);
  std::vector<std::vector<JointHeuristicKind>> kinds =
      req.inadmissible.empty() ? default_heuristic_kinds(*graph_) : req.inadmissible;
  if (kinds.size() != kRepCount)
    throw std::invalid_argument("inadmissible heuristics: one list per representation (bipedal, ladder, crawl)");
  std::vector<std::unique_ptr<JointHeuristic>> owned;
  HeuristicLists lists;
  lists.anchor = &anchor;
  lists.inadmissible.resize(kRepCount);
  for (std::size_t r = 0; r < kRepCount; ++r)
    for (const JointHeuristicKind k : kinds[r]) {
      if (static_cast<std::size_t>(rep_of(k)) != r)
        throw std::invalid_argument(std::string("inadmissible heuristic '") + to_string(k) +
                                    "' is not a heuristic of the " + to_string(static_cast<Rep>(r)) +
                                    " representation");
      owned.push_back(std::make_unique<JointHeuristic>(*graph_, routes_, f, k));
      lists.inadmissible[r].push_back(owned.back().get());
    }
  rep.start_h = anchor.evaluate(start.id);

  PredicateGoal pg([this, &goal](StateId s) { return at_goal(graph_->state(s), goal); }, "goal '" + req.goal + "'");
  const Problem problem{start.id, &pg};
  const std::unique_ptr<Planner> planner = make_planner(*graph_, lists, req.search);
  rep.planner = planner->name();
  // For drawings: every expanded state's anchor point and representation (called under the parallel engine's lock).
  CallbackObserver recorder;
  recorder.expand = [this, &rep](StateId s, std::size_t /*queue*/) {
    const JointState js = graph_->state(s);
    rep.expanded.push_back(graph_->anchor_point(js));
    rep.expanded_rep.push_back(js.rep);
  };
  if (req.record_expansions) planner->set_observer(&recorder);
  const auto t0 = std::chrono::steady_clock::now();
  rep.search = planner->solve(problem, term);
  rep.plan_seconds = seconds_since(t0);
  rep.bound = rep.search.bound;
  rep.status = footstep::plan_status(rep.search.status);
  if (rep.status != PlanStatus::Solved) {
    rep.message = rep.search.message;
    if (rep.status == PlanStatus::NoSolution) {
      JointState s0;
      s0.bipedal = start.state;
      rep.message = "goal '" + req.goal + "' cannot be reached from the start: " +
                    (f.reach && !f.reach->live(s0)
                         ? "no sequence of steps, ladders and passages joins them (reachability analysis: " +
                               std::to_string(f.reach->live_points) + " of " + std::to_string(f.reach->points) +
                               " portal points reach the goal)"
                         : rep.search.message);
    }
    JointState js;
    js.bipedal = start.state;
    rep.states.push_back(js);
    return rep;
  }
  rep.cost = rep.search.cost;
  for (const StateId s : rep.search.path) rep.states.push_back(graph_->state(s));
  rep.edge_costs = rep.search.edge_costs;
  describe_plan(*graph_, rep);
  return rep;
}

bool step_executable(const MultiGraph& g, const footstep::FootstepState& a, const footstep::FootstepState& b) {
  const auto& ss = g.bipedal().surfaces().surfaces();
  const footstep::Foot f = a.next;
  const footstep::FootPose& from = a.foot(f);
  const footstep::FootPose& to = b.foot(f);
  const std::size_t s_from = f == footstep::Foot::Left ? a.left_surface : a.right_surface;
  const std::size_t s_to = f == footstep::Foot::Left ? b.left_surface : b.right_surface;
  return std::abs(to.z - from.z) < 1e-9 && ss.at(s_to).element.kind != world::ElementKind::Staircase &&
         ss.at(s_from).element.kind != world::ElementKind::Staircase;
}

void describe_plan(const MultiGraph& g, MultiPlanReport& rep) {
  rep.segments.clear();
  rep.transitions.clear();
  rep.route.clear();
  const world::Scene& scene = g.scene();
  const auto& ss = g.bipedal().surfaces().surfaces();
  std::vector<std::string> route;
  const auto add_route = [&](const std::string& e) {
    if (route.empty() || route.back() != e) route.push_back(e);
  };
  for (std::size_t i = 0; i + 1 < rep.states.size(); ++i) {
    const JointState& a = rep.states[i];
    const JointState& b = rep.states[i + 1];
    const double cost = i < rep.edge_costs.size() ? rep.edge_costs[i] : 0.0;
    if (a.rep != b.rep) {
      TransitionRecord t;
      t.kind = kind_of(a.rep, b.rep);
      t.from = i;
      t.cost = cost;
      switch (t.kind) {
        case TransitionKind::MountLadder:
          t.portal = scene.ladders.at(b.ladder).name;
          add_route(t.portal);
          break;
        case TransitionKind::DismountLadder: t.portal = scene.ladders.at(a.ladder).name; break;
        case TransitionKind::KneelDown:
          t.portal = g.passage_portals().at(nearest_passage_portal(g, b.crawl.pose)).name;
          add_route(
              scene.low_passages.at(g.passage_portals().at(nearest_passage_portal(g, b.crawl.pose)).passage).name);
          break;
        case TransitionKind::StandUp:
          t.portal = g.passage_portals().at(nearest_passage_portal(g, a.crawl.pose)).name;
          break;
      }
      rep.transitions.push_back(std::move(t));
      continue;
    }
    bool exec = true;
    std::string element;
    switch (a.rep) {
      case Rep::Bipedal: {
        exec = step_executable(g, a.bipedal, b.bipedal);
        const footstep::Foot f = a.bipedal.next;
        const std::size_t s_to = f == footstep::Foot::Left ? b.bipedal.left_surface : b.bipedal.right_surface;
        const world::ElementRef& el = ss.at(s_to).element;
        if (el.kind == world::ElementKind::Staircase) {
          element = scene.staircases.at(el.index).name;
          add_route(element);
        } else {
          element = ss.at(s_to).name;
        }
        break;
      }
      case Rep::Ladder: element = scene.ladders.at(a.ladder).name; break;
      case Rep::Crawl:
        element = scene.low_passages.at(g.passage_portals().at(nearest_passage_portal(g, a.crawl.pose)).passage).name;
        break;
    }
    Segment* last = rep.segments.empty() ? nullptr : &rep.segments.back();
    const bool extends = last != nullptr && last->last == i && last->rep == a.rep && last->executable == exec &&
                         (a.rep != Rep::Ladder || rep.states[last->first].ladder == a.ladder);
    if (extends) {
      last->last = i + 1;
      last->cost += cost;
    } else {
      Segment s;
      s.rep = a.rep;
      s.element = element;
      s.first = i;
      s.last = i + 1;
      s.cost = cost;
      s.executable = exec;
      rep.segments.push_back(std::move(s));
    }
  }
  for (const std::string& e : route) rep.route += (rep.route.empty() ? "" : ", ") + e;
  if (rep.route.empty()) rep.route = "walk";
}

}  // namespace mrmha::multirep
