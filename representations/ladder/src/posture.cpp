#include "mrmha/ladder/posture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrmha::ladder {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

void PostureParams::validate() const {
  const auto fractions = [](double lo, double hi) {
    return std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo < hi && hi <= 1.0;
  };
  if (!std::isfinite(lean) || std::abs(lean) >= 0.5 * 3.14159265358979323846 || !std::isfinite(hip_fraction) ||
      hip_fraction < 0.0 || !std::isfinite(torso_margin) || torso_margin < 0.0 || !fractions(leg_min, leg_max) ||
      !fractions(arm_min, arm_max))
    throw std::invalid_argument(
        "PostureParams: need finite values, |lean| < pi/2, hip_fraction >= 0, torso_margin >= 0 and "
        "0 < min < max <= 1 for the legs and the arms");
}

ClimbFrame ClimbFrame::of(const world::Ladder& ladder) {
  ClimbFrame f;
  f.foot = ladder.pose.position();
  f.yaw = ladder.pose.yaw;
  f.incline = ladder.incline;
  f.forward = Eigen::Vector3d(std::cos(f.yaw), std::sin(f.yaw), 0.0);
  f.left = Eigen::Vector3d(-std::sin(f.yaw), std::cos(f.yaw), 0.0);
  const double c = std::cos(f.incline);
  const double s = std::sin(f.incline);
  f.axis = s * f.forward + c * Eigen::Vector3d::UnitZ();
  f.normal = c * f.forward - s * Eigen::Vector3d::UnitZ();
  return f;
}

