#include "mrmha/footstep/lift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/narrowphase/collision_object.h>

#include "mrmha/robot/lift_attempt.h"
#include "mrmha/robot/link_hits.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::footstep {

namespace {

using robot::CollisionMode;
using robot::CollisionQuery;
using robot::CollisionReport;
using robot::Configuration;
using robot::Limb;
using robot::Robot;
using robot::RobotContext;

/// "%.3f" of a value.
std::string mm3(double v) { return world::fixed_text(v, 3); }

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

/// Heading (yaw of the x axis projected on the ground) of a frame.
double heading(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }

/// Circular mean of two angles; the first when they are opposite.
/// Area centroid of a convex polygon; the vertex mean when it has no area.
Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& poly) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : poly) mean += p;
  if (!poly.empty()) mean /= static_cast<double>(poly.size());
  if (poly.size() < 3) return mean;
  double area2 = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    // Relative to the mean: better conditioned far from the origin.
    const Eigen::Vector2d a = poly[i] - mean;
    const Eigen::Vector2d b = poly[(i + 1) % poly.size()] - mean;
    const double w = a.x() * b.y() - b.x() * a.y();
    area2 += w;
    c += w * (a + b);
  }
  if (std::abs(area2) < 1e-14) return mean;
  return mean + c / (3.0 * area2);
}

/// A leg's data from the description, checked.
struct Leg {
  Limb limb = Limb::LeftLeg;
  std::size_t ee = robot::kNone;    // end effector index
  std::size_t link = robot::kNone;  // foot link
  // Reach pre-check. The first joint's origin (the hip) is fixed in the base
  // frame (torso joints nominal), the last one's (the ankle) in the sole
  // frame, so a sole target puts the ankle at a known point; the distance
  // hip-ankle is at most the sum of the fixed distances between consecutive
  // joint origins (+infinity with a prismatic joint).
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();    // in the base frame
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();  // in the sole frame
  double reach = std::numeric_limits<double>::infinity();
};

Leg leg_of(const Robot& robot, Limb limb) {
  const robot::RobotDescription& d = robot.description();
  const robot::LimbChain& chain = d.limb(limb);
  if (chain.joints.empty() || chain.end_effector >= d.end_effectors.size() ||
      d.end_effectors[chain.end_effector].kind != robot::EndEffectorKind::Foot ||
      d.end_effectors[chain.end_effector].contact_polygon.empty())
    throw std::invalid_argument(std::string("lift: robot '") + d.name + "' has no " + robot::to_string(limb) +
                                " with a foot end effector");
  Leg leg;
  leg.limb = limb;
  leg.ee = chain.end_effector;
  leg.link = d.end_effectors[chain.end_effector].link;
  return leg;
}

/// What the nominal pose says about where the pelvis goes.
struct NominalFrame {
  Configuration q;
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();  // COM - base, x-y in the base frame
  double height = 0.0;                                   // base z above the soles (their mean)
};

/// The nominal frame, and the legs' reach data from the nominal pose.
NominalFrame nominal_frame(const Robot& robot, Leg& left, Leg& right, RobotContext& ctx) {
  NominalFrame n;
  n.q = robot.nominal_configuration();
  const Eigen::Vector3d com = robot.center_of_mass(n.q, ctx);
  const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(n.q, ctx);
  const Eigen::Isometry3d base_inv = n.q.base.inverse();
  const auto joints = robot.model().joints();
  for (Leg* leg : {&left, &right}) {
    // A revolute joint's child frame has its origin on the axis at the joint.
    std::vector<Eigen::Vector3d> points;
    bool prismatic = false;
    for (const std::size_t j : robot.description().limb(leg->limb).joints) {
      prismatic = prismatic || joints[j].type == robot::JointType::Prismatic;
      points.push_back(poses[joints[j].child_link].translation());
    }
    leg->hip = base_inv * points.front();
    leg->ankle = robot.end_effector_pose(poses, leg->ee).inverse() * points.back();
    double reach = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) reach += (points[i] - points[i - 1]).norm();
    leg->reach = prismatic ? std::numeric_limits<double>::infinity() : reach;
  }
  const double sole_z = 0.5 * (robot.end_effector_pose(poses, left.ee).translation().z() +
                               robot.end_effector_pose(poses, right.ee).translation().z());
  n.com_offset = (base_inv * com).head<2>();
  n.height = n.q.base.translation().z() - sole_z;
  return n;
}

