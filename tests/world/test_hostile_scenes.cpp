// Hostile scene files (issue 15): every count that drives memory or time is bounded before
// anything is allocated, with FILE:LINE; non-regular files, CR-only line endings, YAML nested
// too deep and bad names are refused with accurate messages; goals that the planners' fields
// could not use are refused at the goal's line; validation is not quadratic in the solids.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/world/geometry.h"
#include "mrmha/world/input_text.h"
#include "mrmha/world/scene.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::join;
using test::parse_error;

std::string load_error(const std::filesystem::path& p) {
  try {
    (void)load_scene(p);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "<no error>";
}

const std::string kGround = "version: 1\nground: {min: [-50, -50], max: [50, 50]}\n";  // lines 1, 2

TEST(HostileScenes, NonRegularFilesAreRefused) {
  EXPECT_EQ(load_error("/dev/zero"),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as file)");
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  EXPECT_EQ(load_error(dir), dir.string() + ":0: is a directory, not a file");
  const std::filesystem::path fifo = dir / ("mrmha_hostile_fifo_" + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(load_error(fifo),
            fifo.string() + ":0: not a regular file (a device, FIFO or socket cannot be read as file)");
  std::filesystem::remove(fifo);
}

TEST(HostileScenes, HandrailPostSpacingIsBounded) {
  // 1e-6 m over 2 m: two million posts (2 GB) before; 1e-10 overflowed the post count's int.
  EXPECT_EQ(parse_error(kGround + "handrails:\n  - {from: [0, 0, 0], to: [2, 0, 0], post_spacing: 1e-6}"),
            "bad.yaml:4: handrails[0]: post_spacing 1e-06 gives more than 1000 posts over the 2 m of the handrail "
            "(post_spacing must be at least 0.002002002002002002)");
  EXPECT_EQ(parse_error(kGround + "handrails:\n  - {from: [0, 0, 0], to: [2, 0, 0],\n     post_spacing: 1e-10}"),
            "bad.yaml:5: handrails[0]: post_spacing 1e-10 gives more than 1000 posts over the 2 m of the handrail "
            "(post_spacing must be at least 0.002002002002002002)");
  EXPECT_EQ(parse_error(kGround + "handrails:\n  - {from: [0, 0, 0], to: [2, 0, 0], post_spacing: 0.003}"),
            "<no error>");
  // Built in code: the same rule.
  Scene s;
  Handrail h;
  h.to = Eigen::Vector3d(2, 0, 0);
  h.post_spacing = 1e-10;
  s.handrails.push_back(h);
  const auto p = find_scene_problem(s);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->message,
            "handrails[0]: post_spacing 1e-10 gives more than 1000 posts over the 2 m of the handrail "
            "(post_spacing must be at least 0.002002002002002002)");
}

TEST(HostileScenes, ElementAndGoalCountsAreBoundedBeforeReading) {
  std::string boxes = kGround + "boxes: [";
  for (std::size_t i = 0; i <= kMaxElements; ++i) boxes += "{},";
  boxes += "]\n";
  EXPECT_EQ(parse_error(boxes),
            "bad.yaml:3: scene: boxes has 100001 entries, more than the 100000 elements a scene "
            "may have");
  std::string goals = kGround + "goals:\n";
  for (std::size_t i = 0; i <= kMaxGoals; ++i) goals += "  - {}\n";
  EXPECT_EQ(parse_error(goals), "bad.yaml:3: scene: goals has 101 entries, more than the 100 goals a scene may have");
}

TEST(HostileScenes, SolidCountIsBoundedBeforeTheSolidsAreMade) {
  // 1001 staircases of 1000 treads: 1 001 000 solids from a 100 kB file.
  std::string s = "version: 1\nstaircases:\n";
  for (int i = 0; i <= 1000; ++i) {
    s += "  - {name: s" + std::to_string(i) +
         ", steps: 1000, rise: 0.001, run: 0.001, width: 0.5, pose: {x: " + std::to_string(i) + ", y: 0}}\n";
  }
  EXPECT_EQ(parse_error(s),
            "bad.yaml:1003: staircase 's1000': the scene has more than 1000000 solids (treads, "
            "rungs, posts, ...) with this element");
}

TEST(HostileScenes, GoalsThePlannersCannotUseAreRefusedAtTheirLine) {
  // tolerance.xy 500 made the anchor field's neighbourhood too large ("anchor field: max_hop ...").
  EXPECT_EQ(parse_error(kGround + "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}, tolerance: {xy: 500}}"),
            "bad.yaml:4: goal 'g' tolerance: tolerance.xy must be at most 10 m, got 500");
  EXPECT_EQ(parse_error(kGround + "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}, tolerance: {yaw: 7}}"),
            "bad.yaml:4: goal 'g' tolerance: tolerance.yaw must be at most pi, got 7");
  // A goal on the floor under a box (0.5 m clear): `mrmha scene` said valid, `mrmha plan` said
  // "walk field: goal (0, 0, 0) is not on a support surface of the field".
  EXPECT_EQ(parse_error(kGround + "boxes:\n  - {name: shelf, size: [2, 2, 0.2], pose: {x: 0, y: 0, z: 0.6}}\n"
                                  "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}}"),
            "bad.yaml:6: goal 'g' at (0, 0, 0) has no room to stand: box 'shelf' is less than 1 m above it or within "
            "0.25 m of it above knee height 0.25 m");
  // Against a wall at knee height.
  EXPECT_EQ(parse_error(kGround + "boxes:\n  - {name: wall, size: [0.2, 4, 2], pose: {x: 0.3, y: 0, z: 1}}\n"
                                  "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}}"),
            "bad.yaml:6: goal 'g' at (0, 0, 0) has no room to stand: box 'wall' is less than 1 m above it or within "
            "0.25 m of it above knee height 0.25 m");
  EXPECT_EQ(parse_error(kGround + "boxes:\n  - {name: wall, size: [0.2, 4, 2], pose: {x: 0.4, y: 0, z: 1}}\n"
                                  "goals:\n  - {name: g, pose: {x: 0, y: 0, z: 0}}"),
            "<no error>");
}

TEST(HostileScenes, LineEndingsNestingAndNames) {
  EXPECT_EQ(parse_error("version: 1\rground: {min: [0, 0], max: [1, 1]}\r"),
            "bad.yaml:1: a carriage return without a line feed (CR-only line endings are not supported; use LF or "
            "CR LF)");
  EXPECT_EQ(parse_error("version: 1\r\nground: {min: [0, 0], max: [1, 1]}\r\n"), "<no error>");
  // fuzz_scene_yaml: yaml-cpp's LoadAll looped forever (allocating an empty document per turn) on these.
  EXPECT_EQ(parse_error(",w##"), "bad.yaml:1: YAML syntax error: unexpected ',' where a document should start");
  EXPECT_EQ(parse_error("version: 1\n--- ,w"),
            "bad.yaml:2: the file holds more than one YAML document ('---'); a scene is one");
  std::string deep = "version: 1\nname: ";
  for (int i = 0; i < 3000; ++i) deep += "[";
  EXPECT_EQ(parse_error(deep), "bad.yaml:2: YAML syntax error: lists and maps nested too deep (more than 499 levels)");
  EXPECT_EQ(parse_error(kGround + "goals:\n  - {name: \"a\\x1b[31mred\", pose: {x: 0, y: 0, z: 0}}"),
            "bad.yaml:4: goal 'a\\x1b[31mred': name 'a\\x1b[31mred' holds the control character \\x1b at offset 1");
  EXPECT_EQ(parse_error(kGround + "boxes:\n  - {name: a" + '\xff' + ", size: [1, 1, 1], pose: {x: 0, y: 0, z: 0.5}}"),
            "bad.yaml:4: box 'a\\xff': name 'a\\xff' is not valid UTF-8 (byte \\xff at offset 1)");
  EXPECT_EQ(parse_error("version: 1\nname: \"caf\\u00e9\"\nground: {min: [0, 0], max: [1, 1]}"), "<no error>");
}

TEST(HostileScenes, ValidationIsNotQuadraticInTheSolids) {
  // 50 000 obstacles on a 100 m x 100 m floor took 13 s to validate with the all-pairs check.
  std::string s = "version: 1\nground: {min: [-1, -1], max: [101, 101]}\nobstacles:\n";
  for (int i = 0; i < 50000; ++i) {
    s += "  - {size: [0.3, 0.3, 1], pose: {x: " + std::to_string(0.45 * (i % 220)) +
         ", y: " + std::to_string(0.45 * (i / 220)) + ", z: 0.5}}\n";
  }
  const Scene scene = parse_scene_text(s, "many.yaml");
  ASSERT_EQ(scene.obstacles.size(), 50000u);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(find_scene_problem(scene));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 10.0) << "validating 50 000 obstacles took " << seconds << " s";  // 0.1 s in Release
  std::printf("validating 50 000 obstacles: %.3f s\n", seconds);
  // The first overlap is the one the all-pairs check reported: a platform through two of them.
  Scene bad = scene;
  Platform p;
  p.name = "deck";
  p.size = Eigen::Vector2d(1, 1);
  p.pose.x = 45;
  p.pose.y = 45;
  p.pose.z = 0.9;
  p.line = 50004;
  bad.platforms.push_back(p);
  const auto problem = find_scene_problem(bad);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->message.substr(0, 59), "platform 'deck' slab overlaps obstacles[21879] (line 21883)");
}

}  // namespace
}  // namespace mrmha::world
