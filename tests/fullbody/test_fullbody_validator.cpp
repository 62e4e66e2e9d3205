// The independent full-body trajectory validator (validator.h): a step of
// Atlas on flat ground built here from the lifts (footstep/lift.h) and leg IK,
// without the tracker, passes; planted faults are caught, each with its exact
// message: structure (no waypoints, times, dof, non-finite values), joint
// limits, contacts out of the tunnel's order, a sliding stance foot, the COM
// outside the support polygon (at a waypoint, and only between waypoints), a
// self-collision, collisions of the swinging foot (near its footholds:
// checked raised; in between: with the body), a foothold off the ground or on
// another surface, a swinging foot outside the tunnel's radius and the base
// outside its height band.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/lift.h"
#include "mrmha/footstep/types.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/stability.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/text.h"
#include "mrmha/world/world.h"

#include "footstep/footstep_test_support.h"
#include "humanoid_test_support.h"

// A namespace of its own: the test sources of this package are compiled as one unity translation unit.
namespace mrmha::fullbody::validator_tests {
namespace {

using footstep::Foot;
using footstep::FootPose;
using footstep::test::pose;
using mrmha::test::atlas;
using robot::Configuration;
using robot::Limb;

// The step: from (kX, kY +- kHalf) the left foot moves kStep forward, swinging kSwing above the ground.
constexpr double kX = 1.5;
constexpr double kY = 3.5;
constexpr double kHalf = 0.11;
constexpr double kStep = 0.30;
constexpr double kSwing = 0.05;
constexpr double kTouch = 0.0005;  // the swinging sole just above its new foothold when the contact is made
constexpr double kDt = 0.1;        // seconds between waypoints

std::string num(double v) { return world::fixed_text(v, 4); }

/// Flat ground, 5 m x 5 m; `ground_max_x` cuts it short.
world::Scene flat_scene(double ground_max_x = 5.0) {
  world::Scene s;
  s.name = "flat";
  world::Ground g;
  g.min = {0.0, 0.0};
  g.max = {ground_max_x, 5.0};
  s.ground = g;
  return s;
}

std::size_t ee_of(Foot f) {
  return atlas().description().limb(f == Foot::Left ? Limb::LeftLeg : Limb::RightLeg).end_effector;
}

Tunnel make_tunnel() {
  TunnelStance s0;
  s0.left = pose(kX, kY + kHalf, 0.0);
  s0.right = pose(kX, kY - kHalf, 0.0);
  TunnelStance s1 = s0;
  s1.left = pose(kX + kStep, kY + kHalf, 0.0);
  Tunnel t;
  t.stances = {s0, s1};  // the ground is surface 0 of every scene here
  t.moving = {Foot::Left};
  t.element = "flat";
  return t;
}

Configuration lerp(const Configuration& a, const Configuration& b, double s) {
  Configuration q;
  q.base = Eigen::Isometry3d::Identity();
  q.base.linear() =
      Eigen::Quaterniond(a.base.linear()).slerp(s, Eigen::Quaterniond(b.base.linear())).toRotationMatrix();
  q.base.translation() = (1.0 - s) * a.base.translation() + s * b.base.translation();
  q.joints = (1.0 - s) * a.joints + s * b.joints;
  return q;
}

/// Both legs of q solved for their sole targets (from q's joints).
void solve_legs(Configuration& q, const Eigen::Isometry3d& left, const Eigen::Isometry3d& right,
                robot::RobotContext& ctx) {
  robot::IkOptions ik;
  ik.max_restarts = 0;
  for (const auto& [limb, target] :
       {std::pair<Limb, const Eigen::Isometry3d*>{Limb::LeftLeg, &left}, {Limb::RightLeg, &right}}) {
    const robot::IkResult r = robot::solve_limb_ik(atlas(), limb, *target, q, ctx, ik);
    if (!r.success) throw std::runtime_error(std::string("leg IK failed for the ") + robot::to_string(limb));
  }
}

Eigen::Isometry3d sole_at(double x, double y, double z) { return pose(x, y, z).transform(); }

footstep::LiftResult checked(footstep::LiftResult r, const char* what) {
  if (!r.ok()) throw std::runtime_error(std::string(what) + ": " + r.message);
  return r;
}

/// The valid step and where its phases are.
struct Step {
  std::unique_ptr<world::World> world;
  Tunnel tunnel;
  FullBodyTrajectory trajectory;
  std::size_t shifted = 0;      // double support at stance 0, the COM over the right foot
  std::size_t lifted = 0;       // the left foot kSwing up above its old foothold
  std::size_t swung = 0;        // ... above its new foothold
  std::size_t placed = 0;       // the contact made: double support at stance 1
  std::size_t mid_swing = 0;    // the swinging sole half-way (outside both footprints)
  std::size_t early_swing = 0;  // the swinging sole 0.1 m forward (inside the old footprint)
};

class StepBuilder {
 public:
  explicit StepBuilder(robot::RobotContext& ctx) : ctx_(ctx) {}

