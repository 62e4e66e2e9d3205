# mrmha::heuristics: heuristic families over projections of states: grid distances and
# Dijkstra (2D/3D), the misleading test heuristic, and the distance fields and inflations
# over a world's support surfaces and voxel grid. Depends on engine and world, never on
# robot or representations.
mrmha_add_library(NAME heuristics
  SOURCES
    src/occupancy_grid.cpp
    src/distance.cpp
    src/grid_dijkstra.cpp
    src/misleading.cpp
    src/distance_field.cpp
    src/inflation.cpp
    src/heading_field.cpp
  PUBLIC_DEPS mrmha::engine mrmha::world)
