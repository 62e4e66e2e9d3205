#include "mrmha/footstep/planner.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "mrmha/engine/problem.h"
#include "mrmha/engine/termination.h"

namespace mrmha::footstep {

const char* to_string(PlanStatus s) noexcept {
  switch (s) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NoSolution: return "no_solution";
    case PlanStatus::StartUnsupported: return "start_unsupported";
    case PlanStatus::StartInCollision: return "start_in_collision";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::ExpansionLimit: return "expansion_limit";
    case PlanStatus::Cancelled: return "cancelled";
  }
  return "?";
}

FootstepPlanner::FootstepPlanner(world::WorldHolder world, const robot::Robot& robot, FootstepSet steps,
                                 FootstepParams params, FieldOptions fields)
    : world_(std::move(world)),
      graph_(std::make_unique<FootstepGraph>(world_.get(), robot, std::move(steps), params)),
      field_options_(fields) {}

const world::Goal& find_goal(const world::Scene& scene, const std::string& name) {
  const world::Goal* g = scene.find_goal(name);
  if (g == nullptr) {
    std::string names;
    for (const world::Goal& x : scene.goals) names += (names.empty() ? "" : ", ") + x.name;
    throw std::invalid_argument("scene '" + scene.name + "' has no goal '" + name +
                                "' (goals: " + (names.empty() ? "none" : names) + ")");
  }
  return *g;
}

namespace {}  // namespace

const GoalFields& FootstepPlanner::fields(const std::string& goal, std::chrono::steady_clock::time_point deadline,
                                          const heuristics::FieldProgress& progress) {
  const auto it = fields_.find(goal);
  if (it != fields_.end()) return it->second;
  const world::Goal& g = find_goal(graph_->scene(), goal);
  const StepLimits& lim = graph_->footsteps().limits;
  const double radius = g.tolerance_xy + 0.5 * std::hypot(lim.max_length, lim.max_width) + kGoalHeightTolerance;
  FieldOptions options = field_options_;
  options.anchor.deadline = deadline;
  options.walk.deadline = deadline;
  options.anchor.progress = progress;
  options.walk.progress = progress;
  return fields_.emplace(goal, make_goal_fields(*graph_, g.pose.position(), radius, options)).first->second;
}

bool FootstepPlanner::at_goal(const FootstepState& st, const world::Goal& goal) const {
  return stance_at_goal(st, goal);
}

PlanStatus plan_status(SearchStatus s) noexcept {
  switch (s) {
    case SearchStatus::Solved: return PlanStatus::Solved;
    case SearchStatus::NoSolution: return PlanStatus::NoSolution;
    case SearchStatus::Timeout: return PlanStatus::Timeout;
    case SearchStatus::ExpansionLimit: return PlanStatus::ExpansionLimit;
    case SearchStatus::Cancelled: return PlanStatus::Cancelled;
    case SearchStatus::InvalidStart: return PlanStatus::StartUnsupported;
    case SearchStatus::InvalidGoal: return PlanStatus::NoSolution;
  }
  return PlanStatus::NoSolution;
}

std::string field_timeout_message(const std::string& goal, const std::exception& e, double time_limit) {
  std::array<char, 32> limit{};
  std::snprintf(limit.data(), limit.size(), "%g", time_limit);
  return "goal '" + goal + "': " + e.what() + " (" + limit.data() +
         " s; the fields of a goal are built by its first plan and cover the whole scene)";
}

bool stance_at_goal(const FootstepState& st, const world::Goal& goal) {
  const Eigen::Vector2d mid = 0.5 * (st.left.planar() + st.right.planar());
  if ((mid - Eigen::Vector2d(goal.pose.x, goal.pose.y)).norm() > goal.tolerance_xy) return false;
  for (const FootPose* f : {&st.left, &st.right}) {
    if (std::abs(f->z - goal.pose.z) > kGoalHeightTolerance) return false;
    if (std::abs(wrap_angle(f->yaw - goal.pose.yaw)) > goal.tolerance_yaw) return false;
  }
  return true;
}

