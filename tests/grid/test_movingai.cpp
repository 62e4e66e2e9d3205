// Moving AI .map / .scen parsing: the shipped data, and every kind of malformed input.

#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/grid/movingai.h"

#include "test_support.h"

namespace mrmha::grid {
namespace {

using test::movingai_dir;
using test::parse_error_of;
using test::TempDir;

// ---------------------------------------------------------------------------
// The shipped data
// ---------------------------------------------------------------------------

struct DataSet {
  const char* map;
  const char* scen;
  std::int32_t width;
  std::int32_t height;
  std::size_t passable;
  std::size_t problems;
};

const DataSet kDataSets[] = {
    {"arena.map", "arena.map.scen", 49, 49, 2054, 160},
    {"brc202d.map", "brc202d.map.scen", 530, 481, 43151, 2519},
    {"empty-8-8.map", "empty-8-8-random-1.scen", 8, 8, 64, 32},
    {"maze-32-32-2.map", "maze-32-32-2-random-1.scen", 32, 32, 666, 333},
    {"maze512-1-0.map", "maze512-1-0.map.scen", 512, 512, 131071, 11960},
    {"random-32-32-10.map", "random-32-32-10-random-1.scen", 32, 32, 922, 461},
    {"room-32-32-4.map", "room-32-32-4-random-1.scen", 32, 32, 682, 341},
};

TEST(MovingAiData, ParsesAllSevenMapsAndScenarios) {
  for (const DataSet& d : kDataSets) {
    SCOPED_TRACE(d.map);
    const MovingAiMap map = parse_map(movingai_dir() / d.map);
    EXPECT_EQ(map.name, d.map);
    EXPECT_EQ(map.grid.width(), d.width);
    EXPECT_EQ(map.grid.height(), d.height);
    EXPECT_EQ(map.grid.passable_count(), d.passable);
    const std::vector<ScenarioProblem> problems = parse_scenario(movingai_dir() / d.scen);
    EXPECT_EQ(problems.size(), d.problems);
    EXPECT_NO_THROW(validate_scenario_against_map(problems, map, d.scen));
    for (const ScenarioProblem& p : problems) {
      ASSERT_EQ(base_name(p.map), d.map);
      ASSERT_EQ(p.width, d.width);
      ASSERT_EQ(p.height, d.height);
      ASSERT_TRUE(std::isfinite(p.optimal_length));
    }
    // Problems are numbered by their line: line 1 is the version line.
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.front().line, 2u);
    EXPECT_EQ(problems.back().line, d.problems + 1);
  }
}

TEST(MovingAiData, SpotValues) {
  const auto arena = parse_scenario(movingai_dir() / "arena.map.scen");
  EXPECT_EQ(arena[0].bucket, 0);
  EXPECT_EQ(arena[0].map, "maps/dao/arena.map");
  EXPECT_EQ(arena[0].start, (Cell2{1, 11}));
  EXPECT_EQ(arena[0].goal, (Cell2{1, 12}));
  EXPECT_EQ(arena[0].optimal_length, 1.0);
  EXPECT_EQ(arena[0].optimal_text, "1");
  EXPECT_EQ(arena.back().bucket, 15);
  EXPECT_EQ(arena.back().start, (Cell2{1, 7}));
  EXPECT_EQ(arena.back().goal, (Cell2{47, 46}));
  EXPECT_EQ(arena.back().optimal_text, "62.1543");
  EXPECT_DOUBLE_EQ(arena.back().optimal_length, 62.1543);

  const auto brc = parse_scenario(movingai_dir() / "brc202d.map.scen");
  EXPECT_EQ(brc[0].width, 530);
  EXPECT_EQ(brc[0].height, 481);
  EXPECT_EQ(brc[0].start, (Cell2{106, 123}));
  EXPECT_EQ(brc[0].goal, (Cell2{108, 121}));
  EXPECT_EQ(brc[0].optimal_text, "2.82843");
  EXPECT_EQ(brc.back().bucket, 251);
  EXPECT_EQ(brc.back().optimal_text, "1005.74");

  const auto empty = parse_scenario(movingai_dir() / "empty-8-8-random-1.scen");
  EXPECT_EQ(empty[0].map, "empty-8-8.map");
  EXPECT_EQ(empty[0].bucket, 1);
  EXPECT_EQ(empty[0].start, (Cell2{1, 4}));
  EXPECT_EQ(empty[0].goal, (Cell2{4, 7}));
  EXPECT_DOUBLE_EQ(empty[0].optimal_length, 4.24264069);

  const auto maze = parse_scenario(movingai_dir() / "maze512-1-0.map.scen");
  EXPECT_EQ(maze.back().bucket, 1196);
  EXPECT_EQ(maze.back().start, (Cell2{497, 89}));
  EXPECT_EQ(maze.back().goal, (Cell2{467, 44}));
  EXPECT_EQ(maze.back().optimal_length, 4787.0);

  const MovingAiMap arena_map = parse_map(movingai_dir() / "arena.map");
  // Row 0 is all trees; row 1 is "TTT............TTTT.TTT...TTTT.TTTT............TT".
  for (std::int32_t x = 0; x < 49; ++x) EXPECT_FALSE(arena_map.grid.passable(x, 0));
  EXPECT_FALSE(arena_map.grid.passable(2, 1));
  EXPECT_TRUE(arena_map.grid.passable(3, 1));
  EXPECT_TRUE(arena_map.grid.passable(19, 1));
  EXPECT_FALSE(arena_map.grid.passable(20, 1));
  EXPECT_TRUE(arena_map.grid.passable(1, 3));
  EXPECT_FALSE(arena_map.grid.passable(0, 3));
}

TEST(MovingAiData, Tolerance) {
  EXPECT_DOUBLE_EQ(optimal_tolerance("4"), 1.0 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("4787"), 1.0 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("2.82843"), 1e-5 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("1005.74"), 1e-2 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("64.31370850"), 1e-8 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("1."), 1.0 + 1e-6);
  EXPECT_DOUBLE_EQ(optimal_tolerance("1.5e2"), 10.0 + 1e-6);
  EXPECT_THROW((void)optimal_tolerance(""), std::invalid_argument);
  EXPECT_THROW((void)optimal_tolerance("abc"), std::invalid_argument);
  EXPECT_THROW((void)optimal_tolerance("1.2.3"), std::invalid_argument);
  EXPECT_THROW((void)optimal_tolerance("."), std::invalid_argument);

  ScenarioProblem p;
  p.optimal_length = 1005.74;
  p.optimal_text = "1005.74";
  EXPECT_TRUE(matches_optimal(p, 1005.7449));
  EXPECT_TRUE(matches_optimal(p, 1005.7351));
  EXPECT_FALSE(matches_optimal(p, 1005.7602));
  p.optimal_length = 2.82842712;
  p.optimal_text = "2.82842712";
  EXPECT_TRUE(matches_optimal(p, 2.0 * std::sqrt(2.0)));
  EXPECT_FALSE(matches_optimal(p, 2.8284));
}

TEST(MovingAiData, BaseName) {
  EXPECT_EQ(base_name("maps/dao/arena.map"), "arena.map");
  EXPECT_EQ(base_name("maps\\dao\\arena.map"), "arena.map");
  EXPECT_EQ(base_name("arena.map"), "arena.map");
  EXPECT_EQ(base_name(""), "");
}

// ---------------------------------------------------------------------------
// .map: well-formed variants
// ---------------------------------------------------------------------------

constexpr const char* kSmallMap = "type octile\nheight 3\nwidth 4\nmap\n.@T.\nGOSW\n....\n";

TEST(MapParser, SmallMapAllCharacters) {
  TempDir dir;
  const MovingAiMap m = parse_map(dir.write("small.map", kSmallMap));
  EXPECT_EQ(m.name, "small.map");
  ASSERT_EQ(m.grid.width(), 4);
  ASSERT_EQ(m.grid.height(), 3);
  const bool expected[3][4] = {{true, false, false, true}, {true, false, false, false}, {true, true, true, true}};
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 4; ++x) {
      EXPECT_EQ(m.grid.passable(x, y), expected[y][x]) << x << "," << y;
    }
  }
}

