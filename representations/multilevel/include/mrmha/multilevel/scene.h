#pragma once
// Multi-level scenes (thesis Fig. 2.4): ground and platform levels, joined by
// staircases and ladders. This header holds the scene as data and its text
// format; multilevel_graph.h turns a scene into a search graph.
//
// The text format (full reference with examples: docs/multilevel_scenes.md):
//
//   mrmha-scene 1                          first non-comment line: the format version
//   name NAME                              optional
//   size WIDTH HEIGHT                      required, before the first level
//   cost KEY VALUE                         optional, any number of lines
//   level NAME Z                           then exactly HEIGHT rows of WIDTH cells
//   stairs NAME LEVEL_A XA YA LEVEL_B XB YB
//   step X Y Z                             one or more, from the A end to the B end
//   end
//   ladder NAME LEVEL_A XA YA LEVEL_B XB YB RUNGS
//   point NAME LEVEL X Y                   start / goal points ("start", "goal", ...)
//
// Cells: '.' walkable floor; '#' wall, '-' no floor, 'S' stair footprint and
// 'L' ladder footprint are all not walkable. Coordinates are (x = column,
// y = row), from 0 at the top-left, as in Moving AI maps. Blank lines and
// lines whose first non-blank character is '#' are skipped outside level
// grids; a token starting with '#' ends a line. LF or CRLF line endings.
//
// Every malformed input throws ParseError, whose what() reads
// "FILE:LINE: what is wrong" (lines from 1; LINE 0 is the file as a whole:
// it cannot be opened, or a required section is missing).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/engine/input_error.h"
#include "mrmha/heuristics/occupancy_grid.h"

namespace mrmha::multilevel {

using heuristics::Cell2;
using heuristics::OccupancyGrid2D;

/// Malformed input: what() reads "FILE:LINE: what is wrong" (see engine/input_error.h).
using ParseError = InputError;

/// Costs of the moves that are not plain walking (walking costs 1 straight,
/// sqrt(2) diagonal). All must be finite; all but stair_climb must be > 0.
struct CostModel {
  double stair_move = 2.0;   // per unit of planar distance on a staircase
  double stair_climb = 1.0;  // per unit of height change on a staircase (>= 0)
  double rung = 1.0;         // one rung up or down a ladder
  double mount = 2.0;        // foot cell <-> lowest rung
  double dismount = 2.0;     // highest rung <-> top cell
};

struct Level {
  std::string name;
  double z = 0.0;
  OccupancyGrid2D walkable;       // passable = walkable floor
  std::vector<std::string> rows;  // the rows as written
  std::size_t line = 0;           // line of the "level" keyword
};

/// A walkable cell of a level, as an end of a staircase or ladder or a point.
struct LevelCell {
  std::size_t level = 0;
  Cell2 cell;
};

struct StairStep {
  Cell2 cell;
  double z = 0.0;
  std::size_t line = 0;
};

/// A staircase: end A (a walkable cell), steps[0], ..., steps.back(), end B.
/// Consecutive cells of that chain are 8-neighbours (distinct, Chebyshev
/// distance 1). Each move along the chain, including the two transitions
/// between a walkable end and its step, costs
///     stair_move * planar distance + stair_climb * |height change|.
struct Stairs {
  std::string name;
  LevelCell a;
  LevelCell b;
  std::vector<StairStep> steps;
  std::size_t line = 0;
};

/// A ladder from the foot cell (end A) to the top cell (end B), which are the
/// same cell or 8-neighbours. Its states are the rungs 0 .. rungs-1 (0 next to
/// the foot), at the foot's planar position and heights evenly spaced strictly
/// between the two levels. Moves: foot <-> rung 0 (mount), rung i <-> i+1
/// (rung), rung rungs-1 <-> top (dismount).
struct Ladder {
  std::string name;
  LevelCell a;  // foot
  LevelCell b;  // top
  std::int32_t rungs = 1;
  std::size_t line = 0;
};

struct NamedPoint {
  std::string name;
  LevelCell at;
  std::size_t line = 0;
};

struct Scene {
  std::string file;  // for messages: where the scene came from
  std::string name;
  std::int32_t width = 0;
  std::int32_t height = 0;
  CostModel costs;
  std::vector<Level> levels;
  std::vector<Stairs> stairs;
  std::vector<Ladder> ladders;
  std::vector<NamedPoint> points;

  /// Index of the level, point, ... called `name`; -1 when there is none.
  [[nodiscard]] std::ptrdiff_t level_index(std::string_view name) const noexcept;
  [[nodiscard]] const NamedPoint* find_point(std::string_view name) const noexcept;
};

/// Limits that keep a hostile file from exhausting memory.
inline constexpr std::int32_t kMaxSceneSide = 4096;
inline constexpr std::size_t kMaxSceneCells = std::size_t{1} << 24;  // width * height * levels
inline constexpr std::int32_t kMaxLadderRungs = 100000;
inline constexpr std::size_t kMaxStairSteps = 100000;
/// Steps of all staircases and rungs of all ladders together (each is a state of the graph).
inline constexpr std::size_t kMaxConnectorStates = std::size_t{1} << 24;

/// Reads a scene file; errors name `path` as given.
[[nodiscard]] Scene parse_scene(const std::filesystem::path& path);
/// Parses scene text; `file` is used for error messages and Scene::file.
[[nodiscard]] Scene parse_scene_text(std::string_view text, const std::string& file);

/// The semantic checks parse_scene applies after reading (sizes, level
/// indices, ends on walkable cells and in bounds, adjacency along staircases,
/// ladder ends next to each other, distinct levels at the two ends, unique
/// names, costs), for scenes built in code. Throws ParseError naming
/// scene.file and the line stored in the offending item.
void validate_scene(const Scene& scene);

/// The cost of a move along a staircase between planar cells a and b at
/// heights za and zb, under `costs`.
[[nodiscard]] double stair_move_cost(const CostModel& costs, Cell2 a, double za, Cell2 b, double zb) noexcept;

/// Height of rung `i` of `ladder`.
[[nodiscard]] double rung_height(const Scene& scene, const Ladder& ladder, std::int32_t i) noexcept;

}  // namespace mrmha::multilevel
