#include "mrmha/ladder/ladder_space.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "mrmha/world/geometry.h"

namespace mrmha::ladder {

namespace {

std::size_t find_ladder(const world::Scene& scene, std::string_view name) {
  for (std::size_t i = 0; i < scene.ladders.size(); ++i) {
    if (scene.ladders[i].name == name) return i;
  }
  std::string names;
  for (const world::Ladder& l : scene.ladders) names += (names.empty() ? "" : ", ") + l.name;
  throw std::invalid_argument("ladder: scene '" + scene.name + "' has no ladder '" + std::string(name) +
                              "' (ladders: " + (names.empty() ? "none" : names) + ")");
}

void check_params(const LadderParams& p) {
  const auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!std::isfinite(p.slot_spacing) || !finite_nonneg(p.foot_setback) || !std::isfinite(p.foot_spacing) ||
      !finite_nonneg(p.hand_spacing))
    throw std::invalid_argument(
        "LadderParams: slot_spacing, foot_setback, foot_spacing and hand_spacing must be "
        "finite (foot_setback and hand_spacing >= 0)");
  p.posture.validate();
  p.lift.validate();
  if (!std::isfinite(p.move_cost) || p.move_cost <= 0.0)
    throw std::invalid_argument("LadderParams: move_cost must be finite and > 0");
  if (p.min_hand_foot_rungs < 0 || p.max_pair_spread < 0 || p.max_rung_step < 1 || p.max_rung_step > 100)
    throw std::invalid_argument(
        "LadderParams: min_hand_foot_rungs and max_pair_spread must be >= 0, max_rung_step in [1, 100]");
}

}  // namespace

LadderSpace::LadderSpace(const world::World& world, std::string_view ladder, const robot::Robot& robot,
                         LadderParams params)
    : world_(world), ladder_index_(find_ladder(world.scene(), ladder)), robot_(robot), params_(params) {
  check_params(params_);
  body_ = measure_climbing_body(robot_, params_.posture);
  const world::Ladder& l = this->ladder();
  frame_ = ClimbFrame::of(l);
  slot_spacing_ = params_.slot_spacing > 0.0 ? params_.slot_spacing : 0.25 * l.width;
  if (slot_spacing_ > 0.5 * l.width)
    throw std::invalid_argument("LadderParams: slot_spacing " + std::to_string(slot_spacing_) +
                                " puts the outer slots beyond the rung (width " + std::to_string(l.width) + ")");
  foot_spacing_ = params_.foot_spacing > 0.0 ? params_.foot_spacing : 0.7 * body_.stance_width;
}

LadderSpace::~LadderSpace() = default;

std::unique_ptr<LadderCheckContext> LadderSpace::make_check_context() const {
  auto c = std::make_unique<LadderCheckContext>();
  c->world = world_.collision().make_context();
  c->robot = robot_.make_context(&world_.collision());
  return c;
}

ContactPose LadderSpace::contact_pose(Limb limb, Contact c) const {
  const world::Ladder& l = ladder();
  const double h = l.rung_height(c.rung);
  double fwd = h * std::tan(l.incline);
  double up = h;
  if (is_leg(limb)) {
    fwd -= params_.foot_setback;
    up += l.rung_radius;
  }
  const Eigen::Vector3d p =
      frame_.foot + fwd * frame_.forward + c.slot * slot_spacing_ * frame_.left + up * Eigen::Vector3d::UnitZ();
  ContactPose out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  out.theta = l.pose.yaw;
  return out;
}

LadderContacts LadderSpace::contacts(const LadderState& s) const {
  LadderContacts c;
  c.ladder = ladder();
  for (const Limb l : kAllLimbs) {
    c.targets[index(l)] = contact_pose(l, s[l]).transform();
    const int rung = s[l].rung;
    c.touching[index(l)] = rung >= 1 && rung <= rungs() ? rung_solid(rung) : robot::kNone;
  }
  return c;
}

BodyPlacement LadderSpace::place(const LadderState& s) const {
  std::array<Eigen::Vector3d, robot::kLimbCount> pts{};
  for (const Limb l : kAllLimbs) pts[index(l)] = contact_point(l, s[l]);
  return place_body(frame_, body_, pts, body_distance(frame_, body_, pts), params_.posture.lean);
}

Eigen::Isometry3d LadderSpace::torso_box_pose(const BodyPlacement& p) const {
  Eigen::Isometry3d t = p.base;
  t.translate(0.5 * (body_.torso_min + body_.torso_max));
  return t;
}

