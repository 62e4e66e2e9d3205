#pragma once
// Lifting a crawl state to a full-body configuration: the crawling posture
// (posture.h) is rigid, so the configuration of a state is the posture placed
// with its COM frame at the state's pose (x, y, theta, the surface height);
// what the lift adds is the full-body check of that configuration, the same
// one make_crawl_posture applies on flat ground:
//
//  1. self-collision (options.mode, default exact);
//  2. the world (options.mode), the contact links (the posture's hands and
//     knee links, which rest on the surface by design) exempt;
//  3. the contact links alone against the world, the whole configuration
//     raised by options.contact_clearance, always with the EXACT geometry
//     (as footstep/lift.cpp does for the feet: FCL counts touching as
//     colliding, and a capsule reaches below the mesh it contains);
//  4. quasi-static stability: the centre of mass (computed from the placed
//     configuration) projects at least options.stability_margin inside the
//     convex hull of the contact points placed at the pose.
// Without a world in the context only 1 and 4 are checked. Whether the
// contacts are on a support surface is the graph's and the validator's
// business (crawl_graph.h, validator.h).
//
// Threads: pure functions of their arguments plus the caller's context
// (robot.make_context(&world)), which must be this thread's.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/types.h"
#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"

namespace mrmha::crawl {

struct CrawlLiftOptions {
  robot::CollisionMode mode = robot::CollisionMode::Exact;  // steps 1 and 2
  double contact_clearance = 0.002;                         // metres (step 3)
  double stability_margin = 0.05;                           // metres (step 4)
};

enum class CrawlLiftFailure { None, SelfCollision, WorldCollision, ContactCollision, Unstable };

/// "none", "self collision", "world collision", "contact collision", "unstable".
[[nodiscard]] const char* to_string(CrawlLiftFailure f) noexcept;

struct CrawlLiftResult {
  robot::Configuration q;  // the placed configuration (also when not ok())
  CrawlLiftFailure failure = CrawlLiftFailure::None;
  double stability_margin = 0.0;  // signed distance of the COM projection to the polygon's boundary
  Eigen::Vector3d com{0.0, 0.0, 0.0};
  /// Why it failed ("self-collision: link 'l_uleg' collides with link 'l_lleg'",
  /// "link 'utorso' collides with low passage 'crawl_duct' ceiling", ...); empty when ok().
  std::string message;
  [[nodiscard]] bool ok() const noexcept { return failure == CrawlLiftFailure::None; }
};

/// Steps 1-4 for a configuration `q` whose `contact_links` rest on the world
/// at `contact_points` (world coordinates; their x-y span the support polygon).
[[nodiscard]] CrawlLiftResult check_crawl_configuration(const robot::Robot& robot, const robot::Configuration& q,
                                                        std::span<const std::size_t> contact_links,
                                                        std::span<const Eigen::Vector3d> contact_points,
                                                        robot::RobotContext& ctx, const CrawlLiftOptions& options = {});

/// The posture placed at `pose`, checked by check_crawl_configuration.
/// Throws std::invalid_argument for a non-finite pose.
[[nodiscard]] CrawlLiftResult lift_crawl_state(const robot::Robot& robot, const CrawlPosture& posture,
                                               const CrawlPose& pose, robot::RobotContext& ctx,
                                               const CrawlLiftOptions& options = {});

}  // namespace mrmha::crawl