  void add(const Configuration& q, std::size_t stance, bool left, bool right) {
    Waypoint w;
    w.time = kDt * static_cast<double>(traj_.waypoints.size());
    w.q = q;
    w.left_contact = left;
    w.right_contact = right;
    w.stance = stance;
    traj_.waypoints.push_back(std::move(w));
  }
  /// m waypoints from the last one to `to` (the last is `to` itself): the others are the linear
  /// interpolation with both legs solved for the sole targets at the fraction.
  void move(const Configuration& to, int m, const std::function<Eigen::Isometry3d(double)>& left,
            const std::function<Eigen::Isometry3d(double)>& right, std::size_t stance, bool left_contact,
            std::size_t final_stance, bool final_left_contact) {
    const Configuration from = traj_.waypoints.back().q;
    for (int j = 1; j <= m; ++j) {
      const double s = static_cast<double>(j) / m;
      if (j == m) {
        add(to, final_stance, final_left_contact, true);
        break;
      }
      Configuration q = lerp(from, to, s);
      solve_legs(q, left(s), right(s), ctx_);
      add(q, stance, left_contact, true);
    }
  }
  [[nodiscard]] std::size_t last() const { return traj_.waypoints.size() - 1; }
  FullBodyTrajectory take() { return std::move(traj_); }

