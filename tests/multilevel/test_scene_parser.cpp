// The scene text format: the shipped scenes parse, and every kind of bad input
// is reported as "FILE:LINE: what is wrong" (ParseError), never a crash.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

#include "multilevel/multilevel_test_support.h"

namespace mrmha::multilevel {
namespace {

using test::kScenes;

// Line numbers matter: the error tests below refer to them.
const std::vector<std::string> kBase = {
    "mrmha-scene 1",                  // 1
    "size 4 3",                       // 2
    "level ground 0",                 // 3
    "....",                           // 4
    "....",                           // 5
    "....",                           // 6
    "level top 2",                    // 7
    "--..",                           // 8
    "--..",                           // 9
    "--..",                           // 10
    "stairs s ground 0 1 top 3 1",    // 11
    "step 1 1 0.7",                   // 12
    "step 2 1 1.4",                   // 13
    "end",                            // 14
    "ladder l ground 1 2 top 2 2 3",  // 15
    "point goal top 3 0",             // 16
};

std::string join(const std::vector<std::string>& lines, const char* eol = "\n") {
  std::string s;
  for (const std::string& l : lines) s += l + eol;
  return s;
}

/// kBase with line `n` (from 1) replaced by `text`.
std::string with_line(std::size_t n, const std::string& text) {
  std::vector<std::string> l = kBase;
  l.at(n - 1) = text;
  return join(l);
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_scene_text(text, "bad.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(SceneParser, BaseSceneParses) {
  const Scene s = parse_scene_text(join(kBase), "base.txt");
  EXPECT_EQ(s.file, "base.txt");
  EXPECT_EQ(s.width, 4);
  EXPECT_EQ(s.height, 3);
  ASSERT_EQ(s.levels.size(), 2u);
  EXPECT_EQ(s.levels[1].name, "top");
  EXPECT_DOUBLE_EQ(s.levels[1].z, 2.0);
  EXPECT_EQ(s.levels[1].walkable.passable_count(), 6u);
  ASSERT_EQ(s.stairs.size(), 1u);
  EXPECT_EQ(s.stairs[0].a.level, 0u);
  EXPECT_EQ(s.stairs[0].b.level, 1u);
  EXPECT_EQ(s.stairs[0].steps.size(), 2u);
  EXPECT_EQ(s.stairs[0].steps[1].line, 13u);
  ASSERT_EQ(s.ladders.size(), 1u);
  EXPECT_EQ(s.ladders[0].rungs, 3);
  ASSERT_NE(s.find_point("goal"), nullptr);
  EXPECT_EQ(s.find_point("goal")->at.level, 1u);
  EXPECT_EQ(s.level_index("top"), 1);
  EXPECT_EQ(s.level_index("roof"), -1);
}

TEST(SceneParser, CrlfCommentsBlankLinesAndCostsAreAccepted) {
  std::vector<std::string> l = kBase;
  l.insert(l.begin() + 1, "# a comment line");
  l.insert(l.begin() + 2, "");
  l.insert(l.begin() + 3, "name tiny   # trailing comment");
  l.insert(l.begin() + 4, "cost rung 1.5");
  l.insert(l.begin() + 5, "cost stair_climb 0");
  const Scene s = parse_scene_text(join(l, "\r\n"), "crlf.txt");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_DOUBLE_EQ(s.costs.rung, 1.5);
  EXPECT_DOUBLE_EQ(s.costs.stair_climb, 0.0);
  EXPECT_EQ(s.levels[0].rows[0], "....");
  // No final newline is fine too.
  std::string t = join(kBase);
  t.pop_back();
  EXPECT_NO_THROW((void)parse_scene_text(t, "x.txt"));
}

TEST(SceneParser, ShippedScenesParse) {
  for (const char* name : {"two_level.txt", "three_level.txt", "local_minimum.txt"}) {
    SCOPED_TRACE(name);
    const Scene s = parse_scene(kScenes / name);
    EXPECT_GE(s.levels.size(), 2u);
    EXPECT_NE(s.find_point("goal"), nullptr);
  }
}

TEST(SceneParser, HeaderAndMissingSections) {
  EXPECT_EQ(error_of(""), "bad.txt:0: empty scene: expected 'mrmha-scene 1' as the first line");
  EXPECT_EQ(error_of("# only a comment\n\n"), "bad.txt:0: empty scene: expected 'mrmha-scene 1' as the first line");
  EXPECT_EQ(error_of("size 4 3\n"), "bad.txt:1: expected 'mrmha-scene 1' as the first line, got 'size'");
  EXPECT_EQ(error_of(with_line(1, "mrmha-scene 2")),
            "bad.txt:1: unsupported scene format version '2' (this reader knows 1)");
  EXPECT_EQ(error_of("mrmha-scene 1\n"), "bad.txt:0: missing 'size WIDTH HEIGHT' line");
  EXPECT_EQ(error_of("mrmha-scene 1\nsize 4 3\n"), "bad.txt:0: the scene has no levels");
  EXPECT_EQ(error_of(with_line(2, "# no size")), "bad.txt:3: 'level' before the 'size' line");
  EXPECT_EQ(error_of(join({"mrmha-scene 1", "size 4 3", "size 4 3"})),
            "bad.txt:3: duplicate 'size' line (first on line 2)");
}

TEST(SceneParser, UnknownKeywordsAndFieldCounts) {
  EXPECT_EQ(error_of(with_line(16, "portal x")),
            "bad.txt:16: unknown keyword 'portal' (expected name, size, cost, level, stairs, ladder or point)");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 2 top 2 2")),
            "bad.txt:15: 'ladder' expects 8 fields (ladder NAME LEVEL_A XA YA LEVEL_B XB YB RUNGS), got 7");
  EXPECT_EQ(error_of(with_line(2, "size 4")), "bad.txt:2: 'size' expects 2 fields (size WIDTH HEIGHT), got 1");
  EXPECT_EQ(error_of(with_line(16, "end")), "bad.txt:16: 'end' outside a stairs block");
  EXPECT_EQ(error_of(with_line(16, "step 1 1 1")), "bad.txt:16: 'step' outside a stairs block");
  EXPECT_EQ(error_of(with_line(14, "ladder q ground 1 2 top 2 2 3")),
            "bad.txt:14: expected 'step X Y Z' or 'end' in stairs 's', got 'ladder'");
  std::vector<std::string> l(kBase.begin(), kBase.begin() + 13);  // stairs never closed
  EXPECT_EQ(error_of(join(l)), "bad.txt:11: stairs 's' is not closed by 'end'");
  EXPECT_EQ(error_of(with_line(16, "cost speed 2")),
            "bad.txt:16: unknown cost 'speed' (expected stair_move, stair_climb, rung, mount or dismount)");
}

TEST(SceneParser, BadNumbers) {
  EXPECT_EQ(error_of(with_line(3, "level ground zero")), "bad.txt:3: bad number 'zero' for Z of level 'ground'");
  EXPECT_EQ(error_of(with_line(3, "level ground nan")), "bad.txt:3: bad number 'nan' for Z of level 'ground'");
  EXPECT_EQ(error_of(with_line(3, "level ground 1e999")), "bad.txt:3: bad number '1e999' for Z of level 'ground'");
  EXPECT_EQ(error_of(with_line(2, "size 4 x3")), "bad.txt:2: bad integer 'x3' for HEIGHT");
  EXPECT_EQ(error_of(with_line(2, "size 4 3.5")), "bad.txt:2: bad integer '3.5' for HEIGHT");
  EXPECT_EQ(error_of(with_line(2, "size 5000 3")), "bad.txt:2: size 5000 x 3 out of range (1 .. 4096 per side)");
  EXPECT_EQ(error_of(with_line(2, "size 99999999999 3")), "bad.txt:2: integer '99999999999' for WIDTH is out of range");
  EXPECT_EQ(error_of(with_line(12, "step 1 1 high")), "bad.txt:12: bad number 'high' for Z of step 0 of stairs 's'");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 2 top 2 2 three")),
            "bad.txt:15: bad integer 'three' for RUNGS of ladder 'l'");
  EXPECT_EQ(error_of(with_line(16, "point goal top 3 -")), "bad.txt:16: bad integer '-' for Y of point 'goal'");
  EXPECT_EQ(error_of(with_line(16, "cost rung 0")), "bad.txt:16: cost rung must be > 0, got 0");
  EXPECT_EQ(error_of(with_line(16, "cost stair_climb -1")), "bad.txt:16: cost stair_climb must be >= 0, got -1");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 2 top 2 2 0")),
            "bad.txt:15: ladder 'l' has 0 rungs (expected 1 .. 100000)");
}

