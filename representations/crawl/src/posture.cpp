#include "mrmha/crawl/posture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/crawl/lift.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/text.h"

namespace mrmha::crawl {

namespace {

using robot::Configuration;
using robot::Limb;
using robot::Robot;
using robot::RobotContext;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kContactTolerance = 1e-5;  // contact vertices on the ground to this

std::string num(double v) { return world::fixed_text(v, 3); }

/// Points of a collision shape in its link's frame: a mesh's vertices, a box's
/// corners, a cylinder's rims and a sphere's poles and equator (64 points per circle).
std::vector<Eigen::Vector3d> shape_points(const robot::CollisionShape& s) {
  std::vector<Eigen::Vector3d> local;
  switch (s.type) {
    case robot::ShapeType::Mesh:
      if (s.mesh) local = s.mesh->vertices;
      break;
    case robot::ShapeType::Box:
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d h = 0.5 * s.box_size;
        local.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
      }
      break;
    case robot::ShapeType::Cylinder:
    case robot::ShapeType::Sphere: {
      const bool cyl = s.type == robot::ShapeType::Cylinder;
      for (int i = 0; i < 64; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 64.0;
        const double c = s.radius * std::cos(a);
        const double d = s.radius * std::sin(a);
        if (cyl) {
          local.emplace_back(c, d, 0.5 * s.length);
          local.emplace_back(c, d, -0.5 * s.length);
        } else {
          local.emplace_back(c, d, 0.0);
          local.emplace_back(c, 0.0, d);
          local.emplace_back(0.0, c, d);
        }
      }
      break;
    }
  }
  for (Eigen::Vector3d& p : local) p = s.origin * p;
  return local;
}

/// The robot's geometry and the names the options refer to, resolved once.
struct Model {
  const Robot& robot;
  std::vector<std::vector<Eigen::Vector3d>> points;  // per link, in the link frame
  std::vector<std::pair<std::size_t, double>> seed;  // (dof, value)
  std::array<std::size_t, 2> hip_dof{};
  std::array<std::size_t, 2> knee_dof{};
  std::array<std::vector<std::size_t>, 2> knee_links;
  std::array<std::size_t, 2> shoulder_link{};
  std::array<std::size_t, 2> hand_link{};
  std::array<std::size_t, 2> hand_ee{};
  std::array<Eigen::Matrix3d, 2> hand_axes;  // columns: finger axis, palm normal, their cross product (link frame)
};

std::size_t joint_of(const Robot& robot, const std::string& name, const char* option) {
  const auto j = robot.model().find_joint(name);
  if (!j || !robot.model().joint(*j).active())
    throw std::invalid_argument("crawl posture: robot '" + robot.description().name + "' has no active joint '" + name +
                                "' (CrawlPostureOptions::" + option + ")");
  return *j;
}

std::size_t link_of(const Robot& robot, const std::string& name, const char* option) {
  const auto l = robot.model().find_link(name);
  if (!l)
    throw std::invalid_argument("crawl posture: robot '" + robot.description().name + "' has no link '" + name +
                                "' (CrawlPostureOptions::" + option + ")");
  return *l;
}

Model resolve(const Robot& robot, const CrawlPostureOptions& o) {
  Model m{robot, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  const robot::RobotModel& model = robot.model();
  m.points.resize(model.links().size());
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    for (const robot::CollisionShape& s : model.link(l).collision) {
      const std::vector<Eigen::Vector3d> p = shape_points(s);
      m.points[l].insert(m.points[l].end(), p.begin(), p.end());
    }
  }
  for (const auto& [name, value] : o.joints) {
    const robot::Joint& j = model.joint(joint_of(robot, name, "joints"));
    if (!(value >= j.lower && value <= j.upper))
      throw std::invalid_argument("crawl posture: joint '" + name + "' value " + num(value) + " outside its limits [" +
                                  num(j.lower) + ", " + num(j.upper) + "]");
    m.seed.emplace_back(j.dof, value);
  }
  for (std::size_t side = 0; side < 2; ++side) {
    m.hip_dof[side] = model.joint(joint_of(robot, o.hip_pitch_joints[side], "hip_pitch_joints")).dof;
    const robot::Joint& knee = model.joint(joint_of(robot, o.knee_joints[side], "knee_joints"));
    m.knee_dof[side] = knee.dof;
    m.knee_links[side] = {std::min(knee.parent_link, knee.child_link), std::max(knee.parent_link, knee.child_link)};
    m.shoulder_link[side] = link_of(robot, o.shoulder_links[side], "shoulder_links");
    const robot::LimbChain& arm = robot.description().limb(side == 0 ? Limb::LeftArm : Limb::RightArm);
    if (arm.joints.empty() || arm.end_effector >= robot.description().end_effectors.size() ||
        robot.description().end_effectors[arm.end_effector].kind != robot::EndEffectorKind::Hand)
      throw std::invalid_argument("crawl posture: robot '" + robot.description().name + "' has no " +
                                  robot::to_string(side == 0 ? Limb::LeftArm : Limb::RightArm) +
                                  " with a hand end effector");
    const robot::EndEffector& ee = robot.description().end_effectors[arm.end_effector];
    m.hand_ee[side] = arm.end_effector;
    m.hand_link[side] = ee.link;
    if (m.points[ee.link].empty())
      throw std::invalid_argument("crawl posture: hand link '" + model.link(ee.link).name + "' has no geometry");
    // Finger axis: from the link origin to the end-effector frame; palm normal:
    // of the link axes across it, the one along which the hand is thinnest.
    const Eigen::Vector3d f = ee.frame.translation();
    if (f.norm() < 1e-6)
      throw std::invalid_argument("crawl posture: end effector '" + ee.name +
                                  "' is at its link's origin: no finger axis to lay the hand along");
    const Eigen::Vector3d fu = f.normalized();
    Eigen::Vector3d palm = Eigen::Vector3d::Zero();
    double thinnest = kInf;
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
      if (std::abs(axis.dot(fu)) > 0.5) continue;
      double lo = kInf;
      double hi = -kInf;
      for (const Eigen::Vector3d& p : m.points[ee.link]) {
        lo = std::min(lo, p.dot(axis));
        hi = std::max(hi, p.dot(axis));
      }
      if (hi - lo < thinnest) {
        thinnest = hi - lo;
        palm = axis;
      }
    }
    palm = (palm - palm.dot(fu) * fu).normalized();
    m.hand_axes[side].col(0) = fu;
    m.hand_axes[side].col(1) = palm;
    m.hand_axes[side].col(2) = fu.cross(palm);
  }
  return m;
}

