// Lifting footstep stances to whole-body Atlas configurations (lift.h) in
// scenes/industrial.yaml: flat ground (feet on target, stable, collision-free
// in exact mode, deterministic), steps, a stance on the stairs_a treads, a step
// onto the pallet, single support with the swing foot in the air, and the
// failure modes (feet too far apart or too far apart in height: IK; feet
// inside a crate, a toe in the pallet, the body against the cabinet: world
// collision naming the element).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/lift.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

#include "footstep/footstep_test_support.h"

namespace mrmha::footstep {
namespace {

using robot::CollisionMode;
using robot::Limb;
using robot::Robot;

using mrmha::footstep::test::pose;
using mrmha::test::atlas;

const world::CollisionWorld& industrial() {
  static const world::CollisionWorld w(world::load_scene(MRMHA_SCENES_DIR "/industrial.yaml"));
  return w;
}

std::size_t foot_ee(Limb l) { return atlas().description().limb(l).end_effector; }

/// Distance of an end effector's frame from a target, and the angle between their orientations.
double position_error(const robot::Configuration& q, Limb l, const Eigen::Isometry3d& target,
                      robot::RobotContext& ctx) {
  return (atlas().end_effector_pose(q, foot_ee(l), ctx).translation() - target.translation()).norm();
}
double rotation_error(const robot::Configuration& q, Limb l, const Eigen::Isometry3d& target,
                      robot::RobotContext& ctx) {
  return Eigen::AngleAxisd(atlas().end_effector_pose(q, foot_ee(l), ctx).linear() * target.linear().transpose())
      .angle();
}

/// Everything a successful double-support lift promises, checked independently.
void expect_valid_stance(const LiftResult& r, const FootPose& left, const FootPose& right, robot::RobotContext& ctx,
                         double margin = 0.02) {
  ASSERT_TRUE(r.ok()) << to_string(r.failure) << ": " << r.message;
  EXPECT_TRUE(r.message.empty());
  EXPECT_TRUE(atlas().model().within_limits(r.q));
  EXPECT_LE(position_error(r.q, Limb::LeftLeg, left.transform(), ctx), 1e-3);
  EXPECT_LE(position_error(r.q, Limb::RightLeg, right.transform(), ctx), 1e-3);
  EXPECT_LE(rotation_error(r.q, Limb::LeftLeg, left.transform(), ctx), 1e-2);
  EXPECT_LE(rotation_error(r.q, Limb::RightLeg, right.transform(), ctx), 1e-2);
  EXPECT_LE(r.foot_position_error, 1e-3);
  const std::vector<std::size_t> feet = {foot_ee(Limb::LeftLeg), foot_ee(Limb::RightLeg)};
  const robot::StabilityReport st = robot::static_stability(atlas(), r.q, feet, margin, ctx);
  EXPECT_TRUE(st.stable) << "margin " << st.margin;
  EXPECT_NEAR(st.margin, r.stability_margin, 1e-9);
  // The pelvis upright.
  const Eigen::Vector3d z = r.q.base.linear().col(2);
  EXPECT_NEAR(z.z(), 1.0, 1e-12);
  // Collision-free in exact mode, feet exempt; the feet free when raised 2 mm.
  robot::CollisionQuery check;
  check.mode = CollisionMode::Exact;
  check.world_exempt_links = {atlas().description().end_effector(Limb::LeftLeg).link,
                              atlas().description().end_effector(Limb::RightLeg).link};
  EXPECT_FALSE(atlas().in_collision(r.q, ctx, check));
  robot::Configuration raised = r.q;
  raised.base.translation().z() += 0.002;
  robot::CollisionQuery all;
  all.mode = CollisionMode::Exact;
  EXPECT_FALSE(atlas().in_collision(raised, ctx, all)) << "raised by 2 mm, the whole robot";
}

// Open floor of the industrial hall: x = 10, y = 4 is 1.5 m from the pipe,
// 2 m from crate_1 and 2.8 m from the pump room (checked below).
constexpr double kOpenX = 10.0;
constexpr double kOpenY = 4.0;

TEST(LiftStance, FlatGroundSideBySide) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  // The spot is open floor: a 1.6 m box around the robot's footprint reaches nothing but the ground.
  auto wctx = industrial().make_context();
  Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
  box.translation() = Eigen::Vector3d(kOpenX, kOpenY, 1.1);
  EXPECT_FALSE(industrial().box_collides(Eigen::Vector3d(1.6, 1.6, 2.0), box, *wctx));

