# bench_robot: the humanoid robot layer (representations/humanoid) on Atlas v3:
# full-body collision checks (fast capsules / exact meshes, against
# scenes/industrial.yaml plus self-collision), forward kinematics, IK solves;
# 1 and 2 threads, one RobotContext per thread. Included from bench/CMakeLists.txt.
add_executable(bench_robot ${CMAKE_CURRENT_LIST_DIR}/robot_bench.cpp)
target_link_libraries(bench_robot PRIVATE mrmha::mrmha benchmark::benchmark mrmha_warnings)
# The repository root, from this file's place in it (bench/).
get_filename_component(_mrmha_root ${CMAKE_CURRENT_LIST_DIR} DIRECTORY)
target_compile_definitions(bench_robot PRIVATE
  MRMHA_ROBOTS_DIR="${_mrmha_root}/robots"
  MRMHA_SCENES_DIR="${_mrmha_root}/scenes"
  MRMHA_ATLAS_URDF="/usr/share/doc/dart/data/sdf/atlas/atlas_v3_no_head.urdf")
unset(_mrmha_root)
