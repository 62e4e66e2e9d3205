#include "mrmha/ladder/validator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::ladder {

namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

std::string mm3(double v) { return world::fixed_text(v, 3); }

std::string limb_name(Limb l) { return robot::to_string(l); }

std::string where(std::size_t i) { return "state " + std::to_string(i) + ": "; }

}  // namespace

std::string LadderValidationReport::summary() const {
  std::string out;
  for (const LadderViolation& v : violations) out += v.what + "\n";
  return out;
}

LadderValidator::LadderValidator(world::WorldHolder world, std::string_view ladder, const robot::Robot& robot,
                                 LadderValidateOptions options)
    : world_(std::move(world)), robot_(robot), options_(std::move(options)) {
  const world::Scene& scene = world_.get().scene();
  std::size_t which = scene.ladders.size();
  for (std::size_t i = 0; i < scene.ladders.size(); ++i) {
    if (scene.ladders[i].name == ladder) which = i;
  }
  if (which == scene.ladders.size())
    throw std::invalid_argument("LadderValidator: scene '" + scene.name + "' has no ladder '" + std::string(ladder) +
                                "'");
  ladder_ = scene.ladders[which];
  options_.params.posture.validate();
  const LadderParams& p = options_.params;
  slot_spacing_ = p.slot_spacing > 0.0 ? p.slot_spacing : 0.25 * ladder_.width;
  rung_solids_ = world_.get().rung_solids(which);
  ctx_ = robot_.make_context(&world_.get().collision());
  // Reach shells and the stance width, from the model at its nominal pose.
  const robot::Configuration q = robot_.nominal_configuration();
  const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(q, *ctx_);
  const robot::RobotDescription& d = robot_.description();
  for (const Limb l : kAllLimbs) {
    const robot::LimbChain& chain = d.limb(l);
    Eigen::Vector3d prev = poses[robot_.model().joints()[chain.joints.front()].child_link].translation();
    double sum = 0.0;
    for (const std::size_t j : chain.joints) {
      const Eigen::Vector3d at = poses[robot_.model().joints()[j].child_link].translation();
      sum += (at - prev).norm();
      prev = at;
    }
    sum += (robot_.end_effector_pose(poses, chain.end_effector).translation() - prev).norm();
    const PostureParams& pp = p.posture;
    min_reach_[index(l)] = (is_arm(l) ? pp.arm_min : pp.leg_min) * sum;
    max_reach_[index(l)] = (is_arm(l) ? pp.arm_max : pp.leg_max) * sum;
  }
  const Eigen::Isometry3d lf = robot_.end_effector_pose(poses, d.limb(Limb::LeftLeg).end_effector);
  const Eigen::Isometry3d rf = robot_.end_effector_pose(poses, d.limb(Limb::RightLeg).end_effector);
  foot_spacing_ = p.foot_spacing > 0.0 ? p.foot_spacing : 0.7 * std::abs((rf.inverse() * lf.translation()).y());
}

LadderValidator::~LadderValidator() = default;

ContactPose LadderValidator::contact_pose(Limb limb, Contact c) const {
  const double h = ladder_.first_rung + (c.rung - 1) * ladder_.spacing;
  const double yaw = ladder_.pose.yaw;
  // In the ladder's frame: forward h tan(incline) (minus the setback for a foot), left slot * spacing, up h (+ radius).
  const double fwd = h * std::tan(ladder_.incline) - (is_leg(limb) ? options_.params.foot_setback : 0.0);
  const double left = c.slot * slot_spacing_;
  ContactPose p;
  p.x = ladder_.pose.x + std::cos(yaw) * fwd - std::sin(yaw) * left;
  p.y = ladder_.pose.y + std::sin(yaw) * fwd + std::cos(yaw) * left;
  p.z = ladder_.pose.z + h + (is_leg(limb) ? ladder_.rung_radius : 0.0);
  p.theta = yaw;
  return p;
}

double LadderValidator::plan_cost(const std::vector<LadderState>& states) const {
  double cost = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    cost += options_.params.move_cost;
    for (const Limb l : kAllLimbs) {
      if (states[i][l] == states[i - 1][l]) continue;
      cost += (contact_pose(l, states[i][l]).position() - contact_pose(l, states[i - 1][l]).position()).norm();
    }
  }
  return cost;
}

