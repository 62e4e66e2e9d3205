// The independent footstep plan validator (validator.h) catches planted
// faults in hand-made plans on scenes/stairs.yaml: a step that is too long,
// one onto a straddled stair edge, the wrong foot moving, feet that do not
// alternate, soles overlapping, a stance whose body hits the crate; a valid
// 3-step walk on flat ground passes, and plan_cost follows the definition.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "footstep/footstep_test_support.h"
#include "humanoid_test_support.h"

namespace mrmha::footstep {
namespace {

using mrmha::footstep::test::pose;
using mrmha::footstep::test::stairs;
using mrmha::footstep::test::steps;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

const PlanValidator& validator() {
  static const PlanValidator v(stairs(), atlas(), steps());
  return v;
}

/// The support surface under a point at height z (the test's own lookup).
std::size_t surface_at(double x, double y, double z) {
  const auto hit = validator().surfaces().support_at(Eigen::Vector2d(x, y), z - 1e-6, z + 1e-6);
  EXPECT_TRUE(hit.has_value()) << "no surface at " << x << ", " << y << ", " << z;
  return hit ? hit->surface : 0;
}

FootstepState stance(const FootPose& left, const FootPose& right, Foot next) {
  FootstepState s;
  s.left = left;
  s.right = right;
  s.left_surface = surface_at(left.x, left.y, left.z);
  s.right_surface = surface_at(right.x, right.y, right.z);
  s.next = next;
  return s;
}

/// The state after `moving` steps to `to` (on surface `surface`), the other foot next.
FootstepState step(const FootstepState& s, Foot moving, const FootPose& to, std::size_t surface) {
  FootstepState n = s;
  if (moving == Foot::Left) {
    n.left = to;
    n.left_surface = surface;
  } else {
    n.right = to;
    n.right_surface = surface;
  }
  n.next = other(moving);
  return n;
}
FootstepState step(const FootstepState& s, Foot moving, const FootPose& to) {
  return step(s, moving, to, surface_at(to.x, to.y, to.z));
}

/// The nominal stance width of the default set (its first primitive's dy).
double width() { return steps().steps.front().dy; }

/// A valid walk on open ground west of the crate: standing at (1.0, 2.5)
/// facing +x, left 0.2 ahead, right 0.2 past it, left beside it.
std::vector<FootstepState> valid_walk() {
  const double h = 0.5 * width();
  std::vector<FootstepState> plan{stance(pose(1.0, 2.5 + h, 0.0), pose(1.0, 2.5 - h, 0.0), Foot::Left)};
  plan.push_back(step(plan.back(), Foot::Left, pose(1.2, 2.5 + h, 0.0)));
  plan.push_back(step(plan.back(), Foot::Right, pose(1.4, 2.5 - h, 0.0)));
  plan.push_back(step(plan.back(), Foot::Left, pose(1.4, 2.5 + h, 0.0)));
  return plan;
}

/// Whether some violation of `rep` is at `step` and contains every one of `words`.
bool has_violation(const ValidationReport& rep, std::size_t at, const std::vector<std::string>& words) {
  for (const Violation& v : rep.violations) {
    if (v.step != at) continue;
    bool all = true;
    for (const std::string& w : words) all = all && v.what.find(w) != std::string::npos;
    if (all) return true;
  }
  return false;
}

/// No violation at any step but `at`.
void expect_only_at(const ValidationReport& rep, std::size_t at) {
  for (const Violation& v : rep.violations) EXPECT_EQ(v.step, at) << v.what;
}

std::size_t surface_named(const std::string& name) {
  const auto& all = validator().surfaces().surfaces();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].name == name) return i;
  ADD_FAILURE() << "no surface " << name;
  return 0;
}

/// Standing at (x, y) facing +x at the nominal width on the ground, `next` to move first.
FootstepState standing(double x, double y, Foot next = Foot::Left) {
  const double h = 0.5 * width();
  return stance(pose(x, y + h, 0.0), pose(x, y - h, 0.0), next);
}

std::string all_of(const ValidationReport& r) { return r.summary(); }

TEST(Validator, TheDefaultSetIsWhatTheseTestsAssume) {
  const StepLimits& l = steps().limits;
  EXPECT_NEAR(width(), 0.34, 1e-12);
  EXPECT_NEAR(l.max_length, 0.41, 1e-12);
  EXPECT_NEAR(l.min_width, 0.26, 1e-12);
  EXPECT_NEAR(l.max_width, 0.50, 1e-12);
  EXPECT_NEAR(l.max_step_up, 0.23, 1e-12);
  EXPECT_NEAR(l.foot_gap, 0.01, 1e-12);
}