/// One leg to place: its data and its target sole frame.
struct LegTarget {
  Leg leg;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// The problem, common to both entry points.
struct LiftProblem {
  std::array<LegTarget, 2> legs;           // left, right
  std::vector<std::size_t> contacts;       // end effectors in support
  std::vector<std::size_t> support_links;  // their links: exempt from the world, checked raised
  std::vector<Eigen::Vector2d> polygon;    // the support polygon of the targets
  double yaw = 0.0;                        // pelvis heading
  double lower_z = 0.0;                    // the lower sole target's height
};

/// Collision checks of a stable configuration; fills failure and message of `r`.
void check_collisions(const Robot& robot, const LiftProblem& p, RobotContext& ctx, const LiftOptions& options,
                      LiftResult& r) {
  CollisionQuery body;
  body.mode = options.mode;
  body.world_exempt_links = p.support_links;
  const CollisionReport rep = robot.check_collision(r.q, ctx, body);
  if (rep.collision) {
    robot::CollisionText t = robot::describe_collision(robot, r.q, ctx, rep, options.mode);
    r.failure = t.self ? LiftFailure::SelfCollision : LiftFailure::WorldCollision;
    r.message = std::move(t.message);
    return;
  }
  const world::CollisionWorld* world = ctx.world();
  if (world == nullptr) return;
  // The supporting feet alone, raised by the clearance, exact geometry. First
  // the bounding box of each foot shape (in its own frame: tight for a foot
  // standing flat): free for a foot on open ground, and then the meshes
  // need not be asked (they cost 0.1 ms against a surface 2 mm below).
  Configuration raised = r.q;
  raised.base.translation().z() += options.sole_clearance;
  const robot::RobotCollisionModel& cm = robot.collision_model();
  const std::vector<Eigen::Isometry3d>& raised_poses = robot.forward_kinematics(raised, ctx);
  const auto wctx = world->make_context();
  bool boxes_free = true;
  for (const std::size_t link : p.support_links) {
    const auto [first, last] = cm.exact_range(link);
    for (std::size_t i = first; i < last && boxes_free; ++i) {
      const fcl::AABBd& box = cm.exact_shapes()[i].geometry->aabb_local;
      const Eigen::Isometry3d pose =
          raised_poses[link] * cm.exact_shapes()[i].origin * Eigen::Translation3d(box.center());
      const Eigen::Vector3d size(box.width(), box.height(), box.depth());
      boxes_free = !world->box_collides(size.cwiseMax(1e-9), pose, *wctx);
    }
  }
  if (boxes_free) return;
  CollisionQuery feet;
  feet.mode = CollisionMode::Exact;
  feet.self = false;
  const std::size_t links = robot.model().links().size();
  for (std::size_t l = 0; l < links; ++l) {
    if (std::find(p.support_links.begin(), p.support_links.end(), l) == p.support_links.end())
      feet.world_exempt_links.push_back(l);
  }
  const CollisionReport frep = robot.check_collision(raised, ctx, feet);
  if (frep.collision) {
    r.failure = LiftFailure::WorldCollision;
    if (frep.pairs.empty()) {
      r.message = "a foot intersects the world (checked " + mm3(options.sole_clearance) + " m above its sole)";
      return;
    }
    const std::size_t link = frep.pairs.front().link_a;
    const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(raised, ctx);
    r.message = "foot link " + robot::quoted_link_name(robot, link) + " intersects " +
                robot::link_hit_names(robot, poses, link, CollisionMode::Exact, *world) + " (checked " +
                mm3(options.sole_clearance) + " m above its sole)";
  }
}

/// How far an attempt got (collision > unstable > IK), for keeping the better of two failed attempts.
robot::AttemptRank rank(const LiftResult& r) {
  int stage = 0;
  switch (r.failure) {
    case LiftFailure::None: stage = 4; break;
    case LiftFailure::SelfCollision:
    case LiftFailure::WorldCollision: stage = 3; break;
    case LiftFailure::Unstable: stage = 2; break;
    case LiftFailure::Ik: stage = 1; break;
  }
  return {stage, r.failure == LiftFailure::Ik, r.foot_position_error, r.failure == LiftFailure::Unstable,
          r.stability_margin};
}

/// The same progress: keep the earlier (higher pelvis).
bool better(const LiftResult& a, const LiftResult& b) { return robot::better_attempt(rank(a), rank(b)); }

/// One pelvis height and COM target: IK, COM placement, collisions.
LiftResult attempt(const Robot& robot, const LiftProblem& p, const NominalFrame& nominal, double height,
                   const Eigen::Vector2d& target, RobotContext& ctx, const LiftOptions& options) {
  LiftResult r;
  r.pelvis_height = height;
  r.q = nominal.q;
  const Eigen::Rotation2Dd yaw(p.yaw);
  const std::string where = " (pelvis " + mm3(height) + " m above the lower sole)";
  Eigen::Vector2d xy = target - (yaw * nominal.com_offset);
  for (int it = 0;; ++it) {
    r.pelvis_iterations = it;
    r.q.base =
        Eigen::Translation3d(xy.x(), xy.y(), p.lower_z + height) * Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ());
    r.foot_position_error = 0.0;
    for (const LegTarget& leg : p.legs) {
      const double distance = (r.q.base * leg.leg.hip - leg.pose * leg.leg.ankle).norm();
      if (distance > leg.leg.reach) {
        r.failure = LiftFailure::Ik;
        r.foot_position_error = std::max(r.foot_position_error, distance - leg.leg.reach);
        r.message = std::string(robot::to_string(leg.leg.limb)) + " IK: the sole target puts the ankle " +
                    mm3(distance) + " m from the hip, beyond the leg's reach of " + mm3(leg.leg.reach) + " m" + where;
        return r;
      }
      robot::IkOptions ik = options.ik;
      ik.seed = options.ik.seed + static_cast<std::uint64_t>(leg.leg.limb);
      const robot::IkResult res = robot::solve_limb_ik(robot, leg.leg.limb, leg.pose, r.q, ctx, ik);
      r.foot_position_error = std::max(r.foot_position_error, res.position_error);
      if (!res.success) {
        r.failure = LiftFailure::Ik;
        r.message = std::string(robot::to_string(leg.leg.limb)) + " IK: the sole stays " + mm3(res.position_error) +
                    " m and " + mm3(res.orientation_error) + " rad from its target" + where;
        return r;
      }
    }
    const robot::StabilityReport st = robot::static_stability(robot, r.q, p.contacts, options.stability_margin, ctx);
    r.stability_margin = st.margin;
    if (st.stable) break;
    if (it >= options.max_pelvis_iterations) {
      r.failure = LiftFailure::Unstable;
      r.message = "unstable: the centre of mass projects " + mm3(st.margin) +
                  " m from the support polygon's boundary (positive inside), " + mm3(options.stability_margin) +
                  " m required, after " + std::to_string(it) + " pelvis re-placements" + where;
      return r;
    }
    xy += target - st.com.head<2>();
  }
  check_collisions(robot, p, ctx, options, r);
  return r;
}

