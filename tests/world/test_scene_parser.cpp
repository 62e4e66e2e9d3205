// The YAML scene format: the base scene parses into the values written, and
// every kind of malformed input is a SceneError "FILE:LINE: what is wrong",
// never a crash.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/world/scene.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::join;
using test::parse_error;

// Line numbers matter: the error tests below refer to them.
const std::vector<std::string> kBase = {
    "version: 1",                                                          // 1
    "name: small",                                                         // 2
    "ground: {min: [0, 0], max: [10, 8]}",                                 // 3
    "platforms:",                                                          // 4
    "  - name: deck",                                                      // 5
    "    size: [3, 2]",                                                    // 6
    "    pose: {x: 7, y: 5, z: 1.0}",                                      // 7
    "staircases:",                                                         // 8
    "  - name: up",                                                        // 9
    "    steps: 4",                                                        // 10
    "    rise: 0.2",                                                       // 11
    "    run: 0.3",                                                        // 12
    "    width: 1.0",                                                      // 13
    "    pose: {x: 4.3, y: 5, yaw: 0}",                                    // 14
    "ladders:",                                                            // 15
    "  - name: lad",                                                       // 16
    "    rungs: 3",                                                        // 17
    "    spacing: 0.3",                                                    // 18
    "    width: 0.5",                                                      // 19
    "    pose: {x: 7, y: 3.8, yaw: 1.5707963267948966}",                   // 20
    "boxes:",                                                              // 21
    "  - {name: crate, size: [1, 1, 1], pose: {x: 1.5, y: 1.5, z: 0.5}}",  // 22
    "goals:",                                                              // 23
    "  - {name: top, pose: {x: 7, y: 5, z: 1.0}}",                         // 24
    "start: {min: [0.5, 0.5], max: [3, 3]}",                               // 25
};

/// kBase with line n (from 1) replaced.
std::string with_line(std::size_t n, const std::string& text) {
  std::vector<std::string> l = kBase;
  l.at(n - 1) = text;
  return join(l);
}

/// kBase with `text` inserted before line n.
std::string insert_line(std::size_t n, const std::string& text) {
  std::vector<std::string> l = kBase;
  l.insert(l.begin() + static_cast<std::ptrdiff_t>(n - 1), text);
  return join(l);
}

std::string error_at(std::size_t n, const std::string& text) { return parse_error(with_line(n, text)); }

/// A scene text and the exact message parsing it must give.
struct ErrorCase {
  std::string text;
  std::string message;
};

/// Every case gives its message.
void expect_errors(const std::vector<ErrorCase>& cases) {
  for (const ErrorCase& c : cases) EXPECT_EQ(parse_error(c.text), c.message) << c.text;
}

/// kBase with lines first, first + 1, ... replaced by `texts`.
std::string with_lines(std::size_t first, const std::vector<std::string>& texts) {
  std::vector<std::string> l = kBase;
  for (std::size_t i = 0; i < texts.size(); ++i) l.at(first - 1 + i) = texts[i];
  return join(l);
}