  const FootPose left = pose(kOpenX, kOpenY + 0.11, 0.0, 0.0);
  const FootPose right = pose(kOpenX, kOpenY - 0.11, 0.0, 0.0);
  const LiftResult res = lift_stance(r, left, right, *ctx);
  expect_valid_stance(res, left, right, *ctx);
  EXPECT_GE(res.stability_margin, 0.02);
  EXPECT_EQ(res.failure, LiftFailure::None);
  // The nominal pelvis height (0.90 m) is kept on flat ground, the heading is 0.
  EXPECT_NEAR(res.q.base.translation().z(), r.nominal_configuration().base.translation().z(), 2e-3);
  EXPECT_NEAR(std::atan2(res.q.base.linear()(1, 0), res.q.base.linear()(0, 0)), 0.0, 1e-12);
  // The COM over the middle of the feet.
  const Eigen::Vector3d com = r.center_of_mass(res.q, *ctx);
  EXPECT_NEAR(com.y(), kOpenY, 0.01);
  EXPECT_NEAR(com.x(), kOpenX, 0.01);
  // Arms and torso at their nominal values.
  const robot::Configuration nominal = r.nominal_configuration();
  for (const Limb l : {Limb::LeftArm, Limb::RightArm}) {
    for (const std::size_t d : r.description().limb(l).dofs)
      EXPECT_EQ(res.q.joints[static_cast<Eigen::Index>(d)], nominal.joints[static_cast<Eigen::Index>(d)]);
  }
  ASSERT_FALSE(r.description().torso_joints.empty());
  for (const std::size_t j : r.description().torso_joints) {
    const auto d = static_cast<Eigen::Index>(r.model().joints()[j].dof);
    EXPECT_EQ(res.q.joints[d], nominal.joints[d]);
  }
  // Deterministic: a second context gives the same configuration.
  auto other = r.make_context(&industrial());
  const LiftResult again = lift_stance(r, left, right, *other);
  EXPECT_EQ(again.q.joints, res.q.joints);
  EXPECT_TRUE(again.q.base.isApprox(res.q.base, 0.0));
}

TEST(LiftStance, WithoutWorldOnlySelfCollision) {
  // Inside crate_2 the world would collide; a context without a world does not check it.
  const Robot& r = atlas();
  auto ctx = r.make_context();
  const LiftResult res = lift_stance(r, pose(11.0, 1.31, 0.0, 0.0), pose(11.0, 1.09, 0.0, 0.0), *ctx);
  EXPECT_TRUE(res.ok()) << res.message;
}

// Turning steps toe out (the foot that turns leads); toed in at this width the
// thighs meet (ToeInCollidesTheThighs).
TEST(LiftStance, StepsAndTurns) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  struct Case {
    double dx, yaw_left, yaw_right;
  };
  for (const Case c : {Case{0.25, 0.0, 0.0}, Case{0.25, 0.3, 0.0}, Case{-0.25, 0.0, -0.3}, Case{0.0, 0.3, -0.3}}) {
    SCOPED_TRACE(::testing::Message() << "dx " << c.dx << " yaws " << c.yaw_left << " " << c.yaw_right);
    const FootPose left = pose(kOpenX + c.dx, kOpenY + 0.11, 0.0, c.yaw_left);
    const FootPose right = pose(kOpenX, kOpenY - 0.11, 0.0, c.yaw_right);
    const LiftResult res = lift_stance(r, left, right, *ctx);
    expect_valid_stance(res, left, right, *ctx);
    // The pelvis faces the mean heading.
    EXPECT_NEAR(std::atan2(res.q.base.linear()(1, 0), res.q.base.linear()(0, 0)), 0.5 * (c.yaw_left + c.yaw_right),
                1e-9);
  }
}