TEST(SceneParser, GridRows) {
  EXPECT_EQ(error_of(with_line(5, "...")), "bad.txt:5: row 1 of level 'ground' has 3 characters, expected 4");
  EXPECT_EQ(error_of(with_line(5, ".....")), "bad.txt:5: row 1 of level 'ground' has 5 characters, expected 4");
  EXPECT_EQ(error_of(with_line(9, "--x.")),
            "bad.txt:9: unknown cell character 'x' at column 2 of row 1 of level 'top' (expected one of .#-SL)");
  EXPECT_EQ(error_of(with_line(9, "--\t.")),
            "bad.txt:9: unknown cell character byte 0x9 at column 2 of row 1 of level 'top' (expected one of .#-SL)");
  std::vector<std::string> l(kBase.begin(), kBase.begin() + 5);  // the file ends inside the grid
  EXPECT_EQ(error_of(join(l)), "bad.txt:3: level 'ground' has 2 of 3 rows when the file ends");
}

TEST(SceneParser, EndsOffWalkableCellsOrOutOfBounds) {
  EXPECT_EQ(error_of(with_line(11, "stairs s ground 0 1 top 1 1")),
            "bad.txt:11: end B of stairs 's' (1, 1) is not a walkable cell of level 'top'");
  EXPECT_EQ(error_of(with_line(11, "stairs s ground -1 1 top 3 1")),
            "bad.txt:11: end A of stairs 's' (-1, 1) is out of bounds (the scene is 4 x 3)");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 2 top 4 2 3")),
            "bad.txt:15: the top of ladder 'l' (4, 2) is out of bounds (the scene is 4 x 3)");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 2 top 1 2 3")),
            "bad.txt:15: the top of ladder 'l' (1, 2) is not a walkable cell of level 'top'");
  EXPECT_EQ(error_of(with_line(15, "ladder l ground 1 1 top 3 2 3")),
            "bad.txt:15: the top of ladder 'l' (3, 2) is more than one cell away from its foot (1, 1)");
  EXPECT_EQ(error_of(with_line(16, "point goal top 0 0")),
            "bad.txt:16: point 'goal' (0, 0) is not a walkable cell of level 'top'");
  EXPECT_EQ(error_of(with_line(16, "point goal top 3 3")),
            "bad.txt:16: point 'goal' (3, 3) is out of bounds (the scene is 4 x 3)");
  EXPECT_EQ(error_of(with_line(12, "step 2 2 0.7")),
            "bad.txt:12: step 0 of stairs 's' (2, 2) is not next to end A (0, 1)");
  EXPECT_EQ(error_of(with_line(13, "step 1 1 1.4")),
            "bad.txt:13: step 1 of stairs 's' (1, 1) is not next to step 0 (1, 1)");
  EXPECT_EQ(error_of(with_line(13, "step 9 1 1.4")),
            "bad.txt:13: step 1 of stairs 's' (9, 1) is out of bounds (the scene is 4 x 3)");
  EXPECT_EQ(error_of(with_line(13, "step 1 0 1.4")),
            "bad.txt:13: the last step of stairs 's' (1, 0) is not next to end B (3, 1)");
  EXPECT_EQ(error_of(with_line(11, "stairs s ground 0 1 ground 3 1")),
            "bad.txt:11: stairs 's' connects level 'ground' to itself");
}