TEST(Validator, AValidThreeStepWalkOnFlatGroundPasses) {
  const std::vector<FootstepState> plan = valid_walk();
  const ValidationReport r = validator().validate(plan);
  EXPECT_TRUE(r.ok) << all_of(r);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_EQ(r.steps, 3U);
  EXPECT_EQ(r.lifted, 4U);  // every stance, the start included
  EXPECT_GE(r.min_stability_margin, 0.02);
  // Cost from the definition: 3 steps of 0.2 plus 0.2 + 0.4 + 0.2 m of foot travel, flat.
  EXPECT_NEAR(plan_cost(steps(), plan), 3 * 0.2 + 0.8, 1e-12);
  // The mid-swing single-support poses lift too.
  ValidateOptions o;
  o.swing = true;
  const ValidationReport s = validate_plan(stairs(), atlas(), steps(), plan, o);
  EXPECT_TRUE(s.ok) << all_of(s);
  EXPECT_EQ(s.swing_lifted, 3U);
  // A plan of the start stance alone is valid (no steps), an empty one is not.
  const ValidationReport one = validator().validate({plan.front()});
  EXPECT_TRUE(one.ok) << all_of(one);
  EXPECT_EQ(one.lifted, 1U);
  EXPECT_EQ(plan_cost(steps(), {plan.front()}), 0.0);
  EXPECT_FALSE(validator().validate({}).ok);
}

TEST(Validator, UpOneTreadAndBackPassesAndCostsClimbAndDescent) {
  // Standing before the flight (toes 7 cm short of the first riser at x = 4),
  // the left foot onto tread 1 (x 4.0 .. 4.28, 0.15 high) and back.
  const std::size_t tread1 = surface_named("staircase 'flight' step 1");
  std::vector<FootstepState> plan{standing(3.8, 2.5)};
  const double h = 0.5 * width();
  plan.push_back(step(plan.back(), Foot::Left, pose(4.14, 2.5 + h, 0.15), tread1));
  plan.push_back(step(plan.back(), Foot::Right, pose(3.8, 2.5 - h, 0.0)));  // in place
  plan.push_back(step(plan.back(), Foot::Left, pose(3.8, 2.5 + h, 0.0)));
  const ValidationReport r = validator().validate(plan);
  EXPECT_TRUE(r.ok) << all_of(r);
  const double d = std::hypot(0.34, 0.15);
  const double expected = (0.2 + d + 1.0 * 0.15) + 0.2 + (0.2 + d + 0.5 * 0.15);
  EXPECT_NEAR(plan_cost(steps(), plan), expected, 1e-12);
}

TEST(Validator, CatchesAStepThatIsTooLong) {
  std::vector<FootstepState> plan{standing(1.0, 2.5)};
  plan.push_back(step(plan.back(), Foot::Left, pose(1.5, 2.5 + 0.5 * width(), 0.0)));
  const ValidationReport r = validator().validate(plan);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_violation(r, 1, {"step 1 (left foot): |dx| 0.5 > max_length 0.41"})) << all_of(r);
  expect_only_at(r, 1);
  // Backwards too, for the right foot (its limits are mirrored).
  std::vector<FootstepState> back{standing(1.0, 2.5, Foot::Right)};
  back.push_back(step(back.back(), Foot::Right, pose(0.55, 2.5 - 0.5 * width(), 0.0)));
  const ValidationReport rb = validator().validate(back);
  EXPECT_TRUE(has_violation(rb, 1, {"step 1 (right foot): |dx| 0.45 > max_length 0.41"})) << all_of(rb);
}

TEST(Validator, CatchesAStrideThatIsTooLongWithTheRise) {
  // Onto tread 1 (0.15 up) 0.40 ahead: |dx| passes max_length 0.41, the stride sqrt(0.4^2 + 0.15^2) = 0.427
  // does not (the trailing leg would reach back and down 0.43 m). 0.34 ahead (stride 0.372) passes.
  const std::size_t tread1 = surface_named("staircase 'flight' step 1");
  const double h = 0.5 * width();
  std::vector<FootstepState> far{standing(3.74, 2.5)};
  far.push_back(step(far.back(), Foot::Left, pose(4.14, 2.5 + h, 0.15), tread1));
  const ValidationReport r = validator().validate(far);
  EXPECT_TRUE(has_violation(r, 1, {"step 1 (left foot): stride sqrt(dx^2 + dz^2) 0.427", "> max_length 0.41"}))
      << all_of(r);
  expect_only_at(r, 1);
  std::vector<FootstepState> near{standing(3.8, 2.5)};
  near.push_back(step(near.back(), Foot::Left, pose(4.14, 2.5 + h, 0.15), tread1));
  EXPECT_TRUE(validator().validate(near).ok) << all_of(validator().validate(near));
}

