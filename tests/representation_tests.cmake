# The tests of a representation package tests/PKG/: test_*.cpp form test_PKG
# (label unit), test_*_threads.cpp form test_PKG_threads (label threaded, part
# of mrmha_threaded_tests, so also run under ThreadSanitizer). Both get the
# robots/ and scenes/ directories as MRMHA_ROBOTS_DIR / MRMHA_SCENES_DIR.
#
# mrmha_register_gtest: one CTest test per test case (gtest_discover_tests) in
# plain builds; in sanitizer builds one CTest test per executable, so the robot
# (Atlas: 29 BVHs and its capsules, seconds under ASan) is loaded once per
# process instead of once per test case.
function(mrmha_register_gtest target labels)
  if(MRMHA_SANITIZER)
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS "${labels}")
  else()
    gtest_discover_tests(${target} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 120)
  endif()
endfunction()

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
    mrmha_register_gtest(${target} ${label})
    if(label STREQUAL "threaded" AND TARGET mrmha_threaded_tests)
      add_dependencies(mrmha_threaded_tests ${target})
    endif()
  endforeach()
endfunction()
