# mrmha::heuristics: heuristic families over projections of states. Depends on engine only.
add_library(mrmha_heuristics INTERFACE)
add_library(mrmha::heuristics ALIAS mrmha_heuristics)
set_target_properties(mrmha_heuristics PROPERTIES EXPORT_NAME heuristics)
target_include_directories(mrmha_heuristics INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrmha_heuristics INTERFACE mrmha::engine)
