# mrmha::representations: concrete state spaces. Depends on engine and heuristics.
add_library(mrmha_representations
  grid/src/movingai.cpp
  grid/src/grid_graph.cpp
  grid/src/path_validation.cpp
)
add_library(mrmha::representations ALIAS mrmha_representations)
set_target_properties(mrmha_representations PROPERTIES EXPORT_NAME representations OUTPUT_NAME mrmha_representations)
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/grid/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mrmha_representations PUBLIC cxx_std_20)
target_link_libraries(mrmha_representations PUBLIC mrmha::engine mrmha::heuristics PRIVATE mrmha_warnings)

# --- multilevel: multi-level grid worlds with staircases and ladders (thesis Fig. 2.4) ---
target_sources(mrmha_representations PRIVATE
  multilevel/src/scene.cpp
  multilevel/src/multilevel_graph.cpp
  multilevel/src/heuristics.cpp
  multilevel/src/experiment.cpp)
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/multilevel/include>)

# --- world (scenes, FCL collision world) and humanoid (URDF robot): see their .cmake files ---
include(${CMAKE_CURRENT_SOURCE_DIR}/world/world.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/humanoid/humanoid.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/footstep/footstep.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/ladder/ladder.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/crawl/crawl.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/multirep/multirep.cmake)
