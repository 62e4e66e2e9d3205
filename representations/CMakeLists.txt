# The representations: concrete state spaces over the model layer (world, robot) and the
# heuristics. One target each, with its dependencies declared (mrmha_add_library):
#   grid        Moving AI 2D grids, the engine's test bed          engine, heuristics
#   multilevel  multi-level grid worlds (thesis Fig. 2.4)          engine, heuristics
#   footstep    bipedal footsteps (thesis 2.5.3)                   world, robot, heuristics
#   ladder      ladder climbing (thesis 2.5.3)                     world, robot, heuristics
#   crawl       crawling on hands and knees (thesis 2.5.3)         world, robot, heuristics
#   multirep    bipedal, ladder and crawl joined by transitions    footstep, ladder, crawl
#   fullbody    full-body states, tunnel tracking (thesis 2.3-2.5)  footstep
#   adaptive    the two phases joined, adaptive dimensionality      multirep, fullbody
#   macro       macro-actions, bilinear bases + SLSQP (thesis ch. 3) fullbody (NLopt private)
add_subdirectory(grid)
add_subdirectory(multilevel)
add_subdirectory(footstep)
add_subdirectory(ladder)
add_subdirectory(crawl)
add_subdirectory(multirep)
add_subdirectory(fullbody)
add_subdirectory(adaptive)
add_subdirectory(macro)
