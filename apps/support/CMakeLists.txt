# mrmha_cli_support (namespace mrmha::cli): what the mrmha tool and the
# experiment programs share: the option parser, the planner options with the one
# table of their defaults, the data-file lookup, seeded starts, summaries, the
# file digests, the JSON writer and the seeded-starts experiment harness. Not installed.
add_library(mrmha_cli_support STATIC
  src/args.cpp
  src/data_files.cpp
  src/digest.cpp
  src/experiment.cpp
  src/humanoid.cpp
  src/multi_planner.cpp
  src/outputs.cpp
  src/planner_options.cpp
  src/starts.cpp
  src/stats.cpp)
target_include_directories(mrmha_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mrmha_cli_support PUBLIC mrmha::engine mrmha::world mrmha::footstep mrmha::multirep PRIVATE mrmha_warnings)
