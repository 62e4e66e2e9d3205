# bench_robot: the humanoid robot layer (robot/) on Atlas v3:
# full-body collision checks (fast capsules / exact meshes, against
# scenes/industrial.yaml plus self-collision), forward kinematics, IK solves;
# 1 and 2 threads, one RobotContext per thread. Included from bench/CMakeLists.txt.
add_executable(bench_robot ${CMAKE_CURRENT_LIST_DIR}/robot_bench.cpp)
target_link_libraries(bench_robot PRIVATE mrmha_cli_support mrmha::mrmha benchmark::benchmark mrmha_warnings)
# robots/ and scenes/ are found at run time (mrmha/cli/data_files.h); the URDF is Debian's dart-doc copy.
target_compile_definitions(bench_robot PRIVATE
  MRMHA_ATLAS_URDF="/usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf")