TEST(MapParser, CrlfNoFinalNewlineTrailingBlankLinesAndSwappedHeader) {
  TempDir dir;
  const MovingAiMap lf = parse_map(dir.write("lf.map", kSmallMap));
  const MovingAiMap crlf =
      parse_map(dir.write("crlf.map", "type octile\r\nheight 3\r\nwidth 4\r\nmap\r\n.@T.\r\nGOSW\r\n....\r\n"));
  const MovingAiMap no_nl = parse_map(dir.write("nonl.map", "type octile\nheight 3\nwidth 4\nmap\n.@T.\nGOSW\n...."));
  const MovingAiMap blank = parse_map(dir.write("blank.map", std::string(kSmallMap) + "\n  \n\r\n"));
  const MovingAiMap swapped =
      parse_map(dir.write("swapped.map", "type  octile \nwidth\t4\nheight 3\nmap\n.@T.\nGOSW\n....\n"));
  EXPECT_EQ(crlf.grid, lf.grid);
  EXPECT_EQ(no_nl.grid, lf.grid);
  EXPECT_EQ(blank.grid, lf.grid);
  EXPECT_EQ(swapped.grid, lf.grid);
}

// ---------------------------------------------------------------------------
// .map: malformed input, exact messages
// ---------------------------------------------------------------------------