 private:
  robot::RobotContext& ctx_;
  FullBodyTrajectory traj_;
};

Step build_step() {
  Step s;
  s.world = std::make_unique<world::World>(flat_scene());
  s.tunnel = make_tunnel();
  const robot::Robot& r = atlas();
  auto ctx = r.make_context(&s.world->collision());
  const FootPose& l0 = s.tunnel.stances[0].left;
  const FootPose& r0 = s.tunnel.stances[0].right;
  const FootPose& l1 = s.tunnel.stances[1].left;
  footstep::LiftOptions over_right;
  over_right.com_targets = {{0.0, -0.9}};  // the COM far to the right: over the right sole
  const Configuration a = checked(footstep::lift_stance(r, l0, r0, *ctx), "stance 0").q;
  const Configuration b = checked(footstep::lift_stance(r, l0, r0, *ctx, over_right), "stance 0, COM right").q;
  const Configuration c =
      checked(footstep::lift_single_support(r, Foot::Right, r0, sole_at(kX, l0.y, kSwing), *ctx), "lifted").q;
  const Configuration d =
      checked(footstep::lift_single_support(r, Foot::Right, r0, sole_at(l1.x, l1.y, kSwing), *ctx), "swung").q;
  const Configuration e =
      checked(footstep::lift_single_support(r, Foot::Right, r0, sole_at(l1.x, l1.y, kTouch), *ctx), "placed").q;
  const Configuration f = checked(footstep::lift_stance(r, l1, r0, *ctx), "stance 1").q;
  // The sole targets of the legs along each phase (t: the fraction of the phase).
  const auto right = [&r0](double) { return r0.transform(); };
  const auto left_down = [&l0](double) { return l0.transform(); };
  const auto left_up = [&l0](double t) { return sole_at(l0.x, l0.y, kSwing * t); };
  const auto left_forward = [&l0](double t) { return sole_at(l0.x + kStep * t, l0.y, kSwing); };
  const auto left_lowered = [&l1](double t) { return sole_at(l1.x, l1.y, kSwing + (kTouch - kSwing) * t); };
  const auto left_placed = [&l1](double t) { return sole_at(l1.x, l1.y, kTouch * (1.0 - t)); };
  StepBuilder bld(*ctx);
  bld.add(a, 0, true, true);
  bld.move(b, 7, left_down, right, 0, true, 0, true);  // the COM to the right foot
  s.shifted = bld.last();
  bld.move(c, 5, left_up, right, 0, false, 0, false);  // the contact broken, the foot lifted
  s.lifted = bld.last();
  bld.move(d, 12, left_forward, right, 0, false, 0, false);  // 0.025 m per waypoint
  s.swung = bld.last();
  s.early_swing = s.lifted + 4;                            // 0.1 m forward
  s.mid_swing = s.lifted + 6;                              // 0.15 m forward
  bld.move(e, 5, left_lowered, right, 0, false, 1, true);  // the contact made at stance 1
  s.placed = bld.last();
  bld.move(f, 9, left_placed, right, 1, true, 1, true);  // the COM back between the feet
  s.trajectory = bld.take();
  return s;
}

const Step& step() {
  static const Step kBuilt = build_step();
  return kBuilt;
}

/// Waypoint checks only: the faults below that concern no interpolated configuration.
TrajectoryValidatorOptions waypoints_only() {
  TrajectoryValidatorOptions o;
  o.check_interpolated = false;
  return o;
}

TrajectoryReport validate(const FullBodyTrajectory& t, const TrajectoryValidatorOptions& o = {}) {
  return validate_trajectory(*step().world, atlas(), step().tunnel, t, o);
}

bool contains(const TrajectoryReport& r, const std::string& message) {
  return std::any_of(r.violations.begin(), r.violations.end(),
                     [&message](const TrajectoryViolation& v) { return v.message == message; });
}

/// The violations at waypoint k itself (sub-step 0).
std::vector<std::string> at_waypoint(const TrajectoryReport& r, std::size_t k) {
  std::vector<std::string> out;
  for (const TrajectoryViolation& v : r.violations) {
    if (v.waypoint == k && v.substep == 0) out.push_back(v.message);
  }
  return out;
}

Eigen::Isometry3d sole_of(const Configuration& q, Foot f) {
  auto ctx = atlas().make_context();
  return atlas().end_effector_pose(q, ee_of(f), *ctx);
}

TEST(TrajectoryValidator, ValidStepPasses) {
  const Step& s = step();
  const TrajectoryReport r = validate(s.trajectory);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.summary(), "");
  EXPECT_EQ(r.first_message(), "");
  EXPECT_GT(r.interpolated_checked, 0U);
  EXPECT_EQ(r.configurations_checked, s.trajectory.waypoints.size() + r.interpolated_checked);
  EXPECT_GE(r.min_stability_margin, 0.02 - 1e-9);
  // The phases are where the builder says.
  const std::vector<Waypoint>& w = s.trajectory.waypoints;
  EXPECT_TRUE(w[s.shifted].left_contact && w[s.shifted].right_contact);
  EXPECT_FALSE(w[s.lifted].left_contact);
  EXPECT_FALSE(w[s.swung].left_contact);
  EXPECT_EQ(w[s.placed].stance, 1U);
  EXPECT_TRUE(w[s.placed].left_contact);
  EXPECT_FALSE(w[s.placed - 1].left_contact);
}

TEST(TrajectoryValidator, InterpolatedConfigurationsFollowTheStatedRule) {
  const Step& s = step();
  const std::vector<Waypoint>& w = s.trajectory.waypoints;
  const Interpolation& in = s.trajectory.interpolation;
  std::size_t expected = 0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double translation = (w[k + 1].q.base.translation() - w[k].q.base.translation()).norm();
    const double angle = Eigen::AngleAxisd(w[k].q.base.linear().transpose() * w[k + 1].q.base.linear()).angle();
    const double joint = (w[k + 1].q.joints - w[k].q.joints).cwiseAbs().maxCoeff();
    const double n = std::max(
        {1.0, std::ceil(std::max({translation / in.max_translation, angle / in.max_rotation, joint / in.max_joint}))});
    expected += static_cast<std::size_t>(n) - 1;
  }
  TrajectoryValidatorOptions all;
  all.stability_margin = -1.0;  // nothing fails: every configuration is counted
  const TrajectoryReport r = validate(s.trajectory, all);
  EXPECT_TRUE(r.ok()) << r.summary();
  EXPECT_EQ(r.interpolated_checked, expected);
  const TrajectoryReport only = validate(s.trajectory, waypoints_only());
  EXPECT_TRUE(only.ok()) << only.summary();
  EXPECT_EQ(only.interpolated_checked, 0U);
  EXPECT_EQ(only.configurations_checked, w.size());
  // A coarser interpolation checks fewer configurations.
  FullBodyTrajectory coarse = s.trajectory;
  coarse.interpolation = Interpolation{1.0, 1.0, 1.0};
  EXPECT_EQ(validate(coarse, all).interpolated_checked, 0U);
}

