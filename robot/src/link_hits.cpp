#include "mrmha/robot/link_hits.h"

#include <algorithm>
#include <utility>

#include <fcl/narrowphase/collision_object.h>

#include "mrmha/robot/collision_model.h"
#include "mrmha/world/geometry.h"

namespace mrmha::robot {

std::vector<std::size_t> link_world_hits(const Robot& robot, std::size_t link, const Eigen::Isometry3d& pose,
                                         CollisionMode mode, const world::CollisionWorld& world,
                                         world::WorldQueryContext& ctx) {
  const RobotCollisionModel& cm = robot.collision_model();
  std::vector<std::size_t> out;
  const auto query = [&](const fcl::CollisionObjectd& prototype, const Eigen::Isometry3d& at) {
    fcl::CollisionObjectd o(prototype);  // a copy shares the geometry and writes nothing of it
    o.setTransform(at);
    o.computeAABB();
    const std::vector<std::size_t> hit = world.colliding_solids(o, ctx);
    out.insert(out.end(), hit.begin(), hit.end());
  };
  if (mode == CollisionMode::Exact) {
    const auto [first, last] = cm.exact_range(link);
    for (std::size_t i = first; i < last; ++i)
      query(*cm.exact_shapes()[i].prototype, pose * cm.exact_shapes()[i].origin);
  } else {
    const auto [first, last] = cm.capsule_range(link);
    for (std::size_t i = first; i < last; ++i) query(*cm.capsules()[i].prototype, pose * cm.capsules()[i].frame);
  }
  return out;
}

std::string solid_names(const world::CollisionWorld& world, std::vector<std::size_t> solids) {
  std::sort(solids.begin(), solids.end());
  solids.erase(std::unique(solids.begin(), solids.end()), solids.end());
  std::vector<std::string> names;
  for (const std::size_t s : solids) {
    std::string n = world::describe(world.scene(), world.solids().at(s));
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(std::move(n));
  }
  if (names.empty()) return "the world";
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : ", ") + names[i];
  return out;
}

std::string link_hit_names(const Robot& robot, const std::vector<Eigen::Isometry3d>& poses, std::size_t link,
                           CollisionMode mode, const world::CollisionWorld& world) {
  const auto ctx = world.make_context();
  return solid_names(world, link_world_hits(robot, link, poses[link], mode, world, *ctx));
}

std::string quoted_link_name(const Robot& robot, std::size_t link) {
  return "'" + robot.model().links()[link].name + "'";
}

CollisionText describe_collision(const Robot& robot, const Configuration& q, RobotContext& ctx,
                                 const CollisionReport& report, CollisionMode mode) {
  if (report.pairs.empty()) return {true, "collision (no pair reported)"};  // the first pair is always reported
  const CollisionPair& pair = report.pairs.front();
  if (pair.link_b != kNone) {
    return {true, "self-collision: link " + quoted_link_name(robot, pair.link_a) + " collides with link " +
                      quoted_link_name(robot, pair.link_b)};
  }
  std::string what = "the world";
  if (const world::CollisionWorld* world = ctx.world(); world != nullptr)
    what = link_hit_names(robot, robot.forward_kinematics(q, ctx), pair.link_a, mode, *world);
  return {false, "link " + quoted_link_name(robot, pair.link_a) + " collides with " + what};
}

}  // namespace mrmha::robot