TEST(SceneParser, UnknownLevelsAndDuplicateNames) {
  EXPECT_EQ(error_of(with_line(16, "point goal roof 3 0")), "bad.txt:16: unknown level 'roof'");
  EXPECT_EQ(error_of(with_line(11, "stairs s basement 0 1 top 3 1")), "bad.txt:11: unknown level 'basement'");
  EXPECT_EQ(error_of(with_line(7, "level ground 2")),
            "bad.txt:7: duplicate level name 'ground' (first defined on line 3)");
  EXPECT_EQ(error_of(with_line(15, "ladder s ground 1 2 top 2 2 3")),
            "bad.txt:15: duplicate stairs or ladder name 's' (first defined on line 11)");
  std::vector<std::string> l = kBase;
  l.emplace_back("point goal ground 0 0");
  EXPECT_EQ(error_of(join(l)), "bad.txt:17: duplicate point name 'goal' (first defined on line 16)");
}

TEST(SceneParser, MissingFileNamesThePath) {
  try {
    (void)parse_scene("/nonexistent/dir/scene.txt");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/scene.txt:0: cannot open the file");
    EXPECT_EQ(e.file(), "/nonexistent/dir/scene.txt");
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(e.message(), "cannot open the file");
  }
  EXPECT_THROW((void)parse_scene(kScenes), ParseError);  // a directory
}

