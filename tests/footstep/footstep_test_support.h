#pragma once
// What the footstep tests share: the default footstep set of Atlas, the stairs scene, a foot pose.
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/types.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

namespace mrmha::footstep::test {

/// default_footstep_set(atlas()), built on first use (thread-safe static).
inline const FootstepSet& steps() {
  static const FootstepSet set = default_footstep_set(mrmha::test::atlas());
  return set;
}

/// scenes/stairs.yaml, loaded on first use.
inline const world::Scene& stairs() {
  static const world::Scene scene = world::load_scene(mrmha::test::kScenes / "stairs.yaml");
  return scene;
}

inline FootPose pose(double x, double y, double z, double yaw = 0.0) {
  FootPose p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.yaw = yaw;
  return p;
}

}  // namespace mrmha::footstep::test
