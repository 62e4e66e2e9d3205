# --- ladder: the ladder representation (thesis 2.5.3) on the world and robot layers ---
# Included from representations/CMakeLists.txt. Sources are globbed: every src/*.cpp belongs to it.
file(GLOB _mrmha_ladder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ladder/src/*.cpp)
target_sources(mrmha_representations PRIVATE ${_mrmha_ladder_sources})
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ladder/include>)
unset(_mrmha_ladder_sources)
