find_package(GTest REQUIRED)
include(GoogleTest)

# Engine unit tests: no grid, no robot.
add_executable(test_engine
  engine/test_indexed_heap.cpp
  engine/test_state_registry.cpp
  engine/test_planners_basic.cpp)
target_include_directories(test_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_engine PRIVATE mrmha::engine GTest::gtest_main mrmha_warnings)
gtest_discover_tests(test_engine PROPERTIES LABELS "unit")

# --- test_grid: Moving AI parsing, GridGraph, grid heuristics, path validation ---
add_executable(test_grid
  grid/test_movingai.cpp
  grid/test_grid_graph.cpp
  grid/test_heuristics.cpp
  grid/test_path_validation.cpp
)
target_link_libraries(test_grid PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_grid PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
gtest_discover_tests(test_grid PROPERTIES LABELS "unit")

# Threaded engine tests: also built and run under ThreadSanitizer in CI.
add_executable(test_parallel engine/test_parallel.cpp)
target_include_directories(test_parallel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_parallel PRIVATE mrmha::engine GTest::gtest_main mrmha_warnings)
gtest_discover_tests(test_parallel PROPERTIES LABELS "threaded")

# --- test_multilevel: multi-level scenes (stairs, ladders), MR-MHA* bounds and sharing ---
add_executable(test_multilevel
  multilevel/test_scene_parser.cpp
  multilevel/test_multilevel_graph.cpp
  multilevel/test_multilevel_search.cpp)
target_include_directories(test_multilevel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_multilevel PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_multilevel PRIVATE MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
gtest_discover_tests(test_multilevel PROPERTIES LABELS "unit")

# Planners on the Moving AI benchmarks (ground truth from the data files).
add_executable(test_planners
  planners/test_movingai_optimal.cpp
  planners/test_movingai_bounds.cpp
  planners/test_conformance.cpp)
target_include_directories(test_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_planners PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
target_link_libraries(test_planners PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
gtest_discover_tests(test_planners PROPERTIES LABELS "planners" DISCOVERY_TIMEOUT 60)

# The parallel engine on the Moving AI sets and the multi-level scenes.
add_executable(test_parallel_bounds planners/test_parallel_bounds.cpp)
target_include_directories(test_parallel_bounds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_parallel_bounds PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}"
                                                        MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_link_libraries(test_parallel_bounds PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
gtest_discover_tests(test_parallel_bounds PROPERTIES LABELS "threaded" DISCOVERY_TIMEOUT 60)

# The threaded tests, as one target the ThreadSanitizer build of scripts/test.sh builds.
add_custom_target(mrmha_threaded_tests DEPENDS test_parallel test_parallel_bounds)

# World and robot tests: see their .cmake files.
include(${CMAKE_CURRENT_SOURCE_DIR}/world/world_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/humanoid/humanoid_tests.cmake OPTIONAL)
