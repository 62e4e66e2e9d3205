# Google Benchmark programs (Debian's libbenchmark-dev). Run them from a Release build,
# from the repository root (or with MRMHA_DATA_DIR set: data files are found as
# apps/support/include/mrmha/cli/data_files.h says):
#   bench_micro     IndexedHeap and StateRegistry operations, 1k..1M elements
#   bench_grid      A* on the 200 longest brc202d problems: mrmha vs Boost.Graph astar_search
#   bench_parallel  threads 1 vs 2 on slow edges (CpuBurningGraph) and on cheap grid edges
#   bench_tracking  the full-body tracking search on two stairs segments, threads 1 and 2
#   bench_macro     generating a macro-action by SLSQP (thesis Eq. 3.1, Table 3.1), learning the bases
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)

# The CLI support library (planner presets, data files, the experiment harness), also when apps/ is not built.
if(NOT TARGET mrmha_cli_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/apps/support ${PROJECT_BINARY_DIR}/apps/support)
endif()

add_executable(bench_micro micro_bench.cpp)
target_link_libraries(bench_micro PRIVATE mrmha::mrmha benchmark::benchmark mrmha_warnings)

add_executable(bench_grid grid_bench.cpp)
target_link_libraries(bench_grid PRIVATE mrmha_cli_support mrmha::mrmha benchmark::benchmark Boost::headers
                                         mrmha_warnings)

# CpuBurningGraph (slow edges) is a test tool: tests/support/.
add_executable(bench_parallel parallel_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/cpu_burning_graph.cpp)
target_include_directories(bench_parallel PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_parallel PRIVATE mrmha_cli_support mrmha::mrmha benchmark::benchmark mrmha_warnings)
include(${CMAKE_CURRENT_SOURCE_DIR}/robot_bench.cmake OPTIONAL)

add_executable(bench_tracking tracking_bench.cpp)
target_link_libraries(bench_tracking PRIVATE mrmha_cli_support mrmha::mrmha benchmark::benchmark mrmha_warnings)

add_executable(bench_macro macro_bench.cpp)
target_link_libraries(bench_macro PRIVATE mrmha_cli_support mrmha::mrmha benchmark::benchmark mrmha_warnings)

# The footstep experiment (thesis Fig. 2.11) and the industrial experiment
# (thesis Tables 2.1-2.3, planning phase: MR-MHA* and wA* over the bipedal,
# ladder and crawl representations, mrmha::multirep::MultiPlanner): plain
# programs on the seeded-starts harness of the CLI support library
# (mrmha/cli/experiment.h), not Google Benchmark.
add_executable(bench_footsteps footstep_experiment.cpp)
target_link_libraries(bench_footsteps PRIVATE mrmha_cli_support mrmha::mrmha mrmha_warnings)

add_executable(bench_industrial industrial_experiment.cpp experiment_plot.cpp)
target_link_libraries(bench_industrial PRIVATE mrmha_cli_support mrmha::mrmha mrmha_warnings)

# The scenario harnesses' own code is setup, tables and files; what they measure is in the libraries (-O3). At -O1
# they compile in a quarter of the time (bench_industrial's unity TU 31.8 s at -O3, 7.6 s at -O1, a loaded
# machine; docs/testing.md, "CI time"). The Google Benchmark micro programs above keep -O3: their loops and the
# templates they instantiate (the heap, Boost.Graph) are in their own translation units.
foreach(harness bench_footsteps bench_industrial bench_tracking)
  target_compile_options(${harness} PRIVATE $<$<CONFIG:Release>:-O1>)
endforeach()