TEST(TrajectoryValidator, Structure) {
  const Step& s = step();
  const std::size_t dof = atlas().dof_count();
  {
    const TrajectoryReport r = validate(FullBodyTrajectory{});
    ASSERT_EQ(r.violations.size(), 1U);
    EXPECT_EQ(r.first_message(), "the trajectory has no waypoints");
    EXPECT_EQ(r.summary(), "the trajectory has no waypoints\n");
  }
  {
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[3].time = t.waypoints[2].time;
    const TrajectoryReport r = validate(t, waypoints_only());
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message(), "waypoint 3: time 0.2000 s is not after waypoint 2's 0.2000 s");
    EXPECT_EQ(r.violations[0].waypoint, 3U);
    EXPECT_EQ(r.violations[0].substep, 0U);
  }
  {
    FullBodyTrajectory t = s.trajectory;
    for (Waypoint& w : t.waypoints) w.time += 0.5;
    const TrajectoryReport r = validate(t, waypoints_only());
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message(), "waypoint 0: time 0.5000 s, the trajectory must start at 0 s");
  }
  {
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[4].q.joints.conservativeResize(static_cast<Eigen::Index>(dof - 1));
    const TrajectoryReport r = validate(t);
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message(), "waypoint 4: " + std::to_string(dof - 1) + " joint values, the robot has " +
                                     std::to_string(dof) + " joints");
  }
  {
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[4].q.joints[0] = std::nan("");
    const TrajectoryReport r = validate(t);
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    const std::string name = atlas().model().joint(atlas().model().dof_joint(0)).name;
    EXPECT_EQ(r.first_message(), "waypoint 4: joint '" + name + "' = nan is not finite");
  }
  {
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[5].q.base.linear() *= 1.1;
    const TrajectoryReport r = validate(t, waypoints_only());
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message().rfind("waypoint 5: the base orientation is not a rotation (|R^T R - I| = ", 0), 0U);
  }
  {
    FullBodyTrajectory t = s.trajectory;
    t.interpolation.max_joint = 0.0;
    const TrajectoryReport r = validate(t);
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message(),
              "the trajectory's interpolation (max_translation 0.0100 m, max_rotation 0.0500 rad, max_joint 0.0000 "
              "rad) is not finite and > 0: no interpolated configuration is checked");
  }
}