TEST(SceneParser, BaseSceneParses) {
  const Scene s = parse_scene_text(join(kBase), "base.yaml");
  EXPECT_EQ(s.file, "base.yaml");
  EXPECT_EQ(s.name, "small");
  ASSERT_TRUE(s.ground.has_value());
  EXPECT_DOUBLE_EQ(s.ground->z, 0.0);
  EXPECT_DOUBLE_EQ(s.ground->thickness, 0.1);
  EXPECT_DOUBLE_EQ(s.ground->max.x(), 10.0);
  EXPECT_EQ(s.ground->line, 3u);
  ASSERT_EQ(s.platforms.size(), 1u);
  EXPECT_EQ(s.platforms[0].name, "deck");
  EXPECT_EQ(s.platforms[0].line, 5u);
  EXPECT_DOUBLE_EQ(s.platforms[0].top(), 1.0);
  EXPECT_DOUBLE_EQ(s.platforms[0].thickness, 0.2);
  EXPECT_DOUBLE_EQ(s.platforms[0].leg_size, 0.0);
  ASSERT_EQ(s.staircases.size(), 1u);
  const Staircase& st = s.staircases[0];
  EXPECT_EQ(st.steps, 4);
  EXPECT_DOUBLE_EQ(st.rise, 0.2);
  EXPECT_DOUBLE_EQ(st.run, 0.3);
  EXPECT_DOUBLE_EQ(st.width, 1.0);
  EXPECT_DOUBLE_EQ(st.pose.x, 4.3);
  EXPECT_DOUBLE_EQ(st.pose.z, 0.0);
  EXPECT_DOUBLE_EQ(st.climb(), 1.0);
  EXPECT_DOUBLE_EQ(st.tread, 0.0);
  EXPECT_EQ(st.handrails, StairHandrails::None);
  ASSERT_EQ(s.ladders.size(), 1u);
  const Ladder& l = s.ladders[0];
  EXPECT_EQ(l.rungs, 3);
  EXPECT_DOUBLE_EQ(l.first_rung, 0.3);  // defaults to the spacing
  EXPECT_DOUBLE_EQ(l.rung_radius, 0.02);
  EXPECT_DOUBLE_EQ(l.top_rung_height(), 0.9);
  EXPECT_TRUE(l.rails.enabled);
  ASSERT_EQ(s.boxes.size(), 1u);
  EXPECT_EQ(s.boxes[0].line, 22u);
  ASSERT_EQ(s.goals.size(), 1u);
  EXPECT_EQ(s.goals[0].name, "top");
  EXPECT_DOUBLE_EQ(s.goals[0].tolerance_xy, 0.25);
  ASSERT_TRUE(s.start.has_value());
  EXPECT_EQ(s.start->name, "start");
  EXPECT_DOUBLE_EQ(s.start->max.y(), 3.0);
  EXPECT_EQ(s.find("deck")->kind, ElementKind::Platform);
  EXPECT_FALSE(s.find("nothing").has_value());
  EXPECT_NE(s.find_goal("top"), nullptr);
  EXPECT_EQ(s.elements().size(), 5u);
  EXPECT_EQ(s.describe(*s.find("crate")), "box 'crate'");
}

TEST(SceneParser, AllKeysAndDefaults) {
  const std::string text = join({
      "version: 1",
      "ground: {min: [-5, -5], max: [5, 5], z: 0.0, thickness: 0.2}",
      "boxes:",
      "  - {size: [1, 1, 1], pose: {x: 2, y: 2, z: 0.5, yaw: 0.1, roll: 0.0, pitch: 0.0}}",
      "obstacles:",
      "  - {name: pipe, shape: cylinder, radius: 0.1, length: 2, pose: {x: -2, y: 0, z: 0.1, roll: 1.5708}}",
      "  - {name: block, size: [0.5, 0.5, 0.5], pose: {x: 0, y: -3, z: 0.3, pitch: 0.1}}",
      "platforms:",
      "  - {name: p, size: [2, 2], thickness: 0.1, pose: {x: 3, y: -3, z: 1.5, yaw: 0.3}, legs: {size: 0.1, base: 0}}",
      "staircases:",
      "  - {name: s, steps: 3, rise: 0.2, run: 0.3, width: 1.2, pose: {x: -4, y: 3, z: 0},",
      "     tread: 0.05, handrails: left, handrail_height: 1.0}",
      "ladders:",
      "  - name: l",
      "    rungs: 5",
      "    spacing: 0.25",
      "    first_rung: 0.2",
      "    rung_radius: 0.015",
      "    width: 0.4",
      "    incline: 0.1",
      "    pose: {x: 0, y: 3, z: 0, yaw: 0}",
      "    rails: false",
      "handrails:",
      "  - {from: [-1, 4, 0], to: [1, 4, 0], height: 1.1, post_spacing: 0.5, thickness: 0.04}",
      "low_passages:",
      "  - {name: duct, length: 1, width: 0.8, clearance: 0.7, ceiling_thickness: 0.1, walls: false,",
      "     wall_thickness: 0.1, pose: {x: 3, y: 3, yaw: 0.5}}",
      "goals:",
      "  - {name: g, pose: {x: 3, y: -3, z: 1.5, yaw: 1}, tolerance: {xy: 0.1, yaw: 0.2}}",
      "start: {name: here, min: [-4, -4], max: [-3, -3], z: 0}",
  });
  const Scene s = parse_scene_text(text, "all.yaml");
  EXPECT_TRUE(s.boxes[0].name.empty());
  EXPECT_EQ(s.describe(ElementRef{ElementKind::Box, 0}), "boxes[0]");
  EXPECT_EQ(s.obstacles[0].shape, ObstacleShape::Cylinder);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius, 0.1);
  EXPECT_DOUBLE_EQ(s.obstacles[0].pose.roll, 1.5708);
  EXPECT_EQ(s.obstacles[1].shape, ObstacleShape::Box);
  EXPECT_DOUBLE_EQ(s.obstacles[1].pose.pitch, 0.1);
  EXPECT_DOUBLE_EQ(s.platforms[0].leg_size, 0.1);
  EXPECT_DOUBLE_EQ(s.staircases[0].tread, 0.05);
  EXPECT_EQ(s.staircases[0].handrails, StairHandrails::Left);
  EXPECT_DOUBLE_EQ(s.staircases[0].handrail_height, 1.0);
  EXPECT_FALSE(s.ladders[0].rails.enabled);
  EXPECT_DOUBLE_EQ(s.ladders[0].first_rung, 0.2);
  EXPECT_DOUBLE_EQ(s.ladders[0].incline, 0.1);
  EXPECT_DOUBLE_EQ(s.handrails[0].post_spacing, 0.5);
  EXPECT_FALSE(s.low_passages[0].walls);
  EXPECT_DOUBLE_EQ(s.goals[0].tolerance_yaw, 0.2);
  EXPECT_EQ(s.start->name, "here");
}

