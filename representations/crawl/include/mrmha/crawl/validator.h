#pragma once
// An independent check of crawl plans: every state and every move re-checked
// against the crawl controller's constraints from their definitions
// (crawl_graph.h), and every state lifted to the full body (lift.h), which
// must be stable and collision-free in exact mode. It shares no code with
// CrawlGraph (no check_pose()/check_move(), no successor generation, no
// lattice): only the world layer's tested primitives (world::SupportSurfaces,
// world::CollisionWorld), the posture (its contacts and body box) and
// lift_crawl_state().
//
// For a plan states[0] (the start) ... states[n] (the goal):
//  * every state: finite; its surface index names a surface at the state's
//    height (within height_tolerance) whose rectangle holds every contact
//    point of the posture at the state's pose, and SupportSurfaces::support_at()
//    at that height finds that surface for each of them (nothing stands on it
//    there); the body box at the pose is clear of the world
//    (CollisionWorld::box_collides); with options.lift, lift_crawl_state()
//    (exact geometry, contacts raised by the clearance, stability margin) is ok();
//  * every move i (states[i-1] -> states[i]): planar travel <= limits.max_step,
//    |dtheta| <= limits.max_turn, |dz| <= limits.max_rise (+ tolerance); its
//    swept volume is clear: the body box at poses every `sweep_spacing` metres
//    of the fastest box corner's travel along the move (position and heading
//    interpolated linearly), each grown in x-y by half that spacing (so it
//    covers the volume between two samples). This is denser than the graph's
//    sweep (crawl_graph.h), which is the more conservative of the two, except
//    that an obstacle within sweep_spacing / 2 of a straight move's stretched
//    box fails here and not there.
// Lattice placement is NOT checked (a valid plan need not be on any lattice).
// Each violation names the state or move and the constraint with its numbers,
// e.g. "move 7: planar travel 0.412 > max_step 0.25".

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/lift.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::crawl {

struct CrawlValidateOptions {
  bool lift = true;  // lift every state and require ok()
  CrawlLiftOptions lift_options;
  double tolerance = 1e-9;         // slack on the move limits
  double height_tolerance = 1e-6;  // how far a state's z may be from its surface's height
  double sweep_spacing = 0.002;    // metres of corner travel between two sampled boxes of a move
};

struct CrawlViolation {
  std::size_t index = 0;  // the state (for state constraints) or the move's target state
  std::string what;       // "move 7: planar travel 0.412 > max_step 0.25"
};

struct CrawlValidationReport {
  bool ok = true;
  std::vector<CrawlViolation> violations;
  std::size_t moves = 0;              // moves checked (states - 1)
  std::size_t lifted = 0;             // states lifted successfully
  std::size_t sweep_boxes = 0;        // boxes checked for the swept volumes
  double min_stability_margin = 0.0;  // of the successful lifts (+inf when none)
  /// Every violation, one per line ("" when ok).
  [[nodiscard]] std::string summary() const;
};

/// Holds the collision world and support surfaces of one scene. validate()
/// may be called from one thread at a time (it owns one robot context).
class CrawlPlanValidator {
 public:
  /// `robot` must outlive the validator; throws std::invalid_argument for an invalid scene.
  CrawlPlanValidator(const world::Scene& scene, const humanoid::Robot& robot, CrawlPosture posture,
                     CrawlLimits limits = {}, CrawlValidateOptions options = {});
  ~CrawlPlanValidator();
  CrawlPlanValidator(const CrawlPlanValidator&) = delete;
  CrawlPlanValidator& operator=(const CrawlPlanValidator&) = delete;

  [[nodiscard]] CrawlValidationReport validate(const std::vector<CrawlState>& states) const;

 private:
  void check_state(const CrawlState& st, std::size_t i, CrawlValidationReport& rep) const;
  void check_move(const CrawlState& a, const CrawlState& b, std::size_t i, CrawlValidationReport& rep) const;
  [[nodiscard]] bool box_free(const CrawlPose& pose, double grow, double extra_top) const;

  std::unique_ptr<world::CollisionWorld> world_;
  world::SupportSurfaces surfaces_;
  const humanoid::Robot& robot_;
  CrawlPosture posture_;
  CrawlLimits limits_;
  CrawlValidateOptions options_;
  std::unique_ptr<humanoid::RobotContext> ctx_;
  std::unique_ptr<world::WorldQueryContext> wctx_;
};

/// CrawlPlanValidator(scene, robot, posture, limits, options).validate(states).
[[nodiscard]] CrawlValidationReport validate_crawl_plan(const world::Scene& scene, const humanoid::Robot& robot,
                                                        const CrawlPosture& posture,
                                                        const std::vector<CrawlState>& states,
                                                        const CrawlLimits& limits = {},
                                                        const CrawlValidateOptions& options = {});

/// The cost of a plan from the definition: for every move, costs.move + the 3D
/// distance the COM frame's origin travels + costs.turn * |heading change|.
[[nodiscard]] double crawl_plan_cost(const CrawlCosts& costs, const std::vector<CrawlState>& states);

}  // namespace mrmha::crawl
