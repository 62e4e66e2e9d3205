// HeadingField (heading_field.h): the heading-aware field over (x, y, heading) with the body's footprint per
// heading, on a synthetic dead-end corridor: a turn in place is impossible in a narrow one and possible in a
// wide one, and facing away from the goal's heading costs more than facing along it.

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mrmha/heuristics/heading_field.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

#include "world/world_test_support.h"

namespace mrmha::heuristics {
namespace {

constexpr double kNoWay = std::numeric_limits<double>::infinity();

/// Ground 10 x 4; a corridor `width` wide (clear between its 2 m walls) along x from a closed end at x = 2 to an
/// open end at x = 8, centred on y = 2; the open floor east of it (x 8..10) is 4 m across.
world::Scene corridor(double width) {
  world::Scene s;
  s.name = "corridor";
  world::Ground g;
  g.min = Eigen::Vector2d(0.0, 0.0);
  g.max = Eigen::Vector2d(10.0, 4.0);
  s.ground = g;
  const double half = 0.5 * width + 0.1;
  s.boxes.push_back(
      world::test::make_box("south", Eigen::Vector3d(5.0, 2.0 - half, 1.0), Eigen::Vector3d(6.0, 0.2, 2.0)));
  s.boxes.push_back(
      world::test::make_box("north", Eigen::Vector3d(5.0, 2.0 + half, 1.0), Eigen::Vector3d(6.0, 0.2, 2.0)));
  s.boxes.push_back(
      world::test::make_box("end", Eigen::Vector3d(1.9, 2.0, 1.0), Eigen::Vector3d(0.2, width + 0.4, 2.0)));
  return s;
}

/// Atlas's footprint, about (docs/footsteps.md): body box 0.9 x 0.82 m from the knees up, sway 0.13 m.
HeadingFieldOptions atlas_like() {
  HeadingFieldOptions o;
  o.body_min = Eigen::Vector3d(-0.45, -0.41, 0.5);
  o.body_max = Eigen::Vector3d(0.45, 0.41, 1.9);
  o.sway = 0.13;
  o.legs_min = Eigen::Vector2d(-0.13, -0.25);
  o.legs_max = Eigen::Vector2d(0.13, 0.25);
  return o;
}

TEST(HeadingField, TurningInPlaceNeedsRoomAndFacingBackCostsMore) {
  const HeadingFieldOptions o = atlas_like();
  const Eigen::Vector3d goal(4.0, 2.0, 0.0);  // in the corridor, facing east (out of it)
  const world::Scene narrow_scene = corridor(1.3);
  const world::Scene wide_scene = corridor(2.2);
  const world::SupportSurfaces narrow_surfaces(narrow_scene);
  const world::SupportSurfaces wide_surfaces(wide_scene);
  const HeadingField narrow(narrow_scene, narrow_surfaces, goal, 0.0, o);
  const HeadingField wide(wide_scene, wide_surfaces, goal, 0.0, o);
  const int h = o.headings;
  int gx = 0;
  int gy = 0;
  ASSERT_TRUE(narrow.cell(4.0, 2.0, gx, gy));
  // 1.3 m: the body (1.08 m across with its sway, 0.9 m deep) fits facing along the corridor or across it, not at
  // 45 degrees (1.4 m): no turn in place. 2.2 m: every heading fits.
  EXPECT_TRUE(narrow.free(gx, gy, 0));
  EXPECT_TRUE(narrow.free(gx, gy, h / 2));
  EXPECT_FALSE(narrow.free(gx, gy, h / 8));
  for (int k = 0; k < h; ++k) EXPECT_TRUE(wide.free(gx, gy, k)) << "heading " << k;
  EXPECT_EQ(narrow.node(gx, gy, 0), 0.0);
  EXPECT_NEAR(narrow.at(4.0, 2.0, 0.0), 0.0, 1e-9);

  // Facing back (west) at the goal's point: in the wide corridor a half turn in place, in the narrow one the way
  // out backwards, a turn on the open floor and back in backwards.
  const double back_wide = wide.node(gx, gy, h / 2);
  const double back_narrow = narrow.node(gx, gy, h / 2);
  EXPECT_NEAR(back_wide, o.turn * std::numbers::pi, 0.3);
  EXPECT_LT(back_narrow, kNoWay);
  EXPECT_GT(back_narrow, back_wide + 10.0);
  EXPECT_GT(back_narrow, 2.0 * o.backward * (8.0 - 4.0));  // out and back in, both backwards

  // 1 m east of the goal: facing east the robot backs 1 m (the last 0.25 m, within the goal's tolerance, priced as
  // the seeds are: forward x distance); facing west it walks forwards but must turn round.
  for (const HeadingField* f : {&narrow, &wide}) {
    const double east = f->at(5.0, 2.0, 0.0);
    const double west = f->at(5.0, 2.0, std::numbers::pi);
    EXPECT_GT(east, o.backward * 0.75 + o.forward * 0.2);
    EXPECT_LT(east, o.backward * 1.0 + 0.1);
    EXPECT_GT(west, east);
  }
  // Walking in forwards from the open floor is cheaper than backing in: facing west at the corridor's mouth
  // (the goal facing west would be reached forwards) versus facing east there.
  const HeadingField west_goal(narrow_scene, narrow_surfaces, goal, std::numbers::pi, o);
  EXPECT_LT(west_goal.at(8.5, 2.0, std::numbers::pi), west_goal.at(8.5, 2.0, 0.0));
  EXPECT_NEAR(west_goal.at(8.5, 2.0, std::numbers::pi), o.forward * 4.5, 0.3);
  // Off the floor (inside the end wall, beyond the ground) nothing.
  EXPECT_FALSE(narrow.covers(Eigen::Vector3d(4.0, 2.0, 1.0)));
  EXPECT_TRUE(narrow.covers(Eigen::Vector3d(4.0, 2.0, 0.0)));
  EXPECT_EQ(narrow.at(1.9, 2.0, 0.0), kNoWay);
  EXPECT_LT(narrow.memory_bytes(), std::size_t{2} << 20);
}

TEST(HeadingField, RejectsBadOptions) {
  const world::Scene scene = corridor(1.3);
  const world::SupportSurfaces surfaces(scene);
  HeadingFieldOptions o = atlas_like();
  o.headings = 40;
  EXPECT_THROW(HeadingField(scene, surfaces, Eigen::Vector3d(4.0, 2.0, 0.0), 0.0, o), std::invalid_argument);
  o = atlas_like();
  o.resolution = 0.0;
  EXPECT_THROW(HeadingField(scene, surfaces, Eigen::Vector3d(4.0, 2.0, 0.0), 0.0, o), std::invalid_argument);
  EXPECT_THROW(HeadingField(scene, surfaces, Eigen::Vector3d(40.0, 2.0, 0.0), 0.0, atlas_like()),
               std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::heuristics