struct BadMap {
  const char* label;
  std::string contents;
  std::string expected;  // what() after "PATH"
};

TEST(MapParser, MalformedInputGivesFileLineMessage) {
  const std::vector<BadMap> cases = {
      {"empty", "", ":1: empty file, expected 'type octile'"},
      {"wrong type", "type octagonal\nheight 1\nwidth 1\nmap\n.\n",
       ":1: expected 'type octile', found 'type octagonal'"},
      {"type missing", "height 1\nwidth 1\nmap\n.\n", ":1: expected 'type octile', found 'height 1'"},
      {"type alone", "type\nheight 1\nwidth 1\nmap\n.\n", ":1: expected 'type octile', found 'type'"},
      {"height garbled", "type octile\nheight x2\nwidth 1\nmap\n.\n", ":2: height is not an integer: 'x2'"},
      {"height trailing junk", "type octile\nheight 2x\nwidth 1\nmap\n.\n", ":2: height is not an integer: '2x'"},
      {"height negative", "type octile\nheight -3\nwidth 1\nmap\n.\n", ":2: height must be positive, found -3"},
      {"height zero", "type octile\nheight 0\nwidth 1\nmap\n", ":2: height must be positive, found 0"},
      {"height huge", "type octile\nheight 99999999\nwidth 1\nmap\n",
       ":2: height 99999999 is too large (at most 1048576)"},
      {"height overflow", "type octile\nheight 99999999999999999999999\nwidth 1\nmap\n",
       ":2: height is not an integer: '99999999999999999999999'"},
      {"height no value", "type octile\nheight\nwidth 1\nmap\n.\n", ":2: expected 'height N', found 'height'"},
      {"height two values", "type octile\nheight 2 3\nwidth 1\nmap\n.\n.\n",
       ":2: expected 'height N', found 'height 2 3'"},
      {"width garbled", "type octile\nheight 1\nwidth one\nmap\n.\n", ":3: width is not an integer: 'one'"},
      {"duplicate height", "type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n", ":3: duplicate 'height' line"},
      {"unknown header line", "type octile\nheigth 1\nwidth 1\nmap\n.\n",
       ":2: expected 'height H', 'width W' or 'map', found 'heigth 1'"},
      {"missing width", "type octile\nheight 1\nmap\n.\n", ":3: missing 'width' line before 'map'"},
      {"missing height", "type octile\nwidth 1\nmap\n.\n", ":3: missing 'height' line before 'map'"},
      {"missing map line", "type octile\nheight 2\nwidth 2\n..\n..\n", ":4: expected 'map', found '..'"},
      {"ends before map", "type octile\nheight 2\nwidth 2\n", ":4: file ends before the 'map' line"},
      {"short row", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n",
       ":6: row has 2 characters, expected 3 (the width)"},
      {"one-character row", "type octile\nheight 2\nwidth 3\nmap\n.\n...\n",
       ":5: row has 1 character, expected 3 (the width)"},
      {"empty row", "type octile\nheight 2\nwidth 3\nmap\n...\n\n...\n",
       ":6: row has 0 characters, expected 3 (the width)"},
      {"long row", "type octile\nheight 2\nwidth 3\nmap\n....\n...\n",
       ":5: row has 4 characters, expected 3 (the width)"},
      {"trailing whitespace", "type octile\nheight 2\nwidth 3\nmap\n...\n...  \n",
       ":6: row has 5 characters, expected 3 (the width); it ends in trailing whitespace"},
      {"unknown character", "type octile\nheight 2\nwidth 4\nmap\n....\n.@x.\n",
       ":6: unknown map character 'x' at column 3 (x=2); expected one of . G @ T O S W"},
      {"unknown control character", "type octile\nheight 1\nwidth 3\nmap\n\t..\n",
       ":5: unknown map character '\\x09' at column 1 (x=0); expected one of . G @ T O S W"},
      {"unknown byte", "type octile\nheight 1\nwidth 2\nmap\n.\xff\n",
       ":5: unknown map character '\\xff' at column 2 (x=1); expected one of . G @ T O S W"},
      {"missing rows", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n", ":7: map ends after 2 of 3 rows"},
      {"no rows at all", "type octile\nheight 3\nwidth 2\nmap\n", ":5: map ends after 0 of 3 rows"},
      {"trailing garbage", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n..\n",
       ":7: unexpected text after the last of the 2 map rows: '..'"},
      {"trailing garbage after blank", "type octile\nheight 1\nwidth 2\nmap\n..\n\nthe end\n",
       ":7: unexpected text after the last of the 1 map rows: 'the end'"},
      {"lone CR line ends", "type octile\rheight 1\rwidth 1\rmap\r.\r",
       ":1: a carriage return without a line feed (CR-only line endings are not supported; use LF or CR LF)"},
      {"CRLF error line numbers", "type octile\r\nheight 2\r\nwidth 2\r\nmap\r\n..\r\n.\r\n",
       ":6: row has 1 character, expected 2 (the width)"},
  };
  TempDir dir;
  int n = 0;
  for (const BadMap& c : cases) {
    SCOPED_TRACE(c.label);
    const auto path = dir.write("bad" + std::to_string(n++) + ".map", c.contents);
    EXPECT_EQ(parse_error_of([&] { (void)parse_map(path); }), path.string() + c.expected);
    // The in-memory parser reports the same, under the name it is given.
    EXPECT_EQ(parse_error_of([&] { (void)parse_map_text(c.contents, "mem.map"); }), "mem.map" + c.expected);
  }
}

TEST(MapParser, ParseErrorParts) {
  try {
    (void)parse_map_text("type octile\nheight 1\nwidth 1\nmap\nx\n", "some/dir/f.map");
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "some/dir/f.map");
    EXPECT_EQ(e.line(), 5u);
    EXPECT_EQ(e.message(), "unknown map character 'x' at column 1 (x=0); expected one of . G @ T O S W");
    EXPECT_EQ(std::string(e.what()), "some/dir/f.map:5: " + e.message());
    const std::runtime_error& base = e;  // derives from std::runtime_error
    EXPECT_NE(std::string(base.what()).find("f.map:5:"), std::string::npos);
  }
}

