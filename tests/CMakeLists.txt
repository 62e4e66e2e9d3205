find_package(GTest REQUIRED)
include(GoogleTest)

# mrmha_register_gtest(target labels [DISCOVERY_TIMEOUT s]): every GoogleTest program is registered here.
# Plain builds: one CTest test per test case (gtest_discover_tests), except the programs named in
# MRMHA_ONE_PROCESS_TESTS. Those, and every program in sanitizer builds, are one CTest test per
# program, so that the robot (Atlas: 29 BVHs and its capsules) and the scenes load once per program
# instead of once per test case: measured in a Release build, the five listed programs took 49 CPU-s
# as one process per case and 13 CPU-s as one process each; under ASan the robot tests took 109 of
# the suite's 503 CPU-s as one process per case, 23 s as one program. `./tests/test_multirep
# --gtest_filter=...` runs single cases of these. Sharding the heavy programs was measured too and
# rejected: on 2 cores the suite is bound by its total CPU time, and every shard pays the fixture
# again (test_multirep: 64 s in one process, 97 s in four shards under ASan). The programs named in
# MRMHA_HEAVY_TESTS get a COST (every case of them, where cases are registered), so a fresh
# `ctest -j2` (no cost data yet) starts them first instead of last.
# MRMHA_ASAN_TEST_STACK=OFF (scripts/test.sh sets it): in ASan builds the test programs' own sources
# are compiled without ASan's stack instrumentation (redzones around stack objects, use after scope);
# heap and global checks stay, and the libraries and apps keep all of it. gtest's assertions make many
# stack temporaries: measured on test_world's unity TU, 20.5 s -> 16.0 s. (A header-inline library
# function that a test also instantiates may link in the test's copy, without stack redzones.)
# Test sources compile at -O1 in Release builds: their own code is fixtures and assertions, the code
# under test is in the libraries (at -O3); -O1 cuts the test programs' compile time by a third
# (measured: test_world's unity TU 16.7 s at -O3, 11.2 s at -O1).
set(MRMHA_HEAVY_TESTS test_multirep test_planners test_ladder test_footstep test_robot test_multirep_threads
                      test_parallel_bounds test_fullbody test_fullbody_threads)
set(MRMHA_ONE_PROCESS_TESTS test_multirep test_footstep test_robot test_ladder test_crawl test_macro)
# Every test program whose labels do not include "threaded" is part of mrmha_unthreaded_tests: the
# AddressSanitizer build of scripts/test.sh builds that target and runs `ctest -LE threaded` (the threaded
# programs run in the Release build and under ThreadSanitizer; docs/testing.md, "CI time").
# In sanitizer builds the test programs' own sources are compiled with -g0: the libraries keep their line
# tables for the reports, the fixtures and assertions do not need them (docs/testing.md, "CI time").
add_custom_target(mrmha_unthreaded_tests)
# The compile options of every test program's own sources (and of the precompiled header they share).
function(mrmha_test_compile_options target)
  if(MRMHA_SANITIZER)
    target_compile_options(${target} PRIVATE -g0)
  endif()
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  if(NOT MRMHA_ASAN_TEST_STACK AND MRMHA_SANITIZER MATCHES "address")
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE --param=asan-stack=0)
    else()
      target_compile_options(${target} PRIVATE "SHELL:-mllvm -asan-stack=0")
    endif()
  endif()
endfunction()
# MRMHA_TEST_PCH (default ON): every test program reuses one precompiled header (tests/test_pch.h: the
# standard, Eigen, FCL and GoogleTest headers), built once with the test programs' options; the compiler
# refuses a header built with other options (-Winvalid-pch, an error under MRMHA_WERROR). Measured on
# test_crawl's unity TU (g++ 12, Release -O1): 7.8 -> 5.9 CPU-s (docs/testing.md, "CI time").
option(MRMHA_TEST_PCH "Test programs share a precompiled header of third-party headers" ON)
if(MRMHA_TEST_PCH)
  add_library(mrmha_test_pch OBJECT test_pch.cpp)
  target_link_libraries(mrmha_test_pch PRIVATE GTest::gtest fcl Eigen3::Eigen mrmha_warnings)
  target_precompile_headers(mrmha_test_pch PRIVATE test_pch.h)
  mrmha_test_compile_options(mrmha_test_pch)
endif()
function(mrmha_register_gtest target labels)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "DISCOVERY_TIMEOUT" "")
  if(NOT arg_DISCOVERY_TIMEOUT)
    set(arg_DISCOVERY_TIMEOUT 120)
  endif()
  if(NOT "threaded" IN_LIST labels)
    add_dependencies(mrmha_unthreaded_tests ${target})
  endif()
  mrmha_test_compile_options(${target})
  if(MRMHA_TEST_PCH)
    target_precompile_headers(${target} REUSE_FROM mrmha_test_pch)
  endif()
  set(cost 0)
  if(target IN_LIST MRMHA_HEAVY_TESTS)
    set(cost 1000)
  endif()
  if(NOT MRMHA_SANITIZER AND NOT target IN_LIST MRMHA_ONE_PROCESS_TESTS)
    gtest_discover_tests(${target} PROPERTIES LABELS "${labels}" COST ${cost} DISCOVERY_TIMEOUT ${arg_DISCOVERY_TIMEOUT})
    return()
  endif()
  add_test(NAME ${target} COMMAND ${target})
  set_tests_properties(${target} PROPERTIES LABELS "${labels}" COST ${cost})
endfunction()