TEST(Validator, CatchesASoleTurnedAcrossATread) {
  // The left foot onto tread 1 turned 1.2 rad from the flight (+x): it fits the 0.28 m tread turned, but
  // faces neither up nor down the stairs. Turned by pi (facing down the flight) it is not askew.
  const std::size_t tread1 = surface_named("staircase 'flight' step 1");
  const double h = 0.5 * width();
  FootstepState start = standing(3.8, 2.5);
  start.left = pose(3.8, 2.5 + h, 0.0, 0.3);
  std::vector<FootstepState> plan{start};
  plan.push_back(step(plan.back(), Foot::Left, pose(4.14, 2.5 + h, 0.15, 1.2), tread1));
  const ValidationReport r = validator().validate(plan);
  EXPECT_TRUE(has_violation(
      r, 1,
      {"on staircase 'flight' step 1 the sole is turned 1.2 rad", "from the flight's direction > max_rotation 0.45"}))
      << all_of(r);
}

TEST(Validator, CatchesWidthRotationAndHeightLimits) {
  const double h = 0.5 * width();
  // Too wide (right foot, to its right), too much turn (left), a step up two treads.
  std::vector<FootstepState> plan{standing(1.0, 2.5)};
  plan.push_back(step(plan.back(), Foot::Left, pose(1.2, 2.5 + h, 0.0)));
  plan.push_back(step(plan.back(), Foot::Right, pose(1.3, 2.5 + h - 0.55, 0.0)));
  const ValidationReport wide = validator().validate(plan);
  EXPECT_TRUE(has_violation(wide, 2, {"step 2 (right foot): dy 0.55 > max_width 0.5"})) << all_of(wide);

  std::vector<FootstepState> turn{standing(1.0, 2.5)};
  turn.push_back(step(turn.back(), Foot::Left, pose(1.1, 2.5 + h, 0.0, 0.6)));
  const ValidationReport rt = validator().validate(turn);
  EXPECT_TRUE(has_violation(rt, 1, {"step 1 (left foot): |dtheta| 0.6 > max_rotation 0.45"})) << all_of(rt);

  // Both feet on tread 1, the left foot onto tread 3 (0.30 higher, 0.56 ahead).
  const std::size_t t1 = surface_named("staircase 'flight' step 1");
  const std::size_t t3 = surface_named("staircase 'flight' step 3");
  FootstepState on1 = standing(3.0, 2.5);
  on1.left = pose(4.14, 2.5 + h, 0.15);
  on1.right = pose(4.14, 2.5 - h, 0.15);
  on1.left_surface = on1.right_surface = t1;
  const std::vector<FootstepState> up{on1, step(on1, Foot::Left, pose(4.70, 2.5 + h, 0.45), t3)};
  const ValidationReport ru = validator().validate(up);
  EXPECT_TRUE(ru.violations.empty() || has_violation(ru, 1, {"step up 0.3 > max_step_up 0.23"})) << all_of(ru);
  EXPECT_TRUE(has_violation(ru, 1, {"step up 0.3 > max_step_up 0.23"})) << all_of(ru);
  EXPECT_TRUE(has_violation(ru, 1, {"|dx| 0.56 > max_length"})) << all_of(ru);
  // And down again from there.
  const std::vector<FootstepState> down{up[1], step(up[1], Foot::Right, pose(4.70 - 0.56 - 0.56, 2.5 - h, 0.0))};
  const ValidationReport rd = validator().validate(down);
  EXPECT_TRUE(has_violation(rd, 1, {"step down 0.45 > max_step_down 0.23"})) << all_of(rd);
}