/// The lowest point of the links' geometry at `poses`.
Eigen::Vector3d lowest(const Model& m, const std::vector<Eigen::Isometry3d>& poses,
                       const std::vector<std::size_t>& links) {
  Eigen::Vector3d best(0.0, 0.0, kInf);
  for (const std::size_t l : links) {
    for (const Eigen::Vector3d& p : m.points[l]) {
      const Eigen::Vector3d w = poses[l] * p;
      if (w.z() < best.z()) best = w;
    }
  }
  return best;
}

enum class Reason { Ik, Knees, Hands, TooHigh, TooWide, LowLink, Collision, Unstable };
constexpr std::array<const char*, 8> kReasonNames = {"IK",        "knees not level", "hand not on the ground",
                                                     "too high",  "too wide",        "a link too low",
                                                     "collision", "unstable"};

struct Failure {
  Reason reason = Reason::Ik;
  std::string message;
};

struct Candidate {
  double pitch = 0.0;
  Eigen::Vector2d legs{0.0, 0.0};
  double forward = 0.0;
  double tilt = 0.0;
};

/// Builds and checks one candidate in the ground frame; returns the posture (not yet in the COM frame) or a failure.
bool build(const Model& m, const CrawlPostureOptions& o, const Candidate& c, RobotContext& ctx, CrawlPosture& out,
           Failure& why) {
  const Robot& robot = m.robot;
  const robot::RobotModel& model = robot.model();
  Configuration q = robot.nominal_configuration();
  q.base = Eigen::Translation3d(0.0, 0.0, 1.0) * Eigen::AngleAxisd(c.pitch, Eigen::Vector3d::UnitY());
  for (const auto& [dof, value] : m.seed) q.joints[static_cast<Eigen::Index>(dof)] = value;
  for (std::size_t side = 0; side < 2; ++side) {
    q.joints[static_cast<Eigen::Index>(m.hip_dof[side])] = c.legs.x();
    q.joints[static_cast<Eigen::Index>(m.knee_dof[side])] = c.legs.y();
  }
  if (!model.within_limits(q)) {
    why = {Reason::Ik, "leg angles (" + num(c.legs.x()) + ", " + num(c.legs.y()) + ") outside the joint limits"};
    return false;
  }
  // 2. Knees on the ground.
  {
    const std::vector<Eigen::Isometry3d>& poses = robot.forward_kinematics(q, ctx);
    const double zl = lowest(m, poses, m.knee_links[0]).z();
    const double zr = lowest(m, poses, m.knee_links[1]).z();
    q.base.translation().z() -= std::min(zl, zr);
  }
  for (std::size_t side = 0; side < 2; ++side) {
    auto knee_z = [&](double hip) {
      q.joints[static_cast<Eigen::Index>(m.hip_dof[side])] = hip;
      return lowest(m, robot.forward_kinematics(q, ctx), m.knee_links[side]).z();
    };
    double h0 = c.legs.x();
    double f0 = knee_z(h0);
    if (std::abs(f0) <= kContactTolerance) continue;
    double h1 = h0 - f0 / 0.3;  // the knee is about 0.3 m from the hip horizontally
    double f1 = knee_z(h1);
    for (int it = 0; it < 12 && std::abs(f1) > kContactTolerance; ++it) {
      if (std::abs(f1 - f0) < 1e-12) break;
      const double h2 = h1 - f1 * (h1 - h0) / (f1 - f0);
      h0 = h1;
      f0 = f1;
      h1 = h2;
      f1 = knee_z(h1);
    }
    const robot::Joint& hip = model.joint(model.dof_joint(m.hip_dof[side]));
    if (std::abs(f1) > kContactTolerance || h1 < hip.lower || h1 > hip.upper) {
      why = {Reason::Knees, std::string(side == 0 ? "left" : "right") + " knee stays " + num(f1) +
                                " m off the ground after adjusting its hip pitch"};
      return false;
    }
  }
  // 3. Hands on the ground.
  for (std::size_t side = 0; side < 2; ++side) {
    const Limb limb = side == 0 ? Limb::LeftArm : Limb::RightArm;
    const Eigen::Vector3d shoulder = robot.forward_kinematics(q, ctx)[m.shoulder_link[side]].translation();
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(c.tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Eigen::Matrix3d world_axes;
    world_axes.col(0) = tilt * Eigen::Vector3d::UnitX();
    world_axes.col(1) = tilt * -Eigen::Vector3d::UnitZ();
    world_axes.col(2) = world_axes.col(0).cross(world_axes.col(1));
    const Eigen::Matrix3d link_rot = world_axes * m.hand_axes[side].transpose();
    const robot::EndEffector& ee = robot.description().end_effectors[m.hand_ee[side]];
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = link_rot * ee.frame.linear();
    target.translation() = Eigen::Vector3d(shoulder.x() + c.forward, shoulder.y(), 0.05);
    robot::IkOptions ik = o.ik;
    ik.seed = o.ik.seed + side;
    double z = kInf;
    for (int it = 0; it < 8; ++it) {
      const robot::IkResult res = robot::solve_limb_ik(robot, limb, target, q, ctx, ik);
      if (!res.success) {
        why = {Reason::Ik, std::string(robot::to_string(limb)) + ": the hand stays " + num(res.position_error) +
                               " m and " + num(res.orientation_error) + " rad from its target"};
        return false;
      }
      z = lowest(m, robot.forward_kinematics(q, ctx), {m.hand_link[side]}).z();
      if (std::abs(z) <= kContactTolerance) break;
      target.translation().z() -= z;
    }
    if (std::abs(z) > kContactTolerance) {
      why = {Reason::Hands,
             std::string(robot::to_string(limb)) + ": the hand's lowest point stays " + num(z) + " m off the ground"};
      return false;
    }
  }
  // 4. Measures and checks.
  const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(q, ctx);
  out = CrawlPosture{};
  const std::array<const char*, 4> names = {"left_hand", "right_hand", "left_knee", "right_knee"};
  for (std::size_t k = 0; k < 4; ++k) {
    CrawlContact ct;
    ct.name = names[k];
    ct.links = k < 2 ? std::vector<std::size_t>{m.hand_link[k]} : m.knee_links[k - 2];
    ct.point = lowest(m, poses, ct.links);
    out.contact_links.insert(out.contact_links.end(), ct.links.begin(), ct.links.end());
    out.contacts.push_back(std::move(ct));
  }
  std::sort(out.contact_links.begin(), out.contact_links.end());
  out.contact_links.erase(std::unique(out.contact_links.begin(), out.contact_links.end()), out.contact_links.end());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d hi = -lo;
  for (const robot::LinkCapsule& cap : robot.collision_model().capsules()) {
    const robot::Capsule w = robot::transformed(cap.capsule, poses[cap.link]);
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(w.radius);
    lo = lo.cwiseMin(w.a.cwiseMin(w.b) - r);
    hi = hi.cwiseMax(w.a.cwiseMax(w.b) + r);
  }
  out.height = hi.z();
  out.width = hi.y() - lo.y();
  out.length = hi.x() - lo.x();
  out.mesh_height = -kInf;
  out.lowest_link = kInf;
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const bool contact = std::binary_search(out.contact_links.begin(), out.contact_links.end(), l);
    for (const Eigen::Vector3d& p : m.points[l]) {
      const double z = (poses[l] * p).z();
      out.mesh_height = std::max(out.mesh_height, z);
      if (!contact) out.lowest_link = std::min(out.lowest_link, z);
    }
  }
  if (out.height > o.max_height) {
    why = {Reason::TooHigh, "highest capsule point " + num(out.height) + " m > max_height " + num(o.max_height)};
    return false;
  }
  if (out.width > o.max_width) {
    why = {Reason::TooWide, "capsules " + num(out.width) + " m across > max_width " + num(o.max_width)};
    return false;
  }
  if (out.lowest_link < o.link_clearance) {
    why = {Reason::LowLink, "a link other than the contacts' comes " + num(out.lowest_link) +
                                " m above the ground < link_clearance " + num(o.link_clearance)};
    return false;
  }
  std::vector<Eigen::Vector3d> points;
  for (const CrawlContact& ct : out.contacts) points.push_back(ct.point);
  CrawlLiftOptions lo_opts;
  lo_opts.contact_clearance = o.contact_clearance;
  lo_opts.stability_margin = o.stability_margin;
  const CrawlLiftResult check = check_crawl_configuration(robot, q, out.contact_links, points, ctx, lo_opts);
  if (!check.ok()) {
    why = {check.failure == CrawlLiftFailure::Unstable ? Reason::Unstable : Reason::Collision, check.message};
    return false;
  }
  out.q = q;
  out.com = check.com;
  out.stability_margin = check.stability_margin;
  out.body_min = lo;
  out.body_max = hi;
  return true;
}

