# mrmha::world (floor 1 of the model layer): YAML scenes, the FCL collision world with
# per-thread query contexts, support surfaces, the voxel grid, SVG drawings (docs/scenes.md) and World,
# the one shared set of them per scene that the representations borrow.
mrmha_add_library(NAME world
  SOURCES
    src/scene.cpp
    src/scene_parser.cpp
    src/geometry.cpp
    src/fcl_shapes.cpp
    src/support.cpp
    src/collision_world.cpp
    src/distance_field.cpp
    src/distance_field_cache.cpp
    src/voxel_grid.cpp
    src/svg.cpp
    src/output_file.cpp
    src/text.cpp
    src/world.cpp
  PUBLIC_DEPS mrmha::engine fcl Eigen3::Eigen yaml-cpp)
