// The rules of a scene beyond single values (docs/scenes.md, "Rules"):
// overlaps between elements, goals and start region on support surfaces,
// names; the same rules for scenes built in code (std::invalid_argument),
// enforced by every consumer before anything reaches FCL.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"
#include "mrmha/world/svg.h"
#include "mrmha/world/voxel_grid.h"

#include "support/test_constants.h"
#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::join;
using test::make_box;
using test::parse_error;
using test::validation_error;

using mrmha::test::kNaN;

std::string deck_and(const std::string& more) {
  return join({"version: 1",                                                  // 1
               "ground: {min: [-5, -5], max: [5, 5]}",                        // 2
               "platforms:",                                                  // 3
               "  - {name: deck, size: [2, 2], pose: {x: 3, y: 0, z: 1.0}}",  // 4: x 2..4, slab z 0.8..1.0
               more});                                                        // 5...
}

TEST(SceneRules, PlatformsMayTouchButNotOverlap) {
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 4, y: 0, z: 1.1}}")),
            "bad.yaml:5: platform 'second' slab overlaps platform 'deck' slab (line 4) by more than 1 mm");
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 3, y: 0, z: 1.0}}")),
            "bad.yaml:5: platform 'second' slab overlaps platform 'deck' slab (line 4) by more than 1 mm");
  // Touching edges, an overlap within the 1 mm tolerance, one platform above the other.
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 5, y: 0, z: 1.0}}")), "<no error>");
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 4.9995, y: 0, z: 1.0}}")), "<no error>");
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 4.998, y: 0, z: 1.0}}")),
            "bad.yaml:5: platform 'second' slab overlaps platform 'deck' slab (line 4) by more than 1 mm");
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 3, y: 0, z: 2.2}}")), "<no error>");
  // Turned by 45 degrees, the corner reaches into the deck.
  EXPECT_EQ(parse_error(deck_and("  - {name: second, size: [2, 2], pose: {x: 5.3, y: 0, z: 1.0, yaw: 0.785398}}")),
            "bad.yaml:5: platform 'second' slab overlaps platform 'deck' slab (line 4) by more than 1 mm");
}

TEST(SceneRules, StaircaseMayEndAnywhereButNotCutIntoAPlatform) {
  const std::string head = "staircases:";
  // 4 treads of rise 0.25 from x = 1: the fourth (x 1.9..2.2, solid up to 1.0) cuts into the deck's slab.
  EXPECT_EQ(
      parse_error(deck_and(head + "\n  - {name: up, steps: 4, rise: 0.25, run: 0.3, width: 1, pose: {x: 1, y: 0}}")),
      "bad.yaml:6: staircase 'up' step 4 overlaps platform 'deck' slab (line 4) by more than 1 mm");
  // Rise 0.2 from x = 0.8: the flight ends at the deck's edge and climbs (4 + 1) * 0.2 onto it.
  EXPECT_EQ(
      parse_error(deck_and(head + "\n  - {name: up, steps: 4, rise: 0.2, run: 0.3, width: 1, pose: {x: 0.8, y: 0}}")),
      "<no error>");
  // A flight that ends in the air is allowed.
  EXPECT_EQ(
      parse_error(deck_and(head + "\n  - {name: up, steps: 4, rise: 0.2, run: 0.3, width: 1, pose: {x: -3, y: 0}}")),
      "<no error>");
  // Two flights through each other.
  EXPECT_EQ(parse_error(deck_and(
                head + "\n  - {name: a, steps: 4, rise: 0.2, run: 0.3, width: 1, pose: {x: -3, y: 0}}" +
                "\n  - {name: b, steps: 4, rise: 0.2, run: 0.3, width: 1, pose: {x: -2, y: -1, yaw: 1.5708}}")),
            "bad.yaml:7: staircase 'b' step 2 overlaps staircase 'a' step 2 (line 6) by more than 1 mm");
}

