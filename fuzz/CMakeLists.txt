# libFuzzer targets, one per input parser (docs/testing.md, "Fuzzing"). Built only with
# -DMRMHA_BUILD_FUZZERS=ON in a clang build tree of its own (build/fuzz, CC=clang CXX=clang++),
# with MRMHA_SANITIZER=address,undefined: every library of the project is compiled with
# -fsanitize=fuzzer-no-link (coverage for libFuzzer), the targets link -fsanitize=fuzzer.
# The seed corpora are made by fuzz/run_fuzzers.sh from the repository's own files.
set(_fuzz_defs MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots")
add_custom_target(mrmha_fuzzers)
function(mrmha_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} mrmha_warnings)
  target_compile_definitions(${name} PRIVATE ${_fuzz_defs})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(mrmha_fuzzers ${name})
endfunction()
mrmha_fuzzer(fuzz_movingai_map mrmha::grid)
mrmha_fuzzer(fuzz_movingai_scen mrmha::grid)
mrmha_fuzzer(fuzz_multilevel_scene mrmha::multilevel)
mrmha_fuzzer(fuzz_scene_yaml mrmha::world)
mrmha_fuzzer(fuzz_footstep_set mrmha::footstep)
mrmha_fuzzer(fuzz_robot_description mrmha::robot)
mrmha_fuzzer(fuzz_pose_file mrmha::robot)
mrmha_fuzzer(fuzz_urdf mrmha::robot)
mrmha_fuzzer(fuzz_mesh mrmha::robot)
# Plan JSON (`mrmha track`'s input): its reader lives in apps/ and uses nlohmann/json.
find_package(nlohmann_json 3.10 REQUIRED)
mrmha_fuzzer(fuzz_plan_json mrmha::footstep nlohmann_json::nlohmann_json)
target_sources(fuzz_plan_json PRIVATE ${CMAKE_SOURCE_DIR}/apps/plan_file.cpp)
