// The ladder contact lattice and its limits (ladder_space.h, posture.h):
//  * contact geometry of scenes/industrial.yaml's ladder_a (leaning 0.2 rad,
//    facing +y) and scenes/ladder_only.yaml's ladder_v (vertical, facing +x):
//    hand-computed poses, and the world's own rung solids (a grasp point on
//    the rung's axis, a sole's rung point on its top surface);
//  * the robot's numbers the limits use (segment lengths, reach shells,
//    torso box, stance width) measured from Atlas;
//  * every limit rejects a state that breaks it, with its named reason, in
//    the documented order; moves: no move, two limbs, too long;
//  * the body placement: inside every limb's reach shell, torso box clear;
//  * bad inputs: unknown ladder, invalid params.
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/ladder/ladder_space.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"
#include "ladder/ladder_test_support.h"

namespace mrmha::ladder {
namespace {

using mrmha::ladder::test::bottom;
using mrmha::ladder::test::industrial;
using mrmha::ladder::test::state;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;
const world::World& ladder_only() {
  static const world::World world(world::load_scene(kScenes / "ladder_only.yaml"));
  return world;
}

TEST(LadderSpace, IndustrialLadderAContactGeometry) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  const world::Ladder& l = sp.ladder();
  ASSERT_EQ(l.rungs, 8);
  EXPECT_DOUBLE_EQ(sp.slot_spacing(), 0.15);  // width 0.6 / 4
  const double t = std::tan(0.2);
  // Hand, rung 5 (axis 1.5 m up, 1.5 tan 0.2 forward = +y), slot +1 (left of a climber facing +y: -x).
  const ContactPose h = sp.contact_pose(Limb::LeftArm, {5, 1});
  EXPECT_NEAR(h.x, 16.5 - 0.15, 1e-12);
  EXPECT_NEAR(h.y, 7.94 + 1.5 * t, 1e-12);
  EXPECT_NEAR(h.z, 1.5, 1e-12);
  EXPECT_NEAR(h.theta, 0.5 * 3.141592653589793, 1e-12);
  // Foot, rung 2, slot -1: on the rung's top (0.62 m), the sole frame 0.08 m behind the rung's top line.
  const ContactPose f = sp.contact_pose(Limb::RightLeg, {2, -1});
  EXPECT_NEAR(f.x, 16.5 + 0.15, 1e-12);
  EXPECT_NEAR(f.y, 7.94 + 0.6 * t - 0.08, 1e-12);
  EXPECT_NEAR(f.z, 0.62, 1e-12);
  EXPECT_NEAR(f.theta, 0.5 * 3.141592653589793, 1e-12);
  // The same through the world's rung solids: the grasp point is on rung 5's axis, the foot's rung point on
  // rung 2's surface, straight above its axis.
  const world::Solid& rung5 = sp.world().collision().solids().at(sp.rung_solid(5));
  const world::Solid& rung2 = sp.world().collision().solids().at(sp.rung_solid(2));
  EXPECT_EQ(world::describe(industrial().scene(), rung5), "ladder 'ladder_a' rung 5");
  EXPECT_NEAR(rung5.signed_distance(h.position()), -l.rung_radius, 1e-9);
  const Eigen::Vector3d on_rung = f.position() + 0.08 * Eigen::Vector3d(0.0, 1.0, 0.0);
  EXPECT_NEAR(rung2.signed_distance(on_rung), 0.0, 1e-9);
  EXPECT_NEAR(rung2.signed_distance(on_rung - Eigen::Vector3d(0.0, 0.0, l.rung_radius)), -l.rung_radius, 1e-9);
  // The ladder frame: the rung plane contains every rung axis; its normal points away from the climber.
  for (int k = 1; k <= l.rungs; ++k) {
    for (int s = -1; s <= 1; ++s) EXPECT_NEAR(sp.frame().depth(sp.contact_point(Limb::LeftArm, {k, s})), 0.0, 1e-12);
  }
  EXPECT_NEAR(sp.frame().normal.dot(Eigen::Vector3d(0.0, std::cos(0.2), -std::sin(0.2))), 1.0, 1e-12);
  // Contacts target transforms: flat, heading along the ladder's yaw.
  const LadderContacts c = sp.contacts(bottom());
  EXPECT_NEAR(c.targets[index(Limb::LeftLeg)].linear().col(2).z(), 1.0, 1e-12);
  EXPECT_NEAR(c.targets[index(Limb::LeftLeg)].linear().col(0).y(), 1.0, 1e-12);
  EXPECT_EQ(c.touching[index(Limb::RightLeg)], sp.rung_solid(1));
  EXPECT_EQ(c.touching[index(Limb::LeftArm)], sp.rung_solid(5));
}

TEST(LadderSpace, LadderOnlyContactGeometry) {
  LadderSpace sp(ladder_only(), "ladder_v", atlas());
  EXPECT_EQ(sp.rungs(), 7);
  EXPECT_DOUBLE_EQ(sp.slot_spacing(), 0.125);
  // Vertical, facing +x at x = 3: left is +y; rung 7's axis 2.1 m up.
  const ContactPose h = sp.contact_pose(Limb::RightArm, {7, -1});
  EXPECT_NEAR(h.x, 3.0, 1e-12);
  EXPECT_NEAR(h.y, 2.0 - 0.125, 1e-12);
  EXPECT_NEAR(h.z, 2.1, 1e-12);
  EXPECT_NEAR(h.theta, 0.0, 1e-12);
  const ContactPose f = sp.contact_pose(Limb::LeftLeg, {1, 1});
  EXPECT_NEAR(f.x, 3.0 - 0.08, 1e-12);
  EXPECT_NEAR(f.y, 2.125, 1e-12);
  EXPECT_NEAR(f.z, 0.32, 1e-12);
  // The deck's top is level with the top rung; the feet of the top rung stand above the floor strip's height.
  const world::Solid& rung7 = sp.world().collision().solids().at(sp.rung_solid(7));
  EXPECT_NEAR(rung7.signed_distance(h.position()), -0.02, 1e-9);
  // A custom slot spacing and setback.
  LadderParams p;
  p.slot_spacing = 0.2;
  p.foot_setback = 0.0;
  LadderSpace sp2(ladder_only(), "ladder_v", atlas(), p);
  const ContactPose f2 = sp2.contact_pose(Limb::LeftLeg, {1, 1});
  EXPECT_NEAR(f2.x, 3.0, 1e-12);
  EXPECT_NEAR(f2.y, 2.2, 1e-12);
}

TEST(LadderSpace, RobotNumbersFromTheNominalPose) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  const ClimbingBody& b = sp.body();
  // Summed segment lengths, root joint to end-effector frame (docs/ladder.md).
  EXPECT_NEAR(b.segment_length[index(Limb::LeftLeg)], 0.964, 0.002);
  EXPECT_NEAR(b.segment_length[index(Limb::RightArm)], 0.955, 0.002);
  EXPECT_NEAR(b.max_reach[index(Limb::LeftLeg)], 0.97 * b.segment_length[index(Limb::LeftLeg)], 1e-12);
  EXPECT_NEAR(b.min_reach[index(Limb::LeftArm)], 0.65 * b.segment_length[index(Limb::LeftArm)], 1e-12);
  // Hip and shoulder roots, mirrored.
  EXPECT_NEAR(b.root[index(Limb::LeftLeg)].y(), -b.root[index(Limb::RightLeg)].y(), 1e-9);
  EXPECT_NEAR(b.root[index(Limb::LeftArm)].y(), -b.root[index(Limb::RightArm)].y(), 1e-9);
  EXPECT_GT(b.root[index(Limb::LeftArm)].z(), b.root[index(Limb::LeftLeg)].z() + 0.2);
  // The torso box holds the pelvis and torso capsules (front 0.30 m ahead of the pelvis, + 0.02).
  EXPECT_NEAR(b.torso_max.x(), 0.32, 0.01);
  EXPECT_GT(b.torso_max.z(), 0.9);
  EXPECT_NEAR(b.stance_width, 0.342, 0.002);
  EXPECT_NEAR(sp.foot_spacing(), 0.7 * b.stance_width, 1e-12);
  EXPECT_NEAR(b.sole_width, 0.13, 1e-9);
}

