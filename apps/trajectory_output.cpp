#include "trajectory_output.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "plan.h"

namespace mrmha::cli {
namespace {

/// Z-Y-X Euler angles (roll, pitch, yaw) of a rotation: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rpy(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::size_t foot_effector(const robot::Robot& robot, robot::Limb leg) {
  return robot.description().limb(leg).end_effector;
}

/// Indices of at most `max` waypoints to draw as robots: the first, each arrival in double support, the last.
std::vector<std::size_t> drawn_waypoints(const std::vector<fullbody::Waypoint>& w, std::size_t max) {
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const bool arrival =
        i > 0 && w[i].left_contact && w[i].right_contact && !(w[i - 1].left_contact && w[i - 1].right_contact);
    if (i == 0 || i + 1 == w.size() || arrival) picks.push_back(i);
  }
  if (picks.size() <= max || max < 2) return picks;
  std::vector<std::size_t> thinned;
  for (std::size_t k = 0; k < max; ++k) thinned.push_back(picks[k * (picks.size() - 1) / (max - 1)]);
  return thinned;
}

}  // namespace

void write_configuration(JsonWriter& w, const robot::Configuration& q, const std::vector<std::string>& names) {
  const Eigen::Vector3d p = q.base.translation();
  const Eigen::Vector3d a = rpy(q.base.rotation());
  const Eigen::Quaterniond o(q.base.rotation());
  w.key("base").begin_object();
  w.key("xyz").begin_array().value(p.x()).value(p.y()).value(p.z()).end_array();
  w.key("rpy").begin_array().value(a.x()).value(a.y()).value(a.z()).end_array();
  w.key("quaternion").begin_object().field("w", o.w()).field("x", o.x()).field("y", o.y()).field("z", o.z());
  w.end_object().end_object();
  w.key("joints").begin_object();
  for (std::size_t j = 0; j < names.size() && j < static_cast<std::size_t>(q.joints.size()); ++j)
    w.field(names[j], q.joints[static_cast<Eigen::Index>(j)]);
  w.end_object();
}

void write_trajectory(JsonWriter& w, const fullbody::FullBodyTrajectory& t,
                      const std::vector<fullbody::PrimitiveKind>& kinds, const std::vector<double>& costs,
                      const std::vector<std::string>& names) {
  w.begin_object().field("duration", t.waypoints.empty() ? 0.0 : t.waypoints.back().time);
  w.key("interpolation").begin_object().field("max_translation", t.interpolation.max_translation);
  w.field("max_rotation", t.interpolation.max_rotation).field("max_joint", t.interpolation.max_joint).end_object();
  w.key("joint_names").begin_array();
  for (const std::string& n : names) w.value(n);
  w.end_array().key("waypoints").begin_array();
  for (const fullbody::Waypoint& p : t.waypoints) {
    w.begin_object().field("t", p.time);
    write_configuration(w, p.q, names);
    w.field("left_contact", p.left_contact).field("right_contact", p.right_contact);
    w.field("stance", static_cast<std::uint64_t>(p.stance)).end_object();
  }
  w.end_array().key("edge_kinds").begin_array();
  for (const fullbody::PrimitiveKind k : kinds) w.value(fullbody::to_string(k));
  w.end_array().key("edge_costs").begin_array();
  for (const double e : costs) w.value(e);
  w.end_array().end_object();
}

void write_validator(JsonWriter& w, const std::optional<fullbody::TrajectoryReport>& report) {
  if (!report) {
    w.value(std::nan(""));  // null
    return;
  }
  const auto u = [](std::size_t n) { return static_cast<std::uint64_t>(n); };
  w.begin_object().field("ok", report->ok()).field("mode", "exact");
  w.field("configurations_checked", u(report->configurations_checked));
  w.field("interpolated_checked", u(report->interpolated_checked));
  w.field("min_stability_margin", report->min_stability_margin).key("violations").begin_array();
  for (const fullbody::TrajectoryViolation& v : report->violations) {
    w.begin_object().field("waypoint", u(v.waypoint)).field("substep", u(v.substep));
    w.field("message", v.message).end_object();
  }
  w.end_array().end_object();
}

std::string validator_text(const fullbody::TrajectoryReport& report, const std::string& indent) {
  char buf[256];
  if (report.ok()) {
    std::snprintf(buf, sizeof buf,
                  "ok (%zu configurations checked, %zu of them interpolated, exact mode; stability margin >= %.4f m)",
                  report.configurations_checked, report.interpolated_checked, report.min_stability_margin);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%zu violations (%zu configurations checked, exact mode)", report.violations.size(),
                report.configurations_checked);
  std::string out = buf;
  const std::size_t shown = std::min<std::size_t>(report.violations.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) out += "\n" + indent + report.violations[i].message;
  if (shown < report.violations.size())
    out += "\n" + indent + "... " + std::to_string(report.violations.size() - shown) + " more (all in --json)";
  return out;
}

std::string edge_text(const std::vector<fullbody::PrimitiveKind>& kinds) {
  std::array<std::size_t, fullbody::kPrimitiveKinds> n{};
  for (const fullbody::PrimitiveKind k : kinds) ++n.at(static_cast<std::size_t>(k));
  std::string out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (i == static_cast<std::size_t>(fullbody::PrimitiveKind::Snap) && n[i] == 0) continue;  // no macro-actions
    out += (i == 0 ? "" : ", ") + std::string(fullbody::to_string(static_cast<fullbody::PrimitiveKind>(i))) + " " +
           std::to_string(n[i]);
  }
  return out;
}

world::OverlayPolyline path_line(std::vector<Eigen::Vector3d> points, const char* colour, double width,
                                 const std::string& label) {
  world::OverlayPolyline p;
  p.points = std::move(points);
  p.style.stroke = colour;
  p.style.stroke_width = width;
  p.label = label;
  return p;
}

void draw_motion(world::SvgOverlay& overlay, const robot::Robot& robot, const std::vector<fullbody::Waypoint>& way,
                 std::size_t max_robots) {
  if (way.empty()) return;
  auto ctx = robot.make_context();
  for (const std::size_t i : drawn_waypoints(way, max_robots)) draw_robot(overlay, robot, way[i].q, *ctx);
  std::vector<Eigen::Vector3d> com, left, right;
  const std::size_t lf = foot_effector(robot, robot::Limb::LeftLeg);
  const std::size_t rf = foot_effector(robot, robot::Limb::RightLeg);
  for (const fullbody::Waypoint& p : way) {
    com.emplace_back(robot.center_of_mass(p.q, *ctx));
    left.emplace_back(robot.end_effector_pose(p.q, lf, *ctx).translation());
    right.emplace_back(robot.end_effector_pose(p.q, rf, *ctx).translation());
  }
  overlay.polylines.push_back(path_line(left, kTrackLeft, 1.0));
  overlay.polylines.push_back(path_line(right, kTrackRight, 1.0));
  overlay.polylines.push_back(path_line(com, kTrackCom, 1.5, "COM"));
}

}  // namespace mrmha::cli
