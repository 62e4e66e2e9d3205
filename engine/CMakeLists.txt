# mrmha::engine: generic search machinery. Links no FCL, urdfdom or robot code.
add_library(mrmha_engine
  src/text.cpp
  src/vocabulary.cpp
  src/planner_config.cpp
  src/search_result.cpp
  src/search_common.cpp
  src/path_builder.cpp
  src/sharing.cpp
  src/weighted_astar.cpp
  src/mr_mha_star.cpp
  src/imha_star.cpp
  src/mha_queues.cpp
  src/parallel_search.cpp
)
add_library(mrmha::engine ALIAS mrmha_engine)
set_target_properties(mrmha_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME mrmha_engine)
target_include_directories(mrmha_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mrmha_engine PUBLIC cxx_std_20)
target_link_libraries(mrmha_engine PUBLIC TBB::tbb Threads::Threads PRIVATE mrmha_warnings)
