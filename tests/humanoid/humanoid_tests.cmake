# --- humanoid tests: URDF loading and errors, kinematics, IK, capsules, collision, stability ---
# Included from tests/CMakeLists.txt.
set(_mrmha_humanoid_defs
  MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
  MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes"
  MRMHA_ATLAS_URDF="/usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf")

add_executable(test_humanoid
  humanoid/test_loading.cpp
  humanoid/test_kinematics.cpp
  humanoid/test_capsules.cpp
  humanoid/test_ik.cpp
  humanoid/test_collision.cpp
  humanoid/test_stability.cpp)
target_link_libraries(test_humanoid PRIVATE mrmha::representations GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_humanoid PRIVATE ${_mrmha_humanoid_defs})
gtest_discover_tests(test_humanoid PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

# Contexts per thread on one shared robot; also run under ThreadSanitizer (label "threaded").
add_executable(test_humanoid_threads humanoid/test_threads.cpp)
target_link_libraries(test_humanoid_threads PRIVATE mrmha::representations GTest::gtest_main Threads::Threads mrmha_warnings)
target_compile_definitions(test_humanoid_threads PRIVATE ${_mrmha_humanoid_defs})
gtest_discover_tests(test_humanoid_threads PROPERTIES LABELS "threaded" DISCOVERY_TIMEOUT 60)
if(TARGET mrmha_threaded_tests)
  add_dependencies(mrmha_threaded_tests test_humanoid_threads)
endif()
unset(_mrmha_humanoid_defs)