TEST(SceneParser, ValidateSceneChecksScenesBuiltInCode) {
  Scene s = parse_scene_text(join(kBase), "code.txt");
  s.ladders[0].b.level = 7;
  try {
    validate_scene(s);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "code.txt:15: the top of ladder 'l' names level index 7 that does not exist");
  }
  EXPECT_THROW(MultiLevelGraph{s}, ParseError);
}

// Random corruptions of a valid scene: each either parses (and builds a
// graph) or throws ParseError; nothing else.
TEST(SceneParser, CorruptedInputNeverCrashes) {
  const std::string base = join(kBase);
  const std::string alphabet = ".#-SL 0123456789-+eE\n\r\tabxyz";
  SplitMix64 rng(12345);
  int parsed = 0;
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string t = base;
    const int edits = 1 + static_cast<int>(rng.below(3));
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng.below(t.size() + 1);
      switch (rng.below(4)) {
        case 0:
          if (pos < t.size()) t[pos] = alphabet[rng.below(alphabet.size())];
          break;
        case 1: t.insert(pos, 1, alphabet[rng.below(alphabet.size())]); break;
        case 2:
          if (pos < t.size()) t.erase(pos, 1);
          break;
        default: t.resize(pos); break;
      }
    }
    try {
      MultiLevelGraph g(parse_scene_text(t, "fuzz.txt"));
      EXPECT_GT(g.state_capacity(), 0u);
      ++parsed;
    } catch (const ParseError& err) {
      EXPECT_EQ(std::string(err.what()).rfind("fuzz.txt:", 0), 0u) << err.what();
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace mrmha::multilevel

namespace mrmha::multilevel {
namespace {

// Issue 15: hostile multi-level scenes.
TEST(HostileSceneParser, NonRegularFilesLineEndingsAndCounts) {
  try {
    (void)parse_scene("/dev/zero");
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as scene file)");
  }
  EXPECT_EQ(error_of("mrmha-scene 1\rsize 2 2\r"),
            "bad.txt:1: a carriage return without a line feed (CR-only line endings are not supported; use LF or CR "
            "LF)");
  // 200 ladders of 100 000 rungs from 200 lines: 2e7 graph states.
  std::string s = "mrmha-scene 1\nsize 2 1\nlevel a 0\n..\nlevel b 3\n..\n";
  for (int i = 0; i < 200; ++i) s += "ladder l" + std::to_string(i) + " a 0 0 b 1 0 100000\n";
  EXPECT_EQ(error_of(s), "bad.txt:174: too many stair steps and ladder rungs in all together (limit 16777216)");
}

}  // namespace
}  // namespace mrmha::multilevel
