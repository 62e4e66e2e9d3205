#pragma once
// An independent check of footstep plans: every step re-checked against the
// controller constraints Q from their definitions (footstep_set.h,
// footstep_graph.h), and every stance lifted to a whole-body configuration of
// the robot (lift.h) that must be stable and collision-free. It shares no
// code with FootstepGraph (no check_step()/check_stance(), no successor
// generation, no BodyVolumes): only the world layer's tested primitives
// (world::SupportSurfaces, world::CollisionWorld through the robot) and
// lift_stance()/lift_single_support().
//
// For a plan states[0] (the start stance) ... states[n] (the goal stance),
// step i (1..n) goes from states[i-1] to states[i]. The constraints:
//  * sequence: exactly the foot states[i-1].next moves (the other keeps its
//    pose and surface), and states[i].next is the other foot;
//  * support: the moved sole (the robot description's contact polygon of that
//    foot at the pose) is fully on one horizontal surface: the state's surface
//    index names a surface at the foot's height (within height_tolerance)
//    whose rectangle holds every sole vertex, and SupportSurfaces::support()
//    at that height finds it (so nothing stands on that part of it);
//  * in the stance foot's sole frame: |dx| <= max_length, dy (towards the
//    moving foot's side: +y for the left foot, -y for the right) in
//    [min_width, max_width], |dtheta| <= max_rotation, toe-in <= max_toe_in;
//  * the new surface at most max_step_up above and max_step_down below the
//    stance foot's;
//  * the two soles at least foot_gap apart (distance of the convex polygons,
//    computed here, 0 when they overlap);
//  * the stance states[i] lifts (lift_stance, options.lift: exact collision
//    geometry, stability margin) to a configuration that is ok(): IK reached
//    both soles, the COM is inside the support polygon by the margin, no
//    self-collision, no world collision;
//  * with options.swing: the single-support pose halfway through the step
//    lifts too (lift_single_support: the stance foot down, the swing sole at
//    the midpoint of its old and new positions, raised to the higher of the
//    two surfaces + swing_height / 2, at the circular mean of the two headings).
// The start stance (step 0) is checked for support of both soles, the gap, the
// limits of the foot that does not move next relative to the one that does
// (as if it had just stepped there: the invariant every later state keeps), and
// is lifted. Lattice placement is NOT checked (a valid plan need not be on any lattice).
//
// Each violation names the step and the constraint with its numbers, e.g.
// "step 7 (right foot): dy 0.081 < min_width 0.14".

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/types.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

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

/// Holds the collision world and support surfaces of one scene, so that many
/// plans can be validated without rebuilding them. validate() may be called
/// from one thread at a time (it owns one robot context).
class PlanValidator {
 public:
  /// `robot` must outlive the validator; throws std::invalid_argument for an
  /// invalid scene or set.
  PlanValidator(const world::Scene& scene, const humanoid::Robot& robot, FootstepSet steps,
                ValidateOptions options = {});
  ~PlanValidator();
  PlanValidator(const PlanValidator&) = delete;
  PlanValidator& operator=(const PlanValidator&) = delete;

  [[nodiscard]] ValidationReport validate(const std::vector<FootstepState>& states) const;

  [[nodiscard]] const world::SupportSurfaces& surfaces() const noexcept { return surfaces_; }
  [[nodiscard]] const ValidateOptions& options() const noexcept { return options_; }

 private:
  void check_support(const FootstepState& st, Foot f, std::size_t step, ValidationReport& rep) const;
  void check_relative(const FootPose& stance, Foot moving, const FootPose& to, std::size_t step,
                      ValidationReport& rep) const;
  void check_gap(const FootstepState& st, Foot moving, std::size_t step, ValidationReport& rep) const;
  void lift(const FootstepState& st, std::size_t step, ValidationReport& rep) const;
  void lift_swing(const FootstepState& before, const FootstepState& after, std::size_t step,
                  ValidationReport& rep) const;

  std::unique_ptr<world::CollisionWorld> world_;
  world::SupportSurfaces surfaces_;
  const humanoid::Robot& robot_;
  FootstepSet steps_;
  ValidateOptions options_;
  std::vector<Eigen::Vector2d> sole_left_;  // contact polygons of the feet (sole frame)
  std::vector<Eigen::Vector2d> sole_right_;
  std::unique_ptr<humanoid::RobotContext> ctx_;
};

/// PlanValidator(scene, robot, steps, options).validate(states).
[[nodiscard]] ValidationReport validate_plan(const world::Scene& scene, const humanoid::Robot& robot,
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
