#pragma once
// Basic types of the ladder representation (thesis section 2.5.3, "Ladder
// Representation": 4 DOF (x, y, z, theta) per limb): where each of the four
// limbs holds or stands on a ladder, on a lattice of rungs and lateral slots.
//
// A Contact is (rung, slot): rung k from 1 (the lowest) to Ladder::rungs, slot
// in {-1, 0, +1} along the rung (+1 towards the climber's left, the ladder
// frame's +y; slot spacing: LadderParams::slot_spacing). LadderSpace turns it
// into a world pose (ContactPose: x, y, z, theta) of the limb's end-effector
// frame: for a hand the grasp point on the rung's axis, for a foot the sole
// frame on the rung's top surface, both heading along the ladder's yaw.
//
// A LadderState is the contacts of the four limbs, indexed by robot::Limb
// (left leg, right leg, left arm, right arm). Which limb moves next is NOT
// part of the state: any limb may move (docs/ladder.md, "Gait").

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "mrmha/robot/robot_description.h"

namespace mrmha::ladder {

using robot::kAllLimbs;
using robot::Limb;

[[nodiscard]] constexpr std::size_t index(Limb l) noexcept { return static_cast<std::size_t>(l); }
[[nodiscard]] constexpr bool is_arm(Limb l) noexcept { return l == Limb::LeftArm || l == Limb::RightArm; }
[[nodiscard]] constexpr bool is_leg(Limb l) noexcept { return !is_arm(l); }
[[nodiscard]] constexpr bool is_left(Limb l) noexcept { return l == Limb::LeftLeg || l == Limb::LeftArm; }
/// The other limb of the same kind (left leg <-> right leg, left arm <-> right arm).
[[nodiscard]] constexpr Limb partner(Limb l) noexcept {
  switch (l) {
    case Limb::LeftLeg: return Limb::RightLeg;
    case Limb::RightLeg: return Limb::LeftLeg;
    case Limb::LeftArm: return Limb::RightArm;
    case Limb::RightArm: return Limb::LeftArm;
  }
  return l;
}
/// "LL", "RL", "LA", "RA".
[[nodiscard]] constexpr const char* short_name(Limb l) noexcept {
  switch (l) {
    case Limb::LeftLeg: return "LL";
    case Limb::RightLeg: return "RL";
    case Limb::LeftArm: return "LA";
    case Limb::RightArm: return "RA";
  }
  return "?";
}

/// Lateral slots: -1 (right), 0 (middle), +1 (left).
inline constexpr int kMinSlot = -1;
inline constexpr int kMaxSlot = 1;

struct Contact {
  int rung = 1;  // 1 .. Ladder::rungs
  int slot = 0;  // kMinSlot .. kMaxSlot
  friend bool operator==(const Contact&, const Contact&) = default;
};

struct LadderState {
  std::array<Contact, robot::kLimbCount> contacts{};  // indexed by robot::Limb

  [[nodiscard]] Contact& operator[](Limb l) { return contacts[index(l)]; }
  [[nodiscard]] const Contact& operator[](Limb l) const { return contacts[index(l)]; }
  friend bool operator==(const LadderState&, const LadderState&) = default;
};

/// "LL 2/+1 RL 1/-1 LA 5/+1 RA 4/-1" (rung/slot per limb).
[[nodiscard]] std::string to_string(const LadderState& s);

/// A contact in the world: the target of the limb's end-effector frame, a
/// position and a heading (yaw of the frame's x axis; roll = pitch = 0).
struct ContactPose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double theta = 0.0;

  [[nodiscard]] Eigen::Vector3d position() const { return {x, y, z}; }
  /// Rz(theta), translated to the position.
  [[nodiscard]] Eigen::Isometry3d transform() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(position());
    t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    return t;
  }
};

/// Why a ladder state or move breaks the controller constraints (LadderSpace).
enum class LadderCheck : std::uint8_t {
  Ok,
  RungOutOfRange,     // a rung outside 1 .. rungs
  SlotOutOfRange,     // a slot outside -1 .. +1
  SameContact,        // both feet (or both hands) on the same rung and slot
  LimbsCrossed,       // a left limb's slot to the right of its partner's (or not left of it on the same rung)
  TooClose,           // partners on one rung closer than foot_spacing (feet) or hand_spacing (hands)
  FootOnHandRung,     // a foot on a rung a hand holds
  HandsNotAboveFeet,  // a hand less than min_hand_foot_rungs above a foot
  LegsSpread,         // the feet more than max_pair_spread rungs apart
  ArmsSpread,         // the hands more than max_pair_spread rungs apart
  HandOutOfReach,  // no body placement reaches every contact: the hands' reach intervals miss each other or the feet's
  FootOutOfReach,  // no body placement reaches every contact: no hip height reaches both soles
  BodyCollision,   // the torso box of the climbing posture hits the world
  IkFailure,       // kinematic check: a limb's IK does not reach its contact from the body placement
  SelfCollision,   // kinematic check: the configuration collides with itself (fast geometry)
  WorldCollision,  // kinematic check: a link hits the world (fast geometry; hands and feet as in the lift)
  Unstable,        // kinematic check: the COM's projection is not inside the contacts' hull by the margin
  NoMove,          // a move that changes no contact
  SeveralLimbsMoved,  // a move that changes more than one contact
  MoveTooLong,        // a limb moved by more than max_rung_step rungs
};

/// "ok", "rung out of range", ... (one phrase per reason).
[[nodiscard]] const char* to_string(LadderCheck c) noexcept;

}  // namespace mrmha::ladder
