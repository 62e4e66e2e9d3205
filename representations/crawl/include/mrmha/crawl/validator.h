#pragma once
// An independent check of crawl plans: every state (support of all contacts
// on its surface, the body box clear, the lift ok) and every move (the
// controller's limits, the swept volume sampled densely) re-checked against
// the crawl controller's constraints from their definitions (crawl_graph.h),
// every state lifted to the full body (lift.h, exact mode). It shares no code
// with CrawlGraph (no check_pose()/check_move(), no successor generation, no
// lattice): only world::SupportSurfaces, world::CollisionWorld, the posture's
// contacts and body box, and lift_crawl_state(). Lattice placement is NOT
// checked. The rules in full: docs/crawl.md, "Validator".
// Each violation names the state or move and the constraint with its numbers,
// e.g. "move 7: planar travel 0.412 > max_step 0.25".
// Threads: a CrawlPlanValidator validates on one thread at a time (one robot context).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/lift.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/world.h"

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

/// Holds the world of one scene (borrowed, or built from a Scene: world::WorldHolder). validate()
/// may be called from one thread at a time (it owns one robot context).
class CrawlPlanValidator {
 public:
  /// `robot` (and a borrowed world) must outlive the validator; throws std::invalid_argument for an invalid scene.
  CrawlPlanValidator(world::WorldHolder world, const robot::Robot& robot, CrawlPosture posture, CrawlLimits limits = {},
                     CrawlValidateOptions options = {});
  ~CrawlPlanValidator();
  CrawlPlanValidator(const CrawlPlanValidator&) = delete;
  CrawlPlanValidator& operator=(const CrawlPlanValidator&) = delete;

  [[nodiscard]] CrawlValidationReport validate(const std::vector<CrawlState>& states) const;

 private:
  void check_state(const CrawlState& st, std::size_t i, CrawlValidationReport& rep) const;
  void check_move(const CrawlState& a, const CrawlState& b, std::size_t i, CrawlValidationReport& rep) const;
  [[nodiscard]] bool box_free(const CrawlPose& pose, double grow, double extra_top) const;

  world::WorldHolder world_;
  const robot::Robot& robot_;
  CrawlPosture posture_;
  CrawlLimits limits_;
  CrawlValidateOptions options_;
  std::unique_ptr<robot::RobotContext> ctx_;
  std::unique_ptr<world::WorldQueryContext> wctx_;
};

/// CrawlPlanValidator(scene, robot, posture, limits, options).validate(states).
[[nodiscard]] CrawlValidationReport validate_crawl_plan(const world::Scene& scene, const robot::Robot& robot,
                                                        const CrawlPosture& posture,
                                                        const std::vector<CrawlState>& states,
                                                        const CrawlLimits& limits = {},
                                                        const CrawlValidateOptions& options = {});

/// The cost of a plan from the definition: for every move, costs.move + the 3D
/// distance the COM frame's origin travels + costs.turn * |heading change|.
[[nodiscard]] double crawl_plan_cost(const CrawlCosts& costs, const std::vector<CrawlState>& states);

}  // namespace mrmha::crawl