LadderCheck LadderSpace::check_limits(const LadderState& s) const { return check_limits(s, nullptr); }

LadderCheck LadderSpace::check_limits(const LadderState& s, BodyPlacement* placement) const {
  const int n = rungs();
  for (const Limb l : kAllLimbs) {
    if (s[l].rung < 1 || s[l].rung > n) return LadderCheck::RungOutOfRange;
    if (s[l].slot < kMinSlot || s[l].slot > kMaxSlot) return LadderCheck::SlotOutOfRange;
  }
  constexpr double kEps = 1e-9;
  for (const Limb left : {Limb::LeftLeg, Limb::LeftArm}) {
    const Contact& a = s[left];
    const Contact& b = s[partner(left)];
    if (a == b) return LadderCheck::SameContact;
    if (a.slot <= b.slot) return LadderCheck::LimbsCrossed;
    if (a.rung == b.rung) {
      const double need = is_leg(left) ? foot_spacing_ : params_.hand_spacing;
      if ((a.slot - b.slot) * slot_spacing_ < need - kEps) return LadderCheck::TooClose;
    }
  }
  for (const Limb foot : {Limb::LeftLeg, Limb::RightLeg}) {
    for (const Limb hand : {Limb::LeftArm, Limb::RightArm}) {
      if (s[foot].rung == s[hand].rung) return LadderCheck::FootOnHandRung;
    }
  }
  for (const Limb foot : {Limb::LeftLeg, Limb::RightLeg}) {
    for (const Limb hand : {Limb::LeftArm, Limb::RightArm}) {
      if (s[hand].rung - s[foot].rung < params_.min_hand_foot_rungs) return LadderCheck::HandsNotAboveFeet;
    }
  }
  if (std::abs(s[Limb::LeftLeg].rung - s[Limb::RightLeg].rung) > params_.max_pair_spread)
    return LadderCheck::LegsSpread;
  if (std::abs(s[Limb::LeftArm].rung - s[Limb::RightArm].rung) > params_.max_pair_spread)
    return LadderCheck::ArmsSpread;
  const BodyPlacement p = place(s);
  if (!p.reachable) return is_arm(p.worst) ? LadderCheck::HandOutOfReach : LadderCheck::FootOutOfReach;
  if (placement != nullptr) *placement = p;
  return LadderCheck::Ok;
}

LadderCheck LadderSpace::check_state(const LadderState& s, LadderCheckContext& ctx) const {
  BodyPlacement p;
  const LadderCheck c = check_limits(s, &p);
  if (c != LadderCheck::Ok) return c;
  if (world_.collision().box_collides(torso_box_size(), torso_box_pose(p), *ctx.world))
    return LadderCheck::BodyCollision;
  if (!params_.kinematic_check) return LadderCheck::Ok;
  const LadderLiftResult r = lift_ladder_state_at(robot_, contacts(s), p.base, *ctx.robot, params_.lift);
  switch (r.failure) {
    case LadderLiftFailure::None: return LadderCheck::Ok;
    case LadderLiftFailure::Unreachable:
    case LadderLiftFailure::Ik: return LadderCheck::IkFailure;
    case LadderLiftFailure::SelfCollision: return LadderCheck::SelfCollision;
    case LadderLiftFailure::WorldCollision: return LadderCheck::WorldCollision;
    case LadderLiftFailure::Unstable: return LadderCheck::Unstable;
  }
  return LadderCheck::IkFailure;
}

LadderLiftResult LadderSpace::kinematic_lift(const LadderState& s, LadderCheckContext& ctx) const {
  return lift_ladder_state_at(robot_, contacts(s), place(s).base, *ctx.robot, params_.lift);
}

LadderCheck LadderSpace::check_move(const LadderState& from, const LadderState& to, LadderCheckContext& ctx) const {
  int moved = 0;
  for (const Limb l : kAllLimbs) {
    if (from[l] == to[l]) continue;
    ++moved;
    if (std::abs(to[l].rung - from[l].rung) > params_.max_rung_step) return LadderCheck::MoveTooLong;
  }
  if (moved == 0) return LadderCheck::NoMove;
  if (moved > 1) return LadderCheck::SeveralLimbsMoved;
  return check_state(to, ctx);
}

double LadderSpace::move_cost(const LadderState& from, const LadderState& to) const {
  double travel = 0.0;
  for (const Limb l : kAllLimbs) {
    if (from[l] == to[l]) continue;
    travel += (contact_point(l, to[l]) - contact_point(l, from[l])).norm();
  }
  return params_.move_cost + travel;
}

}  // namespace mrmha::ladder
