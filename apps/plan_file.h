#pragma once
// Reading a plan back: the JSON that `mrmha plan --json` writes with all
// representations (plan_multi.cpp's write_json; docs/plan.md, "mrmha track"),
// for `mrmha track`. What is read:
//
//   {"scene": FILE, "scene_digest": HEX (optional: older plans have none),
//    "goal": NAME, "robot": FILE, "representations": "all",
//    "runs": [{"run", "status", "message",
//              "segments": [{"rep", "element", "first", "last", "cost", "executable"}],
//              "states": [{"rep", "point": [x, y, z],
//                          bipedal: "left": [x, y, z, yaw], "right": [x, y, z, yaw]}]}]}
//
// Every other field is ignored. A bipedal state becomes a
// footstep::FootstepState with both feet's poses; its surfaces and `next` are
// left at their defaults (make_bipedal_tunnel finds the surfaces and the
// moving foot). A plan of `--representations bipedal` (steps, no segments) is
// refused by name.
// Errors: std::runtime_error naming the file and, past parsing, the JSON path
// ("plan.json: runs[0].states[12].left: expected 4 numbers"); malformed JSON
// with its line and column ("plan.json:3:17: malformed JSON: ..."). The file
// must be a regular file of at most kMaxPlanFileBytes.
// Threads: read_plan_file is reentrant (no shared state).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/footstep/footstep_graph.h"

namespace mrmha::cli {

/// The largest plan file read (64 MiB; a plan of 20 states is 5 KiB).
inline constexpr std::uintmax_t kMaxPlanFileBytes = std::uintmax_t{64} << 20U;

struct PlanFileSegment {
  std::string rep;  // "bipedal", "ladder", "crawl"
  std::string element;
  std::size_t first = 0;  // states first..last (into PlanFileRun::states)
  std::size_t last = 0;
  double cost = 0.0;  // NaN when the file has null
  bool executable = true;
};

struct PlanFileState {
  std::string rep;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::optional<footstep::FootstepState> bipedal;  // rep "bipedal": the feet (surfaces, next left default)
};

struct PlanFileRun {
  std::size_t index = 0;  // its position in "runs"
  std::string status;     // "solved", "timeout", ...
  std::string message;
  std::vector<PlanFileSegment> segments;  // checked: first <= last < states.size()
  std::vector<PlanFileState> states;
  [[nodiscard]] bool solved() const { return status == "solved"; }
};

struct PlanFile {
  std::string path;                         // as given
  std::string scene;                        // the scene file the plan was made on, as the planner was given it
  std::optional<std::string> scene_digest;  // digest.h; none in plans written before it existed
  std::string goal;
  std::string robot;
  std::vector<PlanFileRun> runs;
};

/// Reads and checks `path` (see the header comment). Throws std::runtime_error.
[[nodiscard]] PlanFile read_plan_file(const std::string& path);

/// The same from the text of a file named `path` (tests, and read_plan_file itself).
[[nodiscard]] PlanFile parse_plan_file(const std::string& text, const std::string& path);

}  // namespace mrmha::cli
