#include "mrmha/footstep/heuristics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrmha::footstep {

heuristics::AnchorFieldOptions anchor_field_options(const FootstepSet& set, double goal_radius,
                                                    heuristics::AnchorFieldOptions base) {
  base.max_hop = std::max(set.max_foot_travel(), goal_radius);
  base.max_rise = set.limits.max_step_up + set.limits.max_step_down;
  return base;
}

heuristics::WalkFieldOptions walk_field_options(const FootstepGraph& graph, heuristics::WalkFieldOptions base) {
  const FootstepSet& set = graph.footsteps();
  base.max_rise = std::min(base.max_rise, std::max(set.limits.max_step_up, set.limits.max_step_down));
  if (!(base.headroom > 0.0)) base.headroom = graph.volumes().body_max.z() - 2.0 * base.resolution;
  if (base.body_clearance < 0.0) {
    // How far the body box reaches beyond a foot: sideways, its half width less half the stance (Atlas 0.24 m);
    // walking sideways through a gap, its half depth (0.49 m). The smaller: feet that close to an obstacle above
    // the knees are where the body box touches it.
    const BodyVolumes& b = graph.volumes();
    const double lateral = std::max(b.body_max.y(), -b.body_min.y()) - 0.5 * b.nominal_width;
    const double sagittal = std::max(b.body_max.x(), -b.body_min.x());
    base.body_clearance = std::max(0.0, std::min(lateral, sagittal));
  }
  return base;
}

heuristics::HeadingFieldOptions heading_field_options(const FootstepGraph& graph,
                                                      heuristics::HeadingFieldOptions base) {
  const BodyVolumes& v = graph.volumes();
  const FootstepSet& set = graph.footsteps();
  const double w = v.nominal_width;
  base.body_min = v.body_min;
  base.body_max = v.body_max;
  base.sway = std::max(0.0, 0.5 * w - kSwayInset);
  base.legs_min = Eigen::Vector2d(v.sole_min.x(), -0.5 * w + v.sole_min.y());
  base.legs_max = Eigen::Vector2d(v.sole_max.x(), 0.5 * w + v.sole_max.y());
  base.step_height = std::min(set.limits.max_step_up, 0.5 * v.knee_height);
  base.headings = graph.params().headings;
  // Per metre (turn: per radian) in the set's costs: walking forwards and backwards, a step of dx moves the foot
  // 2 dx and the stance's middle dx; a sidestep of s (dy = w + s) and the other foot's step after it move the
  // middle s; a turn in place of dtheta takes two steps.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double forward = kInf;
  double backward = kInf;
  double sideways = kInf;
  double turn = kInf;
  const double c = set.costs.step;
  for (const StepPrimitive& p : set.steps) {
    const bool straight = std::abs(p.dtheta) < 1e-9;
    if (straight && p.dx > 1e-9) forward = std::min(forward, (c + 2.0 * p.dx) / p.dx);
    if (straight && p.dx < -1e-9) backward = std::min(backward, (c - 2.0 * p.dx) / -p.dx);
    if (straight && std::abs(p.dx) < 1e-9 && p.dy - w > 1e-9) {
      const double side = p.dy - w;
      sideways = std::min(sideways, 2.0 * (c + side) / side);
    }
    if (!straight && std::abs(p.dx) < 1e-9)
      turn = std::min(turn, 2.0 * (c + std::hypot(p.dx, p.dy - w)) / std::abs(p.dtheta));
  }
  if (!std::isfinite(forward)) forward = 2.0 + c / std::max(1e-3, set.limits.max_length);
  if (!std::isfinite(backward)) backward = 3.0 * forward;
  if (!std::isfinite(sideways)) sideways = 3.0 * forward;
  if (!std::isfinite(turn)) turn = forward;
  const double scale = 2.0 / forward;  // the walk field's units: the sum over both feet, 2 per metre
  base.forward = 2.0;
  base.backward = scale * backward;
  base.sideways = scale * sideways;
  base.turn = scale * turn;
  return base;
}

GoalFields make_goal_fields(const FootstepGraph& graph, const Eigen::Vector3d& goal, double goal_radius,
                            const FieldOptions& options) {
  const FootstepSet& set = graph.footsteps();
  GoalFields f;
  f.goal = goal;
  f.goal_radius = goal_radius;
  f.anchor = std::make_unique<heuristics::AnchorField>(graph.scene(), graph.surfaces(), goal,
                                                       anchor_field_options(set, goal_radius, options.anchor));
  if (set.costs.step < f.anchor->quantization()) {
    throw std::invalid_argument("footstep set '" + set.name + "': costs.step " + std::to_string(set.costs.step) +
                                " is below the anchor field's quantisation " +
                                std::to_string(f.anchor->quantization()) +
                                " (sqrt(3) x its resolution): the anchor heuristic would not be consistent");
  }
  f.walk = std::make_unique<heuristics::WalkField>(graph.scene(), graph.surfaces(), goal,
                                                   walk_field_options(graph, options.walk));
  f.stairs = std::make_unique<heuristics::StairInflation>(graph.scene(), options.stair_gain);
  f.ladder = std::make_unique<heuristics::LadderPlatformInflation>(graph.scene(), options.ladder_gain);
  return f;
}

FootHeuristic::FootHeuristic(const FootstepGraph& graph, const GoalFields& fields, FootHeuristicKind kind)
    : graph_(graph), fields_(fields), kind_(kind) {
  if (!fields.anchor || !fields.walk || !fields.stairs || !fields.ladder)
    throw std::invalid_argument("FootHeuristic: incomplete GoalFields");
  offset_ = fields.goal_radius + fields.anchor->quantization();
}

std::string FootHeuristic::name() const {
  switch (kind_) {
    case FootHeuristicKind::Anchor: return "bipedal_anchor";
    case FootHeuristicKind::Walk: return "bipedal_dijkstra";
    case FootHeuristicKind::Stairs: return "bipedal_stairs";
    case FootHeuristicKind::Ladder: return "bipedal_ladder";
  }
  return "?";
}

double FootHeuristic::foot_term(const FootPose& p) const {
  const Eigen::Vector3d x = p.position();
  switch (kind_) {
    case FootHeuristicKind::Anchor: return std::max(0.0, fields_.anchor->at(x) - offset_);
    case FootHeuristicKind::Walk: return fields_.walk->at(x);
    case FootHeuristicKind::Stairs: return fields_.stairs->factor(x) * fields_.walk->at(x);
    case FootHeuristicKind::Ladder: return fields_.ladder->factor(x) * fields_.walk->at(x);
  }
  return std::numeric_limits<double>::infinity();
}

double FootHeuristic::evaluate(const FootstepState& st) const { return foot_term(st.left) + foot_term(st.right); }

double FootHeuristic::evaluate(StateId s) const { return evaluate(graph_.state(s)); }

}  // namespace mrmha::footstep
