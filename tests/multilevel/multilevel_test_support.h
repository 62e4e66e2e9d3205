#pragma once
// What the multi-level tests share: where the scenes are, the scene files, a graph loaded by file name.
#include <filesystem>

#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

namespace mrmha::multilevel::test {

inline const std::filesystem::path kScenes{MRMHA_SCENES_DIR};
inline const char* const kSceneFiles[] = {"two_level.txt", "three_level.txt", "local_minimum.txt"};

inline MultiLevelGraph load(const char* name) { return MultiLevelGraph(parse_scene(kScenes / name)); }

}  // namespace mrmha::multilevel::test