void check_options(const LiftOptions& o) {
  bool good = std::isfinite(o.stability_margin) && std::isfinite(o.sole_clearance) && o.sole_clearance >= 0.0 &&
              o.max_pelvis_iterations >= 0 && !o.pelvis_height_offsets.empty() && !o.com_targets.empty();
  for (const double h : o.pelvis_height_offsets) good = good && std::isfinite(h);
  for (const Eigen::Vector2d& c : o.com_targets) good = good && c.allFinite() && c.cwiseAbs().maxCoeff() <= 1.0;
  if (!good)
    throw std::invalid_argument(
        "lift: invalid LiftOptions (finite stability_margin, finite sole_clearance >= 0, max_pelvis_iterations >= 0, "
        "at least one finite pelvis height offset and one COM target with components in [-1, 1] required)");
}

/// How far the COM target may move from `from` along the unit vector `u`
/// keeping `margin` inside the convex polygon (0 when `from` has less). The
/// signed distance is concave along a line: bisection.
double room(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& from, const Eigen::Vector2d& u,
            double margin) {
  auto inside = [&](double t) { return robot::signed_distance_to_polygon(polygon, from + t * u) >= margin; };
  if (!inside(0.0)) return 0.0;
  double lo = 0.0;
  double hi = 0.1;
  while (inside(hi) && hi < 100.0) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return lo;
}

