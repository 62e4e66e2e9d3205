# representations/world: YAML scenes, the FCL collision world with per-thread
# query contexts, support surfaces, the voxel grid and SVG drawings
# (docs/scenes.md). Included from representations/CMakeLists.txt, so
# CMAKE_CURRENT_SOURCE_DIR is representations/ here.
find_package(yaml-cpp REQUIRED)
target_sources(mrmha_representations PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/scene_parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/geometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/fcl_shapes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/collision_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/voxel_grid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/src/svg.cpp)
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/world/include>)
target_link_libraries(mrmha_representations PUBLIC fcl Eigen3::Eigen PRIVATE yaml-cpp)
