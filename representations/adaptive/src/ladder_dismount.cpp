#include "ladder_dismount.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "mrmha/ladder/lift.h"
#include "mrmha/world/text.h"

namespace mrmha::adaptive {
namespace dismount_detail {

using robot::Limb;

/// The rail solids of the space's ladder: [0] on its left (+lateral), [1] on its right.
std::array<std::size_t, 2> rail_solids(const ladder::LadderSpace& space) {
  std::array<std::size_t, 2> out{robot::kNone, robot::kNone};
  const std::vector<world::Solid>& solids = space.world().collision().solids();
  std::size_t found = 0;
  for (std::size_t i = 0; i < solids.size() && found < 2; ++i) {
    const world::Solid& s = solids[i];
    if (s.role == world::SolidRole::Rail && s.element.kind == world::ElementKind::Ladder &&
        s.element.index == space.ladder_index())
      out[found++] = i;
  }
  return out;
}

/// A hand's grasp frame on a rail (side +1: left) at height z above the ladder's foot: on the rail's centre line
/// (world/src/geometry.cpp, ladder_solids), heading the ladder's yaw.
Eigen::Isometry3d rail_grasp(const world::Ladder& l, double side, double z) {
  const double c = std::cos(l.incline);
  const double s = std::sin(l.incline);
  const double t = (z - 0.5 * s * l.rails.depth) / c;  // along the rail's axis
  const Eigen::Vector3d local(t * s, side * 0.5 * (l.width + l.rails.width), z);
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.translate(Eigen::Vector3d(l.pose.x, l.pose.y, l.pose.z));
  f.rotate(Eigen::AngleAxisd(l.pose.yaw, Eigen::Vector3d::UnitZ()));
  return f * Eigen::Translation3d(local);
}

std::string limb_name(Limb l) { return robot::to_string(l); }

}  // namespace dismount_detail

DismountMotion ladder_dismount(const robot::Robot& robot, const ladder::LadderSpace& space,
                               const ladder::LadderState& last, const robot::Configuration& from,
                               const robot::Configuration& after, const Eigen::Vector3d& away, robot::RobotContext& ctx,
                               const DismountOptions& options) {
  using dismount_detail::limb_name;
  using robot::Limb;
  DismountMotion out;
  const world::Ladder& l = space.ladder();
  if (!l.rails.enabled) {
    out.message = "ladder '" + l.name + "' has no rails to hold while stepping off its top";
    return out;
  }
  const std::array<std::size_t, 2> rails = dismount_detail::rail_solids(space);
  if (rails[1] == robot::kNone) {
    out.message = "ladder '" + l.name + "': its rails are not in the collision world";
    return out;
  }
  const int top = space.rungs();
  const double top_z = l.pose.z + l.top_rung_height();
  const double rail_top_z =
      l.pose.z + (l.top_rung_height() / std::cos(l.incline) + l.rails.extension) * std::cos(l.incline);
  const double hand_lo = top_z + options.rung_margin;
  const double hand_hi = rail_top_z - options.rail_top_margin;
  if (hand_hi < hand_lo) {
    out.message = "ladder '" + l.name + "': its rails end " + world::trimmed_text(rail_top_z - top_z, 2) +
                  " m above the top rung, too short to hold while stepping off";
    return out;
  }
  ladder::LadderContacts contacts = space.contacts(last);
  std::array<int, 2> foot_rung{last[Limb::LeftLeg].rung, last[Limb::RightLeg].rung};
  double hands_z = -1.0;  // the hands are on rungs
  robot::Configuration q = from;
  // A motion's waypoints after the ones so far (times offset), going to key `key`; the robot is then at its end.
  const auto append = [&](const fullbody::FullBodyTrajectory& t, std::size_t key) {
    const double t0 = out.trajectory.waypoints.empty() ? 0.0 : out.trajectory.waypoints.back().time;
    for (fullbody::Waypoint w : t.waypoints) {
      w.time += t0;
      out.trajectory.waypoints.push_back(std::move(w));
      out.key_of_waypoint.push_back(key);
    }
    q = out.trajectory.waypoints.back().q;
  };

  // One contact change: lift the contacts with `limb` at `target`, then move there.
  const auto change = [&](Limb limb, const Eigen::Isometry3d& target, std::size_t touching,
                          const std::string& what) -> bool {
    const bool along_rail =
        contacts.touching[ladder::index(limb)] == touching && (touching == rails[0] || touching == rails[1]);
    contacts.targets[ladder::index(limb)] = target;
    contacts.touching[ladder::index(limb)] = touching;
    const ladder::LadderLiftResult lift = ladder::lift_ladder_state(robot, contacts, ctx);
    if (!lift.ok()) {
      out.message = what + " (" + limb_name(limb) + "): the key does not lift: " + lift.message;
      return false;
    }
    fullbody::ContactMotionOptions mo;
    mo.snap = false;
    mo.away = away;
    mo.arm_ik = ladder::default_ladder_arm_ik();
    if (along_rail) {
      // Up a rail: the hand leaves it further back than a rung (a rail is one solid along the whole climb: it
      // may touch it only at its grasps).
      mo.retract = options.rail_retract;
    }
    const fullbody::ContactMotion m =
        fullbody::contact_motion(robot, space.world().collision(), q, lift.q, {{limb, false, false}}, ctx, mo);
    out.samples += m.samples;
    if (!m.ok || m.trajectory.waypoints.empty()) {
      out.message = what + " (" + limb_name(limb) + "): " + (m.ok ? std::string("no motion") : m.message);
      return false;
    }
    out.keys.push_back(lift.q);
    append(m.trajectory, out.keys.size() - 1);
    return true;
  };
  // The hands up the rails to `z` (left first), when they are lower.
  const auto hands_to = [&](double z, const std::string& what) -> bool {
    z = std::clamp(z, hand_lo, hand_hi);
    if (hands_z >= 0.0 && z <= hands_z + 0.01) return true;
    if (!change(Limb::LeftArm, dismount_detail::rail_grasp(l, 1.0, z - l.pose.z), rails[0], what)) return false;
    if (!change(Limb::RightArm, dismount_detail::rail_grasp(l, -1.0, z - l.pose.z), rails[1], what)) return false;
    hands_z = z;
    return true;
  };
  const auto foot_z = [&](int rung) { return l.pose.z + l.rung_height(rung) + l.rung_radius; };

  if (!hands_to(hand_lo, "the hands onto the rails")) return out;
  // The feet up to the top rung, the lower first (the left on a tie), at most two rungs above the other.
  while (foot_rung[0] < top || foot_rung[1] < top) {
    const std::size_t lower = foot_rung[0] <= foot_rung[1] ? 0 : 1;
    const int rung = std::min(top, std::max(foot_rung[1 - lower] + 1, foot_rung[lower] + 1));
    const int step = std::min(rung, foot_rung[lower] + space.params().max_rung_step);
    const Limb leg = lower == 0 ? Limb::LeftLeg : Limb::RightLeg;
    const std::string what = "the " + limb_name(leg) + " up to rung " + std::to_string(step);
    const double highest = foot_z(std::max(step, foot_rung[1 - lower]));
    if (!hands_to(highest + options.hand_above, what + ", the hands up the rails first")) return out;
    ladder::Contact c = last[leg];
    c.rung = step;
    if (!change(leg, space.contact_pose(leg, c).transform(), space.rung_solid(step), what)) return out;
    foot_rung[lower] = step;
  }
  // The feet from the top rung onto the top's edge, `edge` metres past the top rung (the top stance's feet
  // moved back), the hands on the rails: the left foot first, at a base between the top rung's and the edge
  // stance's (blends tried in order), then the right, the base over the edge stance. Each key is held by IK
  // (lift_ladder_state_at); it stands on two surfaces and holds the rails, so the ladder plane's stability
  // criterion does not apply to it and is not required.
  const Eigen::Vector3d fwd(-away.x(), -away.y(), 0.0);
  const Eigen::Vector3d top_line = space.contact_pose(Limb::LeftArm, {top, 0}).position();
  const double stance_past = (after.base.translation() - top_line).dot(fwd);
  const auto edge_pose = [&](Limb leg, double edge) {
    Eigen::Isometry3d sole = robot.end_effector_pose(after, robot.description().limb(leg).end_effector, ctx);
    const double past = (sole.translation() - top_line).dot(fwd);
    sole.pretranslate(-(past - edge) * fwd);
    return sole;
  };
  ladder::LadderLiftOptions lo;
  lo.require_stability = false;
  std::string tried;
  const auto base_at = [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate((1.0 - t) * a.translation() + t * b.translation());
    base.rotate(Eigen::Quaterniond(a.rotation()).slerp(t, Eigen::Quaterniond(b.rotation())));
    return base;
  };
  // One foot onto the edge with the base at `base`: the key, then the move; false (reason in `tried`) if not.
  const auto foot_to_edge = [&](Limb leg, const Eigen::Isometry3d& sole, const Eigen::Isometry3d& base,
                                const std::string& label) -> bool {
    ladder::LadderContacts c = contacts;
    c.targets[ladder::index(leg)] = sole;
    c.touching[ladder::index(leg)] = robot::kNone;  // sole_clearance above the top's surface
    const ladder::LadderLiftResult lift = ladder::lift_ladder_state_at(robot, c, base, ctx, lo);
    if (!lift.ok()) {
      tried += (tried.empty() ? "" : "; ") + (label + ": " + lift.message);
      return false;
    }
    fullbody::ContactMotionOptions mo;
    mo.snap = false;
    mo.away = away;
    mo.arm_ik = ladder::default_ladder_arm_ik();
    const fullbody::ContactMotion m =
        fullbody::contact_motion(robot, space.world().collision(), q, lift.q, {{leg, false, false}}, ctx, mo);
    out.samples += m.samples;
    if (!m.ok || m.trajectory.waypoints.empty()) {
      tried += (tried.empty() ? "" : "; ") + (label + ": " + (m.ok ? std::string("no motion") : m.message));
      return false;
    }
    contacts = c;
    out.keys.push_back(lift.q);
    append(m.trajectory, out.keys.size() - 1);
    return true;
  };
  bool on_edge = false;
  for (const double edge : options.edge_distances) {
    Eigen::Isometry3d edge_base = after.base;
    edge_base.pretranslate(-(stance_past - edge) * fwd);
    const robot::Configuration q_rung = q;
    const ladder::LadderContacts c_rung = contacts;
    const std::size_t keys = out.keys.size(), waypoints = out.trajectory.waypoints.size();
    bool left = false;
    for (const double b : options.step_blends) {
      if (foot_to_edge(
              Limb::LeftLeg, edge_pose(Limb::LeftLeg, edge), base_at(q.base, edge_base, b),
              "edge " + world::trimmed_text(edge, 2) + " m, left foot, base at " + world::trimmed_text(b, 2))) {
        left = true;
        break;
      }
    }
    if (left) {
      const Eigen::Isometry3d rung_base = q_rung.base;
      for (const double b : options.second_blends) {
        if (foot_to_edge(
                Limb::RightLeg, edge_pose(Limb::RightLeg, edge), base_at(rung_base, edge_base, b),
                "edge " + world::trimmed_text(edge, 2) + " m, right foot, base at " + world::trimmed_text(b, 2))) {
          on_edge = true;
          break;
        }
      }
      if (on_edge) break;
    }
    q = q_rung;  // undo the left foot's move
    contacts = c_rung;
    out.keys.resize(keys);
    out.trajectory.waypoints.resize(waypoints);
    out.key_of_waypoint.resize(waypoints);
  }
  if (!on_edge) {
    out.message = "the feet from the top rung onto the top's edge (" + std::to_string(options.edge_distances.size()) +
                  " edges tried): " + tried;
    return out;
  }
  // The hands off the rails: up over the rails' top, then to where they hang (as at the top stance, relative to
  // the base) moved ahead, up and in by one of `release` (tried in order; position-only IK): a key with the
  // arms free.
  std::string released_tried;
  bool released_ok = false;
  for (const DismountOptions::Release& r : options.release) {
    robot::Configuration released = q;
    bool reach = true;
    for (const Limb arm : {Limb::LeftArm, Limb::RightArm}) {
      // Where the hand hangs at the top stance, relative to the base, put at the base now, `ahead` in front.
      Eigen::Isometry3d t = q.base * after.base.inverse() *
                            robot.end_effector_pose(after, robot.description().limb(arm).end_effector, ctx);
      const Eigen::Vector3d lateral = q.base.rotation().col(1);  // the body's left
      const double side = arm == Limb::LeftArm ? 1.0 : -1.0;
      t.pretranslate(r.ahead * fwd + r.up * Eigen::Vector3d::UnitZ() - side * r.inward * lateral);
      const robot::IkResult ik = robot::solve_limb_ik(robot, arm, t, released, ctx, ladder::default_ladder_arm_ik());
      if (ik.position_error > 0.01) reach = false;
    }
    const std::string label = "hands " + world::trimmed_text(r.ahead, 2) + " m ahead, " + world::trimmed_text(r.up, 2) +
                              " m up, " + world::trimmed_text(r.inward, 2) + " m in";
    if (!reach) {
      released_tried += (released_tried.empty() ? "" : "; ") + (label + ": out of reach");
      continue;
    }
    fullbody::ContactMotionOptions mo;         // up over the rail's top (the hands hold it rail_top_margin below)
    mo.lift = options.rail_top_margin + 0.15;  // the frame this far above the rails' top
    mo.retract = 0.02;
    mo.arm_ik = ladder::default_ladder_arm_ik();
    mo.arm_ik_moving = true;
    const fullbody::ContactMotion rm =
        fullbody::contact_motion(robot, space.world().collision(), q, released,
                                 {{Limb::LeftArm, false, true}, {Limb::RightArm, false, true}}, ctx, mo);
    out.samples += rm.samples;
    if (!rm.ok || rm.trajectory.waypoints.empty()) {
      released_tried +=
          (released_tried.empty() ? "" : "; ") + (label + ": " + (rm.ok ? std::string("no motion") : rm.message));
      continue;
    }
    out.keys.push_back(released);
    append(rm.trajectory, out.keys.size() - 1);
    released_ok = true;
    break;
  }
  if (!released_ok) {
    out.message = "the hands off the rails, on the top's edge: " + released_tried;
    return out;
  }
  // The feet from the edge to the top stance, the hands by the body (free limbs keep their joints), to `after`;
  // the base's share of the motion tried in order.
  fullbody::ContactMotion m;
  std::string walk_tried;
  for (const double share : options.walk_base_shares) {
    fullbody::ContactMotionOptions mo;
    mo.away = away;
    mo.base_share = share;
    m = fullbody::contact_motion(robot, space.world().collision(), q, after,
                                 {{Limb::LeftLeg, false, false},
                                  {Limb::RightLeg, false, false},
                                  {Limb::LeftArm, true, true},
                                  {Limb::RightArm, true, true}},
                                 ctx, mo);
    out.samples += m.samples;
    if (m.ok && !m.trajectory.waypoints.empty()) break;
    walk_tried += (walk_tried.empty() ? "" : "; ") + ("base share " + world::trimmed_text(share, 2) + ": " +
                                                      (m.ok ? std::string("no motion") : m.message));
  }
  if (!m.ok || m.trajectory.waypoints.empty()) {
    out.message = "the feet from the top's edge to the top stance: " + walk_tried;
    return out;
  }
  append(m.trajectory, out.keys.size());
  out.ok = true;
  return out;
}

}  // namespace mrmha::adaptive
