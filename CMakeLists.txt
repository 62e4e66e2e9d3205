cmake_minimum_required(VERSION 3.22)
project(mrmha VERSION 0.1.0 DESCRIPTION "Multi-representation multi-heuristic search for humanoid motion planning" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MRMHA_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(MRMHA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MRMHA_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MRMHA_BUILD_APPS "Build the mrmha command-line tool" ON)
option(MRMHA_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only, own build tree; docs/testing.md)" OFF)
set(MRMHA_SANITIZER "" CACHE STRING "Sanitizer for the whole build: address, undefined, address,undefined or thread")
set(MRMHA_UBSAN_SKIP "" CACHE STRING "UBSan checks to leave out when MRMHA_SANITIZER has undefined, comma-separated (CI: null,alignment)")
option(MRMHA_ASAN_TEST_STACK "ASan stack instrumentation in the test programs' own sources (CI: OFF; tests/CMakeLists.txt)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MrmhaWarnings)
include(MrmhaSanitizers)
if(MRMHA_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRMHA_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Coverage instrumentation for libFuzzer in every library; the targets link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
include(GNUInstallDirs)
include(MrmhaLibrary)

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# FCL and libccd: collision checking in the model layer (world/, robot/). The engine never links them.
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)
# The model layer's file formats. Found here so that their imported targets are visible to the install rules.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)
# NLopt's C++ build (libnlopt-cxx-dev): SLSQP of the macro-actions (representations/macro, PRIVATE). The hint
# picks its config (cmake/nlopt_cxx) over the C build's (cmake/nlopt) that libnlopt-dev installs beside it.
find_package(NLopt 2.7 REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

# Where the Moving AI data shipped with the project lives (tests, apps, bench).
set(MRMHA_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The layers, bottom up (arrows point down only; docs/ARCHITECTURE.md):
#   engine          generic search, no robot code
#   world           scenes, collision world, support surfaces, voxel grid   (engine)
#   robot           robot model, kinematics, IK, collision, stability       (world)
#   heuristics      grid distances, distance fields over a world           (engine, world)
#   representations one target per state space                             (the above)
add_subdirectory(engine)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(heuristics)
add_subdirectory(representations)

# mrmha::mrmha: everything.
add_library(mrmha INTERFACE)
add_library(mrmha::mrmha ALIAS mrmha)
get_property(_mrmha_libraries GLOBAL PROPERTY MRMHA_LIBRARIES)
target_link_libraries(mrmha INTERFACE mrmha::engine ${_mrmha_libraries})
unset(_mrmha_libraries)

if(MRMHA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MRMHA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRMHA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MRMHA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(MrmhaInstall)