TEST(MapParser, LongGarbageIsTruncatedInMessages) {
  const std::string junk(100, 'z');
  EXPECT_EQ(parse_error_of([&] { (void)parse_map_text(junk, "f.map"); }),
            "f.map:1: expected 'type octile', found '" + std::string(40, 'z') + "...'");
}

TEST(MapParser, FileErrors) {
  TempDir dir;
  const auto missing = dir.path() / "no_such.map";
  EXPECT_EQ(parse_error_of([&] { (void)parse_map(missing); }), missing.string() + ":0: file not found");
  EXPECT_EQ(parse_error_of([&] { (void)parse_scenario(missing); }), missing.string() + ":0: file not found");
  EXPECT_EQ(parse_error_of([&] { (void)parse_map(dir.path()); }),
            dir.path().string() + ":0: is a directory, not a file");
}

TEST(MapParser, UnreadableFile) {
  TempDir dir;
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: cannot make a file unreadable";
  const auto locked = dir.write("locked.map", kSmallMap);
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  EXPECT_EQ(parse_error_of([&] { (void)parse_map(locked); }), locked.string() + ":0: cannot open file for reading");
}

// ---------------------------------------------------------------------------
// .scen
// ---------------------------------------------------------------------------

constexpr const char* kSmallScen =
    "version 1\n"
    "0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.82842712\n"
    "\n"
    "3\tmaps/x/small.map\t4\t3\t3\t0\t0\t2\t4\n";

