# --- footstep tests: distance field, inflation, lifting, graph, validator, planning ---
# Included from tests/CMakeLists.txt. Test sources are globbed (tests/footstep/test_*.cpp);
# test_*_threads.cpp files form the threaded target (also run under ThreadSanitizer).
set(_mrmha_footstep_defs
  MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
  MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
file(GLOB _mrmha_footstep_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/footstep/test_*.cpp)
list(FILTER _mrmha_footstep_tests EXCLUDE REGEX "_threads\\.cpp$")
if(_mrmha_footstep_tests)
  add_executable(test_footstep ${_mrmha_footstep_tests})
  target_include_directories(test_footstep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_footstep PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
  target_compile_definitions(test_footstep PRIVATE ${_mrmha_footstep_defs})
  gtest_discover_tests(test_footstep PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 120)
endif()
file(GLOB _mrmha_footstep_threads CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/footstep/test_*_threads.cpp)
if(_mrmha_footstep_threads)
  add_executable(test_footstep_threads ${_mrmha_footstep_threads})
  target_include_directories(test_footstep_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_footstep_threads PRIVATE mrmha::representations GTest::gtest_main Threads::Threads mrmha_warnings)
  target_compile_definitions(test_footstep_threads PRIVATE ${_mrmha_footstep_defs})
  gtest_discover_tests(test_footstep_threads PROPERTIES LABELS "threaded" DISCOVERY_TIMEOUT 120)
  if(TARGET mrmha_threaded_tests)
    add_dependencies(mrmha_threaded_tests test_footstep_threads)
  endif()
endif()
unset(_mrmha_footstep_defs)
unset(_mrmha_footstep_tests)
unset(_mrmha_footstep_threads)