LiftResult solve(const Robot& robot, const LiftProblem& p, const NominalFrame& nominal, RobotContext& ctx,
                 const LiftOptions& options) {
  const Eigen::Vector2d centre = centroid(p.polygon);
  const Eigen::Rotation2Dd yaw(p.yaw);
  const Eigen::Vector2d fwd = yaw * Eigen::Vector2d::UnitX();
  const Eigen::Vector2d left = yaw * Eigen::Vector2d::UnitY();
  const double m = options.stability_margin;
  // Room forward, backward, left, right of the centroid.
  const std::array<double, 4> rooms = {room(p.polygon, centre, fwd, m), room(p.polygon, centre, -fwd, m),
                                       room(p.polygon, centre, left, m), room(p.polygon, centre, -left, m)};
  LiftResult best;
  bool first = true;
  for (const double offset : options.pelvis_height_offsets) {
    const double height = nominal.height + offset;
    if (height <= 0.0) continue;
    for (std::size_t k = 0; k < options.com_targets.size(); ++k) {
      const Eigen::Vector2d& f = options.com_targets[k];
      const Eigen::Vector2d shift(f.x() * (f.x() >= 0.0 ? rooms[0] : rooms[1]),
                                  f.y() * (f.y() >= 0.0 ? rooms[2] : rooms[3]));
      if (k > 0 && shift.isZero()) continue;  // no room: the centroid again
      LiftResult r = attempt(robot, p, nominal, height, centre + yaw * shift, ctx, options);
      r.com_shift = shift;
      if (r.ok()) return r;
      const bool retry = r.failure == LiftFailure::WorldCollision;
      if (first || better(r, best)) best = std::move(r);
      first = false;
      // Another COM target is for world collisions (next to an obstacle).
      if (k == 0 && !retry) break;
    }
  }
  if (first) {
    best.failure = LiftFailure::Ik;
    best.message = "no pelvis height above the soles to try (all pelvis_height_offsets too low)";
  }
  return best;
}

}  // namespace

const char* to_string(LiftFailure f) noexcept {
  switch (f) {
    case LiftFailure::None: return "none";
    case LiftFailure::Ik: return "ik";
    case LiftFailure::Unstable: return "unstable";
    case LiftFailure::SelfCollision: return "self collision";
    case LiftFailure::WorldCollision: return "world collision";
  }
  return "?";
}

LiftResult lift_stance(const Robot& robot, const FootPose& left, const FootPose& right, RobotContext& ctx,
                       const LiftOptions& options) {
  robot.check_context(ctx);
  check_options(options);
  if (!left.position().allFinite() || !std::isfinite(left.yaw) || !right.position().allFinite() ||
      !std::isfinite(right.yaw))
    throw std::invalid_argument("lift_stance: non-finite foot pose");
  Leg l = leg_of(robot, Limb::LeftLeg);
  Leg r = leg_of(robot, Limb::RightLeg);
  const NominalFrame nominal = nominal_frame(robot, l, r, ctx);
  LiftProblem p;
  p.legs[0].leg = l;
  p.legs[0].pose = left.transform();
  p.legs[1].leg = r;
  p.legs[1].pose = right.transform();
  p.contacts = {l.ee, r.ee};
  p.support_links = {l.link, r.link};
  if (l.link == r.link) p.support_links.pop_back();
  std::vector<Eigen::Vector2d> pts = sole_in_world(left, robot.description().end_effectors[l.ee].contact_polygon);
  const std::vector<Eigen::Vector2d> rs = sole_in_world(right, robot.description().end_effectors[r.ee].contact_polygon);
  pts.insert(pts.end(), rs.begin(), rs.end());
  p.polygon = robot::convex_hull(std::move(pts));
  p.yaw = world::mean_heading(left.yaw, right.yaw);
  p.lower_z = std::min(left.z, right.z);
  return solve(robot, p, nominal, ctx, options);
}

LiftResult lift_single_support(const Robot& robot, Foot stance, const FootPose& stance_pose,
                               const Eigen::Isometry3d& swing_foot_pose, RobotContext& ctx,
                               const LiftOptions& options) {
  robot.check_context(ctx);
  check_options(options);
  if (!stance_pose.position().allFinite() || !std::isfinite(stance_pose.yaw) || !finite(swing_foot_pose))
    throw std::invalid_argument("lift_single_support: non-finite foot pose");
  Leg l = leg_of(robot, Limb::LeftLeg);
  Leg r = leg_of(robot, Limb::RightLeg);
  const NominalFrame nominal = nominal_frame(robot, l, r, ctx);
  const bool left_stance = stance == Foot::Left;
  const Leg& st = left_stance ? l : r;
  LiftProblem p;
  p.legs[0].leg = l;
  p.legs[0].pose = left_stance ? stance_pose.transform() : swing_foot_pose;
  p.legs[1].leg = r;
  p.legs[1].pose = left_stance ? swing_foot_pose : stance_pose.transform();
  p.contacts = {st.ee};
  p.support_links = {st.link};
  p.polygon = robot::convex_hull(sole_in_world(stance_pose, robot.description().end_effectors[st.ee].contact_polygon));
  p.yaw = world::mean_heading(stance_pose.yaw, heading(swing_foot_pose));
  p.lower_z = std::min(stance_pose.z, swing_foot_pose.translation().z());
  return solve(robot, p, nominal, ctx, options);
}

}  // namespace mrmha::footstep