TEST(ScenarioParser, SmallScenario) {
  TempDir dir;
  const auto problems = parse_scenario(dir.write("small.scen", kSmallScen));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].bucket, 0);
  EXPECT_EQ(problems[0].map, "small.map");
  EXPECT_EQ(problems[0].width, 4);
  EXPECT_EQ(problems[0].height, 3);
  EXPECT_EQ(problems[0].start, (Cell2{0, 0}));
  EXPECT_EQ(problems[0].goal, (Cell2{3, 2}));
  EXPECT_DOUBLE_EQ(problems[0].optimal_length, 3.82842712);
  EXPECT_EQ(problems[0].optimal_text, "3.82842712");
  EXPECT_EQ(problems[0].line, 2u);
  EXPECT_EQ(problems[1].bucket, 3);
  EXPECT_EQ(problems[1].map, "maps/x/small.map");
  EXPECT_EQ(problems[1].line, 4u);  // the blank line is skipped but counted
  EXPECT_EQ(problems[1].optimal_length, 4.0);

  const auto crlf = parse_scenario(dir.write(
      "crlf.scen",
      "version 1\r\n0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.82842712\r\n\r\n3\tmaps/x/small.map\t4\t3\t3\t0\t0\t2\t4"));
  ASSERT_EQ(crlf.size(), 2u);
  EXPECT_EQ(crlf[1].line, 4u);
  EXPECT_EQ(crlf[1].optimal_text, "4");
  EXPECT_EQ(crlf[0].optimal_text, "3.82842712");

  const auto spaces = parse_scenario_text("version 1.0\n0 small.map 4 3 0 0 3 2 3.5\n", "s.scen");
  ASSERT_EQ(spaces.size(), 1u);
  EXPECT_EQ(spaces[0].goal, (Cell2{3, 2}));

  // Nothing to plan is an error, not "solved 0/0" (issue 15).
  EXPECT_EQ(parse_error_of([] { (void)parse_scenario_text("version 1\n\n  \n", "only_version.scen"); }),
            "only_version.scen:1: the scenario holds no problem (nothing follows the 'version 1' line)");
}