PlanReport FootstepPlanner::plan(const PlanRequest& req) {
  PlanReport rep;
  const world::Goal& goal = find_goal(graph_->scene(), req.goal);
  req.search.validate();  // THE check of the configuration (make_planner repeats it), before any work
  // One budget for the plan: the goal's fields (when this plan builds them) and the search share the deadline.
  Termination term;
  term.with_expansion_budget(req.max_expansions);
  term.with_time_limit(req.time_limit);
  const auto tf = std::chrono::steady_clock::now();
  const bool cached = fields_.count(req.goal) != 0;
  const GoalFields* fp = nullptr;
  try {
    fp = &fields(req.goal, term.has_deadline() ? term.deadline() : heuristics::kNoFieldDeadline, req.field_progress);
  } catch (const heuristics::FieldTimeout& e) {
    rep.field_seconds = seconds_since(tf);
    rep.status = PlanStatus::Timeout;
    rep.message = field_timeout_message(req.goal, e, req.time_limit);
    graph_->clear_states();
    rep.start = graph_->add_start_movable(req.x, req.y, req.z, req.yaw).state;  // for the report
    return rep;
  }
  const GoalFields& f = *fp;
  rep.field_seconds = cached ? 0.0 : seconds_since(tf);

  graph_->clear_states();  // earlier plans' states would only grow every planner's side tables
  const StartResult start = graph_->add_start_movable(req.x, req.y, req.z, req.yaw);
  rep.start = start.state;
  if (start.status != StartStatus::Ok) {
    rep.status = start.status == StartStatus::InCollision ? PlanStatus::StartInCollision : PlanStatus::StartUnsupported;
    rep.message = start.message;
    return rep;
  }

  FootHeuristic anchor(*graph_, f, FootHeuristicKind::Anchor);
  std::vector<FootHeuristicKind> kinds = req.inadmissible;
  if (kinds.empty()) {
    kinds = {FootHeuristicKind::Walk, FootHeuristicKind::Stairs};
    if (!graph_->scene().ladders.empty()) kinds.push_back(FootHeuristicKind::Ladder);
  }
  std::vector<std::unique_ptr<FootHeuristic>> inad;
  for (const FootHeuristicKind k : kinds) inad.push_back(std::make_unique<FootHeuristic>(*graph_, f, k));

  rep.start_h = anchor.evaluate(start.id);
  if (rep.start_h == std::numeric_limits<double>::infinity()) {
    rep.status = PlanStatus::NoSolution;
    rep.message = "goal '" + req.goal +
                  "' cannot be reached from the start: no sequence of steps within the step "
                  "limits leads from the start's surface onto the goal's (anchor field)";
    return rep;
  }

  PredicateGoal pg([this, &goal](StateId s) { return at_goal(graph_->state(s), goal); }, "goal '" + req.goal + "'");
  const Problem problem{start.id, &pg};

  std::vector<const Heuristic*> list;
  for (const auto& h : inad) list.push_back(h.get());
  const std::unique_ptr<Planner> planner = make_planner(*graph_, HeuristicLists::single(anchor, list), req.search);
  rep.planner = planner->name();
  // For drawings: the foot that moved into each expanded state (called under the parallel engine's lock).
  CallbackObserver recorder;
  recorder.expand = [this, &rep](StateId s, std::size_t /*queue*/) {
    const FootstepState st = graph_->state(s);
    rep.expanded_feet.push_back(st.foot(other(st.next)));
  };
  if (req.record_expansions) planner->set_observer(&recorder);
  const auto t0 = std::chrono::steady_clock::now();
  rep.search = planner->solve(problem, term);
  rep.plan_seconds = seconds_since(t0);
  rep.bound = rep.search.bound;
  rep.status = plan_status(rep.search.status);
  if (rep.status != PlanStatus::Solved) {
    rep.message = rep.search.message;
    if (rep.status == PlanStatus::NoSolution)
      rep.message = "goal '" + req.goal + "' cannot be reached from the start: " + rep.search.message;
    return rep;
  }
  rep.cost = rep.search.cost;
  for (std::size_t i = 0; i < rep.search.path.size(); ++i) {
    rep.states.push_back(graph_->state(rep.search.path[i]));
    if (i == 0) continue;
    const FootstepState& a = rep.states[i - 1];
    const FootstepState& b = rep.states[i];
    PlannedStep st;
    st.foot = a.next;
    st.from = a.foot(a.next);
    st.pose = b.foot(a.next);
    const std::size_t surf = a.next == Foot::Left ? b.left_surface : b.right_surface;
    const std::size_t from_surf = a.next == Foot::Left ? a.left_surface : a.right_surface;
    const auto& ss = graph_->surfaces().surfaces();
    st.surface = ss.at(surf).name;
    st.cost = rep.search.edge_costs[i - 1];
    st.executable = std::abs(st.pose.z - st.from.z) < 1e-9 &&
                    ss.at(surf).element.kind != world::ElementKind::Staircase &&
                    ss.at(from_surf).element.kind != world::ElementKind::Staircase;
    rep.steps.push_back(st);
  }
  return rep;
}

}  // namespace mrmha::footstep
