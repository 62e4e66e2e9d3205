#pragma once
// An independent check of ladder plans: every state and move re-checked
// against the controller constraints from their definitions (ladder_space.h),
// and every state lifted to a whole-body configuration (lift.h) that must hold
// the four contacts, be collision-free (exact geometry) and satisfy the
// stability criterion. It shares no code with LadderSpace or LadderGraph: the
// contact poses are computed here from world::Ladder, the reach shells from
// the robot model, and the reach is checked on the LIFTED configuration's
// joints, not on a body placement model. The rules in full: docs/ladder.md,
// "The validator".
// Each violation names the state and the constraint with its numbers, e.g.
// "state 3: left_arm rung 2 is less than 2 rungs above right_leg rung 1".
// Threads: a LadderValidator validates on one thread at a time (one robot context).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/ladder/ladder_space.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/ladder/types.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

namespace mrmha::ladder {

struct LadderValidateOptions {
  /// The numbers of the limits (slot spacing, foot setback, spacings, spreads,
  /// steps, reach fractions); the kinematic check settings are not used.
  LadderParams params;
  /// Lift every state and check the configuration.
  bool lift = true;
  /// Options of the lift (default: exact geometry, the graph's first placement first).
  LadderLiftOptions lift_options;
  /// Metres: how far an end-effector frame may be from its contact.
  double contact_tolerance = 1e-3;
  /// Slack on distances (reach, spacings), metres.
  double tolerance = 1e-6;
};

struct LadderViolation {
  std::size_t state = 0;  // index into the plan's states
  std::string what;
};

struct LadderValidationReport {
  bool ok = true;
  std::vector<LadderViolation> violations;
  std::size_t steps = 0;   // states - 1
  std::size_t lifted = 0;  // states lifted successfully
  /// The lifted configurations (one per state; nominal where the lift failed), with options.lift.
  std::vector<robot::Configuration> configurations;
  /// The smallest stability margin of the successful lifts (+inf when none).
  double min_stability_margin = 0.0;
  /// Every violation, one per line ("" when ok).
  [[nodiscard]] std::string summary() const;
};

/// Holds the world of one scene (borrowed, or built from a Scene: world::WorldHolder) and the
/// robot's reach numbers. validate() may be called from one thread at a time (one robot context).
class LadderValidator {
 public:
  /// The ladder named `ladder` of `world`; `robot` (and a borrowed world) must outlive the validator.
  /// Throws std::invalid_argument for an invalid scene or an unknown ladder.
  LadderValidator(world::WorldHolder world, std::string_view ladder, const robot::Robot& robot,
                  LadderValidateOptions options = {});
  ~LadderValidator();
  LadderValidator(const LadderValidator&) = delete;
  LadderValidator& operator=(const LadderValidator&) = delete;

  [[nodiscard]] LadderValidationReport validate(const std::vector<LadderState>& states) const;
  /// The contact pose of a limb, computed from the ladder's definition.
  [[nodiscard]] ContactPose contact_pose(Limb limb, Contact c) const;
  /// The plan's cost from the definition: per step move_cost + the moving contact's 3D travel.
  [[nodiscard]] double plan_cost(const std::vector<LadderState>& states) const;
  [[nodiscard]] const LadderValidateOptions& options() const noexcept { return options_; }

 private:
  void check_state(const LadderState& s, std::size_t i, LadderValidationReport& rep) const;
  void check_lift(const LadderState& s, std::size_t i, LadderValidationReport& rep) const;

  world::WorldHolder world_;
  world::Ladder ladder_;
  const robot::Robot& robot_;
  LadderValidateOptions options_;
  double slot_spacing_ = 0.0;
  double foot_spacing_ = 0.0;
  std::vector<std::size_t> rung_solids_;
  std::array<double, robot::kLimbCount> min_reach_{};
  std::array<double, robot::kLimbCount> max_reach_{};
  std::unique_ptr<robot::RobotContext> ctx_;
};

}  // namespace mrmha::ladder