TEST(TrajectoryValidator, JointBeyondItsLimit) {
  const Step& s = step();
  FullBodyTrajectory t = s.trajectory;
  const robot::RobotModel& m = atlas().model();
  const robot::Joint& j = m.joint(m.joint_index("l_arm_wrx"));
  const auto d = static_cast<Eigen::Index>(j.dof);
  const std::size_t k = t.waypoints.size() - 1;
  t.waypoints[k].q.joints[d] = m.upper_limits()[d] + 0.05;
  const TrajectoryReport r = validate(t);
  ASSERT_EQ(r.violations.size(), 1U) << r.summary();
  EXPECT_EQ(r.first_message(),
            "waypoint " + std::to_string(k) + ": joint 'l_arm_wrx' = " + num(m.upper_limits()[d] + 0.05) +
                " rad is outside its limits [" + num(m.lower_limits()[d]) + ", " + num(m.upper_limits()[d]) + "]");
}

TEST(TrajectoryValidator, ContactsOutOfTheTunnelsOrder) {
  const Step& s = step();
  const auto options = waypoints_only();
  {  // The right foot swings, but step 0 moves the left one.
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[s.mid_swing].left_contact = true;
    t.waypoints[s.mid_swing].right_contact = false;
    const TrajectoryReport r = validate(t, options);
    EXPECT_TRUE(contains(r, "waypoint " + std::to_string(s.mid_swing) +
                                ": the right foot is not in contact at stance 0, but step 0 moves the left foot (the "
                                "right foot stays)"))
        << r.summary();
  }
  {  // A stance skipped and back.
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[2].stance = 1;
    const TrajectoryReport r = validate(t, options);
    EXPECT_TRUE(contains(r,
                         "waypoint 2: contacts change from double support at stance 0 to double support at stance 1, "
                         "not by the tunnel's next event: breaking the left contact at stance 0"))
        << r.summary();
    EXPECT_TRUE(contains(r,
                         "waypoint 3: contacts change from double support at stance 1 to double support at stance 0, "
                         "but the last stance has no contact event left"))
        << r.summary();
  }
  {  // The swinging foot lands on the old foothold: a contact made at stance 0.
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[s.placed].stance = 0;
    const TrajectoryReport r = validate(t, options);
    EXPECT_TRUE(contains(r, "waypoint " + std::to_string(s.placed) +
                                ": contacts change from the left foot swinging from stance 0 to double support at "
                                "stance 0, not by the tunnel's next event: making the left contact at stance 1"))
        << r.summary();
  }
  {  // A tunnel that moves the right foot first.
    Tunnel tunnel = s.tunnel;
    tunnel.moving = {Foot::Right};
    const TrajectoryReport r = validate_trajectory(*s.world, atlas(), tunnel, s.trajectory, options);
    EXPECT_TRUE(contains(r, "waypoint " + std::to_string(s.shifted + 1) +
                                ": the left foot is not in contact at stance 0, but step 0 moves the right foot (the "
                                "left foot stays)"))
        << r.summary();
  }
  {  // Stance out of range, no contact, and a trajectory that starts and ends mid-step.
    FullBodyTrajectory t = s.trajectory;
    t.waypoints[3].stance = 5;
    t.waypoints[4].left_contact = false;
    t.waypoints[4].right_contact = false;
    const TrajectoryReport r = validate(t, options);
    EXPECT_TRUE(contains(r, "waypoint 3: stance 5 is out of range: the tunnel has stances 0..1")) << r.summary();
    EXPECT_TRUE(contains(r, "waypoint 4: no foot is in contact (stance 0)")) << r.summary();
    FullBodyTrajectory mid;
    mid.waypoints.assign(s.trajectory.waypoints.begin() + static_cast<std::ptrdiff_t>(s.lifted),
                         s.trajectory.waypoints.begin() + static_cast<std::ptrdiff_t>(s.swung) + 1);
    for (std::size_t k = 0; k < mid.waypoints.size(); ++k) mid.waypoints[k].time = kDt * static_cast<double>(k);
    const TrajectoryReport m = validate(mid, options);
    ASSERT_EQ(m.violations.size(), 2U) << m.summary();
    EXPECT_EQ(m.violations[0].message,
              "waypoint 0: the trajectory starts in the left foot swinging from stance 0, not in double support at "
              "stance 0");
    EXPECT_EQ(m.violations[1].message, "waypoint " + std::to_string(mid.waypoints.size() - 1) +
                                           ": the trajectory ends in the left foot swinging from stance 0, not in "
                                           "double support at the last stance 1");
  }
}

