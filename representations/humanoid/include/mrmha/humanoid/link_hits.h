#pragma once
// Naming what a robot link hits in the world, for the lifts' messages
// (footstep, ladder and crawl lift.cpp): which solids a link's geometry
// intersects, and their names.
//
// Threads: pure functions of their arguments plus the caller's world context.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/humanoid/robot.h"
#include "mrmha/world/collision_world.h"

namespace mrmha::humanoid {

/// The world solids the exact shapes (mode Exact) or capsules (Fast) of `link`
/// placed at `pose` intersect (unsorted; a solid may repeat).
[[nodiscard]] std::vector<std::size_t> link_world_hits(const Robot& robot, std::size_t link,
                                                       const Eigen::Isometry3d& pose, CollisionMode mode,
                                                       const world::CollisionWorld& world,
                                                       world::WorldQueryContext& ctx);
/// The solids' names (world::describe), each once, comma-separated; "the world" when none.
[[nodiscard]] std::string solid_names(const world::CollisionWorld& world, std::vector<std::size_t> solids);
/// solid_names(link_world_hits(...)) for link `link` at poses[link], with a context of its own.
[[nodiscard]] std::string link_hit_names(const Robot& robot, const std::vector<Eigen::Isometry3d>& poses,
                                         std::size_t link, CollisionMode mode, const world::CollisionWorld& world);
/// The link's name in quotes: "'l_foot'".
[[nodiscard]] std::string quoted_link_name(const Robot& robot, std::size_t link);

}  // namespace mrmha::humanoid