void check_options(const CrawlPostureOptions& o) {
  bool good = !o.base_pitches.empty() && !o.leg_angles.empty() && !o.hand_forward.empty() && !o.hand_tilts.empty();
  for (const double v : o.base_pitches) good = good && std::isfinite(v);
  for (const Eigen::Vector2d& v : o.leg_angles) good = good && v.allFinite();
  for (const double v : o.hand_forward) good = good && std::isfinite(v);
  for (const double v : o.hand_tilts) good = good && std::isfinite(v);
  for (const double v : {o.max_height, o.max_width, o.box_margin, o.box_floor, o.link_clearance, o.contact_clearance})
    good = good && std::isfinite(v) && v >= 0.0;
  good = good && std::isfinite(o.stability_margin);
  if (!good)
    throw std::invalid_argument(
        "crawl posture: invalid CrawlPostureOptions (every candidate list non-empty and finite; max_height, "
        "max_width, box_margin, box_floor, link_clearance, contact_clearance finite and >= 0)");
}

}  // namespace

robot::Configuration CrawlPosture::placed(const CrawlPose& pose) const {
  robot::Configuration out = q;
  out.base = pose.transform() * q.base;
  return out;
}

Eigen::Vector3d CrawlPosture::contact_at(std::size_t contact, const CrawlPose& pose) const {
  return pose.transform() * contacts.at(contact).point;
}