TEST(SceneParser, UnknownKeys) {
  expect_errors({
      {with_line(2, "nmae: small"),
       "bad.yaml:2: scene: unknown key 'nmae' (expected one of: version, name, ground, boxes, obstacles, "
       "platforms, staircases, ladders, handrails, low_passages, goals, start)"},
      {with_line(6, "    sise: [3, 2]"),
       "bad.yaml:6: platform 'deck': unknown key 'sise' (expected one of: name, size, thickness, pose, legs)"},
      {with_line(7, "    pose: {x: 7, y: 5, z: 1.0, roll: 0.1}"),
       "bad.yaml:7: platform 'deck' pose: unknown key 'roll' (expected one of: x, y, z, yaw; only boxes and "
       "obstacles may have roll or pitch)"},
      {with_line(22, "  - {name: crate, size: [1, 1, 1], pose: {x: 1.5, y: 1.5, z: 0.5, w: 1}}"),
       "bad.yaml:22: box 'crate' pose: unknown key 'w' (expected one of: x, y, z, yaw, roll, pitch)"},
      {with_line(25, "start: {min: [0.5, 0.5], max: [3, 3], zz: 0}"),
       "bad.yaml:25: start: unknown key 'zz' (expected one of: name, min, max, z)"},
  });
}

TEST(SceneParser, DuplicateKeys) {
  EXPECT_EQ(parse_error(insert_line(7, "    size: [3, 2]")),
            "bad.yaml:7: platform 'deck': duplicate key 'size' (first at line 6)");
  EXPECT_EQ(parse_error(insert_line(4, "name: again")), "bad.yaml:4: scene: duplicate key 'name' (first at line 2)");
}

TEST(SceneParser, MissingFields) {
  expect_errors({
      {with_line(13, ""), "bad.yaml:9: staircase 'up': missing key 'width'"},
      {with_line(7, ""), "bad.yaml:5: platform 'deck': missing key 'pose'"},
      {with_line(7, "    pose: {x: 7, y: 5}"), "bad.yaml:7: platform 'deck' pose: missing key 'z'"},
      {with_line(5, "  - thickness: 0.2"), "bad.yaml:5: platforms[0]: missing key 'name'"},
      {with_line(1, ""), "bad.yaml:2: scene: missing key 'version' (this format: version: 1)"},
      {with_line(3, "ground: {min: [0, 0]}"), "bad.yaml:3: ground: missing key 'max'"},
  });
}

