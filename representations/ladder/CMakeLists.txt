# mrmha::ladder: the ladder representation (thesis 2.5.3, docs/ladder.md).
mrmha_add_library(NAME ladder
  SOURCES src/types.cpp src/ladder_space.cpp src/ladder_graph.cpp src/posture.cpp src/lift.cpp src/heuristics.cpp
          src/validator.cpp
  PUBLIC_DEPS mrmha::engine mrmha::world mrmha::robot mrmha::heuristics)
