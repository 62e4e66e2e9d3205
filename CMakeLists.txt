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
set(MRMHA_SANITIZER "" CACHE STRING "Sanitizer for the whole build: address, undefined, address,undefined or thread")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MrmhaWarnings)
include(MrmhaSanitizers)
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# FCL and libccd are found now so a missing package fails at configure time;
# the world/robot layer of representations (collision checking) links them.
# The engine never does.
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)
# The world and robot layers (representations/world, representations/humanoid).
# Found here so that their imported targets are visible to the install rules.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(urdfdom_headers REQUIRED)
find_package(console_bridge REQUIRED)
find_package(assimp REQUIRED)

# Where the Moving AI data shipped with the project lives (tests, apps, bench).
set(MRMHA_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_subdirectory(engine)
add_subdirectory(heuristics)
add_subdirectory(representations)

add_library(mrmha INTERFACE)
add_library(mrmha::mrmha ALIAS mrmha)
target_link_libraries(mrmha INTERFACE mrmha::engine mrmha::heuristics mrmha::representations)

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

include(MrmhaInstall)