TEST(SceneParser, WrongTypes) {
  expect_errors({
      {with_line(11, "    rise: high"), "bad.yaml:11: staircase 'up': rise must be a number, got 'high'"},
      {with_line(11, "    rise: \"0.2\""),
       "bad.yaml:11: staircase 'up': rise must be a number, got the quoted string '0.2'"},
      {with_line(11, "    rise: [0.2]"), "bad.yaml:11: staircase 'up': rise must be a number, got a list"},
      {with_line(11, "    rise:"), "bad.yaml:11: staircase 'up': rise must be a number, got an empty value"},
      {with_line(10, "    steps: 4.5"),
       "bad.yaml:10: staircase 'up': steps must be an integer from 1 to 1000, got '4.5'"},
      {with_line(6, "    size: 3"), "bad.yaml:6: platform 'deck': size must be a list of 2 numbers [x, y], got '3'"},
      {with_line(6, "    size: [3]"),
       "bad.yaml:6: platform 'deck': size must be a list of 2 numbers [x, y], got 1 number"},
      {with_line(6, "    size: [3, two]"), "bad.yaml:6: platform 'deck': size[1] must be a number, got 'two'"},
      {with_line(7, "    pose: [7, 5, 1]"), "bad.yaml:7: platform 'deck' pose must be a map (key: value), got a list"},
      {with_line(1, "version: 2"), "bad.yaml:1: scene: version must be 1, got '2'"},
      {with_lines(4, {"platforms: {name: deck}", "#", "#", "#"}),
       "bad.yaml:4: scene: platforms must be a list (lines starting with '- '), got a map"},
      {with_lines(5, {"  - deck", "#", "#"}), "bad.yaml:5: platforms[0] must be a map (key: value), got 'deck'"},
      {with_line(2, "name: [a, b]"), "bad.yaml:2: scene: name must be a string, got a list"},
      {insert_line(14, "    handrails: yes"),
       "bad.yaml:14: staircase 'up': handrails must be none, left, right or both, got 'yes'"},
      {insert_line(20, "    rails: maybe"), "bad.yaml:20: ladder 'lad': rails must be true or false, got 'maybe'"},
      {with_line(22, "  - {name: crate, shape: cylinder, size: [1, 1, 1], pose: {x: 1.5, y: 1.5, z: 0.5}}"),
       "bad.yaml:22: box 'crate': unknown key 'shape' (expected one of: name, size, pose)"},
  });
}

TEST(SceneParser, NonFiniteAndNegativeValues) {
  expect_errors({
      {with_line(11, "    rise: .nan"), "bad.yaml:11: staircase 'up': rise must be finite, got nan"},
      {with_line(11, "    rise: nan"), "bad.yaml:11: staircase 'up': rise must be finite, got nan"},
      {with_line(12, "    run: .inf"), "bad.yaml:12: staircase 'up': run must be finite, got inf"},
      {with_line(12, "    run: -.inf"), "bad.yaml:12: staircase 'up': run must be finite, got -inf"},
      {with_line(12, "    run: 1e999"), "bad.yaml:12: staircase 'up': run must be finite, got inf"},
      {with_line(13, "    width: -1"), "bad.yaml:13: staircase 'up': width must be > 0, got -1"},
      {with_line(13, "    width: 0"), "bad.yaml:13: staircase 'up': width must be > 0, got 0"},
      {with_line(13, "    width: 2000"),
       "bad.yaml:13: staircase 'up': width must be at most 1000 in magnitude, got 2000"},
      {with_line(10, "    steps: 0"), "bad.yaml:10: staircase 'up': steps must be an integer from 1 to 1000, got 0"},
      {with_line(10, "    steps: -3"), "bad.yaml:10: staircase 'up': steps must be an integer from 1 to 1000, got -3"},
      {with_line(22, "  - {name: crate, size: [1, -1, 1], pose: {x: 1.5, y: 1.5, z: 0.5}}"),
       "bad.yaml:22: box 'crate': size[1] must be > 0, got -1"},
      {with_line(22, "  - {name: crate, size: [1, .nan, 1], pose: {x: 1.5, y: 1.5, z: 0.5}}"),
       "bad.yaml:22: box 'crate': size[1] must be finite, got nan"},
      {with_line(7, "    pose: {x: .nan, y: 5, z: 1.0}"),
       "bad.yaml:7: platform 'deck' pose: x must be finite, got nan"},
      {with_line(14, "    pose: {x: 4.3, y: 5, yaw: .inf}"),
       "bad.yaml:14: staircase 'up' pose: yaw must be finite, got inf"},
      {with_line(3, "ground: {min: [0, 0], max: [10, 8], thickness: -0.1}"),
       "bad.yaml:3: ground: thickness must be > 0, got -0.1"},
      {with_line(3, "ground: {min: [0, 0], max: [0, 8]}"),
       "bad.yaml:3: ground: min must be below max in x and in y, got min [0, 0] and max [0, 8]"},
      {insert_line(20, "    incline: -0.1"), "bad.yaml:20: ladder 'lad': incline must be >= 0, got -0.1"},
  });
}

