#pragma once
// LadderSpace: the contact lattice of one ladder of a scene for one robot,
// and the controller constraints on ladder states and moves (thesis 2.5.3).
//
// Contacts (types.h): rung k (1..n) and slot s in {-1, 0, +1}. With the
// ladder frame L (origin at the ladder's foot, x along yaw, z up), rung k's
// axis point at slot s is L * (h tan(incline), s * slot_spacing, h), h =
// Ladder::rung_height(k). A hand's contact pose is that point; a foot's is its
// sole frame on the rung's top line, L * (h tan(incline) - foot_setback,
// s * slot_spacing, h + rung_radius) (foot_setback 0.08: the ball of the foot
// on the rung, the heel behind it); both head along the ladder's yaw
// (theta = yaw, roll = pitch = 0: the sole lies flat on the rung).
//
// Limits (check_limits(), in this order; LadderCheck names each):
//   * ranges: 1 <= rung <= n, -1 <= slot <= 1;
//   * partners (both feet, both hands): not on the same rung and slot; the
//     left limb's slot strictly greater than the right one's (no crossing,
//     no stacking: measured on Atlas, feet or hands at one slot on adjacent
//     rungs collide or leave the arm's workspace); on one rung at least
//     foot_spacing (feet: 0.7 * the nominal stance width, 0.24 m for Atlas) or
//     hand_spacing (hands, 0.12 m) apart laterally;
//   * no foot on a rung a hand holds;
//   * every hand at least min_hand_foot_rungs (2) rungs above every foot;
//   * the feet at most max_pair_spread (2) rungs apart, the hands too;
//   * reach: a body placement exists (posture.h, place_body()) from which
//     every limb's root joint (hip, shoulder) is within its reach shell of its
//     contact: max reach = max fraction * the summed segment lengths of the
//     limb at the nominal pose (Atlas: legs 0.97 * 0.964 = 0.935 m, arms 0.82
//     * 0.955 = 0.783 m), min reach likewise (legs 0.636 m, arms 0.621 m).
// check_state() adds, in this order:
//   * fast collision: the torso box (the capsules of the pelvis and torso
//     links at the nominal pose, + torso_margin) at the body placement, behind
//     the rung plane and leaning with the posture, against the world
//     (world::CollisionWorld::box_collides) -> BodyCollision;
//   * the kinematic check (kinematic_check, on by default): one attempt of
//     the lift (lift.h, lift_ladder_state_at) at exactly that placement, with
//     `lift` (exact collision geometry by default): the four limb IKs, self-
//     and world collision (hands and feet as the lift treats them), the
//     stability criterion -> IkFailure, SelfCollision, WorldCollision,
//     Unstable. Why: the reach shells are necessary, not sufficient (Atlas's
//     shins meet the rung above a foot, an arm reaching across to the middle
//     slot leaves the workspace; docs/ladder.md has the census). A state that
//     passes lifts: lift_ladder_state() with the same options tries exactly
//     this placement first (deterministic IK), so the validator's lift of a
//     planned state cannot fail.
// check_move(): exactly one contact changes, by at most max_rung_step rungs
// (any slot), and the new state passes check_state(). The three other limbs
// keep their contacts during the move.
// Cost of a move: move_cost + the 3D distance the moving contact travels.
//
// Thread safety: immutable after construction; const members may be called
// from any number of threads, each passing its own LadderCheckContext.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/humanoid/robot.h"
#include "mrmha/ladder/lift.h"
#include "mrmha/ladder/posture.h"
#include "mrmha/ladder/types.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

/// The lift options of the graph's kinematic check: LadderLiftOptions{} (exact collision geometry).
/// Measured on Atlas over every limit-passing state of both test ladders:
/// fast capsules reject 119 of 312 for self-collision (the thigh capsules of
/// feet 0.30 m apart touch, the upper-arm capsules the torso's) that exact
/// geometry accepts; exact costs 0.36 ms per check against 0.27 ms.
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
  std::unique_ptr<humanoid::RobotContext> robot;
};

class LadderSpace {
 public:
  /// The ladder named `ladder` of `scene` (validated; std::invalid_argument
  /// for an invalid scene, an unknown ladder or invalid params). `robot` must
  /// outlive the space.
  LadderSpace(const world::Scene& scene, std::string_view ladder, const humanoid::Robot& robot,
              LadderParams params = {});
  ~LadderSpace();
  LadderSpace(const LadderSpace&) = delete;
  LadderSpace& operator=(const LadderSpace&) = delete;

  [[nodiscard]] const world::Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const world::Ladder& ladder() const noexcept { return scene_.ladders[ladder_index_]; }
  [[nodiscard]] std::size_t ladder_index() const noexcept { return ladder_index_; }
  [[nodiscard]] const world::CollisionWorld& world() const noexcept { return *world_; }
  [[nodiscard]] const humanoid::Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const LadderParams& params() const noexcept { return params_; }
  [[nodiscard]] const ClimbFrame& frame() const noexcept { return frame_; }
  [[nodiscard]] const ClimbingBody& body() const noexcept { return body_; }
  [[nodiscard]] int rungs() const noexcept { return ladder().rungs; }
  [[nodiscard]] double slot_spacing() const noexcept { return slot_spacing_; }
  /// Feet on one rung at least this far apart laterally (LadderParams::foot_spacing, resolved).
  [[nodiscard]] double foot_spacing() const noexcept { return foot_spacing_; }
  [[nodiscard]] std::unique_ptr<LadderCheckContext> make_check_context() const;
  [[nodiscard]] std::unique_ptr<world::WorldQueryContext> make_world_context() const { return world_->make_context(); }

  /// The world pose of a limb's contact (the contact need not be in range).
  [[nodiscard]] ContactPose contact_pose(Limb limb, Contact c) const;
  [[nodiscard]] Eigen::Vector3d contact_point(Limb limb, Contact c) const { return contact_pose(limb, c).position(); }
  /// Index into world().solids() of rung k (1..n).
  [[nodiscard]] std::size_t rung_solid(int rung) const { return rung_solids_.at(static_cast<std::size_t>(rung - 1)); }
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

  world::Scene scene_;
  std::size_t ladder_index_ = 0;
  std::unique_ptr<world::CollisionWorld> world_;
  const humanoid::Robot& robot_;
  LadderParams params_;
  ClimbFrame frame_;
  ClimbingBody body_;
  double slot_spacing_ = 0.0;
  double foot_spacing_ = 0.0;
  std::vector<std::size_t> rung_solids_;
};

}  // namespace mrmha::ladder
