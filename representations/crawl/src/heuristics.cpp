#include "mrmha/crawl/heuristics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrmha::crawl {

CrawlGoal crawl_goal(const world::Goal& goal) {
  CrawlGoal g;
  g.point = goal.pose.position();
  g.yaw = goal.pose.yaw;
  g.tolerance_xy = goal.tolerance_xy;
  g.tolerance_yaw = goal.tolerance_yaw;
  return g;
}

bool at_goal(const CrawlPose& pose, const CrawlGoal& goal) {
  const Eigen::Vector2d d = pose.planar() - goal.point.head<2>();
  return d.norm() <= goal.tolerance_xy && std::abs(pose.z - goal.point.z()) <= goal.tolerance_z &&
         std::abs(wrap_angle(pose.yaw - goal.yaw)) <= goal.tolerance_yaw;
}

bool CrawlGoalTest::valid() const {
  return goal_.point.allFinite() && std::isfinite(goal_.yaw) && goal_.tolerance_xy >= 0.0 &&
         goal_.tolerance_yaw >= 0.0 && goal_.tolerance_z >= 0.0;
}

std::string CrawlGoalTest::describe() const {
  std::ostringstream o;
  o << "crawl goal (" << goal_.point.x() << ", " << goal_.point.y() << ", " << goal_.point.z() << ") yaw " << goal_.yaw
    << " within " << goal_.tolerance_xy << " m, " << goal_.tolerance_yaw << " rad";
  return o.str();
}

CrawlGoalFields make_crawl_goal_fields(const CrawlGraph& graph, const CrawlGoal& goal,
                                       const CrawlFieldOptions& options) {
  const CrawlPosture& p = graph.posture();
  heuristics::WalkFieldOptions wo;
  wo.resolution = options.resolution;
  wo.headroom = options.headroom >= 0.0 ? options.headroom : p.height;
  wo.knee_height = wo.headroom;
  wo.max_rise = std::max(graph.params().limits.max_rise, options.resolution);
  wo.clearance = options.clearance >= 0.0
                     ? options.clearance
                     : std::max(0.0, 0.5 * (p.body_max.y() - p.body_min.y()) - 2.0 * options.resolution);
  wo.deadline = options.deadline;
  wo.progress = options.progress;
  CrawlGoalFields f;
  f.goal = goal;
  f.walk = std::make_unique<heuristics::WalkField>(graph.scene(), graph.surfaces(), goal.point, wo);
  return f;
}

CrawlHeuristic::CrawlHeuristic(const CrawlGraph& graph, const CrawlGoalFields& fields, CrawlHeuristicKind kind)
    : graph_(graph), fields_(fields), kind_(kind) {
  if (kind == CrawlHeuristicKind::Dijkstra && !fields.walk)
    throw std::invalid_argument("CrawlHeuristic: the Dijkstra heuristic needs the goal's walk field");
  radius_ = std::hypot(fields.goal.tolerance_xy, fields.goal.tolerance_z);
}

std::string CrawlHeuristic::name() const {
  return kind_ == CrawlHeuristicKind::Anchor ? "crawl_anchor" : "crawl_dijkstra";
}

double CrawlHeuristic::evaluate(const CrawlPose& pose) const {
  if (kind_ == CrawlHeuristicKind::Anchor)
    return std::max(0.0, (pose.position() - fields_.goal.point).norm() - radius_);
  return fields_.walk->at(pose.position());
}

double CrawlHeuristic::evaluate(StateId s) const { return evaluate(graph_.state(s).pose); }

}  // namespace mrmha::crawl