TEST(SceneRules, LaddersHandrailsObstaclesAndGround) {
  // A ladder whose top rung pokes into the slab.
  EXPECT_EQ(
      parse_error(deck_and("ladders:\n  - {name: lad, rungs: 3, spacing: 0.3, width: 0.5, pose: {x: 1.99, y: 0}}")),
      "bad.yaml:6: ladder 'lad' rung 3 overlaps platform 'deck' slab (line 4) by more than 1 mm");
  // 0.15 m in front of the edge it is fine (and reaches the deck).
  EXPECT_EQ(
      parse_error(deck_and("ladders:\n  - {name: lad, rungs: 3, spacing: 0.3, width: 0.5, pose: {x: 1.85, y: 0}}")),
      "<no error>");
  // Guard rail posts starting inside the slab.
  EXPECT_EQ(parse_error(deck_and("handrails:\n  - {name: h, from: [2.5, -0.9, 0.9], to: [2.5, 0.9, 0.9]}")),
            "bad.yaml:6: handrail 'h' post 1 overlaps platform 'deck' slab (line 4) by more than 1 mm");
  EXPECT_EQ(parse_error(deck_and("handrails:\n  - {name: h, from: [2.5, -0.9, 1.0], to: [2.5, 0.9, 1.0]}")),
            "<no error>");
  // A cylinder (exact FCL test) through the slab; a box sunk into the ground.
  EXPECT_EQ(parse_error(deck_and(
                "obstacles:\n  - {name: tank, shape: cylinder, radius: 0.3, length: 2, pose: {x: 2, y: 0, z: 1}}")),
            "bad.yaml:6: obstacle 'tank' overlaps platform 'deck' slab (line 4) by more than 1 mm");
  EXPECT_EQ(parse_error(deck_and(
                "obstacles:\n  - {name: tank, shape: cylinder, radius: 0.3, length: 0.8, pose: {x: 2, y: 0, z: 0.4}}")),
            "<no error>");
  EXPECT_EQ(parse_error(deck_and("boxes:\n  - {name: b, size: [1, 1, 1], pose: {x: 0, y: 0, z: 0.4}}")),
            "bad.yaml:6: box 'b' overlaps ground (line 2) by more than 1 mm");
  // Clutter may pile up: boxes and obstacles through each other.
  EXPECT_EQ(parse_error(deck_and(
                "boxes:\n  - {name: b, size: [1, 1, 1], pose: {x: 0, y: 0, z: 0.5}}\n"
                "  - {name: c, size: [1, 1, 1], pose: {x: 0.5, y: 0, z: 0.5, yaw: 0.3}}\n"
                "obstacles:\n  - {name: o, shape: cylinder, radius: 0.2, length: 1, pose: {x: 0, y: 0.5, z: 0.5}}")),
            "<no error>");
  // A low passage wall through a box.
  EXPECT_EQ(parse_error(deck_and(
                "boxes:\n  - {name: b, size: [1, 1, 1], pose: {x: -2, y: 0, z: 0.5}}\n"
                "low_passages:\n  - {name: duct, length: 1, width: 0.8, clearance: 0.7, pose: {x: -2, y: 0.9}}")),
            "bad.yaml:8: low passage 'duct' ceiling overlaps box 'b' (line 6) by more than 1 mm");
}

