# mrmha::multirep: bipedal, ladder and crawl joined by transitions for MR-MHA* (thesis 2.5,
# Fig. 2.5; docs/multirep.md).
mrmha_add_library(NAME multirep
  SOURCES src/multi_graph.cpp src/heuristics.cpp src/planner.cpp src/validator.cpp
  PUBLIC_DEPS mrmha::footstep mrmha::ladder mrmha::crawl)
