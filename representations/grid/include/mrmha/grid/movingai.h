#pragma once
// Moving AI grid benchmark files (.map and .scen), see data/movingai/README.md.
//
// .map:  "type octile", "height H", "width W" (these two in either order),
//        "map", then H rows of exactly W characters. '.' and 'G' are
//        passable; '@', 'T', 'O', 'S' and 'W' are blocked; anything else is an
//        error. Header keywords and values are separated by blanks; blank
//        lines after the last row are allowed, anything else there is an error.
// .scen: "version 1" (or "version 1.0"), then one problem per line:
//        bucket, map, width, height, start_x, start_y, goal_x, goal_y,
//        optimal_length, tab-separated (blank-separated lines are accepted
//        too when they contain no tab). Blank lines are skipped.
// Both: LF or CRLF line endings; the last line may lack its newline.
//
// Every malformed input throws ParseError, whose what() reads
// "FILE:LINE: what is wrong" (lines counted from 1; LINE is 0 for problems
// with the file as a whole, such as a file that cannot be opened).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/engine/input_error.h"
#include "mrmha/heuristics/occupancy_grid.h"

namespace mrmha::grid {

using heuristics::Cell2;
using heuristics::OccupancyGrid2D;

/// Malformed input: what() reads "FILE:LINE: what is wrong" (see engine/input_error.h).
using ParseError = InputError;

struct MovingAiMap {
  std::string name;  // base name of the file, e.g. "arena.map"
  OccupancyGrid2D grid;
};

/// Reads a .map file. The name is the path's file name.
[[nodiscard]] MovingAiMap parse_map(const std::filesystem::path& path);
/// Parses .map text; `file` is used for error messages and the name (its base name).
[[nodiscard]] MovingAiMap parse_map_text(std::string_view text, const std::string& file);

struct ScenarioProblem {
  std::int64_t bucket = 0;
  std::string map;  // as printed, possibly with a folder prefix ("maps/dao/arena.map")
  std::int32_t width = 0;
  std::int32_t height = 0;
  Cell2 start;
  Cell2 goal;
  double optimal_length = 0.0;
  std::string optimal_text;  // the optimal length as printed (for optimal_tolerance)
  std::size_t line = 0;      // line in the .scen file, from 1
};

/// Reads a .scen file. Checks each problem against its own width and height
/// (coordinates inside), not against a map: see validate_scenario_against_map.
/// A file with no problem after its 'version 1' line is refused (at line 1).
[[nodiscard]] std::vector<ScenarioProblem> parse_scenario(const std::filesystem::path& path);
[[nodiscard]] std::vector<ScenarioProblem> parse_scenario_text(std::string_view text, const std::string& file);

/// Why `problem` does not fit `map` (map name, size, coordinates inside,
/// start and goal passable), or nullopt when it does. The map name is compared
/// by base name, and only when map.name is not empty.
[[nodiscard]] std::optional<std::string> check_problem_against_map(const ScenarioProblem& problem,
                                                                   const MovingAiMap& map);
/// Throws ParseError("scenario_file:LINE: ...") for the first problem that does not fit.
void validate_scenario_against_map(const std::vector<ScenarioProblem>& problems, const MovingAiMap& map,
                                   const std::string& scenario_file);

/// The comparison tolerance for an optimal length printed as `printed`: one
/// unit of its last printed digit plus 1e-6 ("4" -> 1 + 1e-6,
/// "2.82843" -> 1e-5 + 1e-6). Throws std::invalid_argument when `printed` is
/// not a decimal number.
[[nodiscard]] double optimal_tolerance(std::string_view printed);
/// |cost - optimal_length| <= optimal_tolerance(optimal_text).
[[nodiscard]] bool matches_optimal(const ScenarioProblem& problem, double cost);

/// "maps/dao/arena.map" -> "arena.map" (either slash).
[[nodiscard]] std::string_view base_name(std::string_view path) noexcept;

}  // namespace mrmha::grid