Eigen::Matrix3d ClimbFrame::body_rotation(double lean) const {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(incline + lean, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Isometry3d ClimbFrame::body_pose(double along_, double lateral_, double distance, double lean) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = body_rotation(lean);
  t.translation() = foot + along_ * axis + lateral_ * left - distance * normal;
  return t;
}

ClimbingBody measure_climbing_body(const robot::Robot& robot, const PostureParams& posture) {
  auto ctx = robot.make_context();
  return measure_climbing_body(robot, *ctx, posture);
}

ClimbingBody measure_climbing_body(const robot::Robot& robot, robot::RobotContext& ctx, const PostureParams& posture) {
  posture.validate();
  const robot::RobotDescription& d = robot.description();
  const robot::RobotModel& model = robot.model();
  const robot::Configuration q = robot.nominal_configuration();
  const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(q, ctx);
  const Eigen::Isometry3d base_inv = q.base.inverse();
  ClimbingBody b;
  b.posture = posture;
  std::vector<bool> limb_link(model.links().size(), false);
  std::array<Eigen::Isometry3d, robot::kLimbCount> ee_pose{};
  for (const Limb l : kAllLimbs) {
    const robot::LimbChain& chain = d.limb(l);
    if (chain.joints.empty())
      throw std::invalid_argument(std::string("ladder: limb ") + robot::to_string(l) + " has no joints");
    std::vector<Eigen::Vector3d> points;
    for (const std::size_t j : chain.joints) points.push_back(poses[model.joints()[j].child_link].translation());
    ee_pose[index(l)] = robot.end_effector_pose(poses, chain.end_effector);
    points.push_back(ee_pose[index(l)].translation());
    double sum = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) sum += (points[i] - points[i - 1]).norm();
    const std::size_t i = index(l);
    b.root[i] = base_inv * points.front();
    b.segment_length[i] = sum;
    b.min_reach[i] = (is_arm(l) ? posture.arm_min : posture.leg_min) * sum;
    b.max_reach[i] = (is_arm(l) ? posture.arm_max : posture.leg_max) * sum;
    std::vector<std::size_t> todo{model.joints()[chain.joints.front()].child_link};
    while (!todo.empty()) {
      const std::size_t k = todo.back();
      todo.pop_back();
      limb_link[k] = true;
      for (const std::size_t c : model.links()[k].child_links) todo.push_back(c);
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf);
  Eigen::Vector3d hi = -lo;
  for (const robot::LinkCapsule& c : robot.collision_model().capsules()) {
    if (limb_link[c.link]) continue;
    for (const Eigen::Vector3d& p : {c.capsule.a, c.capsule.b}) {
      const Eigen::Vector3d w = base_inv * (poses[c.link] * p);
      lo = lo.cwiseMin(w - Eigen::Vector3d::Constant(c.capsule.radius));
      hi = hi.cwiseMax(w + Eigen::Vector3d::Constant(c.capsule.radius));
    }
  }
  if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Zero();  // no torso geometry: an empty box
  b.torso_min = lo - Eigen::Vector3d::Constant(posture.torso_margin);
  b.torso_max = hi + Eigen::Vector3d::Constant(posture.torso_margin);
  const std::vector<Eigen::Vector2d>& sole = d.end_effector(Limb::LeftLeg).contact_polygon;
  double ymin = kInf;
  double ymax = -kInf;
  for (const Eigen::Vector2d& p : sole) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  b.sole_width = sole.empty() ? 0.0 : ymax - ymin;
  b.stance_width =
      std::abs((ee_pose[index(Limb::RightLeg)].inverse() * ee_pose[index(Limb::LeftLeg)].translation()).y());
  return b;
}

double body_distance(const ClimbFrame& frame, const ClimbingBody& body,
                     const std::array<Eigen::Vector3d, robot::kLimbCount>& contacts) {
  const std::size_t l = index(Limb::LeftLeg);
  const std::size_t r = index(Limb::RightLeg);
  const double feet = -0.5 * (frame.depth(contacts[l]) + frame.depth(contacts[r]));
  return feet + body.posture.hip_fraction * 0.5 * (body.segment_length[l] + body.segment_length[r]);
}

BodyPlacement place_body(const ClimbFrame& frame, const ClimbingBody& body,
                         const std::array<Eigen::Vector3d, robot::kLimbCount>& contacts, double distance, double lean) {
  BodyPlacement p;
  p.distance = distance;
  p.lean = lean;
  double lateral = 0.0;
  for (const Eigen::Vector3d& c : contacts) lateral += frame.lateral(c);
  p.lateral = lateral / static_cast<double>(contacts.size());
  const Eigen::Isometry3d at0 = frame.body_pose(0.0, p.lateral, distance, lean);
  double lo = -kInf;
  double hi = kInf;
  for (const Limb l : kAllLimbs) {
    const std::size_t i = index(l);
    const Eigen::Vector3d w = at0 * body.root[i] - contacts[i];
    const double b = w.dot(frame.axis);  // (root(a) - c).u = a + b
    const double perp2 = std::max(0.0, w.squaredNorm() - b * b);
    const double outer = body.max_reach[i] * body.max_reach[i] - perp2;
    const double inner = body.min_reach[i] * body.min_reach[i] - perp2;
    const double ih = inner > 0.0 ? std::sqrt(inner) : 0.0;
    double llo = kInf;
    double lhi = -kInf;
    if (outer >= 0.0) {
      llo = -b - std::sqrt(outer);
      lhi = -b + std::sqrt(outer);
      if (is_leg(l))
        llo = std::max(llo, -b + ih);  // the hip at least ih above the sole along the axis
      else
        lhi = std::min(lhi, -b - ih);  // the shoulder at least ih below the hand
    }
    p.limb_lo[i] = llo;
    p.limb_hi[i] = lhi;
    lo = std::max(lo, llo);
    hi = std::min(hi, lhi);
  }
  p.along_lo = lo;
  p.along_hi = hi;
  p.reachable = lo <= hi;
  p.along = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  p.base = frame.body_pose(p.along, p.lateral, distance, lean);
  for (const Limb l : kAllLimbs) p.reach[index(l)] = (p.base * body.root[index(l)] - contacts[index(l)]).norm();
  // Who is out of reach: the feet when the legs' own intervals do not meet, else
  // the hands (their own intervals do not meet, or they do not meet the legs').
  const auto pair_of = [&](Limb a, Limb b) {
    return std::pair{std::max(p.limb_lo[index(a)], p.limb_lo[index(b)]),
                     std::min(p.limb_hi[index(a)], p.limb_hi[index(b)])};
  };
  const auto [legs_lo, legs_hi] = pair_of(Limb::LeftLeg, Limb::RightLeg);
  const auto [arms_lo, arms_hi] = pair_of(Limb::LeftArm, Limb::RightArm);
  const auto bound_of = [&](Limb a, Limb b, bool low) {
    // The limb giving the binding bound (lower or upper) of its pair.
    if (low) return p.limb_lo[index(a)] >= p.limb_lo[index(b)] ? a : b;
    return p.limb_hi[index(a)] <= p.limb_hi[index(b)] ? a : b;
  };
  if (!(legs_lo <= legs_hi)) {
    p.worst = p.limb_lo[index(Limb::LeftLeg)] > p.limb_hi[index(Limb::LeftLeg)] ? Limb::LeftLeg
              : p.limb_lo[index(Limb::RightLeg)] > p.limb_hi[index(Limb::RightLeg)]
                  ? Limb::RightLeg
                  : bound_of(Limb::LeftLeg, Limb::RightLeg, true);
  } else if (!(arms_lo <= arms_hi)) {
    p.worst = p.limb_lo[index(Limb::LeftArm)] > p.limb_hi[index(Limb::LeftArm)] ? Limb::LeftArm
              : p.limb_lo[index(Limb::RightArm)] > p.limb_hi[index(Limb::RightArm)]
                  ? Limb::RightArm
                  : bound_of(Limb::LeftArm, Limb::RightArm, true);
  } else {
    // Both pairs reachable on their own: the hands need the body higher (or lower) than the feet allow.
    p.worst = arms_lo > legs_hi ? bound_of(Limb::LeftArm, Limb::RightArm, true)
                                : bound_of(Limb::LeftArm, Limb::RightArm, false);
  }
  return p;
}

}  // namespace mrmha::ladder
