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
# Representation packages (footstep, crawl, ladder, multirep): tests/representation_tests.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/representation_tests.cmake)
mrmha_representation_tests(footstep)
mrmha_representation_tests(crawl)
mrmha_representation_tests(ladder)
mrmha_representation_tests(multirep)

# The command-line tool: exit codes and messages users see.
if(TARGET mrmha_cli)
  set(_maps ${MRMHA_DATA_DIR}/movingai)
  add_test(NAME cli.grid_arena_astar COMMAND mrmha_cli grid --map ${_maps}/arena.map --scen ${_maps}/arena.map.scen --quiet)
  set_tests_properties(cli.grid_arena_astar PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "solved       160/160")
  add_test(NAME cli.grid_smha_json COMMAND mrmha_cli grid --map ${_maps}/arena.map --scen ${_maps}/arena.map.scen
                                           --planner smha --json)
  set_tests_properties(cli.grid_smha_json PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "\"failures\":0")
  add_test(NAME cli.grid_bad_map COMMAND mrmha_cli grid --map ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_char.map
                                         --scen ${_maps}/arena.map.scen)
  set_tests_properties(cli.grid_bad_map PROPERTIES LABELS "cli" WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "bad_char.map:6: unknown map character 'x' at column 2")
  add_test(NAME cli.grid_unknown_option COMMAND mrmha_cli grid --mapp x)
  set_tests_properties(cli.grid_unknown_option PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "unknown option --mapp")
  add_test(NAME cli.multi_local_minimum COMMAND mrmha_cli multi --scene ${CMAKE_SOURCE_DIR}/scenes/local_minimum.txt
                                                --starts 20 --planner wastar,smha,mrmha:on_demand)
  set_tests_properties(cli.multi_local_minimum PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "mrmha:on_demand:round_robin +100.0%")
  add_test(NAME cli.multi_bad_planner COMMAND mrmha_cli multi --scene ${CMAKE_SOURCE_DIR}/scenes/two_level.txt --planner astar)
  set_tests_properties(cli.multi_bad_planner PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "unknown planner 'astar' \\(expected wastar, smha or mrmha\\)")
  set(_stairs ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml)
  set(_atlas --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml)
  add_test(NAME cli.plan_stairs COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs --start 1.5,2.5,0
                                        --quiet)
  set_tests_properties(cli.plan_stairs PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "status       solved\n")
  # The default mode plans over all representations: the ladder-only scene is solved through its ladder.
  add_test(NAME cli.plan_ladder_route COMMAND mrmha_cli plan --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml ${_atlas}
                                             --goal deck_goal --start 1.5,2.0,0 --quiet)
  set_tests_properties(cli.plan_ladder_route PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "route        ladder_v\n.*full body    [0-9]+/[0-9]+ states lift")
  add_test(NAME cli.plan_bad_representations COMMAND mrmha_cli plan --scene ${_stairs} --goal upstairs --start 1.5,2.5,0
                                                    --representations legs)
  set_tests_properties(cli.plan_bad_representations PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "option --representations: expected all or bipedal, got 'legs'")
  add_test(NAME cli.plan_unknown_goal COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal roof --start 1.5,2.5,0)
  set_tests_properties(cli.plan_unknown_goal PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "has no goal 'roof' \\(goals: upstairs, floor\\)")
  # Facing the crate (x 1.6..2.4, y 0.8..1.6) from 15 cm away: the feet stand on the ground, the body hits the
  # crate. (Feet inside the crate stand on no surface: start_unsupported.)
  add_test(NAME cli.plan_start_in_collision COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs
                                                    --start 1.45,1.2,0)
  set_tests_properties(cli.plan_start_in_collision PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "status       start_in_collision\n")
  add_test(NAME cli.plan_start_unsupported COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs
                                                   --start -5,2.5,0)
  set_tests_properties(cli.plan_start_unsupported PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "status       start_unsupported\n")
endif()

if(TARGET mrmha_cli)
  add_test(NAME cli.scene_pose_svg COMMAND mrmha_cli scene --scene ${CMAKE_SOURCE_DIR}/scenes/industrial.yaml
                                           --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml
                                           --pose ${CMAKE_SOURCE_DIR}/scenes/atlas_start.pose
                                           --svg ${CMAKE_CURRENT_BINARY_DIR}/scene_pose.svg)
  set_tests_properties(cli.scene_pose_svg PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "collision    fast: no, exact: no.*stability    stable")
  add_test(NAME cli.scene_bad_pose COMMAND mrmha_cli scene --scene ${CMAKE_SOURCE_DIR}/scenes/industrial.yaml
                                           --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml
                                           --pose ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad.pose)
  set_tests_properties(cli.scene_bad_pose PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "bad.pose:1: expected 'base X Y Z YAW' with four finite numbers")
endif()