TEST(SceneParser, ElementRules) {
  expect_errors({
      {insert_line(14, "    tread: 0.3"),
       "bad.yaml:9: staircase 'up': tread 0.3 must not be thicker than the rise 0.2"},
      {insert_line(20, "    incline: 1.2"),
       "bad.yaml:16: ladder 'lad': incline 1.2 must be at most pi/3 (60 degrees from the vertical)"},
      {insert_line(20, "    rung_radius: 0.2"),
       "bad.yaml:16: ladder 'lad': rung_radius 0.2 is too large for the spacing 0.3 (rungs would touch)"},
      {insert_line(7, "    legs: {size: 0.2, base: 0.9}"),
       "bad.yaml:5: platform 'deck': legs.base 0.9 must be below the platform's underside at 0.8"},
      {insert_line(7, "    legs: {size: 1.5}"),
       "bad.yaml:5: platform 'deck': legs.size 1.5 is more than half the platform's smaller side 2"},
      {join({"version: 1", "handrails:", "  - {name: h, from: [1, 1, 0], to: [1, 1, 0]}"}),
       "bad.yaml:3: handrail 'h': from and to must be at least one thickness apart in x-y"},
  });
}

TEST(SceneParser, DuplicateNames) {
  EXPECT_EQ(error_at(22, "  - {name: deck, size: [1, 1, 1], pose: {x: 1.5, y: 1.5, z: 0.5}}"),
            "bad.yaml:22: box 'deck': duplicate name 'deck' (first used at line 5)");
  EXPECT_EQ(error_at(24, "  - {name: lad, pose: {x: 7, y: 5, z: 1.0}}"),
            "bad.yaml:24: goal 'lad': duplicate name 'lad' (first used at line 16)");
}

TEST(SceneParser, FileLevelProblems) {
  EXPECT_EQ(parse_error(""),
            "bad.yaml:0: the file is empty (expected a YAML map with 'version: 1' and the scene's "
            "elements)");
  EXPECT_EQ(parse_error("# nothing but a comment\n"),
            "bad.yaml:0: the file is empty (expected a YAML map with 'version: 1' and the scene's elements)");
  EXPECT_EQ(parse_error("version: 1\n"),
            "bad.yaml:0: the scene has no shapes (ground, boxes, obstacles, platforms, staircases, ladders, "
            "handrails or low passages)");
  EXPECT_EQ(parse_error("version: 1\nboxes: []\ngoals:\n"),
            "bad.yaml:0: the scene has no shapes (ground, boxes, obstacles, platforms, staircases, ladders, "
            "handrails or low passages)");
  EXPECT_EQ(parse_error("just text\n"), "bad.yaml:1: scene must be a map (key: value), got 'just text'");
  EXPECT_EQ(parse_error(join(kBase) + "---\nversion: 1\n"),
            "bad.yaml:27: the file holds more than one YAML document ('---'); a scene is one");
  EXPECT_EQ(error_at(7, "    pose: {x: 7, y: 5, z: 1.0"), "bad.yaml:8: YAML syntax error: end of map flow not found");
  EXPECT_EQ(error_at(22, "  - {name: crate, size: *nope, pose: {x: 1.5, y: 1.5, z: 0.5}}"),
            "bad.yaml:22: YAML syntax error: the referenced anchor is not defined");
  try {
    (void)load_scene("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.yaml:0: file not found");
    EXPECT_EQ(e.file(), "/nonexistent/scene.yaml");
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(e.message(), "file not found");
  }
  EXPECT_THROW((void)load_scene(test::kScenes), SceneError);  // a directory
}

TEST(SceneParser, ErrorParts) {
  try {
    (void)parse_scene_text(with_line(13, "    width: -1"), "parts.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "parts.yaml");
    EXPECT_EQ(e.line(), 13u);
    EXPECT_EQ(e.message(), "staircase 'up': width must be > 0, got -1");
  }
}

TEST(SceneParser, YamlFeatures) {
  // Anchors and aliases, comments, block style, CRLF line ends are all fine.
  std::string crlf;
  for (const std::string& l : kBase) crlf += l + "\r\n";
  EXPECT_EQ(parse_scene_text(crlf, "crlf.yaml").platforms.size(), 1u);
  const std::string aliased = with_line(6, "    size: &deck_size [3, 2]  # comment");
  EXPECT_DOUBLE_EQ(parse_scene_text(aliased, "a.yaml").platforms[0].size.x(), 3.0);
  EXPECT_EQ(parse_error(with_line(3, "ground: {min: [0, 0], max: [10, 8], z: +0.0}")), "<no error>");
}

}  // namespace
}  // namespace mrmha::world
