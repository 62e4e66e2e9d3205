# mrmha::multilevel: multi-level grid worlds with staircases and ladders (thesis Fig. 2.4).
mrmha_add_library(NAME multilevel
  SOURCES src/scene.cpp src/multilevel_graph.cpp src/heuristics.cpp src/experiment.cpp
  PUBLIC_DEPS mrmha::engine mrmha::heuristics)