TEST(SceneRules, GoalsAndStartOnSurfaces) {
  EXPECT_EQ(parse_error(deck_and("goals:\n  - {name: g, pose: {x: 3, y: 0, z: 1.0}}")), "<no error>");
  EXPECT_EQ(parse_error(deck_and("goals:\n  - {name: g, pose: {x: 3, y: 0, z: 1.5}}")),
            "bad.yaml:6: goal 'g' at (3, 0, 1.5) is not on a free support surface (ground, box top, platform or stair "
            "tread at that height)");
  // Under the deck (its underside 0.8 m up): no room to stand for the planners' walk field.
  EXPECT_EQ(parse_error(deck_and("goals:\n  - {name: g, pose: {x: 3, y: 0, z: 0.0}}")),
            "bad.yaml:6: goal 'g' at (3, 0, 0) has no room to stand: platform 'deck' slab is less than 1 m above it "
            "or within 0.25 m of it above knee height 0.25 m");
  EXPECT_EQ(parse_error(deck_and("boxes:\n  - {name: b, size: [1, 1, 1], pose: {x: 0, y: 0, z: 0.5}}\n"
                                 "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}}")),
            "bad.yaml:8: goal 'g' at (0, 0, 0) is not on a free support surface (ground, box top, platform or stair "
            "tread at that height)");
  EXPECT_EQ(parse_error(deck_and("boxes:\n  - {name: b, size: [1, 1, 1], pose: {x: 0, y: 0, z: 0.5}}\n"
                                 "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 1}}")),
            "<no error>");
  EXPECT_EQ(parse_error(deck_and("start: {min: [-4, -4], max: [4, 4]}")), "<no error>");
  EXPECT_EQ(parse_error(deck_and("start: {min: [-4, -4], max: [6, 4]}")),
            "bad.yaml:5: start: the point (6, -4, 0) of the region is not over a support surface at height 0");
  EXPECT_EQ(parse_error(deck_and("start: {min: [-4, -4], max: [-4, 4]}")),
            "bad.yaml:5: start: min must be below max in x and in y");
}

// --- scenes built in code ---

Scene one_box(const Box& b) {
  Scene s;
  s.name = "code";
  s.boxes.push_back(b);
  return s;
}

TEST(SceneRules, CodeBuiltScenesAreChecked) {
  Box b = make_box("b", {0, 0, 0.5}, {1, 1, 1});
  EXPECT_EQ(validation_error(one_box(b)), "<no error>");
  b.pose.x = kNaN;
  EXPECT_EQ(validation_error(one_box(b)), "scene 'code': box 'b': pose.x must be finite, got nan");
  b = make_box("b", {0, 0, 0.5}, {1, -1, 1});
  EXPECT_EQ(validation_error(one_box(b)), "scene 'code': box 'b': size[1] must be > 0, got -1");
  b = make_box("", {0, 0, 0.5}, {1, 1, std::numeric_limits<double>::infinity()});
  EXPECT_EQ(validation_error(one_box(b)), "scene 'code': boxes[0]: size[2] must be finite, got inf");

  Scene s;
  Platform p;
  p.name = "p";
  p.size = {2, 2};
  p.pose.z = 1;
  p.pose.roll = 0.1;
  s.platforms.push_back(p);
  EXPECT_EQ(validation_error(s), "scene: platform 'p': only boxes and obstacles may have roll or pitch");
  s.platforms[0].pose.roll = 0;
  s.platforms[0].name.clear();
  EXPECT_EQ(validation_error(s), "scene: platforms[0]: a platform needs a name");
  s.platforms[0].name = "p";
  s.boxes.push_back(make_box("p", {5, 5, 0.5}, {1, 1, 1}));
  EXPECT_EQ(validation_error(s), "scene: platform 'p': duplicate name 'p' (used twice)");
  s.boxes.clear();

  Staircase st;
  st.name = "st";
  st.steps = 0;
  st.rise = 0.2;
  st.run = 0.3;
  st.width = 1;
  s.staircases.push_back(st);
  EXPECT_EQ(validation_error(s), "scene: staircase 'st': steps must be an integer from 1 to 1000, got 0");
  s.staircases[0].steps = 3;
  s.staircases[0].pose.x = -5;
  EXPECT_EQ(validation_error(s), "<no error>");

  Ladder l;
  l.name = "l";
  l.rungs = 4;
  l.incline = kNaN;
  l.pose.x = 5;
  s.ladders.push_back(l);
  EXPECT_EQ(validation_error(s), "scene: ladder 'l': incline must be finite, got nan");
  s.ladders[0].incline = 0;
  s.ladders[0].rails.depth = -0.01;
  EXPECT_EQ(validation_error(s), "scene: ladder 'l': rails.depth must be > 0, got -0.01");
  s.ladders[0].rails.enabled = false;  // the rails' sizes do not matter then
  EXPECT_EQ(validation_error(s), "<no error>");

  Obstacle o;
  o.name = "o";
  o.shape = ObstacleShape::Cylinder;
  o.radius = 0.2;
  o.length = 0;
  o.pose.x = -5;
  o.pose.y = 5;
  s.obstacles.push_back(o);
  EXPECT_EQ(validation_error(s), "scene: obstacle 'o': length must be > 0, got 0");
  s.obstacles[0].length = 1;
  s.obstacles[0].pose.z = 0.5;

  Goal g;
  g.name = "g";
  g.pose.z = 1;
  s.goals.push_back(g);
  EXPECT_EQ(validation_error(s), "<no error>");
  s.goals[0].pose.z = 1.2;
  EXPECT_EQ(validation_error(s),
            "scene: goal 'g' at (0, 0, 1.2) is not on a free support surface (ground, box top, platform or stair tread "
            "at that height)");
  s.goals[0].pose.z = 1;
  s.goals[0].tolerance_xy = 0;
  EXPECT_EQ(validation_error(s), "scene: goal 'g': tolerance.xy must be > 0, got 0");
}

