# --- multirep: the bipedal, ladder and crawl representations joined by transitions (thesis 2.5, Fig. 2.5) ---
# Included from representations/CMakeLists.txt. Sources are globbed: every src/*.cpp belongs to it.
file(GLOB _mrmha_multirep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/multirep/src/*.cpp)
target_sources(mrmha_representations PRIVATE ${_mrmha_multirep_sources})
target_include_directories(mrmha_representations PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/multirep/include>)
unset(_mrmha_multirep_sources)