TEST(ScenarioParser, MalformedInputGivesFileLineMessage) {
  const std::string fields_text = "(bucket map width height start_x start_y goal_x goal_y optimal_length), found ";
  struct BadScen {
    const char* label;
    std::string contents;
    std::string expected;
  };
  const std::vector<BadScen> cases = {
      {"empty", "", ":1: empty file, expected 'version 1'"},
      {"bad version", "version 2\n", ":1: expected 'version 1', found 'version 2'"},
      {"version garbled", "versoin 1\n", ":1: expected 'version 1', found 'versoin 1'"},
      {"no version line", "0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n",
       R"(:1: expected 'version 1', found '0\x09m.map\x098\x098\x090\x090\x091\x091\x091.4')"},
      {"too few fields", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\n",
       ":2: expected 9 tab-separated fields " + fields_text + "8"},
      {"too many fields", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\t7\n",
       ":2: expected 9 tab-separated fields " + fields_text + "10"},
      {"single field", "version 1\nhello\n", ":2: expected 9 tab-separated fields " + fields_text + "1"},
      {"non-numeric bucket", "version 1\nb\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n",
       ":2: field 1 (bucket) is not an integer: 'b'"},
      {"non-numeric width", "version 1\n0\tm.map\tabc\t8\t0\t0\t1\t1\t1.4\n",
       ":2: field 3 (width) is not an integer: 'abc'"},
      {"fractional start", "version 1\n0\tm.map\t8\t8\t0.5\t0\t1\t1\t1.4\n",
       ":2: field 5 (start_x) is not an integer: '0.5'"},
      {"non-numeric goal_y", "version 1\n0\tm.map\t8\t8\t0\t0\t1\ty\t1.4\n",
       ":2: field 8 (goal_y) is not an integer: 'y'"},
      {"empty field", "version 1\n0\tm.map\t8\t8\t\t0\t1\t1\t1.4\n", ":2: field 5 (start_x) is empty"},
      {"empty map", "version 1\n0\t\t8\t8\t0\t0\t1\t1\t1.4\n", ":2: field 2 (map) is empty"},
      {"non-numeric optimal", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.2.3\n",
       ":2: field 9 (optimal_length) is not a number: '1.2.3'"},
      {"infinite optimal", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\tinf\n",
       ":2: field 9 (optimal_length) is not a number: 'inf'"},
      {"hex optimal", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t0x10\n",
       ":2: field 9 (optimal_length) is not a number: '0x10'"},
      {"negative optimal", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t-1\n",
       ":2: field 9 (optimal_length) must be >= 0, found '-1'"},
      {"negative bucket", "version 1\n-1\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n",
       ":2: field 1 (bucket) must be >= 0, found -1"},
      {"zero width", "version 1\n0\tm.map\t0\t8\t0\t0\t1\t1\t1.4\n",
       ":2: field 3 (width) must be in 1..1048576, found 0"},
      {"start outside", "version 1\n0\tm.map\t8\t8\t8\t0\t1\t1\t1.4\n", ":2: start (8, 0) is outside the 8x8 map"},
      {"goal outside", "version 1\n0\tm.map\t8\t6\t0\t0\t1\t6\t1.4\n", ":2: goal (1, 6) is outside the 8x6 map"},
      {"negative coordinate", "version 1\n0\tm.map\t8\t8\t0\t-1\t1\t1\t1.4\n",
       ":2: start (0, -1) is outside the 8x8 map"},
      {"huge coordinate", "version 1\n0\tm.map\t8\t8\t0\t0\t4294967296\t1\t1.4\n",
       ":2: field 7 (goal_x) is out of range: '4294967296'"},
      {"error on a later line", "version 1\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\n\n0\tm.map\t8\t8\t0\t0\t1\tq\t1.4\n",
       ":4: field 8 (goal_y) is not an integer: 'q'"},
      {"CRLF error line", "version 1\r\n0\tm.map\t8\t8\t0\t0\t1\t1\t1.4\r\n0\tm.map\t8\t8\t0\t0\t1\t1\r\n",
       ":3: expected 9 tab-separated fields " + fields_text + "8"},
  };
  TempDir dir;
  int n = 0;
  for (const BadScen& c : cases) {
    SCOPED_TRACE(c.label);
    const auto path = dir.write("bad" + std::to_string(n++) + ".scen", c.contents);
    EXPECT_EQ(parse_error_of([&] { (void)parse_scenario(path); }), path.string() + c.expected);
    EXPECT_EQ(parse_error_of([&] { (void)parse_scenario_text(c.contents, "mem.scen"); }), "mem.scen" + c.expected);
  }
}

