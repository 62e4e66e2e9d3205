#include "mrmha/adaptive/crawl_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/crawl/lift.h"
#include "mrmha/robot/robot_description.h"

namespace mrmha::adaptive {

CrawlKnees crawl_knees(const robot::Robot& robot, const crawl::CrawlPosture& posture) {
  const robot::RobotModel& model = robot.model();
  const robot::RobotDescription& d = robot.description();
  CrawlKnees out;
  const std::vector<Eigen::Isometry3d> poses = [&] {
    std::vector<Eigen::Isometry3d> p;
    model.forward_kinematics(posture.q, p);
    return p;
  }();
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t c = 2 + side;  // the posture's contacts: left hand, right hand, left knee, right knee
    if (posture.contacts.size() != 4 || posture.contacts[c].links.empty())
      throw std::invalid_argument("crawl model: the posture has no knee contact " + std::to_string(c));
    const crawl::CrawlContact& knee = posture.contacts[c];
    // The link the contact point lies on: the one with a mesh vertex nearest to it (the posture's contact is the
    // lowest vertex of the knee's links).
    std::size_t on = knee.links.front();
    double nearest = std::numeric_limits<double>::infinity();
    for (const std::size_t l : knee.links)
      for (const robot::CollisionShape& sh : model.link(l).collision) {
        if (!sh.mesh) continue;
        for (const Eigen::Vector3d& v : sh.mesh->vertices) {
          const double dist = (poses[l] * (sh.origin * v) - knee.point).norm();
          if (dist < nearest) {
            nearest = dist;
            on = l;
          }
        }
      }
    const robot::LimbChain& leg = d.limb(out.legs[side]);
    fullbody::ContactPoint p;
    p.link = on;
    p.point = poses[on].inverse() * knee.point;
    p.links = knee.links;
    // The joints that place it: the leg's joints whose child link is that link or above it (the hip's, and the
    // knee's when the point is on the shin); the ankle keeps the posture's angles.
    for (std::size_t k = 0; k < leg.joints.size(); ++k)
      if (model.is_ancestor(model.joint(leg.joints[k]).child_link, on)) p.dofs.push_back(leg.dofs[k]);
    if (p.dofs.empty())
      throw std::invalid_argument("crawl model: the " + knee.name + " contact's link '" + model.link(on).name +
                                  "' is on no joint of the robot's " + robot::to_string(out.legs[side]));
    out.resting.push_back({knee.name, p.links, p.link, p.point});
    out.points[side] = std::move(p);
  }
  return out;
}

double motion_length(const robot::Robot& robot, const robot::Configuration& from, const fullbody::FullBodyTrajectory& t,
                     robot::RobotContext& ctx) {
  const robot::RobotDescription& d = robot.description();
  double len = 0.0;
  std::vector<Eigen::Isometry3d> prev = robot.forward_kinematics(from, ctx);
  Eigen::Vector3d base = from.base.translation();
  for (const fullbody::Waypoint& w : t.waypoints) {
    const std::vector<Eigen::Isometry3d> p = robot.forward_kinematics(w.q, ctx);
    double ee = 0.0;
    for (const robot::EndEffector& e : d.end_effectors)
      ee = std::max(ee, (p[e.link].translation() - prev[e.link].translation()).norm());
    len += ee + (w.q.base.translation() - base).norm();
    prev = p;
    base = w.q.base.translation();
  }
  return len;
}

