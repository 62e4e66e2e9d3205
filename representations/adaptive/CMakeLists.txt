# mrmha::adaptive: the two phases joined (thesis Fig. 2.2, section 2.4; docs/adaptive.md): a plan's tracking
# phase (plan_tracking.h) and the adaptive-dimensionality loop with its full-dimensional regions (adaptive.h).
mrmha_add_library(NAME adaptive
  SOURCES src/plan_tracking.cpp src/ladder_dismount.cpp src/crawl_motion.cpp src/adaptive.cpp
  PUBLIC_DEPS mrmha::multirep mrmha::fullbody)
