# --- humanoid: URDF robot model, kinematics, IK, COM, stability, collision geometry ---
# Included from representations/CMakeLists.txt (CMAKE_CURRENT_SOURCE_DIR is representations/).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)          # urdfdom::urdfdom_model (+ urdfdom_headers, console_bridge, tinyxml)
find_package(urdfdom_headers REQUIRED)  # urdfdom_headers::urdfdom_headers
find_package(console_bridge REQUIRED)   # console_bridge::console_bridge: urdfdom's messages, captured for errors
find_package(assimp REQUIRED)           # assimp::assimp: STL / DAE collision meshes
find_package(yaml-cpp REQUIRED)         # yaml-cpp: robot descriptions
# TinyXML (v1) is what urdfdom parses with; used directly for the line numbers of URDF elements.
find_library(MRMHA_TINYXML_LIBRARY NAMES tinyxml REQUIRED)
find_path(MRMHA_TINYXML_INCLUDE_DIR NAMES tinyxml.h REQUIRED)

set(_mrmha_humanoid ${CMAKE_CURRENT_SOURCE_DIR}/humanoid)
target_sources(mrmha_representations PRIVATE
  ${_mrmha_humanoid}/src/mesh.cpp
  ${_mrmha_humanoid}/src/capsule.cpp
  ${_mrmha_humanoid}/src/robot_model.cpp
  ${_mrmha_humanoid}/src/robot_description.cpp
  ${_mrmha_humanoid}/src/collision_model.cpp
  ${_mrmha_humanoid}/src/robot.cpp
  ${_mrmha_humanoid}/src/inverse_kinematics.cpp
  ${_mrmha_humanoid}/src/stability.cpp
  ${_mrmha_humanoid}/src/link_hits.cpp)
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/humanoid/include>)
target_include_directories(mrmha_representations SYSTEM PRIVATE ${MRMHA_TINYXML_INCLUDE_DIR})
# The robot-vs-world checks use representations/world (CollisionWorld), part of the same library.
target_link_libraries(mrmha_representations
  PUBLIC Eigen3::Eigen fcl
  PRIVATE urdfdom::urdfdom_model urdfdom_headers::urdfdom_headers console_bridge::console_bridge
          ${MRMHA_TINYXML_LIBRARY} assimp::assimp yaml-cpp)
unset(_mrmha_humanoid)