TEST(LiftStance, HeadingAcrossPi) {
  // Circular mean: feet at 3.0 and -3.0 rad face (almost) -x, not +x.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose left = pose(kOpenX, kOpenY - 0.11, 0.0, -3.0);
  const FootPose right = pose(kOpenX, kOpenY + 0.11, 0.0, 3.0);
  const LiftResult res = lift_stance(r, left, right, *ctx);
  expect_valid_stance(res, left, right, *ctx);
  EXPECT_NEAR(std::abs(std::atan2(res.q.base.linear()(1, 0), res.q.base.linear()(0, 0))), std::numbers::pi, 1e-9);
}

/// The centre of tread i of a staircase at lateral offset v (left of the climbing direction: +).
FootPose tread_pose(const world::Staircase& s, int i, double v) {
  const double u = (i - 0.5) * s.run;
  const double c = std::cos(s.pose.yaw);
  const double sn = std::sin(s.pose.yaw);
  return pose(s.pose.x + c * u - sn * v, s.pose.y + sn * u + c * v, s.pose.z + i * s.rise, s.pose.yaw);
}

TEST(LiftStance, OnTheStairs) {
  const Robot& r = atlas();
  const world::Scene& scene = industrial().scene();
  const auto ref = scene.find("stairs_a");
  ASSERT_TRUE(ref.has_value());
  const world::Staircase& s = scene.staircases.at(ref->index);
  auto ctx = r.make_context(&industrial());
  // Left on tread 3, right on tread 4 (0.16 m higher, 0.28 m ahead), the
  // other way round, from the floor onto tread 1, both feet on one tread.
  struct Case {
    int left, right;
  };
  for (const Case c : {Case{3, 4}, Case{4, 3}, Case{0, 1}, Case{1, 2}, Case{5, 5}}) {
    SCOPED_TRACE(::testing::Message() << "treads " << c.left << " " << c.right);
    const FootPose left = tread_pose(s, c.left, 0.11);
    const FootPose right = tread_pose(s, c.right, -0.11);
    EXPECT_NEAR(left.x, 12.89, 1e-12);  // climbing +y: left is -x
    const LiftResult res = lift_stance(r, left, right, *ctx);
    expect_valid_stance(res, left, right, *ctx);
    EXPECT_NEAR(res.pelvis_height, res.q.base.translation().z() - std::min(left.z, right.z), 1e-12);
    // On two treads the pelvis is lowered from the nominal 0.902 m (0.04 m).
    if (c.left != c.right) {
      EXPECT_NEAR(res.pelvis_height, 0.862, 2e-3);
    }
  }
  // Treads 3 and 4 at the nominal pelvis height: the lower leg cannot reach
  // its tread (the pelvis is 0.14 m ahead of it, the legs have about 3 cm to
  // spare at that height): only the lower pelvis heights make it.
  const FootPose left = tread_pose(s, 3, 0.11);
  const FootPose right = tread_pose(s, 4, -0.11);
  LiftOptions nominal;
  nominal.pelvis_height_offsets = {0.0};
  const LiftResult high = lift_stance(r, left, right, *ctx, nominal);
  EXPECT_EQ(high.failure, LiftFailure::Ik);
  EXPECT_NE(high.message.find("left_leg IK"), std::string::npos) << high.message;
  // Far too low, the shin of the lower leg meets the riser of the next tread.
  LiftOptions low;
  low.pelvis_height_offsets = {-0.16};
  low.com_targets = {{0.0, 0.0}};
  const LiftResult crouched = lift_stance(r, left, right, *ctx, low);
  EXPECT_EQ(crouched.failure, LiftFailure::WorldCollision);
  EXPECT_NE(crouched.message.find("link 'l_lleg' collides with staircase 'stairs_a' step 4"), std::string::npos)
      << crouched.message;
}

TEST(LiftStance, OntoThePallet) {
  // The right foot on the floor, the left on the pallet's top (0.15 m) ahead.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose left = pose(15.1, 4.8, 0.15, std::numbers::pi / 2);
  const FootPose right = pose(15.32, 4.6, 0.0, std::numbers::pi / 2);
  const LiftResult res = lift_stance(r, left, right, *ctx);
  expect_valid_stance(res, left, right, *ctx);
}

