# Google Benchmark programs (Debian's libbenchmark-dev). Run them from a Release build:
#   bench_micro     IndexedHeap and StateRegistry operations, 1k..1M elements
#   bench_grid      A* on the 200 longest brc202d problems: mrmha vs Boost.Graph astar_search
#   bench_parallel  threads 1 vs 2 on slow edges (CpuBurningGraph) and on cheap grid edges
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)

add_executable(bench_micro micro_bench.cpp)
target_link_libraries(bench_micro PRIVATE mrmha::mrmha benchmark::benchmark mrmha_warnings)

add_executable(bench_grid grid_bench.cpp)
target_link_libraries(bench_grid PRIVATE mrmha::mrmha benchmark::benchmark Boost::headers mrmha_warnings)
target_compile_definitions(bench_grid PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")

add_executable(bench_parallel parallel_bench.cpp)
target_link_libraries(bench_parallel PRIVATE mrmha::mrmha benchmark::benchmark mrmha_warnings)
target_compile_definitions(bench_parallel PRIVATE MRMHA_DATA_DIR="${MRMHA_DATA_DIR}")
include(${CMAKE_CURRENT_SOURCE_DIR}/robot_bench.cmake OPTIONAL)

# The footstep experiment (thesis Fig. 2.11): a plain program, not Google
# Benchmark (a scenario harness: seeded random starts, every planner, a table).
# It shares the command-line parser and JSON writer of the mrmha tool.
add_executable(bench_footsteps footstep_experiment.cpp ${PROJECT_SOURCE_DIR}/apps/cli_args.cpp)
target_include_directories(bench_footsteps PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(bench_footsteps PRIVATE mrmha::mrmha mrmha_warnings)
target_compile_definitions(bench_footsteps PRIVATE MRMHA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The industrial experiment (thesis Tables 2.1-2.3, planning phase): seeded
# random starts on the ground of scenes/industrial.yaml, MR-MHA* and wA* over
# the bipedal, ladder and crawl representations (mrmha::multirep::MultiPlanner),
# success rates, times, expansions and the routes taken. Same harness as bench_footsteps.
add_executable(bench_industrial industrial_experiment.cpp ${PROJECT_SOURCE_DIR}/apps/cli_args.cpp)
target_include_directories(bench_industrial PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(bench_industrial PRIVATE mrmha::mrmha mrmha_warnings)
target_compile_definitions(bench_industrial PRIVATE MRMHA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