TEST(LadderSpace, ValidStatePlacementInsideEveryShell) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  auto ctx = sp.make_check_context();
  const LadderState s = bottom();
  EXPECT_EQ(sp.check_limits(s), LadderCheck::Ok);
  EXPECT_EQ(sp.check_state(s, *ctx), LadderCheck::Ok);
  const BodyPlacement p = sp.place(s);
  ASSERT_TRUE(p.reachable);
  EXPECT_LE(p.along_lo, p.along);
  EXPECT_LE(p.along, p.along_hi);
  EXPECT_NEAR(p.along, 0.5 * (p.along_lo + p.along_hi), 1e-12);
  for (const Limb l : kAllLimbs) {
    const double d = (p.base * sp.body().root[index(l)] - sp.contact_point(l, s[l])).norm();
    EXPECT_NEAR(d, p.reach[index(l)], 1e-12);
    EXPECT_LE(d, sp.body().max_reach[index(l)] + 1e-9) << robot::to_string(l);
    EXPECT_GE(d, sp.body().min_reach[index(l)] - 1e-9) << robot::to_string(l);
  }
  // Behind the rungs (mean sole depth 0.08 + half the leg length), leaning back 0.3 rad from the ladder's axis.
  EXPECT_NEAR(p.distance, 0.08 + 0.5 * sp.body().segment_length[index(Limb::LeftLeg)], 0.005);
  EXPECT_NEAR(sp.frame().depth(p.base.translation()), -p.distance, 1e-12);
  const Eigen::Vector3d z = p.base.linear().col(2);
  EXPECT_NEAR(std::atan2(z.dot(sp.frame().normal), z.dot(sp.frame().axis)), -0.3, 1e-12);
  // The torso box is behind the rung plane.
  auto wctx = sp.make_world_context();
  EXPECT_FALSE(sp.world().collision().box_collides(sp.torso_box_size(), sp.torso_box_pose(p), *wctx));
  const Eigen::Vector3d front = sp.torso_box_pose(p) * Eigen::Vector3d(0.5 * sp.torso_box_size().x(), 0.0, 0.0);
  EXPECT_LT(sp.frame().depth(front), -0.05);
}

