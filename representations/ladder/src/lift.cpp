#include "mrmha/ladder/lift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/narrowphase/collision_object.h>

#include "mrmha/ladder/posture.h"
#include "mrmha/robot/lift_attempt.h"
#include "mrmha/robot/link_hits.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::ladder {

namespace {

using robot::CollisionMode;
using robot::CollisionQuery;
using robot::CollisionReport;
using robot::Configuration;
using robot::Robot;
using robot::RobotContext;

std::string num(double v) { return world::fixed_text(v, 3); }

struct Limbs {
  std::array<std::size_t, robot::kLimbCount> ee{};    // end effector indices
  std::array<std::size_t, robot::kLimbCount> link{};  // their links
};

Limbs limbs_of(const Robot& robot) {
  const robot::RobotDescription& d = robot.description();
  Limbs out;
  for (const Limb l : kAllLimbs) {
    const robot::LimbChain& chain = d.limb(l);
    if (chain.joints.empty() || chain.end_effector >= d.end_effectors.size())
      throw std::invalid_argument(std::string("lift_ladder_state: robot '") + d.name + "' has no " +
                                  robot::to_string(l) + " with an end effector");
    const robot::EndEffector& ee = d.end_effectors[chain.end_effector];
    if (is_leg(l) && (ee.kind != robot::EndEffectorKind::Foot || ee.contact_polygon.empty()))
      throw std::invalid_argument(std::string("lift_ladder_state: robot '") + d.name + "' has no " +
                                  robot::to_string(l) + " with a foot end effector");
    out.ee[index(l)] = chain.end_effector;
    out.link[index(l)] = ee.link;
  }
  return out;
}

}  // namespace

void LadderLiftOptions::validate() const {
  const LadderLiftOptions& o = *this;
  bool good = std::isfinite(o.sole_clearance) && o.sole_clearance >= 0.0 && std::isfinite(o.stability_margin) &&
              !o.distance_offsets.empty() && !o.along_offsets.empty() && !o.lean_offsets.empty();
  for (const double v : o.distance_offsets) good = good && std::isfinite(v);
  for (const double v : o.along_offsets) good = good && std::isfinite(v);
  for (const double v : o.lean_offsets) good = good && std::isfinite(v);
  if (!good)
    throw std::invalid_argument(
        "lift_ladder_state: invalid LadderLiftOptions (finite sole_clearance >= 0, finite stability_margin, at least "
        "one finite lean, distance and along offset required)");
  o.posture.validate();
}

