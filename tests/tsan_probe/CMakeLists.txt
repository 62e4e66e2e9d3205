# Stand-alone probe: checks that a TSan build against the instrumented libtbb gives no false reports
# and still catches a real race. Not part of the main build.
#
#   TBB_DIR=$(bash scripts/build_tbb_tsan.sh build-tsan | tail -1)
#   cmake -S tests/tsan_probe -B build-tsan/probe -DTBB_DIR="$TBB_DIR"
#   cmake --build build-tsan/probe
#   bash tests/tsan_probe/run_probe.sh build-tsan/probe
cmake_minimum_required(VERSION 3.22)
project(tsan_probe LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# TBB_DIR must point at BUILD_DIR/tbb-tsan/install/lib/cmake/TBB (printed by build_tbb_tsan.sh).
# NO_DEFAULT_PATH: never fall back to Debian's uninstrumented /usr/lib/x86_64-linux-gnu/cmake/TBB.
find_package(TBB 2021 REQUIRED CONFIG NO_DEFAULT_PATH PATHS "${TBB_DIR}")
get_target_property(_tbb_cfgs TBB::tbb IMPORTED_CONFIGURATIONS)
list(GET _tbb_cfgs 0 _tbb_cfg)
get_target_property(_tbb_lib TBB::tbb IMPORTED_LOCATION_${_tbb_cfg})
message(STATUS "tsan_probe: libtbb = ${_tbb_lib}")
if(_tbb_lib MATCHES "^/usr/")
  message(FATAL_ERROR "TBB_DIR resolves to the system libtbb (${_tbb_lib}); pass the instrumented one")
endif()

foreach(variant clean planted)
  add_executable(tsan_probe_${variant} tsan_probe.cpp)
  target_compile_options(tsan_probe_${variant} PRIVATE -fsanitize=thread -fno-omit-frame-pointer -g)
  target_link_options(tsan_probe_${variant} PRIVATE -fsanitize=thread)
  target_link_libraries(tsan_probe_${variant} PRIVATE TBB::tbb)
endforeach()
target_compile_definitions(tsan_probe_planted PRIVATE TSAN_PROBE_PLANT_RACE=1)