CrawlPosture make_crawl_posture(const Robot& robot, const CrawlPostureOptions& options) {
  check_options(options);
  const Model m = resolve(robot, options);
  world::Scene flat;
  flat.name = "crawl posture ground";
  world::Ground g;
  g.min = Eigen::Vector2d(-10.0, -10.0);
  g.max = Eigen::Vector2d(10.0, 10.0);
  flat.ground = g;
  const world::CollisionWorld ground(flat);
  const std::unique_ptr<RobotContext> ctx = robot.make_context(&ground);
  std::array<std::size_t, kReasonNames.size()> counts{};
  std::array<std::string, kReasonNames.size()> first;
  std::size_t tried = 0;
  for (const double pitch : options.base_pitches) {
    for (const Eigen::Vector2d& legs : options.leg_angles) {
      for (const double forward : options.hand_forward) {
        for (const double tilt : options.hand_tilts) {
          ++tried;
          CrawlPosture p;
          Failure why;
          if (!build(m, options, Candidate{pitch, legs, forward, tilt}, *ctx, p, why)) {
            const auto k = static_cast<std::size_t>(why.reason);
            if (counts[k]++ == 0) first[k] = why.message;
            continue;
          }
          // The COM frame: the COM's projection at the origin.
          const Eigen::Vector3d shift(-p.com.x(), -p.com.y(), 0.0);
          p.q.base.pretranslate(shift);
          p.com += shift;
          for (CrawlContact& c : p.contacts) c.point += shift;
          p.body_min += shift;
          p.body_max += shift;
          p.body_min -= Eigen::Vector3d::Constant(options.box_margin);
          p.body_max += Eigen::Vector3d::Constant(options.box_margin);
          p.body_min.z() = options.box_floor;
          std::vector<Eigen::Vector2d> pts;
          for (const CrawlContact& c : p.contacts) pts.emplace_back(c.point.head<2>());
          p.support_polygon = robot::convex_hull(std::move(pts));
          p.base_pitch = pitch;
          p.leg_angles = Eigen::Vector2d(p.q.joints[static_cast<Eigen::Index>(m.hip_dof[0])],
                                         p.q.joints[static_cast<Eigen::Index>(m.knee_dof[0])]);
          p.hand_forward = forward;
          p.hand_tilt = tilt;
          p.candidates_tried = tried;
          return p;
        }
      }
    }
  }
  std::string msg = "crawl posture: none of the " + std::to_string(tried) + " candidates fits robot '" +
                    robot.description().name + "':";
  bool any = false;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0) continue;
    msg +=
        std::string(any ? "," : "") + " " + std::to_string(counts[k]) + " " + kReasonNames[k] + " (" + first[k] + ")";
    any = true;
  }
  throw std::runtime_error(msg);
}

}  // namespace mrmha::crawl
