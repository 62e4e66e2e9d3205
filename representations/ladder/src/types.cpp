#include "mrmha/ladder/types.h"

#include <sstream>
#include <string>

namespace mrmha::ladder {

std::string to_string(const LadderState& s) {
  std::ostringstream o;
  bool first = true;
  for (const Limb l : kAllLimbs) {
    const Contact& c = s[l];
    o << (first ? "" : " ") << short_name(l) << ' ' << c.rung << '/' << (c.slot > 0 ? "+" : "") << c.slot;
    first = false;
  }
  return o.str();
}

const char* to_string(LadderCheck c) noexcept {
  switch (c) {
    case LadderCheck::Ok: return "ok";
    case LadderCheck::RungOutOfRange: return "rung out of range";
    case LadderCheck::SlotOutOfRange: return "slot out of range";
    case LadderCheck::SameContact: return "two limbs of a kind on the same rung and slot";
    case LadderCheck::LimbsCrossed: return "left and right limbs crossed";
    case LadderCheck::TooClose: return "two limbs of a kind too close on one rung";
    case LadderCheck::FootOnHandRung: return "a foot on a rung a hand holds";
    case LadderCheck::HandsNotAboveFeet: return "a hand less than min_hand_foot_rungs above a foot";
    case LadderCheck::LegsSpread: return "feet more than max_pair_spread rungs apart";
    case LadderCheck::ArmsSpread: return "hands more than max_pair_spread rungs apart";
    case LadderCheck::HandOutOfReach: return "a hand out of reach";
    case LadderCheck::FootOutOfReach: return "a foot out of reach";
    case LadderCheck::BodyCollision: return "torso box in collision";
    case LadderCheck::IkFailure: return "a limb's IK fails from the body placement";
    case LadderCheck::SelfCollision: return "self-collision at the body placement";
    case LadderCheck::WorldCollision: return "a link in collision with the world at the body placement";
    case LadderCheck::Unstable: return "the centre of mass is not inside the contacts' hull";
    case LadderCheck::NoMove: return "the move changes no contact";
    case LadderCheck::SeveralLimbsMoved: return "the move changes more than one contact";
    case LadderCheck::MoveTooLong: return "a limb moved more than max_rung_step rungs";
  }
  return "?";
}

}  // namespace mrmha::ladder