namespace {

/// How far an attempt got (unstable > collision > IK > unreachable), for keeping the better of two failed attempts.
robot::AttemptRank rank(const LadderLiftResult& r) {
  int stage = 0;
  switch (r.failure) {
    case LadderLiftFailure::None: stage = 5; break;
    case LadderLiftFailure::Unstable: stage = 4; break;
    case LadderLiftFailure::SelfCollision:
    case LadderLiftFailure::WorldCollision: stage = 3; break;
    case LadderLiftFailure::Ik: stage = 2; break;
    case LadderLiftFailure::Unreachable: stage = 1; break;
  }
  return {stage, r.failure == LadderLiftFailure::Ik, r.contact_error, r.failure == LadderLiftFailure::Unstable,
          r.stability_margin};
}

bool better(const LadderLiftResult& a, const LadderLiftResult& b) { return robot::better_attempt(rank(a), rank(b)); }

/// Collision checks of a configuration whose limbs reached their targets; fills failure and message.
void check_collisions(const Robot& robot, const LadderContacts& c, const Limbs& limbs, RobotContext& ctx,
                      const LadderLiftOptions& options, LadderLiftResult& r) {
  CollisionQuery body;
  body.mode = options.mode;
  body.world_exempt_links.assign(limbs.link.begin(), limbs.link.end());
  const CollisionReport rep = robot.check_collision(r.q, ctx, body);
  const world::CollisionWorld* world = ctx.world();
  if (rep.collision) {
    robot::CollisionText t = robot::describe_collision(robot, r.q, ctx, rep, options.mode);
    r.failure = t.self ? LadderLiftFailure::SelfCollision : LadderLiftFailure::WorldCollision;
    r.message = std::move(t.message);
    return;
  }
  if (world == nullptr) return;
  const auto wctx = world->make_context();
  // The feet, raised by the clearance, exact geometry: free of everything.
  Configuration raised = r.q;
  raised.base.translation().z() += options.sole_clearance;
  {
    const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(raised, ctx);
    for (const Limb l : {Limb::LeftLeg, Limb::RightLeg}) {
      const std::size_t link = limbs.link[index(l)];
      const std::vector<std::size_t> hits =
          robot::link_world_hits(robot, link, poses[link], CollisionMode::Exact, *world, *wctx);
      if (!hits.empty()) {
        r.failure = LadderLiftFailure::WorldCollision;
        r.message = "foot link " + robot::quoted_link_name(robot, link) + " intersects " +
                    robot::solid_names(*world, hits) + " (checked " + num(options.sole_clearance) +
                    " m above its sole)";
        return;
      }
    }
  }
  // The hands, exact geometry: only the rung each holds.
  const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(r.q, ctx);
  for (const Limb l : {Limb::LeftArm, Limb::RightArm}) {
    const std::size_t link = limbs.link[index(l)];
    std::vector<std::size_t> hits =
        robot::link_world_hits(robot, link, poses[link], CollisionMode::Exact, *world, *wctx);
    const std::size_t held = c.touching[index(l)];
    hits.erase(std::remove(hits.begin(), hits.end(), held), hits.end());
    if (!hits.empty()) {
      r.failure = LadderLiftFailure::WorldCollision;
      r.message = "hand link " + robot::quoted_link_name(robot, link) + " collides with " +
                  robot::solid_names(*world, hits) + " (besides the rung it holds)";
      return;
    }
  }
}

LadderLiftResult attempt(const Robot& robot, const LadderContacts& c, const Limbs& limbs, const ClimbFrame& frame,
                         const Eigen::Isometry3d& base, RobotContext& ctx, const LadderLiftOptions& options) {
  LadderLiftResult r;
  r.q = robot.nominal_configuration();
  r.q.base = base;
  r.body_distance = -frame.depth(base.translation());
  r.along = frame.along(base.translation());
  {
    // The lean: the angle of the base's z axis from the ladder's axis, about the ladder's left axis.
    const Eigen::Vector3d z = base.linear().col(2);
    r.lean = std::atan2(z.dot(frame.normal), z.dot(frame.axis));
  }
  const std::string where =
      " (body " + num(r.body_distance) + " m behind the rungs, " + num(r.along) + " m along the ladder)";
  // Legs first (they carry the body), then arms.
  for (const Limb l : {Limb::LeftLeg, Limb::RightLeg, Limb::LeftArm, Limb::RightArm}) {
    robot::IkOptions ik = is_arm(l) ? options.arm_ik : options.leg_ik;
    ik.seed += static_cast<std::uint64_t>(index(l));
    const robot::IkResult res = robot::solve_limb_ik(robot, l, c.targets[index(l)], r.q, ctx, ik);
    r.contact_error = std::max(r.contact_error, res.position_error);
    if (!res.success) {
      r.failure = LadderLiftFailure::Ik;
      r.message = std::string(robot::to_string(l)) + " IK: the " + (is_arm(l) ? "hand" : "sole") + " stays " +
                  num(res.position_error) + " m and " + num(res.orientation_error) + " rad from its target" + where;
      return r;
    }
  }
  check_collisions(robot, c, limbs, ctx, options, r);
  if (!r.ok()) {
    r.message += where;
    return r;
  }
  r.stability_margin = ladder_stability_margin(robot, r.q, c, ctx, &r.com);
  if (options.require_stability && r.stability_margin < options.stability_margin) {
    r.failure = LadderLiftFailure::Unstable;
    r.message = "unstable: the centre of mass projects " + num(r.stability_margin) +
                " m from the boundary of the contacts' hull on the rung plane (positive inside), " +
                num(options.stability_margin) + " m required" + where;
  }
  return r;
}

}  // namespace

const char* to_string(LadderLiftFailure f) noexcept {
  switch (f) {
    case LadderLiftFailure::None: return "none";
    case LadderLiftFailure::Unreachable: return "unreachable";
    case LadderLiftFailure::Ik: return "ik";
    case LadderLiftFailure::SelfCollision: return "self collision";
    case LadderLiftFailure::WorldCollision: return "world collision";
    case LadderLiftFailure::Unstable: return "unstable";
  }
  return "?";
}

