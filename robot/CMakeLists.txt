# mrmha::robot (floor 2 of the model layer): URDF robot model, forward/inverse kinematics,
# COM, support polygon and stability, exact (mesh) and fast (capsule) collision geometry, and
# the robot-vs-world checks on mrmha::world (docs/robot.md).
# TinyXML (v1) is what urdfdom parses with; used directly for the line numbers of URDF elements.
find_library(MRMHA_TINYXML_LIBRARY NAMES tinyxml REQUIRED)
find_path(MRMHA_TINYXML_INCLUDE_DIR NAMES tinyxml.h REQUIRED)
mrmha_add_library(NAME robot
  SOURCES
    src/mesh.cpp
    src/capsule.cpp
    src/spheres.cpp
    src/robot_model.cpp
    src/urdf_scan.cpp
    src/robot_description.cpp
    src/collision_model.cpp
    src/robot.cpp
    src/inverse_kinematics.cpp
    src/stability.cpp
    src/link_hits.cpp
    src/pose_file.cpp
  PUBLIC_DEPS mrmha::world Eigen3::Eigen fcl
  PRIVATE_DEPS urdfdom::urdfdom_model urdfdom_headers::urdfdom_headers console_bridge::console_bridge
               ${MRMHA_TINYXML_LIBRARY} assimp::assimp yaml-cpp)
target_include_directories(mrmha_robot SYSTEM PRIVATE ${MRMHA_TINYXML_INCLUDE_DIR})