void LadderValidator::check_state(const LadderState& s, std::size_t i, LadderValidationReport& rep) const {
  const auto fail = [&](const std::string& what) {
    rep.ok = false;
    rep.violations.push_back({i, where(i) + what});
  };
  const LadderParams& p = options_.params;
  bool in_range = true;
  for (const Limb l : kAllLimbs) {
    if (s[l].rung < 1 || s[l].rung > ladder_.rungs) {
      fail(limb_name(l) + " rung " + std::to_string(s[l].rung) + " outside 1.." + std::to_string(ladder_.rungs));
      in_range = false;
    }
    if (s[l].slot < -1 || s[l].slot > 1) {
      fail(limb_name(l) + " slot " + std::to_string(s[l].slot) + " outside -1..1");
      in_range = false;
    }
  }
  for (const auto& [left, right] :
       {std::pair{Limb::LeftLeg, Limb::RightLeg}, std::pair{Limb::LeftArm, Limb::RightArm}}) {
    const Contact& a = s[left];
    const Contact& b = s[right];
    if (a == b) fail(limb_name(left) + " and " + limb_name(right) + " on the same contact");
    if (a.slot <= b.slot)
      fail(limb_name(left) + " slot " + std::to_string(a.slot) + " not left of " + limb_name(right) + " slot " +
           std::to_string(b.slot));
    if (a.rung == b.rung && a.slot != b.slot) {
      const double need = is_leg(left) ? foot_spacing_ : p.hand_spacing;
      const double gap = (contact_pose(left, a).position() - contact_pose(right, b).position()).norm();
      if (gap < need - options_.tolerance)
        fail(limb_name(left) + " and " + limb_name(right) + " " + mm3(gap) + " m apart on rung " +
             std::to_string(a.rung) + ", less than " + mm3(need));
    }
    if (std::abs(a.rung - b.rung) > p.max_pair_spread)
      fail(limb_name(left) + " rung " + std::to_string(a.rung) + " and " + limb_name(right) + " rung " +
           std::to_string(b.rung) + " more than " + std::to_string(p.max_pair_spread) + " rungs apart");
  }
  for (const Limb foot : {Limb::LeftLeg, Limb::RightLeg}) {
    for (const Limb hand : {Limb::LeftArm, Limb::RightArm}) {
      if (s[foot].rung == s[hand].rung)
        fail(limb_name(foot) + " on rung " + std::to_string(s[foot].rung) + ", which " + limb_name(hand) + " holds");
      else if (s[hand].rung - s[foot].rung < p.min_hand_foot_rungs)
        fail(limb_name(hand) + " rung " + std::to_string(s[hand].rung) + " is less than " +
             std::to_string(p.min_hand_foot_rungs) + " rungs above " + limb_name(foot) + " rung " +
             std::to_string(s[foot].rung));
    }
  }
  if (in_range && options_.lift) check_lift(s, i, rep);
}

void LadderValidator::check_lift(const LadderState& s, std::size_t i, LadderValidationReport& rep) const {
  const auto fail = [&](const std::string& what) {
    rep.ok = false;
    rep.violations.push_back({i, where(i) + what});
  };
  LadderContacts c;
  c.ladder = ladder_;
  for (const Limb l : kAllLimbs) {
    c.targets[index(l)] = contact_pose(l, s[l]).transform();
    c.touching[index(l)] = rung_solids_.at(static_cast<std::size_t>(s[l].rung - 1));
  }
  const LadderLiftResult r = lift_ladder_state(robot_, c, *ctx_, options_.lift_options);
  rep.configurations.push_back(r.q);
  if (!r.ok()) {
    fail(std::string("lift failed (") + to_string(r.failure) + "): " + r.message);
    return;
  }
  bool good = true;
  const auto bad = [&](const std::string& what) {
    fail(what);
    good = false;
  };
  if (!robot_.model().within_limits(r.q)) bad("the lifted configuration is outside the joint limits");
  const std::vector<Eigen::Isometry3d> poses = robot_.forward_kinematics(r.q, *ctx_);
  const robot::RobotDescription& d = robot_.description();
  for (const Limb l : kAllLimbs) {
    const robot::LimbChain& chain = d.limb(l);
    const Eigen::Isometry3d ee = robot_.end_effector_pose(poses, chain.end_effector);
    const Eigen::Isometry3d& target = c.targets[index(l)];
    const double e = (ee.translation() - target.translation()).norm();
    if (e > options_.contact_tolerance)
      bad(limb_name(l) + " end effector " + mm3(e) + " m from its contact (tolerance " +
          mm3(options_.contact_tolerance) + ")");
    if (is_leg(l)) {
      const double angle = Eigen::AngleAxisd(ee.linear() * target.linear().transpose()).angle();
      if (angle > 0.01) bad(limb_name(l) + " sole " + mm3(angle) + " rad from flat along the ladder");
    }
    const Eigen::Vector3d root = poses[robot_.model().joints()[chain.joints.front()].child_link].translation();
    const double dist = (root - target.translation()).norm();
    if (dist > max_reach_[index(l)] + options_.tolerance || dist < min_reach_[index(l)] - options_.tolerance)
      bad(limb_name(l) + " root joint " + mm3(dist) + " m from its contact, outside its reach [" +
          mm3(min_reach_[index(l)]) + ", " + mm3(max_reach_[index(l)]) + "]");
  }
  const double margin = ladder_stability_margin(robot_, r.q, c, *ctx_);
  if (options_.lift_options.require_stability && margin < options_.lift_options.stability_margin - 1e-9)
    bad("stability margin " + mm3(margin) + " < " + mm3(options_.lift_options.stability_margin));
  if (good) {
    ++rep.lifted;
    rep.min_stability_margin = std::min(rep.min_stability_margin, margin);
  }
}

LadderValidationReport LadderValidator::validate(const std::vector<LadderState>& states) const {
  LadderValidationReport rep;
  rep.min_stability_margin = kNoLimit;
  rep.steps = states.empty() ? 0 : states.size() - 1;
  for (std::size_t i = 0; i < states.size(); ++i) {
    check_state(states[i], i, rep);
    if (i == 0) continue;
    int moved = 0;
    for (const Limb l : kAllLimbs) {
      if (states[i][l] == states[i - 1][l]) continue;
      ++moved;
      const int dr = std::abs(states[i][l].rung - states[i - 1][l].rung);
      if (dr > options_.params.max_rung_step) {
        rep.ok = false;
        rep.violations.push_back({i, where(i) + limb_name(l) + " moved " + std::to_string(dr) + " rungs, more than " +
                                         std::to_string(options_.params.max_rung_step)});
      }
    }
    if (moved != 1) {
      rep.ok = false;
      rep.violations.push_back({i, where(i) + std::to_string(moved) + " limbs moved in one step (exactly one must)"});
    }
  }
  return rep;
}

}  // namespace mrmha::ladder
