# mrmha::footstep: the bipedal footstep representation (thesis 2.5.3, docs/footsteps.md).
mrmha_add_library(NAME footstep
  SOURCES src/footstep_graph.cpp src/footstep_set.cpp src/heuristics.cpp src/lift.cpp src/planner.cpp
          src/validator.cpp
  PUBLIC_DEPS mrmha::engine mrmha::world mrmha::robot mrmha::heuristics)