TEST(LiftStance, FeetTooFarApartFailIk) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const LiftOptions o;
  const LiftResult wide =
      lift_stance(r, pose(kOpenX, kOpenY + 0.75, 0.0, 0.0), pose(kOpenX, kOpenY - 0.75, 0.0, 0.0), *ctx, o);
  EXPECT_EQ(wide.failure, LiftFailure::Ik);
  EXPECT_FALSE(wide.ok());
  EXPECT_NE(wide.message.find("leg IK"), std::string::npos) << wide.message;
  EXPECT_NE(wide.message.find("beyond the leg's reach"), std::string::npos) << wide.message;
  EXPECT_GT(wide.foot_position_error, 0.01);
  // A metre apart in height.
  const LiftResult high =
      lift_stance(r, pose(kOpenX, kOpenY + 0.11, 1.0, 0.0), pose(kOpenX, kOpenY - 0.11, 0.0, 0.0), *ctx, o);
  EXPECT_EQ(high.failure, LiftFailure::Ik);
  EXPECT_NE(high.message.find("left_leg IK"), std::string::npos) << high.message;
}

TEST(LiftStance, ToeInCollidesTheThighs) {
  // 0.22 m apart, each foot turned in by 0.1 rad: the thigh meshes meet.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const LiftResult res =
      lift_stance(r, pose(kOpenX, kOpenY + 0.11, 0.0, -0.1), pose(kOpenX, kOpenY - 0.11, 0.0, 0.1), *ctx);
  EXPECT_EQ(res.failure, LiftFailure::SelfCollision) << res.message;
  EXPECT_NE(res.message.find("'l_uleg'"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("'r_uleg'"), std::string::npos) << res.message;
  // Turned out instead, they part.
  const FootPose left = pose(kOpenX, kOpenY + 0.11, 0.0, 0.1);
  const FootPose right = pose(kOpenX, kOpenY - 0.11, 0.0, -0.1);
  expect_valid_stance(lift_stance(r, left, right, *ctx), left, right, *ctx);
}

TEST(LiftStance, InsideACrateIsAWorldCollision) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  // crate_1: 1 x 1 x 0.8 at (9, 2), turned by 0.3 rad. The feet in it, at
  // Atlas's nominal width (0.34 m; narrower stances collide the thighs'
  // capsules in fast mode).
  const FootPose left = pose(9.0, 2.17, 0.0, 0.3);
  const FootPose right = pose(9.0, 1.83, 0.0, 0.3);
  const LiftResult res = lift_stance(r, left, right, *ctx);
  EXPECT_EQ(res.failure, LiftFailure::WorldCollision);
  EXPECT_NE(res.message.find("box 'crate_1'"), std::string::npos) << res.message;
  LiftOptions fast;
  fast.mode = CollisionMode::Fast;
  const LiftResult f = lift_stance(r, left, right, *ctx, fast);
  EXPECT_EQ(f.failure, LiftFailure::WorldCollision);
  EXPECT_NE(f.message.find("box 'crate_1'"), std::string::npos) << f.message;
}