TEST(TrajectoryValidator, StanceFootSlides) {
  const Step& s = step();
  FullBodyTrajectory t = s.trajectory;
  const std::size_t k = 3;
  const FootPose& r0 = s.tunnel.stances[0].right;
  auto ctx = atlas().make_context();
  solve_legs(t.waypoints[k].q, s.tunnel.stances[0].left.transform(), sole_at(r0.x + 0.01, r0.y, r0.z), *ctx);
  const double d = (sole_of(t.waypoints[k].q, Foot::Right).translation() - r0.position()).norm();
  EXPECT_NEAR(d, 0.01, 2e-4);
  const TrajectoryReport r = validate(t);
  const std::vector<std::string> here = at_waypoint(r, k);
  ASSERT_EQ(here.size(), 1U) << r.summary();
  EXPECT_EQ(here[0], "waypoint 3: the right sole is " + num(d) +
                         " m from its foothold at (1.5, 3.39, 0, yaw 0), more than slide_tolerance 0.0030 m");
  for (const TrajectoryViolation& v : r.violations) {  // the motions to and from it slide too, nothing else
    EXPECT_NE(v.message.find(": the right sole is "), std::string::npos) << v.message;
    EXPECT_TRUE(v.waypoint == k || (v.waypoint == k - 1 && v.substep > 0)) << v.message;
  }
}

TEST(TrajectoryValidator, CentreOfMassOutsideTheSupportPolygon) {
  const Step& s = step();
  FullBodyTrajectory t = s.trajectory;
  const std::size_t k = s.mid_swing;
  auto ctx = atlas().make_context(&s.world->collision());
  footstep::LiftOptions off;
  off.stability_margin = -0.05;
  off.com_targets = {{0.0, 0.8}};  // to the left of the right sole, 2.7 cm outside
  const Eigen::Isometry3d swing = sole_of(t.waypoints[k].q, Foot::Left);
  t.waypoints[k].q =
      checked(footstep::lift_single_support(atlas(), Foot::Right, s.tunnel.stances[0].right, swing, *ctx, off),
              "COM off")
          .q;
  const robot::StabilityReport st =
      robot::static_stability(atlas(), t.waypoints[k].q, std::vector<std::size_t>{ee_of(Foot::Right)}, 0.02, *ctx);
  ASSERT_LT(st.margin, -0.01);
  const TrajectoryReport r = validate(t);
  const std::vector<std::string> here = at_waypoint(r, k);
  ASSERT_EQ(here.size(), 1U) << r.summary();
  EXPECT_EQ(here[0], "waypoint " + std::to_string(k) + ": the centre of mass at (" + num(st.com.x()) + ", " +
                         num(st.com.y()) + ") is " + num(-st.margin) +
                         " m outside the support polygon of the right foot, less than stability_margin 0.0200 m "
                         "inside");
  EXPECT_LT(r.min_stability_margin, -0.01);
  for (const TrajectoryViolation& v : r.violations) EXPECT_TRUE(v.waypoint == k || v.waypoint == k - 1) << v.message;
}

