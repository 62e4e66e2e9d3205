# mrmha::grid: Moving AI maps and scenarios, 8/4-connected grid graphs, path validation.
mrmha_add_library(NAME grid
  SOURCES src/movingai.cpp src/grid_graph.cpp src/path_validation.cpp
  PUBLIC_DEPS mrmha::engine mrmha::heuristics)
