# --- robot tests: URDF loading and errors, kinematics, IK, capsules, collision, stability ---
# Included from tests/CMakeLists.txt.
set(_mrmha_robot_defs
  MRMHA_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
  MRMHA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes"
  MRMHA_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MRMHA_ATLAS_URDF="/usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf")

add_executable(test_robot
  robot/test_loading.cpp
  robot/test_kinematics.cpp
  robot/test_capsules.cpp
  robot/test_decimate.cpp
  robot/test_ik.cpp
  robot/test_collision.cpp
  robot/test_spheres.cpp
  robot/test_stability.cpp
  robot/test_hostile_robot.cpp)
target_include_directories(test_robot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_robot PRIVATE mrmha::robot GTest::gtest_main mrmha_warnings)
target_compile_definitions(test_robot PRIVATE ${_mrmha_robot_defs})
mrmha_register_gtest(test_robot unit DISCOVERY_TIMEOUT 60)

# Contexts per thread on one shared robot; also run under ThreadSanitizer (label "threaded").
add_executable(test_robot_threads robot/test_threads.cpp)
target_link_libraries(test_robot_threads PRIVATE mrmha::robot GTest::gtest_main Threads::Threads mrmha_warnings)
target_compile_definitions(test_robot_threads PRIVATE ${_mrmha_robot_defs})
mrmha_register_gtest(test_robot_threads threaded DISCOVERY_TIMEOUT 60)
if(TARGET mrmha_threaded_tests)
  add_dependencies(mrmha_threaded_tests test_robot_threads)
endif()
unset(_mrmha_robot_defs)
