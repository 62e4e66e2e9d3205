#pragma once
// LadderSpace: the contact lattice of one ladder of a world (world::World,
// borrowed) for one robot, and the controller constraints on ladder states and
// moves (thesis 2.5.3). Contacts (types.h) are (rung, slot); contact_pose()
// puts a hand on the rung's axis and a foot's sole frame on its top line,
// foot_setback behind it, both heading the ladder's yaw.
// check_limits(): ranges, partners (not stacked or crossed, spaced on one
// rung), no foot on a hand's rung, hands min_hand_foot_rungs above the feet,
// the pairs at most max_pair_spread apart, and reach (a body placement,
// posture.h). check_state() adds the torso box against the world and, with
// kinematic_check, one lift at that placement (so a state it accepts lifts).
// check_move(): exactly one contact changes, by at most max_rung_step rungs.
// Cost: move_cost + the moving contact's 3D travel. Every rule with its
// LadderCheck and its numbers: docs/ladder.md, "Limits" and "Fast collision".
// Threads: immutable after construction; const members may be called from any
// number of threads, each passing its own LadderCheckContext.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/ladder/lift.h"
#include "mrmha/ladder/posture.h"
#include "mrmha/ladder/types.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

namespace mrmha::ladder {

/// The lift options of the graph's kinematic check: LadderLiftOptions{} (exact collision geometry;
/// fast capsules reject a third of the valid states: docs/ladder.md, "Fast collision").
[[nodiscard]] inline LadderLiftOptions default_kinematic_check() { return LadderLiftOptions{}; }

struct LadderParams {
  double slot_spacing = 0.0;   // metres between lateral slots; <= 0: the ladder's width / 4
  double foot_setback = 0.08;  // the sole frame this far behind the rung's top line: the ball of the foot on the rung
  PostureParams posture;       // the climbing posture and the reach shells (posture.h)
  int min_hand_foot_rungs = 2;
  int max_pair_spread = 2;
  int max_rung_step = 2;
  double foot_spacing = 0.0;   // feet on one rung at least this far apart; <= 0: 0.7 * the nominal stance width
  double hand_spacing = 0.12;  // hands on one rung at least this far apart
  double move_cost = 0.3;      // per move (> 0), plus the contact's travel
  bool kinematic_check = true;
  LadderLiftOptions lift = default_kinematic_check();  // of the kinematic check (its posture is not used)
};

/// Per-thread scratch of the checks: a world query context and a robot context over the space's world.
struct LadderCheckContext {
  std::unique_ptr<world::WorldQueryContext> world;
  std::unique_ptr<robot::RobotContext> robot;
};

class LadderSpace {
 public:
  /// The ladder named `ladder` of `world` (std::invalid_argument for an
  /// unknown ladder or invalid params). `world` and `robot` must outlive the space.
  LadderSpace(const world::World& world, std::string_view ladder, const robot::Robot& robot, LadderParams params = {});
  LadderSpace(const world::World&&, std::string_view, const robot::Robot&, LadderParams = {}) = delete;  // would dangle
  ~LadderSpace();
  LadderSpace(const LadderSpace&) = delete;
  LadderSpace& operator=(const LadderSpace&) = delete;

  [[nodiscard]] const world::World& world() const noexcept { return world_; }
  [[nodiscard]] const world::Scene& scene() const noexcept { return world_.scene(); }
  [[nodiscard]] const world::Ladder& ladder() const noexcept { return scene().ladders[ladder_index_]; }
  [[nodiscard]] std::size_t ladder_index() const noexcept { return ladder_index_; }
  [[nodiscard]] const robot::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const LadderParams& params() const noexcept { return params_; }
  [[nodiscard]] const ClimbFrame& frame() const noexcept { return frame_; }
  [[nodiscard]] const ClimbingBody& body() const noexcept { return body_; }
  [[nodiscard]] int rungs() const noexcept { return ladder().rungs; }
  [[nodiscard]] double slot_spacing() const noexcept { return slot_spacing_; }
  /// Feet on one rung at least this far apart laterally (LadderParams::foot_spacing, resolved).
  [[nodiscard]] double foot_spacing() const noexcept { return foot_spacing_; }
  [[nodiscard]] std::unique_ptr<LadderCheckContext> make_check_context() const;
  [[nodiscard]] std::unique_ptr<world::WorldQueryContext> make_world_context() const {
    return world_.collision().make_context();
  }

  /// The world pose of a limb's contact (the contact need not be in range).
  [[nodiscard]] ContactPose contact_pose(Limb limb, Contact c) const;
  [[nodiscard]] Eigen::Vector3d contact_point(Limb limb, Contact c) const { return contact_pose(limb, c).position(); }
  /// Index into world().collision().solids() of rung k (1..n).
  [[nodiscard]] std::size_t rung_solid(int rung) const {
    return world_.rung_solids(ladder_index_).at(static_cast<std::size_t>(rung - 1));
  }
  /// The input of lift_ladder_state() for a state.
  [[nodiscard]] LadderContacts contacts(const LadderState& s) const;
  /// The body placement of posture.h for a state.
  [[nodiscard]] BodyPlacement place(const LadderState& s) const;
  /// The torso box (size, and its pose at a placement).
  [[nodiscard]] Eigen::Vector3d torso_box_size() const { return body_.torso_max - body_.torso_min; }
  [[nodiscard]] Eigen::Isometry3d torso_box_pose(const BodyPlacement& p) const;

  /// The limits (everything before the torso box).
  [[nodiscard]] LadderCheck check_limits(const LadderState& s) const;
  /// The limits, the torso box and (kinematic_check) the kinematic check.
  [[nodiscard]] LadderCheck check_state(const LadderState& s, LadderCheckContext& ctx) const;
  /// The kinematic check's lift at the state's placement (for its message and configuration).
  [[nodiscard]] LadderLiftResult kinematic_lift(const LadderState& s, LadderCheckContext& ctx) const;
  [[nodiscard]] LadderCheck check_move(const LadderState& from, const LadderState& to, LadderCheckContext& ctx) const;
  /// move_cost + the 3D travel of the contacts that differ (one for a valid move).
  [[nodiscard]] double move_cost(const LadderState& from, const LadderState& to) const;

 private:
  [[nodiscard]] LadderCheck check_limits(const LadderState& s, BodyPlacement* placement) const;

  const world::World& world_;
  std::size_t ladder_index_ = 0;
  const robot::Robot& robot_;
  LadderParams params_;
  ClimbFrame frame_;
  ClimbingBody body_;
  double slot_spacing_ = 0.0;
  double foot_spacing_ = 0.0;
};

}  // namespace mrmha::ladder
