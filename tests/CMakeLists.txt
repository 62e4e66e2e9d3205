find_package(GTest REQUIRED)
include(GoogleTest)

# Engine unit tests: no grid, no robot.
add_executable(test_engine
  engine/test_indexed_heap.cpp
  engine/test_state_registry.cpp
  engine/test_planners_basic.cpp)
target_include_directories(test_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_engine PRIVATE mrmha::engine GTest::gtest_main mrmha_warnings)
gtest_discover_tests(test_engine PROPERTIES LABELS "unit")
