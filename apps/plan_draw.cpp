// The pieces both modes of `mrmha plan` draw and write (plan.h).
#include <algorithm>
#include <cstdio>

#include "mrmha/footstep/footstep_graph.h"

#include "plan.h"
#include "plan_colours.h"

namespace mrmha::cli {

void draw_robot(world::SvgOverlay& overlay, const robot::Robot& robot, const robot::Configuration& q,
                robot::RobotContext& ctx) {
  const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(q, ctx);
  for (const robot::LinkCapsule& c : robot.collision_model().capsules()) {
    world::OverlayCapsule oc;
    oc.a = poses[c.link] * c.capsule.a;
    oc.b = poses[c.link] * c.capsule.b;
    oc.radius = c.capsule.radius;
    oc.style.stroke = "#555555";
    oc.style.stroke_width = 0.6;
    oc.style.opacity = 0.7;
    overlay.capsules.push_back(oc);
  }
}

world::OverlayPolyline sole_outline(const footstep::FootPose& pose, const std::vector<Eigen::Vector2d>& sole,
                                    const std::string& colour, const std::string& label) {
  world::OverlayPolyline p;
  for (const Eigen::Vector2d& q : footstep::sole_in_world(pose, sole)) p.points.emplace_back(q.x(), q.y(), pose.z);
  p.closed = true;
  p.style.stroke = colour;
  p.style.stroke_width = 1.2;
  p.label = label;
  return p;
}

std::vector<Eigen::Vector3d> thin_points(const std::vector<Eigen::Vector3d>& points, std::size_t max) {
  const std::size_t stride = points.size() / std::max<std::size_t>(max, 1) + 1;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < points.size(); i += stride) out.push_back(points[i]);
  return out;
}

std::size_t draw_expanded(world::SvgOverlay& overlay, const std::vector<Eigen::Vector3d>& points) {
  const std::vector<Eigen::Vector3d> drawn = thin_points(points, kMaxDrawnExpansions);
  for (const Eigen::Vector3d& q : drawn) {
    world::OverlayPoint p;
    p.position = q;
    p.radius_px = 1.0;
    p.style.stroke = "none";
    p.style.fill = kExpanded;
    p.style.opacity = 0.6;
    overlay.points.push_back(p);
  }
  return drawn.size();
}

void write_queues(JsonWriter& w, const SearchResult& search, bool with_seconds) {
  w.key("queues").begin_array();
  for (const QueueStats& q : search.queues) {
    w.begin_object().field("name", q.name).field("expansions", q.expansions).field("generated", q.generated);
    w.field("insertions", q.insertions).field("skipped_by_sharing", q.skipped_by_sharing);
    if (with_seconds) w.field("seconds", q.seconds);
    w.end_object();
  }
  w.end_array();
}

void print_queues(const SearchResult& search) {
  for (const QueueStats& q : search.queues) {
    std::printf("queue        %-24s %10llu expansions %10llu generated\n", q.name.c_str(),
                static_cast<unsigned long long>(q.expansions), static_cast<unsigned long long>(q.generated));
  }
}

void write_planner_fields(JsonWriter& w, const PlanSetup& setup) {
  const PlannerConfig& c = setup.search;
  w.field("planner", to_string(c.kind)).field("sharing", to_string(c.sharing));
  w.field("scheduler", to_string(c.scheduler)).field("w", c.w).field("w1", c.w1).field("w2", c.w2);
  w.field("threads", c.parallel.threads).field("max_expansions", setup.budget.max_expansions);
  w.field("time_limit", setup.budget.time_limit);
}

}  // namespace mrmha::cli
