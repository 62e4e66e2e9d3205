# --- footstep: the bipedal footstep representation (thesis 2.5.3) on the world and robot layers ---
# Included from representations/CMakeLists.txt (CMAKE_CURRENT_SOURCE_DIR is representations/).
# Sources are globbed: every src/*.cpp of this package belongs to it.
file(GLOB _mrmha_footstep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/footstep/src/*.cpp)
target_sources(mrmha_representations PRIVATE ${_mrmha_footstep_sources})
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/footstep/include>)
unset(_mrmha_footstep_sources)
