# The tests of a representation package tests/PKG/: test_*.cpp form test_PKG
# (label unit), test_*_threads.cpp form test_PKG_threads (label threaded, part
# of mrmha_threaded_tests, so also run under ThreadSanitizer). Both get the
# robots/ and scenes/ directories as MRMHA_ROBOTS_DIR / MRMHA_SCENES_DIR.
#
# mrmha_register_gtest(target labels [SHARDS n]): one CTest test per test case (gtest_discover_tests) in
# plain builds; in sanitizer builds one CTest test per executable, so the robot (Atlas: 29 BVHs and its
# capsules, seconds under ASan) is loaded once per process instead of once per test case. SHARDS n
# splits such an executable into n CTest tests (GoogleTest's GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX,
# every test case in exactly one shard) with a COST that makes ctest start them first: the heaviest
# programs take a minute under ASan and would otherwise run alone at the end of `ctest -j2`.
function(mrmha_register_gtest target labels)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "SHARDS" "")
  if(NOT MRMHA_SANITIZER)
    gtest_discover_tests(${target} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 120)
    return()
  endif()
  if(NOT arg_SHARDS OR arg_SHARDS LESS 2)
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS "${labels}")
    return()
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(i RANGE ${last})
    add_test(NAME ${target}.shard${i} COMMAND ${target})
    set_tests_properties(${target}.shard${i} PROPERTIES LABELS "${labels}" COST 1000
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
endfunction()

# Sanitizer builds split these programs into shards (measured under ASan+UBSan, -O1, 2 cores: test_multirep
# 64 s, test_ladder and test_footstep 34 s, test_multirep_threads 21 s; every other program under 15 s).
set(MRMHA_SANITIZER_SHARDS test_multirep=4 test_ladder=2 test_footstep=2 test_multirep_threads=2)

function(mrmha_representation_tests pkg)  # ARGN: further representations the tests compare with
  set(defs MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots" MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
  file(GLOB all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${pkg}/test_*.cpp)
  set(unit ${all})
  list(FILTER unit EXCLUDE REGEX "_threads\\.cpp$")
  set(threads ${all})
  list(FILTER threads INCLUDE REGEX "_threads\\.cpp$")
  foreach(kind IN ITEMS unit threads)
    if(NOT ${kind})
      continue()
    endif()
    if(kind STREQUAL "unit")
      set(target test_${pkg})
      set(label unit)
    else()
      set(target test_${pkg}_threads)
      set(label threaded)
    endif()
    add_executable(${target} ${${kind}})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    set(extra "")
    foreach(dep IN LISTS ARGN)
      list(APPEND extra mrmha::${dep})
    endforeach()
    target_link_libraries(${target} PRIVATE mrmha::${pkg} ${extra} GTest::gtest_main Threads::Threads mrmha_warnings)
    target_compile_definitions(${target} PRIVATE ${defs})
    set(shards 1)
    foreach(entry IN LISTS MRMHA_SANITIZER_SHARDS)
      if(entry MATCHES "^${target}=([0-9]+)$")
        set(shards ${CMAKE_MATCH_1})
      endif()
    endforeach()
    mrmha_register_gtest(${target} ${label} SHARDS ${shards})
    if(label STREQUAL "threaded" AND TARGET mrmha_threaded_tests)
      add_dependencies(mrmha_threaded_tests ${target})
    endif()
  endforeach()
endfunction()