TEST(SceneRules, EveryConsumerValidates) {
  Box b = make_box("b", {0, 0, 0.5}, {1, 1, 1});
  b.size.x() = -1.0;  // FCL would report "no collision" for this box
  const Scene bad = one_box(b);
  const std::string message = "scene 'code': box 'b': size[0] must be > 0, got -1";
  auto expect_message = [&](auto&& f) {
    try {
      f();
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(e.what(), message);
    }
  };
  expect_message([&] { const CollisionWorld w(bad); });
  expect_message([&] { const SupportSurfaces s(bad); });
  expect_message([&] { (void)make_voxel_grid(bad, 0.1); });
  expect_message([&] { (void)render_svg(bad); });
  b.size.x() = 1.0;
  b.pose.yaw = kNaN;  // FCL would report "no collision" and abort in distance()
  const Scene nan_pose = one_box(b);
  EXPECT_THROW(const CollisionWorld w(nan_pose), std::invalid_argument);
}

TEST(SceneRules, EmptySceneInCodeIsAnEmptyWorld) {
  const Scene s;
  EXPECT_EQ(validation_error(s), "<no error>");
  const CollisionWorld w(s);
  EXPECT_EQ(w.object_count(), 0u);
  EXPECT_TRUE(w.bounds().isEmpty());
}

// Damaged files (characters deleted, duplicated or replaced, seeded) give a
// SceneError or a scene, never a crash or another exception.
TEST(SceneRules, DamagedFilesNeverCrash) {
  const std::string base = deck_and(
      "staircases:\n  - {name: up, steps: 4, rise: 0.2, run: 0.3, width: 1, pose: {x: 0.8, y: 0}}\n"
      "ladders:\n  - {name: lad, rungs: 3, spacing: 0.3, width: 0.5, pose: {x: 1.85, y: -0.85}}\n"
      "goals:\n  - {name: g, pose: {x: 3, y: 0, z: 1.0}}");
  ASSERT_EQ(parse_error(base), "<no error>");
  std::mt19937_64 rng(7);
  const std::string alphabet = " :-[]{},.#\n0123456789abcnex-";
  int errors = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0: t.erase(at, 1); break;
        case 1: t.insert(at, 1, t[at]); break;
        default: t[at] = alphabet[rng() % alphabet.size()]; break;
      }
    }
    try {
      (void)parse_scene_text(t, "damaged.yaml");
    } catch (const SceneError& ex) {
      ++errors;
      EXPECT_EQ(std::string(ex.what()).rfind("damaged.yaml:", 0), 0u) << ex.what();
    }
  }
  EXPECT_GT(errors, 500);
}

}  // namespace
}  // namespace mrmha::world