TEST(Validator, CatchesAStepOntoAStraddledStairEdge) {
  // The left sole centred on the first riser (x = 4): half on the ground,
  // half on tread 1, at tread 1's height.
  const std::size_t tread1 = surface_named("staircase 'flight' step 1");
  std::vector<FootstepState> plan{standing(3.8, 2.5)};
  plan.push_back(step(plan.back(), Foot::Left, pose(4.0, 2.5 + 0.5 * width(), 0.15), tread1));
  const ValidationReport r = validator().validate(plan);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_violation(r, 1, {"step 1 (left foot)", "not fully on staircase 'flight' step 1", "2 of 4 corners"}))
      << all_of(r);
  EXPECT_TRUE(has_violation(r, 1, {"unsupported"})) << all_of(r);
  expect_only_at(r, 1);
  // Straddling treads 1 and 2 (edge at x = 4.28) from tread 1.
  FootstepState on1 = plan[0];
  const double h = 0.5 * width();
  on1.left = pose(4.14, 2.5 + h, 0.15);
  on1.right = pose(4.14, 2.5 - h, 0.15);
  on1.left_surface = on1.right_surface = tread1;
  const std::size_t tread2 = surface_named("staircase 'flight' step 2");
  const ValidationReport r2 = validator().validate({on1, step(on1, Foot::Left, pose(4.28, 2.5 + h, 0.30), tread2)});
  EXPECT_TRUE(has_violation(r2, 1, {"not fully on staircase 'flight' step 2"})) << all_of(r2);
  EXPECT_TRUE(has_violation(r2, 1, {"unsupported"})) << all_of(r2);
  // On tread 1 but at the wrong height.
  const ValidationReport r3 =
      validator().validate({plan[0], step(plan[0], Foot::Left, pose(4.14, 2.5 + h, 0.10), tread1)});
  EXPECT_TRUE(has_violation(r3, 1, {"z 0.1 is not the height 0.15 of its surface staircase 'flight' step 1"}))
      << all_of(r3);
  // Off the ground's edge (x < 0).
  const ValidationReport r4 = validator().validate({standing(0.05, 2.5)});
  EXPECT_TRUE(has_violation(r4, 0, {"start stance (left foot)", "not fully on ground"})) << all_of(r4);
  EXPECT_TRUE(has_violation(r4, 0, {"start stance (right foot)", "not fully on ground"})) << all_of(r4);
}

TEST(Validator, CatchesTheWrongFootMovingAndFeetThatDoNotAlternate) {
  const double h = 0.5 * width();
  const FootstepState start = standing(1.0, 2.5, Foot::Left);
  // The right foot moves although the start names the left as next.
  FootstepState wrong = start;
  wrong.right = pose(1.2, 2.5 - h, 0.0);
  wrong.next = Foot::Left;
  const ValidationReport r = validator().validate({start, wrong});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_violation(r, 1,
                            {"step 1 (right foot): the right foot moved (by 0.2 m, 0 rad) but state 0 names the left "
                             "foot as the next to move"}))
      << all_of(r);
  EXPECT_TRUE(has_violation(r, 1, {"step 1 (left foot): next is the left foot again"})) << all_of(r);
  // Both feet move at once.
  FootstepState both = step(start, Foot::Left, pose(1.2, 2.5 + h, 0.0));
  both.right = pose(1.1, 2.5 - h, 0.0);
  EXPECT_TRUE(has_violation(validator().validate({start, both}), 1, {"the right foot moved (by 0.1 m"}));
  // The left foot steps correctly but `next` stays left.
  FootstepState same = step(start, Foot::Left, pose(1.2, 2.5 + h, 0.0));
  same.next = Foot::Left;
  const ValidationReport rs = validator().validate({start, same});
  EXPECT_TRUE(has_violation(rs, 1, {"step 1 (left foot): next is the left foot again"})) << all_of(rs);
  // A stance foot whose surface index changes under it.
  FootstepState surf = step(start, Foot::Left, pose(1.2, 2.5 + h, 0.0));
  surf.right_surface = surface_named("box 'crate'");
  EXPECT_TRUE(has_violation(validator().validate({start, surf}), 1, {"surface changed"}));
}