TEST(LadderSpace, LimitsRejectWithNamedReasons) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  auto ctx = sp.make_check_context();
  const auto check = [&](const LadderState& s) { return sp.check_state(s, *ctx); };
  EXPECT_EQ(check(bottom()), LadderCheck::Ok);
  EXPECT_EQ(check(state({0, 1}, {1, -1}, {5, 1}, {5, -1})), LadderCheck::RungOutOfRange);
  EXPECT_EQ(check(state({2, 1}, {1, -1}, {9, 1}, {5, -1})), LadderCheck::RungOutOfRange);
  EXPECT_EQ(check(state({2, 2}, {1, -1}, {5, 1}, {5, -1})), LadderCheck::SlotOutOfRange);
  EXPECT_EQ(check(state({1, 0}, {1, 0}, {5, 1}, {5, -1})), LadderCheck::SameContact);
  EXPECT_EQ(check(state({2, -1}, {1, 1}, {5, 1}, {5, -1})), LadderCheck::LimbsCrossed);  // legs crossed
  EXPECT_EQ(check(state({2, 0}, {1, 0}, {5, 1}, {5, -1})), LadderCheck::LimbsCrossed);   // feet stacked
  EXPECT_EQ(check(state({2, 1}, {1, -1}, {5, -1}, {6, 1})), LadderCheck::LimbsCrossed);  // arms crossed
  EXPECT_EQ(check(state({1, 0}, {1, -1}, {5, 1}, {5, -1})), LadderCheck::TooClose);      // 0.15 < 0.24 m
  EXPECT_EQ(check(state({2, 1}, {1, -1}, {2, 0}, {5, -1})), LadderCheck::FootOnHandRung);
  EXPECT_EQ(check(state({2, 1}, {1, -1}, {3, 1}, {5, -1})), LadderCheck::HandsNotAboveFeet);
  EXPECT_EQ(check(state({4, 1}, {1, -1}, {7, 1}, {7, -1})), LadderCheck::LegsSpread);
  EXPECT_EQ(check(state({2, 1}, {1, -1}, {8, 1}, {5, -1})), LadderCheck::ArmsSpread);
  EXPECT_EQ(check(state({3, 1}, {1, -1}, {6, 1}, {6, -1})), LadderCheck::FootOutOfReach);  // no hip height for both
  EXPECT_EQ(check(state({1, 1}, {1, -1}, {8, 1}, {8, -1})), LadderCheck::HandOutOfReach);  // hands too high
  EXPECT_EQ(check(state({1, 1}, {1, -1}, {3, 1}, {3, -1})), LadderCheck::HandOutOfReach);  // hands too low
  // The order: an out-of-range rung is reported before anything else.
  EXPECT_EQ(check(state({0, 0}, {0, 0}, {0, 0}, {0, 0})), LadderCheck::RungOutOfRange);
  // Every reason has a phrase.
  for (int c = 0; c <= static_cast<int>(LadderCheck::MoveTooLong); ++c)
    EXPECT_STRNE(to_string(static_cast<LadderCheck>(c)), "?");
}