TEST(LiftStance, ToeInThePalletIsAWorldCollision) {
  // The pallet (x 14.9..16.1, y 5..6, 0.15 high): a foot on the floor whose
  // toe reaches 5 cm into it. Only the foot touches it: the separate, raised
  // foot check finds it.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose left = pose(15.2, 5.0 + 0.05 - 0.1315, 0.0, std::numbers::pi / 2);  // sole's front edge at y = 5.05
  const FootPose right = pose(15.42, 4.70, 0.0, std::numbers::pi / 2);
  const LiftResult res = lift_stance(r, left, right, *ctx);
  EXPECT_EQ(res.failure, LiftFailure::WorldCollision) << res.message;
  EXPECT_NE(res.message.find("box 'pallet'"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("'l_foot'"), std::string::npos) << res.message;
  // Standing 5 cm in front of it instead is fine.
  const FootPose back = pose(15.2, 5.0 - 0.05 - 0.1315, 0.0, std::numbers::pi / 2);
  const FootPose back_r = pose(15.42, 4.70 - 0.10, 0.0, std::numbers::pi / 2);
  expect_valid_stance(lift_stance(r, back, back_r, *ctx), back, back_r, *ctx);
}

TEST(LiftStance, FacingTheCabinet) {
  // The cabinet: x 19.3..19.9, y 5.25..6.75, 1.8 m high. Feet 0.34 m apart
  // facing it; the forearms (walking posture) reach about 0.3 m beyond the toes.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  auto stance = [](double gap) {
    const double x = 19.3 - gap - 0.1315;
    return std::pair{pose(x, 6.17, 0.0, 0.0), pose(x, 5.83, 0.0, 0.0)};
  };
  // Toes 2 cm short of it: the feet are free, the body is not, wherever the COM goes.
  {
    const auto [left, right] = stance(0.02);
    const LiftResult res = lift_stance(r, left, right, *ctx);
    EXPECT_EQ(res.failure, LiftFailure::WorldCollision) << res.message;
    EXPECT_NE(res.message.find("collides with box 'cabinet'"), std::string::npos) << res.message;
    EXPECT_EQ(res.message.find("foot link"), std::string::npos) << res.message;
  }
  // 25 cm short: with the COM over the middle of the feet the hands touch it;
  // the COM target half-way to the heels (minus the margin) leans the body back clear.
  {
    const auto [left, right] = stance(0.25);
    LiftOptions centred;
    centred.com_targets = {{0.0, 0.0}};
    const LiftResult blocked = lift_stance(r, left, right, *ctx, centred);
    EXPECT_EQ(blocked.failure, LiftFailure::WorldCollision) << blocked.message;
    EXPECT_NE(blocked.message.find("box 'cabinet'"), std::string::npos) << blocked.message;
    const LiftResult res = lift_stance(r, left, right, *ctx);
    expect_valid_stance(res, left, right, *ctx);
    EXPECT_LT(res.com_shift.x(), -0.03) << res.com_shift.transpose();
    EXPECT_EQ(res.com_shift.y(), 0.0);
  }
  // 40 cm short it fits as it is.
  {
    const auto [left, right] = stance(0.4);
    const LiftResult res = lift_stance(r, left, right, *ctx);
    expect_valid_stance(res, left, right, *ctx);
    EXPECT_TRUE(res.com_shift.isZero());
  }
}

TEST(LiftSingleSupport, SwingFootAboveTheGroundAhead) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose stance = pose(kOpenX, kOpenY + 0.11, 0.0, 0.0);
  Eigen::Isometry3d swing = pose(kOpenX + 0.15, kOpenY - 0.11, 0.1, 0.0).transform();
  const LiftResult res = lift_single_support(r, Foot::Left, stance, swing, *ctx);
  ASSERT_TRUE(res.ok()) << to_string(res.failure) << ": " << res.message;
  EXPECT_LE(position_error(res.q, Limb::LeftLeg, stance.transform(), *ctx), 1e-3);
  EXPECT_LE(position_error(res.q, Limb::RightLeg, swing, *ctx), 1e-3);
  EXPECT_LE(rotation_error(res.q, Limb::RightLeg, swing, *ctx), 1e-2);
  // The COM over the left sole with the margin; not over the right (swing) one.
  const robot::StabilityReport st =
      robot::static_stability(r, res.q, std::vector<std::size_t>{foot_ee(Limb::LeftLeg)}, 0.02, *ctx);
  EXPECT_TRUE(st.stable) << st.margin;
  EXPECT_NEAR(st.margin, res.stability_margin, 1e-9);
  EXPECT_NEAR(st.com.y(), stance.y, 0.045);
  EXPECT_FALSE(robot::static_stability(r, res.q, std::vector<std::size_t>{foot_ee(Limb::RightLeg)}, 0.0, *ctx).stable);
  // Collision-free in exact mode with only the stance foot exempt (the swing foot is in the air).
  robot::CollisionQuery check;
  check.mode = CollisionMode::Exact;
  check.world_exempt_links = {r.description().end_effector(Limb::LeftLeg).link};
  EXPECT_FALSE(r.in_collision(res.q, *ctx, check));

  // The mirror image: standing on the right foot, the left one lifted and turned.
  const FootPose rstance = pose(kOpenX, kOpenY - 0.11, 0.0, 0.0);
  swing = pose(kOpenX + 0.15, kOpenY + 0.11, 0.1, 0.2).transform();
  const LiftResult mirror = lift_single_support(r, Foot::Right, rstance, swing, *ctx);
  ASSERT_TRUE(mirror.ok()) << mirror.message;
  const robot::StabilityReport rs =
      robot::static_stability(r, mirror.q, std::vector<std::size_t>{foot_ee(Limb::RightLeg)}, 0.02, *ctx);
  EXPECT_TRUE(rs.stable) << rs.margin;
  EXPECT_LE(position_error(mirror.q, Limb::LeftLeg, swing, *ctx), 1e-3);
}