TEST(TrajectoryValidator, UnstableOnlyBetweenWaypoints) {
  // Straight from the centred double support to single support on the right foot: both waypoints are
  // stable, but the COM crosses to the right sole while the left foot is already off the ground.
  const Step& s = step();
  FullBodyTrajectory t;
  t.waypoints.push_back(s.trajectory.waypoints[0]);
  t.waypoints.insert(t.waypoints.end(), s.trajectory.waypoints.begin() + static_cast<std::ptrdiff_t>(s.shifted) + 1,
                     s.trajectory.waypoints.end());
  for (std::size_t k = 0; k < t.waypoints.size(); ++k) t.waypoints[k].time = kDt * static_cast<double>(k);
  EXPECT_TRUE(validate(t, waypoints_only()).ok()) << validate(t, waypoints_only()).summary();
  const TrajectoryReport r = validate(t);
  ASSERT_FALSE(r.ok());
  bool unstable = false;
  for (const TrajectoryViolation& v : r.violations) {
    EXPECT_EQ(v.waypoint, 0U) << v.message;
    EXPECT_GT(v.substep, 0U) << v.message;
    if (v.message.find(" m outside the support polygon of the right foot, less than stability_margin 0.0200 m "
                       "inside") != std::string::npos) {
      unstable = true;
      EXPECT_EQ(v.substep, 1U);
      EXPECT_EQ(v.message.rfind("waypoint 0 -> 1, sub-step 1 of ", 0), 0U) << v.message;
    }
  }
  EXPECT_TRUE(unstable) << r.summary();
}

TEST(TrajectoryValidator, SelfCollision) {
  // The left elbow bent all the way: the forearm goes into the thigh.
  const Step& s = step();
  FullBodyTrajectory t = s.trajectory;
  const robot::RobotModel& m = atlas().model();
  const auto d = static_cast<Eigen::Index>(m.joint(m.joint_index("l_arm_ely")).dof);
  const std::size_t k = t.waypoints.size() - 1;
  t.waypoints[k].q.joints[d] = m.upper_limits()[d];
  const TrajectoryReport r = validate(t);
  EXPECT_EQ(at_waypoint(r, k), std::vector<std::string>{"waypoint " + std::to_string(k) +
                                                        ": self-collision: link 'l_farm' collides with link 'l_uleg'"})
      << r.summary();
  for (const TrajectoryViolation& v : r.violations) {  // on the way there, the hand hits the thigh first
    EXPECT_NE(v.message.find(": self-collision: link '"), std::string::npos) << v.message;
    EXPECT_NE(v.message.find("' collides with link 'l_uleg'"), std::string::npos) << v.message;
  }
}

TEST(TrajectoryValidator, SwingingFootHitsAnObstacle) {
  const Step& s = step();
  world::Scene scene = flat_scene();
  world::Obstacle block;  // across the swing path, 8 cm high, between the two footprints
  block.name = "block";
  block.size = {0.02, 0.12, 0.08};
  block.pose.x = kX + 0.15;
  block.pose.y = kY + kHalf;
  block.pose.z = 0.04;
  scene.obstacles.push_back(block);
  const world::World w(scene);
  const TrajectoryReport r = validate_trajectory(w, atlas(), s.tunnel, s.trajectory, waypoints_only());
  // 0.1 m forward the sole frame is still over the old footprint: the foot is checked alone, raised.
  EXPECT_EQ(at_waypoint(r, s.early_swing),
            std::vector<std::string>{"waypoint " + std::to_string(s.early_swing) +
                                     ": foot link 'l_foot' intersects obstacle 'block' (checked 0.0020 m above its "
                                     "sole)"})
      << r.summary();
  // Half-way it is over neither footprint: checked with the body.
  EXPECT_EQ(at_waypoint(r, s.mid_swing), std::vector<std::string>{"waypoint " + std::to_string(s.mid_swing) +
                                                                  ": link 'l_foot' collides with obstacle 'block'"})
      << r.summary();
  // Standing still before the step, nothing is hit.
  EXPECT_TRUE(at_waypoint(r, 0).empty()) << r.summary();
  EXPECT_TRUE(at_waypoint(r, s.lifted).empty()) << r.summary();
}

