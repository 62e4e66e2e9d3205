# mrmha::crawl: the crawl representation (thesis 2.5.3, docs/crawl.md).
mrmha_add_library(NAME crawl
  SOURCES src/posture.cpp src/crawl_graph.cpp src/lift.cpp src/heuristics.cpp src/validator.cpp
  PUBLIC_DEPS mrmha::engine mrmha::world mrmha::robot mrmha::heuristics)
