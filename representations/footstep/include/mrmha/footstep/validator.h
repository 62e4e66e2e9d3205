#pragma once
// An independent check of footstep plans: every step re-checked against the
// controller constraints Q from their definitions (the foot that moves,
// support of the moved sole, the step limits in the stance foot's frame, the
// step height, the feet's gap) and every stance lifted to a whole-body
// configuration (lift.h, exact geometry) that must be stable and
// collision-free; with ValidateOptions::swing the mid-swing pose too. It
// shares no code with FootstepGraph: only world::SupportSurfaces,
// world::CollisionWorld (through the robot) and the lifts. Lattice placement
// is not checked. The rules in full: docs/footsteps.md, "The validator".
// Each violation names the step and the constraint with its numbers, e.g.
// "step 7 (right foot): dy 0.081 < min_width 0.14".
// Threads: a PlanValidator validates on one thread at a time (one robot context).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/types.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/world.h"

namespace mrmha::footstep {

struct ValidateOptions {
  /// Lift every stance (double support) and require lift_stance(...).ok().
  bool lift = true;
  /// Also lift the mid-swing single-support pose of every step and require ok().
  bool swing = false;
  /// Options of both lifts (default: exact collision geometry, margin 0.02 m).
  LiftOptions lift_options;
  /// Slack on the step limits (metres / radians), for rounding.
  double tolerance = 1e-9;
  /// How far a foot's z may be from its surface's height.
  double height_tolerance = 1e-6;
};

struct Violation {
  std::size_t step = 0;  // index into the plan's states (0 = the start stance)
  std::string what;      // "step 7 (right foot): dy 0.081 < min_width 0.14"
};

struct ValidationReport {
  bool ok = true;
  std::vector<Violation> violations;
  std::size_t steps = 0;         // steps checked (states - 1)
  std::size_t lifted = 0;        // stances lifted successfully
  std::size_t swing_lifted = 0;  // mid-swing poses lifted successfully (options.swing)
  /// The smallest stability margin of the successful stance lifts (+inf when none).
  double min_stability_margin = 0.0;
  /// Every violation, one per line ("" when ok).
  [[nodiscard]] std::string summary() const;
};

/// Holds the world of one scene (borrowed, or built from a Scene: world::WorldHolder), so that
/// many plans can be validated without rebuilding it. validate() may be called
/// from one thread at a time (it owns one robot context).
class PlanValidator {
 public:
  /// `robot` (and a borrowed world) must outlive the validator; throws std::invalid_argument for an
  /// invalid scene or set.
  PlanValidator(world::WorldHolder world, const robot::Robot& robot, FootstepSet steps, ValidateOptions options = {});
  ~PlanValidator();
  PlanValidator(const PlanValidator&) = delete;
  PlanValidator& operator=(const PlanValidator&) = delete;

  [[nodiscard]] ValidationReport validate(const std::vector<FootstepState>& states) const;

  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return world_.get().surfaces(); }
  [[nodiscard]] const ValidateOptions& options() const noexcept { return options_; }

 private:
  void check_support(const FootstepState& st, Foot f, std::size_t step, ValidationReport& rep) const;
  void check_relative(const FootPose& stance, Foot moving, const FootPose& to, std::size_t step,
                      ValidationReport& rep) const;
  void check_gap(const FootstepState& st, Foot moving, std::size_t step, ValidationReport& rep) const;
  void lift(const FootstepState& st, std::size_t step, ValidationReport& rep) const;
  void lift_swing(const FootstepState& before, const FootstepState& after, std::size_t step,
                  ValidationReport& rep) const;

  world::WorldHolder world_;
  const robot::Robot& robot_;
  FootstepSet steps_;
  ValidateOptions options_;
  std::vector<Eigen::Vector2d> sole_left_;  // contact polygons of the feet (sole frame)
  std::vector<Eigen::Vector2d> sole_right_;
  std::unique_ptr<robot::RobotContext> ctx_;
};

/// PlanValidator(scene, robot, steps, options).validate(states).
[[nodiscard]] ValidationReport validate_plan(const world::Scene& scene, const robot::Robot& robot,
                                             const FootstepSet& steps, const std::vector<FootstepState>& states,
                                             const ValidateOptions& options = {});

/// The cost of a plan from the definition: for every step, costs.step + the 3D
/// distance the moving foot travels + costs.up per metre it climbs / costs.down
/// per metre it descends. The moving foot of step i is states[i-1].next.
[[nodiscard]] double plan_cost(const FootstepSet& steps, const std::vector<FootstepState>& states);

/// Distance between two convex polygons in the plane (0 when they overlap or touch).
[[nodiscard]] double convex_polygon_distance(const std::vector<Eigen::Vector2d>& a,
                                             const std::vector<Eigen::Vector2d>& b);

}  // namespace mrmha::footstep