TEST(Validator, CatchesOverlappingFeet) {
  const double h = 0.5 * width();
  // The left sole 0.07 m beside the right one: the 0.13 m wide soles overlap.
  std::vector<FootstepState> plan{standing(1.0, 2.5)};
  plan.push_back(step(plan.back(), Foot::Left, pose(1.1, 2.5 - h + 0.07, 0.0)));
  const ValidationReport r = validator().validate(plan);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_violation(r, 1, {"step 1 (left foot): soles 0 m apart < foot_gap 0.01 (they overlap)"})) << all_of(r);
  EXPECT_TRUE(has_violation(r, 1, {"dy 0.07 < min_width 0.26"})) << all_of(r);
  // Crossed over: the left foot to the right of the right one, clear of it.
  std::vector<FootstepState> crossed{standing(1.0, 2.5)};
  crossed.push_back(step(crossed.back(), Foot::Left, pose(1.0, 2.5 - h - 0.3, 0.0)));
  const ValidationReport rc = validator().validate(crossed);
  EXPECT_TRUE(has_violation(rc, 1, {"dy -0.3 < min_width 0.26"})) << all_of(rc);
  // A start stance with the feet overlapping.
  const ValidationReport r0 = validator().validate({stance(pose(1.0, 2.55, 0.0), pose(1.0, 2.45, 0.0), Foot::Left)});
  EXPECT_TRUE(has_violation(r0, 0, {"start stance (right foot): soles 0 m apart", "(they overlap)"})) << all_of(r0);
  EXPECT_TRUE(has_violation(r0, 0, {"dy 0.1 < min_width 0.26"})) << all_of(r0);
}

TEST(Validator, PolygonDistance) {
  const std::vector<Eigen::Vector2d> a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto shifted = [&a](double dx, double dy) {
    std::vector<Eigen::Vector2d> b = a;
    for (Eigen::Vector2d& p : b) p += Eigen::Vector2d(dx, dy);
    return b;
  };
  EXPECT_EQ(convex_polygon_distance(a, shifted(0.5, 0.5)), 0.0);  // overlap
  EXPECT_EQ(convex_polygon_distance(a, shifted(0.2, 0.2)), 0.0);  // overlap
  EXPECT_NEAR(convex_polygon_distance(a, shifted(1.5, 0.0)), 0.5, 1e-12);
  EXPECT_NEAR(convex_polygon_distance(a, shifted(1.3, 1.4)), std::hypot(0.3, 0.4), 1e-12);  // corner to corner
  EXPECT_NEAR(convex_polygon_distance(a, shifted(0.5, -1.25)), 0.25, 1e-12);                // edge to edge
  EXPECT_NEAR(convex_polygon_distance(a, shifted(1.0, 0.0)), 0.0, 1e-12);                   // touching
  // Clockwise input and a diamond reaching into the square's edge region.
  const std::vector<Eigen::Vector2d> diamond = {{2.0, 0.5}, {1.5, 1.0}, {1.2, 0.5}, {1.5, 0.0}};
  EXPECT_NEAR(convex_polygon_distance(a, diamond), 0.2, 1e-12);
}

TEST(Validator, CatchesAStanceWhoseBodyHitsTheCrate) {
  // The crate of scenes/stairs.yaml: x 1.6 .. 2.4, y 0.8 .. 1.6, 0.8 m high.
  // Walking towards its west face at y = 1.2: the last stance has the right
  // toes 5 cm short of it. The soles are on free ground (Q holds), but the
  // lifted robot's arms reach into the crate.
  std::vector<FootstepState> plan{standing(1.0, 1.2)};
  const double h = 0.5 * width();
  plan.push_back(step(plan.back(), Foot::Left, pose(1.2, 1.2 + h, 0.0)));
  plan.push_back(step(plan.back(), Foot::Right, pose(1.6 - 0.05 - 0.1315, 1.2 - h, 0.0)));
  plan.push_back(step(plan.back(), Foot::Left, pose(1.6 - 0.05 - 0.1315, 1.2 + h, 0.0)));
  const ValidationReport r = validator().validate(plan);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_violation(r, 3, {"step 3: the stance", "does not lift", "world collision", "box 'crate'"}))
      << all_of(r);
  for (const Violation& v : r.violations) {
    EXPECT_NE(v.what.find("does not lift"), std::string::npos) << "only the lift fails: " << v.what;
    EXPECT_GE(v.step, 2U) << v.what;
  }
  EXPECT_GE(r.lifted, 2U);
  // Without lifting, the same plan satisfies Q.
  ValidateOptions q_only;
  q_only.lift = false;
  const ValidationReport q = validate_plan(stairs(), atlas(), steps(), plan, q_only);
  EXPECT_TRUE(q.ok) << all_of(q);
  EXPECT_EQ(q.lifted, 0U);
}

}  // namespace
}  // namespace mrmha::footstep
