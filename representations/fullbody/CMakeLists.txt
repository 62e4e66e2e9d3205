# mrmha::fullbody: the full-body representation and tunnel tracking (thesis 2.3-2.5, docs/fullbody.md).
mrmha_add_library(NAME fullbody
  SOURCES src/tunnel.cpp src/trajectory.cpp src/fullbody_graph.cpp src/heuristics.cpp src/tracker.cpp
          src/validator.cpp src/contact_motion.cpp
  PUBLIC_DEPS mrmha::engine mrmha::world mrmha::robot mrmha::heuristics mrmha::footstep)
