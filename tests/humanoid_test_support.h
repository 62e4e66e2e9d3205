#pragma once
// What the humanoid tests (footstep, ladder, crawl, multirep) share: where the
// scenes and robots are, and the Atlas robot loaded once per test program.
#include <filesystem>

#include "mrmha/robot/robot.h"

namespace mrmha::test {

inline const std::filesystem::path kScenes{MRMHA_SCENES_DIR};
inline const std::filesystem::path kRobots{MRMHA_ROBOTS_DIR};

/// robots/atlas_v3.yaml, loaded on first use (thread-safe static).
inline const robot::Robot& atlas() {
  static const robot::Robot robot = robot::load_robot(kRobots / "atlas_v3.yaml");
  return robot;
}

}  // namespace mrmha::test
