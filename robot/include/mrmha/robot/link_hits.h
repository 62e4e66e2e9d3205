#pragma once
// Naming what a robot link hits in the world, for the lifts' messages
// (footstep, ladder and crawl lift.cpp): which solids a link's geometry
// intersects, their names, and the message of a collision report.
//
// Threads: pure functions of their arguments plus the caller's world context.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"

namespace mrmha::robot {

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

/// What a colliding report of check_collision(q, ctx, ...) says: whether it is a self-collision (also when no
/// pair is reported) and the message: "self-collision: link 'a' collides with link 'b'", "link 'a' collides
/// with <the solids its `mode` geometry hits>", "collision (no pair reported)".
struct CollisionText {
  bool self = true;
  std::string message;
};
[[nodiscard]] CollisionText describe_collision(const Robot& robot, const Configuration& q, RobotContext& ctx,
                                               const CollisionReport& report, CollisionMode mode);

}  // namespace mrmha::robot