TEST(LadderSpace, KinematicCheckRejectsWhatTheLiftCannotDo) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  auto ctx = sp.make_check_context();
  // Feet level on rung 1, hands on rung 5 but the left hand in the middle slot across from a right hand one
  // rung higher: inside every reach shell, yet the left arm's IK cannot reach it from the placement.
  const LadderState s = state({1, 1}, {1, -1}, {6, 0}, {5, -1});
  EXPECT_EQ(sp.check_limits(s), LadderCheck::Ok);
  EXPECT_EQ(sp.check_state(s, *ctx), LadderCheck::IkFailure);
  const LadderLiftResult r = sp.kinematic_lift(s, *ctx);
  EXPECT_EQ(r.failure, LadderLiftFailure::Ik);
  EXPECT_NE(r.message.find("left_arm IK"), std::string::npos) << r.message;
  // Without the kinematic check the state passes.
  LadderParams p;
  p.kinematic_check = false;
  LadderSpace cheap(industrial(), "ladder_a", atlas(), p);
  auto cctx = cheap.make_check_context();
  EXPECT_EQ(cheap.check_state(s, *cctx), LadderCheck::Ok);
}

TEST(LadderSpace, MovesAndCosts) {
  LadderSpace sp(industrial(), "ladder_a", atlas());
  auto ctx = sp.make_check_context();
  const LadderState a = bottom();
  LadderState b = a;
  b[Limb::LeftArm] = {6, 1};
  EXPECT_EQ(sp.check_move(a, b, *ctx), LadderCheck::Ok);
  EXPECT_NEAR(sp.move_cost(a, b), 0.3 + 0.3 / std::cos(0.2), 1e-12);  // one rung up along the leaning ladder
  EXPECT_EQ(sp.check_move(a, a, *ctx), LadderCheck::NoMove);
  LadderState two = b;
  two[Limb::RightArm] = {6, -1};
  EXPECT_EQ(sp.check_move(a, two, *ctx), LadderCheck::SeveralLimbsMoved);
  LadderState far = a;
  far[Limb::LeftArm] = {8, 1};
  EXPECT_EQ(sp.check_move(a, far, *ctx), LadderCheck::MoveTooLong);
  // A lateral move costs the slot spacing.
  LadderState side = a;
  side[Limb::LeftArm] = {5, 0};
  EXPECT_NEAR(sp.move_cost(a, side), 0.3 + 0.15, 1e-12);
  // A move into an invalid state is refused with that state's reason.
  LadderState low = a;
  low[Limb::LeftArm] = {3, 1};
  EXPECT_EQ(sp.check_move(a, low, *ctx), LadderCheck::HandsNotAboveFeet);
}

TEST(LadderSpace, BadInputs) {
  EXPECT_THROW(LadderSpace(industrial(), "ladder_b", atlas()), std::invalid_argument);
  try {
    LadderSpace sp(industrial(), "nope", atlas());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ladders: ladder_a"), std::string::npos) << e.what();
  }
  LadderParams p;
  p.move_cost = 0.0;
  EXPECT_THROW(LadderSpace(industrial(), "ladder_a", atlas(), p), std::invalid_argument);
  p = LadderParams{};
  p.slot_spacing = 0.31;  // beyond the rung's half width
  EXPECT_THROW(LadderSpace(industrial(), "ladder_a", atlas(), p), std::invalid_argument);
  p = LadderParams{};
  p.posture.leg_min = 0.99;
  EXPECT_THROW(LadderSpace(industrial(), "ladder_a", atlas(), p), std::invalid_argument);
  p = LadderParams{};
  p.max_rung_step = 0;
  EXPECT_THROW(LadderSpace(industrial(), "ladder_a", atlas(), p), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::ladder
