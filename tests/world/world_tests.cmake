# World tests (world/: scenes, collision world, support
# surfaces, voxel grid, SVG, World). Included from tests/CMakeLists.txt, so
# CMAKE_CURRENT_SOURCE_DIR is tests/ here.
add_executable(test_world
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_scene_parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_scene_rules.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_collision_world.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_distance_field.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_voxel_grid.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_industrial.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_svg.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_hostile_scenes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/world/test_world.cpp)
target_include_directories(test_world PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_world PRIVATE mrmha::world GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_world PRIVATE MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
mrmha_register_gtest(test_world unit)

# Concurrent queries, one context per thread: also built and run under
# ThreadSanitizer (scripts/test.sh builds the mrmha_threaded_tests target).
add_executable(test_world_threads ${CMAKE_CURRENT_SOURCE_DIR}/world/threads/test_world_threads.cpp)
target_include_directories(test_world_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_world_threads PRIVATE mrmha::world GTest::gtest_main Threads::Threads mrmha_warnings)
target_compile_definitions(test_world_threads PRIVATE MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
mrmha_register_gtest(test_world_threads threaded)
if(TARGET mrmha_threaded_tests)
  add_dependencies(mrmha_threaded_tests test_world_threads)
endif()