double ladder_stability_margin(const Robot& robot, const Configuration& q, const LadderContacts& contacts,
                               RobotContext& ctx, Eigen::Vector3d* com) {
  const Limbs limbs = limbs_of(robot);
  const ClimbFrame frame = ClimbFrame::of(contacts.ladder);
  std::vector<Eigen::Vector2d> pts;
  for (const Limb l : kAllLimbs) {
    const Eigen::Isometry3d& t = contacts.targets[index(l)];
    if (is_leg(l)) {
      for (const Eigen::Vector2d& v : robot.description().end_effectors[limbs.ee[index(l)]].contact_polygon) {
        const Eigen::Vector3d p = t * Eigen::Vector3d(v.x(), v.y(), 0.0);
        pts.emplace_back(frame.lateral(p), frame.along(p));
      }
    } else {
      pts.emplace_back(frame.lateral(t.translation()), frame.along(t.translation()));
    }
  }
  const std::vector<Eigen::Vector2d> hull = robot::convex_hull(std::move(pts));
  const Eigen::Vector3d c = robot.center_of_mass(q, ctx);
  if (com != nullptr) *com = c;
  return robot::signed_distance_to_polygon(hull, Eigen::Vector2d(frame.lateral(c), frame.along(c)));
}

LadderLiftResult lift_ladder_state_at(const Robot& robot, const LadderContacts& contacts, const Eigen::Isometry3d& base,
                                      RobotContext& ctx, const LadderLiftOptions& options) {
  robot.check_context(ctx);
  options.validate();
  for (const Eigen::Isometry3d& t : contacts.targets) {
    if (!t.matrix().allFinite()) throw std::invalid_argument("lift_ladder_state_at: non-finite contact target");
  }
  if (!base.matrix().allFinite()) throw std::invalid_argument("lift_ladder_state_at: non-finite base pose");
  LadderLiftResult r = attempt(robot, contacts, limbs_of(robot), ClimbFrame::of(contacts.ladder), base, ctx, options);
  r.attempts = 1;
  return r;
}

LadderLiftResult lift_ladder_state(const Robot& robot, const LadderContacts& contacts, RobotContext& ctx,
                                   const LadderLiftOptions& options) {
  robot.check_context(ctx);
  options.validate();
  for (const Eigen::Isometry3d& t : contacts.targets) {
    if (!t.matrix().allFinite()) throw std::invalid_argument("lift_ladder_state: non-finite contact target");
  }
  const Limbs limbs = limbs_of(robot);
  const ClimbingBody body = measure_climbing_body(robot, ctx, options.posture);
  const ClimbFrame frame = ClimbFrame::of(contacts.ladder);
  std::array<Eigen::Vector3d, robot::kLimbCount> points{};
  for (const Limb l : kAllLimbs) points[index(l)] = contacts.targets[index(l)].translation();
  const double d0 = body_distance(frame, body, points);
  LadderLiftResult best;
  bool first = true;
  int attempts = 0;
  for (const double loff : options.lean_offsets) {
    for (const double doff : options.distance_offsets) {
      const BodyPlacement p = place_body(frame, body, points, d0 + doff, options.posture.lean + loff);
      if (!p.reachable) {
        if (first) {
          best.q = robot.nominal_configuration();
          best.q.base = p.base;
          best.failure = LadderLiftFailure::Unreachable;
          best.body_distance = p.distance;
          best.along = p.along;
          best.lean = p.lean;
          best.message = std::string(robot::to_string(p.worst)) +
                         " out of reach: no body position along the ladder at " + num(p.distance) +
                         " m behind the rungs (lean " + num(p.lean) + " rad) lets every limb reach";
          first = false;
        }
        continue;
      }
      for (const double aoff : options.along_offsets) {
        const double along = p.along + aoff;
        if (along < p.along_lo || along > p.along_hi) continue;  // outside the reach intervals
        ++attempts;
        LadderLiftResult r =
            attempt(robot, contacts, limbs, frame, frame.body_pose(along, p.lateral, p.distance, p.lean), ctx, options);
        if (r.ok()) {
          r.attempts = attempts;
          return r;
        }
        if (first || better(r, best)) best = std::move(r);
        first = false;
      }
    }
  }
  if (first) {  // no placement at all (cannot happen: the middle of a reachable interval is inside it)
    best.q = robot.nominal_configuration();
    best.failure = LadderLiftFailure::Unreachable;
    best.message = "no body placement to try";
  }
  best.attempts = attempts;
  return best;
}

}  // namespace mrmha::ladder