TEST(LiftSingleSupport, PelvisReplacedForALargeMargin) {
  // The nominal pose's COM offset puts the COM about 2 cm off the sole's
  // centre line (margin 0.044 of at most 0.065 m); asking for 0.05 takes a
  // pelvis re-placement, and without re-placements it is unstable.
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose stance = pose(kOpenX, kOpenY + 0.17, 0.0, 0.0);
  const Eigen::Isometry3d swing = pose(kOpenX + 0.15, kOpenY - 0.17, 0.1, 0.0).transform();
  LiftOptions o;
  o.stability_margin = 0.05;
  const LiftResult res = lift_single_support(r, Foot::Left, stance, swing, *ctx, o);
  ASSERT_TRUE(res.ok()) << res.message;
  EXPECT_GE(res.pelvis_iterations, 1);
  EXPECT_GE(res.stability_margin, 0.05);
  const robot::StabilityReport st =
      robot::static_stability(r, res.q, std::vector<std::size_t>{foot_ee(Limb::LeftLeg)}, 0.05, *ctx);
  EXPECT_TRUE(st.stable) << st.margin;
  o.max_pelvis_iterations = 0;
  const LiftResult stuck = lift_single_support(r, Foot::Left, stance, swing, *ctx, o);
  EXPECT_EQ(stuck.failure, LiftFailure::Unstable);
  EXPECT_LT(stuck.stability_margin, 0.05);
  EXPECT_GT(stuck.stability_margin, 0.0);
  EXPECT_NE(stuck.message.find("0.050 m required"), std::string::npos) << stuck.message;
}

TEST(LiftSingleSupport, SwingFootInTheFloorIsAWorldCollision) {
  const Robot& r = atlas();
  auto ctx = r.make_context(&industrial());
  const FootPose stance = pose(kOpenX, kOpenY + 0.11, 0.0, 0.0);
  const Eigen::Isometry3d swing = pose(kOpenX + 0.15, kOpenY - 0.11, -0.05, 0.0).transform();
  const LiftResult res = lift_single_support(r, Foot::Left, stance, swing, *ctx);
  EXPECT_EQ(res.failure, LiftFailure::WorldCollision) << res.message;
  EXPECT_NE(res.message.find("ground"), std::string::npos) << res.message;
}

TEST(Lift, BadInputIsRefused) {
  const Robot& r = atlas();
  auto ctx = r.make_context();
  EXPECT_THROW((void)lift_stance(r, pose(std::nan(""), 0, 0, 0), pose(0, 0, 0, 0), *ctx), std::invalid_argument);
  LiftOptions o;
  o.pelvis_height_offsets.clear();
  EXPECT_THROW((void)lift_stance(r, pose(0, 0.11, 0, 0), pose(0, -0.11, 0, 0), *ctx, o), std::invalid_argument);
  LiftOptions far;
  far.com_targets = {{0.0, 0.0}, {1.5, 0.0}};  // fractions of the room: at most 1
  EXPECT_THROW((void)lift_stance(r, pose(0, 0.11, 0, 0), pose(0, -0.11, 0, 0), *ctx, far), std::invalid_argument);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().z() = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)lift_single_support(r, Foot::Left, pose(0, 0, 0, 0), bad, *ctx), std::invalid_argument);
  EXPECT_STREQ(to_string(LiftFailure::WorldCollision), "world collision");
}

}  // namespace
}  // namespace mrmha::footstep
