# mrmha::heuristics: heuristic families over projections of states. Depends on engine only
# (never on representations/).
add_library(mrmha_heuristics
  src/occupancy_grid.cpp
  src/distance.cpp
  src/grid_dijkstra.cpp
  src/misleading.cpp
)
add_library(mrmha::heuristics ALIAS mrmha_heuristics)
set_target_properties(mrmha_heuristics PROPERTIES EXPORT_NAME heuristics OUTPUT_NAME mrmha_heuristics)
target_include_directories(mrmha_heuristics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mrmha_heuristics PUBLIC cxx_std_20)
target_link_libraries(mrmha_heuristics PUBLIC mrmha::engine PRIVATE mrmha_warnings)