TEST(TrajectoryValidator, FootholdOffTheGround) {
  const Step& s = step();
  // The ground ends 5 cm past the new left foothold's centre: its sole hangs over the edge.
  const world::World w(flat_scene(kX + kStep + 0.05));
  const TrajectoryReport r = validate_trajectory(w, atlas(), s.tunnel, s.trajectory, waypoints_only());
  ASSERT_EQ(r.violations.size(), 1U) << r.summary();
  EXPECT_EQ(r.first_message(), "waypoint " + std::to_string(s.placed) +
                                   ": the left foothold of stance 1 at (1.8, 3.61, 0, yaw 0) stands on no support "
                                   "surface within 0.0500 m of its height");
  // A tunnel naming another surface.
  Tunnel tunnel = s.tunnel;
  tunnel.stances[0].right_surface = 3;
  const TrajectoryReport n = validate_trajectory(*s.world, atlas(), tunnel, s.trajectory, waypoints_only());
  ASSERT_EQ(n.violations.size(), 1U) << n.summary();
  EXPECT_EQ(n.first_message(), "waypoint 0: the right foothold of stance 0 at (1.5, 3.39, 0, yaw 0) stands on " +
                                   s.world->surfaces().surfaces()[0].name + ", the tunnel names surface 3 of 1");
}

TEST(TrajectoryValidator, OutsideTheTunnel) {
  const Step& s = step();
  {  // The swinging foot 15 cm to the side of its path.
    FullBodyTrajectory t = s.trajectory;
    const std::size_t k = s.mid_swing;
    const Eigen::Isometry3d swing = sole_of(t.waypoints[k].q, Foot::Left);
    auto ctx = atlas().make_context();
    solve_legs(t.waypoints[k].q, Eigen::Translation3d(0.0, 0.15, 0.0) * swing, s.tunnel.stances[0].right.transform(),
               *ctx);
    const double d = std::abs(sole_of(t.waypoints[k].q, Foot::Left).translation().y() - (kY + kHalf));
    EXPECT_NEAR(d, 0.15, 1e-3);
    const TrajectoryReport r = validate(t, waypoints_only());
    ASSERT_EQ(r.violations.size(), 1U) << r.summary();
    EXPECT_EQ(r.first_message(), "waypoint " + std::to_string(k) + ": the swinging left sole is " + num(d) +
                                     " m (x-y) from the segment between its footholds of stances 0 and 1, more than "
                                     "radius 0.1200 m");
  }
  {  // The base below the tunnel's band.
    Tunnel tunnel = s.tunnel;
    tunnel.params.base_height_min = 0.95;
    tunnel.params.base_height_max = 1.05;
    const TrajectoryReport r = validate_trajectory(*s.world, atlas(), tunnel, s.trajectory, waypoints_only());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_message(), "waypoint 0: the base is " + num(s.trajectory.waypoints[0].q.base.translation().z()) +
                                     " m above the lower foothold of stance 0, outside [0.9500, 1.0500] m");
  }
}

TEST(TrajectoryValidator, RefusesBadInputs) {
  const Step& s = step();
  Tunnel no_steps = s.tunnel;
  no_steps.stances.resize(1);
  no_steps.moving.clear();
  EXPECT_THROW((void)validate_trajectory(*s.world, atlas(), no_steps, s.trajectory), std::invalid_argument);
  TrajectoryValidatorOptions o;
  o.slide_tolerance = -1.0;
  EXPECT_THROW((void)validate(s.trajectory, o), std::invalid_argument);
  o = {};
  o.max_substeps = 0;
  EXPECT_THROW((void)validate(s.trajectory, o), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::fullbody::validator_tests