TEST(ScenarioParser, ValidateAgainstMap) {
  const MovingAiMap map = parse_map_text(kSmallMap, "dir/small.map");
  ASSERT_EQ(map.name, "small.map");
  const std::string good = "version 1\n0\tmaps/small.map\t4\t3\t0\t0\t3\t2\t3.82842712\n";
  EXPECT_NO_THROW(validate_scenario_against_map(parse_scenario_text(good, "s.scen"), map, "s.scen"));

  struct Case {
    const char* label;
    std::string line;  // the problem line (line 3 of the scenario; line 2 is fine)
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"size mismatch", "0\tsmall.map\t4\t4\t0\t0\t3\t2\t1",
       "s.scen:3: map size 4x4 (width x height) does not match the map's 4x3"},
      {"swapped size", "0\tsmall.map\t3\t4\t0\t0\t2\t2\t1",
       "s.scen:3: map size 3x4 (width x height) does not match the map's 4x3"},
      {"blocked start", "0\tsmall.map\t4\t3\t1\t0\t3\t2\t1", "s.scen:3: start (1, 0) is blocked in the map"},
      {"blocked goal", "0\tsmall.map\t4\t3\t0\t0\t2\t1\t1", "s.scen:3: goal (2, 1) is blocked in the map"},
      {"other map", "0\tmaps/other.map\t4\t3\t0\t0\t3\t2\t1",
       "s.scen:3: scenario is for map 'maps/other.map', not 'small.map'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    const auto problems = parse_scenario_text(good + c.line + "\n", "s.scen");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(parse_error_of([&] { validate_scenario_against_map(problems, map, "s.scen"); }), c.expected);
    const auto why = check_problem_against_map(problems[1], map);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ("s.scen:3: " + *why, c.expected);
  }

  // Coordinates outside the map (possible when the scenario's size is not checked against it first).
  ScenarioProblem p;
  p.map = "small.map";
  p.width = 4;
  p.height = 3;
  p.start = Cell2{-1, 0};
  EXPECT_EQ(check_problem_against_map(p, map), std::optional<std::string>("start (-1, 0) is outside the map"));
  // No name check for a map without a name.
  MovingAiMap anonymous{"", map.grid};
  const auto other = parse_scenario_text("version 1\n0\tother.map\t4\t3\t0\t0\t3\t2\t1\n", "s.scen");
  EXPECT_NO_THROW(validate_scenario_against_map(other, anonymous, "s.scen"));
}

}  // namespace
}  // namespace mrmha::grid

namespace mrmha::grid {
namespace {

using test::parse_error_of;

// Issue 15: hostile Moving AI files.
TEST(HostileMovingAi, RowsAreCountedBeforeTheCellsAreAllocated) {
  // A five-line file claiming 1 048 576 x 4000 cells reserved 4 GB before reading a row.
  EXPECT_EQ(parse_error_of([] { (void)parse_map_text("type octile\nheight 4000\nwidth 1048576\nmap\n.\n", "m.map"); }),
            "m.map:6: map ends after 1 of 4000 rows");
}

TEST(HostileMovingAi, NonRegularFilesAndBadNames) {
  EXPECT_EQ(parse_error_of([] { (void)parse_map("/dev/zero"); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as file)");
  EXPECT_EQ(parse_error_of([] { (void)parse_scenario("/dev/zero"); }),
            "/dev/zero:0: not a regular file (a device, FIFO or socket cannot be read as file)");
  EXPECT_EQ(parse_error_of(
                [] { (void)parse_scenario_text("version 1\n0\ta\x1b.map\t8\t8\t0\t0\t1\t1\t1.41421356\n", "s.scen"); }),
            "s.scen:2: field 2 (map) 'a\\x1b.map' holds the control character \\x1b at offset 1");
  EXPECT_EQ(parse_error_of([] { (void)parse_scenario_text("version 1\r0\tm.map\t8\t8\t0\t0\t1\t1\t1\r", "s.scen"); }),
            "s.scen:1: a carriage return without a line feed (CR-only line endings are not supported; use LF or CR "
            "LF)");
}

}  // namespace
}  // namespace mrmha::grid