# Engine unit tests: no grid, no robot.
add_executable(test_engine
  engine/test_indexed_heap.cpp
  engine/test_state_registry.cpp
  engine/test_concurrent_state_registry.cpp
  engine/test_planners_basic.cpp)
target_include_directories(test_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_engine PRIVATE mrmha::engine GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_engine unit)

# --- test_grid: Moving AI parsing, GridGraph, grid heuristics, path validation ---
add_executable(test_grid
  grid/test_movingai.cpp
  grid/test_grid_graph.cpp
  grid/test_heuristics.cpp
  grid/test_path_validation.cpp
)
target_include_directories(test_grid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_grid PRIVATE mrmha::grid GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_grid PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
mrmha_register_gtest(test_grid unit)

# Threaded engine tests: also built and run under ThreadSanitizer in CI.
add_executable(test_parallel engine/test_parallel.cpp engine/test_concurrent_state_registry_threads.cpp
                             support/cpu_burning_graph.cpp)
target_include_directories(test_parallel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_parallel PRIVATE mrmha::engine GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_parallel threaded)

# --- test_multilevel: multi-level scenes (stairs, ladders), MR-MHA* bounds and sharing ---
add_executable(test_multilevel
  multilevel/test_scene_parser.cpp
  multilevel/test_multilevel_graph.cpp
  multilevel/test_multilevel_search.cpp)
target_include_directories(test_multilevel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_multilevel PRIVATE mrmha::multilevel GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_multilevel PRIVATE MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
mrmha_register_gtest(test_multilevel unit)

# Planners on the Moving AI benchmarks (ground truth from the data files).
add_executable(test_planners
  planners/test_movingai_optimal.cpp
  planners/test_movingai_bounds.cpp
  planners/test_conformance.cpp)
target_include_directories(test_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_planners PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
target_link_libraries(test_planners PRIVATE mrmha::grid GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_planners planners DISCOVERY_TIMEOUT 60)

# The parallel engine on the Moving AI sets and the multi-level scenes.
add_executable(test_parallel_bounds planners/test_parallel_bounds.cpp)
target_include_directories(test_parallel_bounds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_parallel_bounds PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}"
                                                        MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_link_libraries(test_parallel_bounds PRIVATE mrmha::grid mrmha::multilevel GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_parallel_bounds threaded DISCOVERY_TIMEOUT 60)

# The graph conformance suite on the grids, multi-level scenes and test lattices (two walkers at once).
add_executable(test_graph_conformance planners/test_graph_conformance.cpp)
target_include_directories(test_graph_conformance PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_graph_conformance PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}"
                                                          MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_link_libraries(test_graph_conformance PRIVATE mrmha::grid mrmha::multilevel GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_graph_conformance threaded)

# The threaded tests, as one target the ThreadSanitizer build of scripts/test.sh builds.
add_custom_target(mrmha_threaded_tests DEPENDS test_parallel test_parallel_bounds test_graph_conformance)

# World and robot tests: see their .cmake files.
include(${CMAKE_CURRENT_SOURCE_DIR}/world/world_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/robot/robot_tests.cmake)

# Distance fields and inflations over a world (heuristics/).
add_executable(test_heuristics heuristics/test_distance_field.cpp heuristics/test_heading_field.cpp)
target_link_libraries(test_heuristics PRIVATE mrmha::heuristics GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_heuristics PRIVATE MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
target_include_directories(test_heuristics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
mrmha_register_gtest(test_heuristics unit)
# Representation packages (footstep, crawl, ladder, multirep): tests/representation_tests.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/representation_tests.cmake)
mrmha_representation_tests(footstep)
mrmha_representation_tests(crawl footstep)  # the crawl tests show where the walking robot cannot go
mrmha_representation_tests(ladder)
mrmha_representation_tests(multirep)
mrmha_representation_tests(fullbody multirep)  # tracks segments of multirep plans
mrmha_representation_tests(adaptive)  # the two phases in the adaptive-dimensionality loop
# The macro-actions (representations/macro, docs/macro_actions.md): one program on the shipped small data set,
# one process (Atlas loads once).
add_executable(test_macro macro/test_macro.cpp)
target_include_directories(test_macro PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_macro PRIVATE MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
                                              MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes" MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
target_link_libraries(test_macro PRIVATE mrmha::macro mrmha::multirep GTest::gtest_main mrmha_warnings)
mrmha_register_gtest(test_macro "unit;macro")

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
  # One vocabulary: every command parses the engine's planner words and refuses, by name, the kinds it cannot run.
  add_test(NAME cli.multi_bad_planner COMMAND mrmha_cli multi --scene ${CMAKE_SOURCE_DIR}/scenes/two_level.txt --planner bogus)
  set_tests_properties(cli.multi_bad_planner PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "unknown planner 'bogus' \\(expected astar, wastar, imha, smha or mrmha\\)")
  add_test(NAME cli.multi_refuses_imha COMMAND mrmha_cli multi --scene ${CMAKE_SOURCE_DIR}/scenes/two_level.txt --planner imha)
  set_tests_properties(cli.multi_refuses_imha PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "mrmha multi cannot run 'imha' \\(it accepts astar \\| wastar \\| smha \\| mrmha\\)")
  add_test(NAME cli.grid_mrmha_on_demand COMMAND mrmha_cli grid --map ${_maps}/arena.map --scen ${_maps}/arena.map.scen
                                                --planner mrmha --sharing on_demand --scheduler rr --first 40 --quiet)
  set_tests_properties(cli.grid_mrmha_on_demand PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "failures     0\n")
  set(_stairs ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml)
  set(_atlas --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml)
  # `mrmha plan` tracks by default (plan_track.h): the ground and the landing by the controller model, the flight
  # by the tracking search, every motion validated. Sanitizer builds plan only (the flight's search takes a
  # minute there; TrackPlan.* in test_fullbody_threads runs the tracking phase under them).
  if(MRMHA_SANITIZER)
    add_test(NAME cli.plan_stairs COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs --start 1.5,2.5,0
                                          --quiet --no-track)
    set_tests_properties(cli.plan_stairs PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "status       solved\n")
  else()
    add_test(NAME cli.plan_stairs COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs --start 1.5,2.5,0
                                          --quiet)
    set_tests_properties(cli.plan_stairs PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION
      "status       solved\n.*tracking     tracked in [^\n]*\n[^\n]*\n  0 +bipedal +ground +6 controller +tracked [^\n]* ok\n  1 +bipedal +flight +10 tracked +tracked [^\n]* ok\n  2 +bipedal +platform 'landing' +3 controller +tracked [^\n]* ok\ntrajectory +[0-9]+ waypoints")
  endif()
  # The default mode plans over all representations: the ladder-only scene is solved through its ladder.
  add_test(NAME cli.plan_ladder_route COMMAND mrmha_cli plan --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml ${_atlas}
                                             --goal deck_goal --start 1.5,2.0,0 --quiet)
  # Its ladder segment: the ladder controller's model mounts and climbs part of the vertical ladder, then a foot
  # would cross a rung (docs/fullbody.md, "Ladder segments"): no full-body motion, status partial, said, exit 0.
  set_tests_properties(cli.plan_ladder_route PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "route        ladder_v\n.*full body    [0-9]+/[0-9]+ states lift[^\n]*\ntracking     partial in [^\n]*: segment 1 \\(ladder 'ladder_v', plan states 4..14\\) has no full-body motion: the ladder controller's model fails at the climb from plan state [^\n]*\n.*  1 +ladder +ladder_v +10 controller +not_tracked")
  add_test(NAME cli.plan_bad_representations COMMAND mrmha_cli plan --scene ${_stairs} --goal upstairs --start 1.5,2.5,0
                                                    --representations legs)
  set_tests_properties(cli.plan_bad_representations PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "option --representations: expected all or bipedal, got 'legs'")
  # PlannerConfig::validate() is the one check of the numbers; the CLI names the option (exit 2).
  add_test(NAME cli.plan_bad_w1 COMMAND mrmha_cli plan --scene ${_stairs} --goal upstairs --start 1.5,2.5,0 --w1 0.5)
  set_tests_properties(cli.plan_bad_w1 PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "option --w1: MR-MHA\\*: weight w1 must be a finite number >= 1, got 0.5")
  add_test(NAME cli.plan_bad_threads COMMAND mrmha_cli plan --scene ${_stairs} --goal upstairs --start 1.5,2.5,0
                                             --threads 0)
  set_tests_properties(cli.plan_bad_threads PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "option --threads: MR-MHA\\*: threads must lie in \\[1, 256\\], got 0")
  add_test(NAME cli.plan_all_refuses_imha COMMAND mrmha_cli plan --scene ${_stairs} --goal upstairs --start 1.5,2.5,0
                                                  --planner imha)
  set_tests_properties(cli.plan_all_refuses_imha PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "cannot run 'imha' \\(it accepts astar \\| wastar \\| mrmha\\)")
  # The help shows every default once, generated from the preset table (two modes: both values).
  add_test(NAME cli.plan_help_defaults COMMAND mrmha_cli plan --help)
  set_tests_properties(cli.plan_help_defaults PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "--w1 W1 +heuristic inflation of the MHA\\* planners \\(default 10 all, 5 bipedal\\)")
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
  # Regexes here never nest a star in a starred group (`(.*\n)*`): CMake's regex engine backtracks on it
  # exponentially, in ctest's own loop, stalling every running test (cli.track_stairs' output: 13.6 s).
  # `.` matches a newline in CMake's regexes: `.*` spans lines.
  # mrmha track (docs/plan.md): the plan of stairs.yaml is made at test time (fixture cli_stairs_plan, in the
  # build tree): ground (executable), the flight (to track), the landing. Then the refusals and one real track.
  set(_stairs_plan ${CMAKE_CURRENT_BINARY_DIR}/cli_stairs_plan.json)
  set(_track mrmha_cli track --scene ${_stairs} ${_atlas} --plan ${_stairs_plan})
  add_test(NAME cli.track_make_plan COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs --start 1.5,2.5,0
                                            --no-track
                                            --json ${_stairs_plan})
  set_tests_properties(cli.track_make_plan PROPERTIES LABELS "cli" FIXTURES_SETUP cli_stairs_plan
                       PASS_REGULAR_EXPRESSION "bipedal  ground .* yes\n  bipedal  flight .* no \\(tracking\\)\n")
  add_test(NAME cli.track_bad_segment COMMAND ${_track} --segment 5)
  set_tests_properties(cli.track_bad_segment PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan
                       PASS_REGULAR_EXPRESSION "--segment 5: the plan's run 0 has 3 segments \\(0..2\\)")
  add_test(NAME cli.track_executable_segment COMMAND ${_track} --segment 0)
  set_tests_properties(cli.track_executable_segment PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan
                       PASS_REGULAR_EXPRESSION "segment 0 \\(bipedal on ground\\) is executable by the walking controller: nothing to track; the segments to track: 1 \\(flight\\)")
  add_test(NAME cli.track_bad_run COMMAND ${_track} --segment 1 --run 1)
  set_tests_properties(cli.track_bad_run PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan
                       PASS_REGULAR_EXPRESSION "--run 1: the plan has 1 run \\(0..0\\)")
  # The scene digest: a plan of stairs.yaml is no plan of industrial.yaml.
  add_test(NAME cli.track_other_scene COMMAND mrmha_cli track --scene ${CMAKE_SOURCE_DIR}/scenes/industrial.yaml ${_atlas}
                                              --plan ${_stairs_plan} --segment 1)
  set_tests_properties(cli.track_other_scene PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan
                       PASS_REGULAR_EXPRESSION "cli_stairs_plan.json was planned on scene '[^']*stairs.yaml' \\(digest [0-9a-f]+\\), not on [^ ]*industrial.yaml \\(digest [0-9a-f]+\\)")
  add_test(NAME cli.track_no_digest COMMAND mrmha_cli track --scene ${_stairs} ${_atlas}
                                            --plan ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_no_digest.json --segment 0)
  set_tests_properties(cli.track_no_digest PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "plan_no_digest.json has no scene_digest .*: cannot check that it was planned on")
  # Ladder and crawl segments are executed by their controllers: tracking them is refused by name.
  set(_ladder_plan ${CMAKE_CURRENT_BINARY_DIR}/cli_ladder_plan.json)
  add_test(NAME cli.track_make_ladder_plan COMMAND mrmha_cli plan --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml
                                                   ${_atlas} --goal deck_goal --start 1.5,2.0,0 --quiet --no-track
                                                   --json ${_ladder_plan})
  set_tests_properties(cli.track_make_ladder_plan PROPERTIES LABELS "cli" FIXTURES_SETUP cli_ladder_plan
                       PASS_REGULAR_EXPRESSION "route        ladder_v\n")
  add_test(NAME cli.track_ladder_segment COMMAND mrmha_cli track --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml
                                                 ${_atlas} --plan ${_ladder_plan} --segment 1)
  set_tests_properties(cli.track_ladder_segment PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_ladder_plan
                       PASS_REGULAR_EXPRESSION "segment 1 \\(ladder_v\\) is a ladder segment: tracking it is not built")
  add_test(NAME cli.track_malformed_json COMMAND mrmha_cli track --scene ${_stairs} ${_atlas}
                                                 --plan ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed_plan.json --segment 0)
  set_tests_properties(cli.track_malformed_json PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "malformed_plan.json:4:18: malformed JSON: syntax error while parsing object")
  add_test(NAME cli.track_bad_state COMMAND mrmha_cli track --scene ${_stairs} ${_atlas}
                                            --plan ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_bad_state.json --segment 0)
  set_tests_properties(cli.track_bad_state PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "plan_bad_state.json: runs\\[0\\].states\\[1\\].left: expected 4 numbers, got 3 values")
  add_test(NAME cli.track_help COMMAND mrmha_cli track --help)
  set_tests_properties(cli.track_help PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "--threads T +worker threads of the tracking search \\(edge-parallel\\) \\(default 1\\)")
  # One real track: the whole flight of stairs, tracked in its tunnel in windows of one step and passed by the
  # validator (exact mode), on a budget.
  # Sanitizer builds track the first windows only (the whole flight takes 20 s under ASan; CI time).
  if(MRMHA_SANITIZER)
    add_test(NAME cli.track_stairs COMMAND ${_track} --segment 1 --max-expansions 150
                                           --json ${CMAKE_CURRENT_BINARY_DIR}/cli_stairs_track.json)
    set_tests_properties(cli.track_stairs PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan TIMEOUT 600
                         PASS_REGULAR_EXPRESSION "segment      1: bipedal on flight, plan states 6..16, 10 steps[^\n]*\n.*status       expansion_limit\n.*window       stances 1-2: [0-9]+ expansions[^\n]*Solved, transfer of [0-9]+\n.*furthest     stance [0-9]+ of 10")
  else()
    add_test(NAME cli.track_stairs COMMAND ${_track} --segment 1 --max-expansions 20000
                                           --json ${CMAKE_CURRENT_BINARY_DIR}/cli_stairs_track.json)
    set_tests_properties(cli.track_stairs PROPERTIES LABELS "cli" FIXTURES_REQUIRED cli_stairs_plan TIMEOUT 600
                         PASS_REGULAR_EXPRESSION "segment      1: bipedal on flight, plan states 6..16, 10 steps[^\n]*\n.*status       tracked\n.*window       stances 9-10: [0-9]+ expansions[^\n]*Solved, transfer of [0-9]+\n.*validator    ok \\(")
  endif()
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
  # Default data files: found through MRMHA_DATA_DIR (or the working directory, or <exe>/../share/mrmha);
  # missing everywhere, the error lists where it looked.
  add_test(NAME cli.scene_default_from_data_dir COMMAND mrmha_cli scene)
  set_tests_properties(cli.scene_default_from_data_dir PROPERTIES LABELS "cli" ENVIRONMENT "MRMHA_DATA_DIR=${CMAKE_SOURCE_DIR}"
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PASS_REGULAR_EXPRESSION "scene        industrial \\(")
  add_test(NAME cli.scene_default_missing COMMAND mrmha_cli scene)
  set_tests_properties(cli.scene_default_missing PROPERTIES LABELS "cli" ENVIRONMENT "MRMHA_DATA_DIR="
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       PASS_REGULAR_EXPRESSION "scenes/industrial.yaml: data file not found \\(looked at .*MRMHA_DATA_DIR is not set")
endif()

# The tool's option parser, outputs and JSON writer (mrmha_cli_support), without running a command.
if(TARGET mrmha_cli_support)
  # bench_industrial's plot (bench/experiment_plot.cpp) is tested here: it has no library of its own.
  add_executable(test_cli cli/test_cli_support.cpp cli/test_experiment_plot.cpp ${CMAKE_SOURCE_DIR}/bench/experiment_plot.cpp)
  target_include_directories(test_cli PRIVATE ${CMAKE_SOURCE_DIR}/bench)
  target_link_libraries(test_cli PRIVATE mrmha_cli_support GTest::gtest_main mrmha_warnings)
  mrmha_register_gtest(test_cli unit)
endif()

# Hostile input to the tool (issue 15): exit status and the whole standard error, exactly (tests/cli/expect.cmake).
# mrmha_cli_expect(NAME EXIT N STDERR TEXT [STDOUT_REGEX RE] [STDOUT_FILE F] [EXISTS F...] [MISSING F...]
#                  [PROGRAM TARGET] COMMAND ARGS...): the command is the mrmha tool (or TARGET) with ARGS. Each fails before any planning, or
# plans 5 expansions of the test biped, so all of them together take well under a second.
function(mrmha_cli_expect name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;STDERR;STDOUT_REGEX;STDOUT_FILE;PROGRAM" "EXISTS;MISSING;COMMAND")
  if(NOT arg_PROGRAM)
    set(arg_PROGRAM mrmha_cli)
  endif()
  set(expected ${CMAKE_CURRENT_BINARY_DIR}/cli_expect/${name}.stderr)
  file(WRITE ${expected} "${arg_STDERR}")
  set(defs -DEXIT=${arg_EXIT} -DSTDERR_FILE=${expected})
  if(DEFINED arg_STDOUT_REGEX)
    list(APPEND defs "-DSTDOUT_REGEX=${arg_STDOUT_REGEX}")
  endif()
  if(DEFINED arg_STDOUT_FILE)
    list(APPEND defs -DSTDOUT_FILE=${arg_STDOUT_FILE})
  endif()
  list(JOIN arg_EXISTS "|" exists)
  list(JOIN arg_MISSING "|" missing)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} "-DEXISTS=${exists}" "-DMISSING=${missing}"
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake -- $<TARGET_FILE:${arg_PROGRAM}> ${arg_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS "cli")
endfunction()

if(TARGET mrmha_cli)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli_hostile)
  file(MAKE_DIRECTORY ${_out})
  set(_arena --map ${MRMHA_DATA_DIR}/movingai/arena.map --scen ${MRMHA_DATA_DIR}/movingai/arena.map.scen --first 1)
  set(_biped --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml --robot ${CMAKE_SOURCE_DIR}/robots/test_biped.yaml
             --goal upstairs --representations bipedal --max-expansions 5 --quiet)
  # Point 4: no silent wrong answer. Integers are never narrowed; absurd starts and empty work are refused.
  mrmha_cli_expect(cli.hostile_threads_wrap EXIT 2 COMMAND plan ${_biped} --start 1.5,2.5,0 --threads 4294967297
    STDERR "mrmha plan: option --threads: threads must lie in [1, 256], got 4294967297")
  mrmha_cli_expect(cli.hostile_start_yaw EXIT 2 COMMAND plan ${_biped} --start 1.5,2.5,1e17
    STDERR "mrmha plan: option --start: THETA 1e+17 is out of range (at most 2 pi = 6.28319 rad in magnitude)")
  mrmha_cli_expect(cli.hostile_start_far EXIT 2 COMMAND plan ${_biped} --start 1.5,2e3,0
    STDERR "mrmha plan: option --start: Y 2000 is out of range (at most 1000 m in magnitude)")
  mrmha_cli_expect(cli.hostile_random_starts EXIT 2 COMMAND plan ${_biped} --random-starts 100000000000
    STDERR "mrmha plan: option --random-starts: must lie in [1, 100000], got 100000000000")
  mrmha_cli_expect(cli.hostile_multi_starts EXIT 2
    COMMAND multi --scene ${CMAKE_SOURCE_DIR}/scenes/two_level.txt --starts 99999999999
    STDERR "mrmha multi: option --starts: must lie in [1, 100000], got 99999999999")
  mrmha_cli_expect(cli.hostile_voxels EXIT 2 COMMAND scene --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml --voxels 1e-5
    STDOUT_REGEX "scene        stairs"
    STDERR "mrmha scene: option --voxels: voxel grid: 1000000 x 500000 x 228386 voxels exceed the limit 536870912")
  # Point 3: the goal's fields honour --time-limit (here in the default mode, all representations).
  mrmha_cli_expect(cli.hostile_field_time_limit EXIT 3 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
    --robot ${CMAKE_SOURCE_DIR}/robots/test_biped.yaml --goal upstairs --start 1.5,2.5,0 --time-limit 1e-9 --quiet
    STDERR "" STDOUT_REGEX "status       timeout\nmessage      goal 'upstairs': anchor field: not built within the time limit \\(1e-09 s")
  # A plan solved but not tracked (the tracking search's budget): exit 4, the failed segment named.
  mrmha_cli_expect(cli.plan_not_tracked EXIT 4 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
    --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml --goal upstairs --start 1.5,2.5,0 --quiet --track-max-expansions 5
    --iterations 1
    STDERR "" STDOUT_REGEX "tracking     not_tracked in [^\n]*: segment 1 \\(plan states 6..16\\): expansion_limit: expansion budget exhausted after 5 expansions")
  # Adaptive dimensionality (docs/adaptive.md): the step where tracking stopped is marked, a region added there,
  # and the second plan avoids the step (its flight starts one state later); still not tracked: exit 4.
  mrmha_cli_expect(cli.plan_adaptive_region EXIT 4 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
    --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml --goal upstairs --start 1.5,2.5,0 --quiet --track-max-expansions 5
    --iterations 2
    STDERR "" STDOUT_REGEX "adaptive     not_tracked after 2 iterations, 1 region: iteration 2, tracking: segment 1 \\(plan states 7..18\\)[^\n]*\n  iteration 1: plan solved [^\n]*; tracking not_tracked[^\n]*\n    added region 0 at X_end = plan state 6 \\(3.683, 2.5, 0\\), radius 0.25 m \\(step 6 -> 7 marked infeasible\\)\n  iteration 2: plan solved [^\n]*region edge checks [1-9]")
  # A goal nothing leads to (docs/multirep.md, "Reachability"): no_solution before any expansion, exit 3.
  mrmha_cli_expect(cli.plan_unreachable_goal EXIT 3 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/unreachable_island.yaml
    --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml --goal island_goal --start 1,2.5,0 --quiet
    STDERR "" STDOUT_REGEX "status       no_solution\nmessage      goal 'island_goal' cannot be reached from the start: no sequence of steps, ladders and passages joins them \\(reachability analysis: 0 of 2 portal points reach the goal\\)[^\n]*\n[^\n]*\nexpansions   0\n")
  mrmha_cli_expect(cli.hostile_route_fields_time_limit EXIT 3 COMMAND plan --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml
    --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml --goal deck_goal --start 1,2,0 --time-limit 0.001 --quiet
    STDERR "mrmha plan: ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml: the route fields (one walk field to every ladder and passage portal): walk field: not built within the time limit (--time-limit 0.001 s)")
  mrmha_cli_expect(cli.hostile_empty_scenario EXIT 1
    COMMAND grid --map ${MRMHA_DATA_DIR}/movingai/arena.map --scen ${CMAKE_CURRENT_SOURCE_DIR}/cli/empty.scen
    STDERR "mrmha grid: ${CMAKE_CURRENT_SOURCE_DIR}/cli/empty.scen:1: the scenario holds no problem (nothing follows the 'version 1' line)")
  # Point 5: no lost output. Outputs are checked before the work, a failed write is an error with the errno
  # text, one failed output does not prevent the other, and no output overwrites an input.
  mrmha_cli_expect(cli.hostile_json_full EXIT 1 COMMAND grid ${_arena} --quiet --json=/dev/full
    STDERR "mrmha grid: /dev/full: cannot write: No space left on device")
  mrmha_cli_expect(cli.hostile_stdout_full EXIT 1 STDOUT_FILE /dev/full COMMAND grid ${_arena} --quiet
    STDERR "mrmha grid: standard output: cannot write: No space left on device")
  mrmha_cli_expect(cli.hostile_json_stdout_full EXIT 1 STDOUT_FILE /dev/full COMMAND grid ${_arena} --json
    STDERR "mrmha grid: standard output: cannot write: No space left on device")
  mrmha_cli_expect(cli.hostile_json_empty_name EXIT 2 COMMAND grid ${_arena} --json=
    STDERR "mrmha grid: option --json: an empty file name")
  mrmha_cli_expect(cli.hostile_output_dir_missing EXIT 1 COMMAND plan ${_biped} --start 1.5,2.5,0
    --svg ${_out}/no/such/dir/plan.svg
    STDERR "mrmha plan: option --svg: ${_out}/no/such/dir/plan.svg: the directory ${_out}/no/such/dir does not exist")
  mrmha_cli_expect(cli.hostile_output_is_directory EXIT 1 COMMAND scene --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
    --svg ${_out} STDERR "mrmha scene: option --svg: ${_out}: is a directory")
  mrmha_cli_expect(cli.hostile_svg_onto_scene EXIT 1 COMMAND scene --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml
    --svg ${CMAKE_SOURCE_DIR}/scenes/../scenes/stairs.yaml
    STDERR "mrmha scene: option --svg: ${CMAKE_SOURCE_DIR}/scenes/../scenes/stairs.yaml: is the input file of --scene (${CMAKE_SOURCE_DIR}/scenes/stairs.yaml); writing it would destroy the input")
  mrmha_cli_expect(cli.hostile_json_onto_map EXIT 1 COMMAND grid ${_arena} --json=${MRMHA_DATA_DIR}/movingai/arena.map
    STDERR "mrmha grid: option --json: ${MRMHA_DATA_DIR}/movingai/arena.map: is the input file of --map; writing it would destroy the input")
  mrmha_cli_expect(cli.hostile_two_outputs_one_file EXIT 1 COMMAND plan ${_biped} --start 1.5,2.5,0
    --svg ${_out}/same --json ${_out}/same MISSING ${_out}/same
    STDERR "mrmha plan: option --json: ${_out}/same: is also the file of --svg")
  mrmha_cli_expect(cli.hostile_one_output_fails EXIT 1 COMMAND plan ${_biped} --start 1.5,2.5,0
    --svg /dev/full --json ${_out}/written.json EXISTS ${_out}/written.json
    STDERR "mrmha plan: /dev/full: cannot write: No space left on device")
  # mrmha track through the same outputs (the plan of stairs.yaml comes from the fixture cli_stairs_plan).
  mrmha_cli_expect(cli.hostile_track_json_onto_plan EXIT 1 COMMAND track --scene ${_stairs} ${_atlas}
    --plan ${_stairs_plan} --segment 1 --json ${_stairs_plan}
    STDERR "mrmha track: option --json: ${_stairs_plan}: is the input file of --plan; writing it would destroy the input")
  mrmha_cli_expect(cli.hostile_track_json_full EXIT 1 COMMAND track --scene ${_stairs} ${_atlas} --plan ${_stairs_plan}
    --segment 1 --max-expansions 5 --json /dev/full STDERR "mrmha track: /dev/full: cannot write: No space left on device")
  # A failed SVG does not prevent the JSON; --threads beyond the limit names the value given.
  mrmha_cli_expect(cli.hostile_track_svg_full EXIT 1 COMMAND track --scene ${_stairs} ${_atlas} --plan ${_stairs_plan}
    --segment 1 --max-expansions 5 --svg /dev/full --json ${_out}/track.json EXISTS ${_out}/track.json
    STDERR "mrmha track: /dev/full: cannot write: No space left on device")
  mrmha_cli_expect(cli.hostile_track_threads EXIT 2 COMMAND track --scene ${_stairs} ${_atlas} --plan ${_stairs_plan}
    --segment 1 --threads 4294967297 STDERR "mrmha track: option --threads: threads must lie in [1, 256], got 4294967297")
  set_tests_properties(cli.hostile_track_json_onto_plan cli.hostile_track_json_full cli.hostile_track_svg_full
                       cli.hostile_track_threads PROPERTIES FIXTURES_REQUIRED cli_stairs_plan)
  mrmha_cli_expect(cli.hostile_outputs_written EXIT 3 COMMAND plan ${_biped} --start 1.5,2.5,0
    --svg ${_out}/plan.svg --json ${_out}/plan.json EXISTS ${_out}/plan.svg ${_out}/plan.json STDERR ""
    STDOUT_REGEX "status       expansion_limit")
endif()

# mrmha macro (docs/macro_actions.md): a model learnt from the shipped small data set, a generated and an
# infeasible macro-action, the drawing, and the errors (file and line, usage).
if(TARGET mrmha_cli)
  set(_macro ${CMAKE_CURRENT_BINARY_DIR}/cli_macro)
  file(MAKE_DIRECTORY ${_macro})
  set(_steps ${MRMHA_DATA_DIR}/macro/steps_small.txt)
  set(_mrobot --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml)
  mrmha_cli_expect(cli.macro_learn EXIT 0 COMMAND macro learn --data ${_steps} --foot left --kt 6 --ks 6
    --out ${_macro}/left.model EXISTS ${_macro}/left.model STDERR ""
    STDOUT_REGEX "bases        K_t 6, K_s 6 \\(given\\)\nheld out     joint RMS 0\\.0[0-9]+ rad")
  mrmha_cli_expect(cli.macro_learn_right EXIT 0 COMMAND macro learn --data ${_steps} --foot right --kt 6 --ks 6
    --out ${_macro}/right.model EXISTS ${_macro}/right.model STDERR "" STDOUT_REGEX "bases        K_t 6, K_s 6")
  set_tests_properties(cli.macro_learn cli.macro_learn_right PROPERTIES FIXTURES_SETUP macro_model)
  mrmha_cli_expect(cli.macro_generate EXIT 0 COMMAND macro generate --model ${_macro}/left.model ${_mrobot}
    --length 0.3 --height 0.25 --json - STDERR "" STDOUT_REGEX "^{\"status\":\"generated\",\"message\":\"\"")
  mrmha_cli_expect(cli.macro_generate_infeasible EXIT 3 COMMAND macro generate --model ${_macro}/left.model ${_mrobot}
    --length 2 STDERR "" STDOUT_REGEX "status       infeasible: the step's end \\(2, [-0-9.]+, 0.25\\) is [0-9.]+ m from the stance sole, beyond the legs' reach")
  mrmha_cli_expect(cli.macro_show EXIT 0 COMMAND macro show --model ${_macro}/left.model ${_mrobot}
    --svg ${_macro}/step.svg EXISTS ${_macro}/step.svg STDERR "" STDOUT_REGEX "drawn        .*step.svg \\(50 frames, 5 robots\\)")
  set_tests_properties(cli.macro_generate cli.macro_generate_infeasible cli.macro_show PROPERTIES
                       FIXTURES_REQUIRED macro_model)
  mrmha_cli_expect(cli.macro_bad_steps EXIT 1
    COMMAND macro learn --data ${CMAKE_CURRENT_SOURCE_DIR}/macro/bad_steps.txt --foot left --out ${_macro}/bad.model
    MISSING ${_macro}/bad.model
    STDERR "mrmha macro: ${CMAKE_CURRENT_SOURCE_DIR}/macro/bad_steps.txt:6: frame 1 of step 's:0' has 3 numbers, expected 15")
  mrmha_cli_expect(cli.macro_bad_foot EXIT 2 COMMAND macro learn --data ${_steps} --foot middle --out ${_macro}/x.model
    STDERR "mrmha macro: option --foot: 'left' or 'right', not 'middle'")
  mrmha_cli_expect(cli.macro_no_model EXIT 2 COMMAND macro generate STDERR "mrmha macro: option --model is required")
  mrmha_cli_expect(cli.macro_unknown EXIT 2 COMMAND macro bogus
    STDERR "mrmha macro: unknown subcommand 'bogus' (dataset, learn, generate, show, track)")
  mrmha_cli_expect(cli.macro_bad_model EXIT 1 COMMAND macro generate --model ${CMAKE_CURRENT_SOURCE_DIR}/macro/bad_steps.txt
    STDERR "mrmha macro: ${CMAKE_CURRENT_SOURCE_DIR}/macro/bad_steps.txt:1: not a macro-action model (expected 'mrmha-macro-model 1')")
  # mrmha track --macro-actions: the pursuit queue is searched (a short budget: a few windows of the flight).
  add_test(NAME cli.track_macro_actions COMMAND ${_track} --segment 1 --max-expansions 150
                                                --macro-actions ${_macro}/left.model,${_macro}/right.model)
  set_tests_properties(cli.track_macro_actions PROPERTIES FIXTURES_REQUIRED "cli_stairs_plan;macro_model"
                       PASS_REGULAR_EXPRESSION "queue        fullbody/macro_pursuit +[1-9][0-9]* expansions")
  mrmha_cli_expect(cli.track_macro_actions_two_left EXIT 1 COMMAND track --scene ${_stairs} ${_atlas} --plan ${_stairs_plan}
    --segment 1 --macro-actions ${_macro}/left.model,${_macro}/left.model
    STDERR "mrmha track: macro: the macro-action set needs a left and a right model")
  set_tests_properties(cli.track_macro_actions_two_left PROPERTIES FIXTURES_REQUIRED "cli_stairs_plan;macro_model")
  # mrmha plan --macro-actions: the flight's tracking search runs with the pursuit queue (a short budget, 0.4 s;
  # the snap edges of a tracked flight are tested in test_macro), and the usage errors.
  add_test(NAME cli.plan_macro_actions COMMAND mrmha_cli plan --scene ${_stairs} ${_atlas} --goal upstairs
                                               --start 1.5,2.5,0 --track-max-expansions 40 --iterations 1
                                               --macro-actions ${_macro}/left.model,${_macro}/right.model)
  set_tests_properties(cli.plan_macro_actions PROPERTIES FIXTURES_REQUIRED macro_model PASS_REGULAR_EXPRESSION
    "1 +bipedal +flight +[0-9]+ tracked +expansion_limit [^\n]*\n +macro-actions: pursuit queue [1-9][0-9]* expansions, no motion")
  mrmha_cli_expect(cli.plan_macro_actions_one_file EXIT 2 COMMAND plan --scene ${_stairs} --goal upstairs
    --start 1.5,2.5,0 --macro-actions ${_macro}/left.model
    STDERR "mrmha plan: option --macro-actions: LEFT,RIGHT (two model files)")
  mrmha_cli_expect(cli.plan_macro_actions_no_track EXIT 2 COMMAND plan --scene ${_stairs} --goal upstairs
    --start 1.5,2.5,0 --no-track --macro-actions a.model,b.model
    STDERR "mrmha plan: option --macro-actions: needs the tracking phase (not --no-track)")
  get_property(_macro_tests DIRECTORY PROPERTY TESTS)
  list(FILTER _macro_tests INCLUDE REGEX "^cli\\.(macro_|track_macro_|plan_macro_)")
  set_tests_properties(${_macro_tests} PROPERTIES LABELS "cli;macro")
endif()

# The experiment programs: the help shows the relative defaults, never the source tree.
if(MRMHA_BUILD_BENCH)
  add_test(NAME cli.bench_industrial_help COMMAND bench_industrial --help)
  set_tests_properties(cli.bench_industrial_help PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "--scene FILE +humanoid scene \\(default scenes/industrial.yaml\\)"
                       FAIL_REGULAR_EXPRESSION "${CMAKE_SOURCE_DIR}")
  # The experiment programs' outputs are checked before hours of planning start (outputs.h).
  mrmha_cli_expect(cli.hostile_bench_csv_dir EXIT 1 PROGRAM bench_industrial
    COMMAND --scene ${CMAKE_SOURCE_DIR}/scenes/stairs.yaml --robot ${CMAKE_SOURCE_DIR}/robots/test_biped.yaml
    --csv ${CMAKE_CURRENT_BINARY_DIR}/no/such/dir/runs.csv
    STDERR "bench_industrial: option --csv: ${CMAKE_CURRENT_BINARY_DIR}/no/such/dir/runs.csv: the directory ${CMAKE_CURRENT_BINARY_DIR}/no/such/dir does not exist")
  add_test(NAME cli.bench_industrial_unknown_planner COMMAND bench_industrial --planners mrmha,mrmha_x)
  set_tests_properties(cli.bench_industrial_unknown_planner PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION
                       "option --planners: unknown planner 'mrmha_x' \\(expected astar \\| wastar \\| mrmha or mrmha_sod\\)")
  # The route fields are built once, within their own limit (issue 15, point 3): past it, exit 3 naming it.
  mrmha_cli_expect(cli.hostile_bench_route_fields_time_limit EXIT 3 PROGRAM bench_industrial
    COMMAND --scene ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml --robot ${CMAKE_SOURCE_DIR}/robots/atlas_v3.yaml
    --goals deck_goal --starts 1 --route-fields-time-limit 1e-9
    STDERR "bench_industrial: ${CMAKE_SOURCE_DIR}/scenes/ladder_only.yaml: the route fields (one walk field to every ladder and passage portal): walk field: not built within the time limit (--route-fields-time-limit 1e-09 s)")
  add_test(NAME cli.bench_footsteps_bad_threads COMMAND bench_footsteps --threads-list 1,300)
  set_tests_properties(cli.bench_footsteps_bad_threads PROPERTIES LABELS "cli"
                       PASS_REGULAR_EXPRESSION "option --threads-list: MR-MHA\\*: threads must lie in \\[1, 256\\], got 300")
endif()

# The 3D viewer in headless Chromium, and its refusals (tests/viewer/viewer_tests.cmake).
if(TARGET mrmha_cli)
  include(${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_tests.cmake)
endif()
