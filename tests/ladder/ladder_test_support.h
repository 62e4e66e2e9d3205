#pragma once
// What the ladder tests share: the industrial world, a contact state built limb by limb, the bottom state.
#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"

namespace mrmha::ladder::test {

/// scenes/industrial.yaml as a world, built on first use (thread-safe static).
inline const world::World& industrial() {
  static const world::World world(world::load_scene(mrmha::test::kScenes / "industrial.yaml"));
  return world;
}

inline LadderState state(Contact ll, Contact rl, Contact la, Contact ra) {
  LadderState s;
  s[robot::Limb::LeftLeg] = ll;
  s[robot::Limb::RightLeg] = rl;
  s[robot::Limb::LeftArm] = la;
  s[robot::Limb::RightArm] = ra;
  return s;
}

/// The bottom state of a ladder: the left foot on rung 2, the right on rung 1, both hands on rung 5 (outer
/// slots). With hands on rungs 4 and 5 instead, Atlas's arms leave their reach shells (HandOutOfReach).
inline LadderState bottom() { return state({2, 1}, {1, -1}, {5, 1}, {5, -1}); }

}  // namespace mrmha::ladder::test