CrawlMotion crawl_segment_motion(const robot::Robot& robot, const world::World& world,
                                 const crawl::CrawlPosture& posture, const std::vector<crawl::CrawlPose>& poses,
                                 std::size_t first_state, robot::RobotContext& ctx, const CrawlGaitOptions& o) {
  CrawlMotion out;
  if (poses.empty()) {
    out.message = "the crawl segment has no state";
    return out;
  }
  const CrawlKnees knees = crawl_knees(robot, posture);
  const auto lift = [&](const crawl::CrawlPose& pose, std::string& why) -> std::optional<robot::Configuration> {
    const crawl::CrawlLiftResult l = crawl::lift_crawl_state(robot, posture, pose, ctx);
    if (!l.ok()) {
      why = l.message;
      return std::nullopt;
    }
    return l.q;
  };
  std::string why;
  const std::optional<robot::Configuration> q0 = lift(poses.front(), why);
  if (!q0) {
    out.message = "crawl state " + std::to_string(first_state) + " does not lift: " + why;
    return out;
  }
  out.keys.push_back(*q0);
  fullbody::ContactMotionOptions mo;
  mo.retract = 0.0;  // straight up and down: the crawl's contacts are on the ground under the body
  mo.foot_retract = 0.0;
  mo.lift = o.lift;
  mo.max_step = o.max_step;
  mo.ik_tolerance = o.ik_tolerance;
  mo.ik.max_restarts = 5;  // few: a restart may jump to another branch of the arm
  mo.speed = 0.15;
  mo.point_ik.base_height = true;  // a knee is a point of the thigh: the hips follow the knees
  mo.point_ik.base_tilt = true;
  mo.point_ik.tolerance = 1e-4;
  // The hands hold their contact points first and their orientation as far as it goes (0.05 m per radian: the
  // folded arms are near their elbows' limits and cannot keep it exactly while the base moves; without any
  // orientation term the redundant arm drifts to another branch within a cycle, measured).
  robot::IkOptions arm = mo.ik;
  arm.orientation_weight = 0.05;
  mo.arm_ik = arm;
  mo.arm_ik_moving = true;
  for (std::size_t side = 0; side < 2; ++side)
    mo.contact_points[static_cast<std::size_t>(knees.legs[side])] = knees.points[side];
  // The gait: each side's knee, then its hand (see the header comment).
  const std::vector<fullbody::LimbMove> gait = {{robot::Limb::LeftLeg, false, false},
                                                {robot::Limb::LeftArm, false, false},
                                                {robot::Limb::RightLeg, false, false},
                                                {robot::Limb::RightArm, false, false}};
  fullbody::Waypoint first;
  first.q = out.keys.front();
  first.stance = first_state;
  first.left_contact = false;
  first.right_contact = false;
  out.trajectory.waypoints.push_back(std::move(first));
  double time = 0.0;
  // The knees' radius: the farthest a body point moves per radian of the base's turn (the knees, 0.53 m from the
  // COM on Atlas).
  double radius = 0.0;
  for (const crawl::CrawlContact& c : posture.contacts) radius = std::max(radius, c.point.head<2>().norm());
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const crawl::CrawlPose& a = poses[i];
    const crawl::CrawlPose& b = poses[i + 1];
    const double turn = world::wrap_angle(b.yaw - a.yaw);
    const double travel = std::max((b.planar() - a.planar()).norm(), radius * std::abs(turn));
    const auto cycles = static_cast<std::size_t>(std::max(1.0, std::ceil(travel / o.max_cycle - 1e-9)));
    for (std::size_t k = 1; k <= cycles; ++k) {
      const std::string what = "the crawl from plan state " + std::to_string(first_state + i) + " to " +
                               std::to_string(first_state + i + 1) + " (gait cycle " + std::to_string(k) + " of " +
                               std::to_string(cycles) + ")";
      const double t = static_cast<double>(k) / static_cast<double>(cycles);
      crawl::CrawlPose mid;
      mid.x = a.x + t * (b.x - a.x);
      mid.y = a.y + t * (b.y - a.y);
      mid.z = a.z + t * (b.z - a.z);
      mid.yaw = world::wrap_angle(a.yaw + t * turn);
      const std::optional<robot::Configuration> q1 = lift(mid, why);
      if (!q1) {
        out.message = what + ": " + (k == cycles ? "the state" : "its intermediate pose") + " does not lift: " + why;
        return out;
      }
      const robot::Configuration from = out.keys.back();
      out.keys.push_back(*q1);
      const fullbody::ContactMotion m = fullbody::contact_motion(robot, world.collision(), from, *q1, gait, ctx, mo);
      out.samples += m.samples;
      if (!m.ok) {
        out.message = what + ": " + m.message;
        return out;
      }
      out.cost += motion_length(robot, from, m.trajectory, ctx);
      for (fullbody::Waypoint w : m.trajectory.waypoints) {
        w.time += time;
        w.stance = first_state + i;
        w.left_contact = false;  // the feet are in the air while crawling
        w.right_contact = false;
        out.trajectory.waypoints.push_back(std::move(w));
      }
      time = out.trajectory.waypoints.back().time;
    }
  }
  out.ok = true;
  return out;
}

}  // namespace mrmha::adaptive
