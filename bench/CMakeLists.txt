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
