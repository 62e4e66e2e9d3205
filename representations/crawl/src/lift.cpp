#include "mrmha/crawl/lift.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/narrowphase/collision_object.h>

#include "mrmha/robot/link_hits.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"

namespace mrmha::crawl {

namespace {

using robot::CollisionMode;
using robot::CollisionQuery;
using robot::CollisionReport;
using robot::Configuration;
using robot::Robot;
using robot::RobotContext;

std::string mm3(double v) { return world::fixed_text(v, 3); }

}  // namespace

const char* to_string(CrawlLiftFailure f) noexcept {
  switch (f) {
    case CrawlLiftFailure::None: return "none";
    case CrawlLiftFailure::SelfCollision: return "self collision";
    case CrawlLiftFailure::WorldCollision: return "world collision";
    case CrawlLiftFailure::ContactCollision: return "contact collision";
    case CrawlLiftFailure::Unstable: return "unstable";
  }
  return "?";
}

CrawlLiftResult check_crawl_configuration(const Robot& robot, const Configuration& q,
                                          std::span<const std::size_t> contact_links,
                                          std::span<const Eigen::Vector3d> contact_points, RobotContext& ctx,
                                          const CrawlLiftOptions& options) {
  robot.check_context(ctx);
  if (!(options.contact_clearance >= 0.0) || !std::isfinite(options.contact_clearance) ||
      !std::isfinite(options.stability_margin))
    throw std::invalid_argument("crawl lift: contact_clearance must be finite and >= 0, stability_margin finite");
  CrawlLiftResult r;
  r.q = q;
  // 1 and 2: self and world, the contact links exempt from the world.
  CollisionQuery body;
  body.mode = options.mode;
  body.world_exempt_links.assign(contact_links.begin(), contact_links.end());
  const CollisionReport rep = robot.check_collision(q, ctx, body);
  if (rep.collision) {
    robot::CollisionText t = robot::describe_collision(robot, q, ctx, rep, options.mode);
    r.failure = t.self ? CrawlLiftFailure::SelfCollision : CrawlLiftFailure::WorldCollision;
    r.message = std::move(t.message);
    return r;
  }
  // 3: the contact links alone, raised, exact.
  if (const world::CollisionWorld* world = ctx.world(); world != nullptr && !contact_links.empty()) {
    Configuration raised = q;
    raised.base.translation().z() += options.contact_clearance;
    CollisionQuery contacts;
    contacts.mode = CollisionMode::Exact;
    contacts.self = false;
    const std::size_t links = robot.model().links().size();
    for (std::size_t l = 0; l < links; ++l) {
      if (std::find(contact_links.begin(), contact_links.end(), l) == contact_links.end())
        contacts.world_exempt_links.push_back(l);
    }
    const CollisionReport crep = robot.check_collision(raised, ctx, contacts);
    if (crep.collision) {
      r.failure = CrawlLiftFailure::ContactCollision;
      if (crep.pairs.empty()) {
        r.message =
            "a contact link intersects the world (checked " + mm3(options.contact_clearance) + " m above its surface)";
      } else {
        const std::size_t link = crep.pairs.front().link_a;
        const std::vector<Eigen::Isometry3d> poses = robot.forward_kinematics(raised, ctx);
        r.message = "contact link " + robot::quoted_link_name(robot, link) + " intersects " +
                    robot::link_hit_names(robot, poses, link, CollisionMode::Exact, *world) + " (checked " +
                    mm3(options.contact_clearance) + " m above its surface)";
      }
      return r;
    }
  }
  // 4: stability over the contact points.
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(contact_points.size());
  for (const Eigen::Vector3d& p : contact_points) pts.emplace_back(p.head<2>());
  const std::vector<Eigen::Vector2d> polygon = robot::convex_hull(std::move(pts));
  r.com = robot.center_of_mass(q, ctx);
  r.stability_margin = robot::signed_distance_to_polygon(polygon, r.com.head<2>());
  if (!(r.stability_margin >= options.stability_margin)) {
    r.failure = CrawlLiftFailure::Unstable;
    r.message = "unstable: the centre of mass projects " + mm3(r.stability_margin) +
                " m from the contacts' polygon boundary (positive inside), " + mm3(options.stability_margin) +
                " m required";
  }
  return r;
}

CrawlLiftResult lift_crawl_state(const Robot& robot, const CrawlPosture& posture, const CrawlPose& pose,
                                 RobotContext& ctx, const CrawlLiftOptions& options) {
  if (!pose.position().allFinite() || !std::isfinite(pose.yaw))
    throw std::invalid_argument("lift_crawl_state: non-finite pose");
  const Configuration q = posture.placed(pose);
  std::vector<Eigen::Vector3d> points;
  points.reserve(posture.contacts.size());
  for (std::size_t c = 0; c < posture.contacts.size(); ++c) points.push_back(posture.contact_at(c, pose));
  return check_crawl_configuration(robot, q, posture.contact_links, points, ctx, options);
}

}  // namespace mrmha::crawl
