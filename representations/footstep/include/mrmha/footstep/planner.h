#pragma once
// FootstepPlanner: footstep planning on a scene for a robot with any planner
// of make_planner() (weighted A* or MR-MHA* in the thesis: the bipedal
// representation alone, Fig. 2.11), the entry point of
// `mrmha plan --representations bipedal` and of the footstep experiment.
//
// A goal is a named goal of the scene (world::Goal): reached when the point
// midway between the soles is within tolerance_xy of the goal's position, both
// feet stand within kGoalHeightTolerance of its height, and both headings are
// within tolerance_yaw of its yaw. The goal's fields (heuristics.h) are built
// on the first plan to it and kept for later plans.
//
// Each plan starts from an empty state registry (FootstepGraph::clear_states):
// ids of an earlier plan's states are invalid after the next plan.
//
// Threads: one FootstepPlanner per thread of the caller; inside a plan the
// search uses request.search.parallel.threads workers (edge-level and
// queue-level parallelism).

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/heuristics.h"

namespace mrmha::footstep {

inline constexpr double kGoalHeightTolerance = 0.05;

/// The goal of that name; throws std::invalid_argument naming the scene's goals otherwise.
[[nodiscard]] const world::Goal& find_goal(const world::Scene& scene, const std::string& name);
/// The goal rule of the header comment for a stance.
[[nodiscard]] bool stance_at_goal(const FootstepState& st, const world::Goal& goal);
/// The message of a plan whose goal fields were not built within its time limit (`e`: heuristics::FieldTimeout):
/// "goal 'G': walk field: not built within the time limit (1 s; ...)".
[[nodiscard]] std::string field_timeout_message(const std::string& goal, const std::exception& e, double time_limit);

struct PlanRequest {
  std::string goal;         // name of a goal of the scene
  double x = 0.0, y = 0.0;  // where the robot stands (midway between its feet), facing yaw
  double z = 0.0;           // height hint: the feet go onto the highest surface within +-0.3 of it
  double yaw = 0.0;
  /// The planner (make_planner(): astar and wastar search with the anchor;
  /// imha, smha and mrmha with the anchor and the inadmissible heuristics),
  /// its weights and threads; checked by PlannerConfig::validate().
  PlannerConfig search;
  /// Inadmissible heuristics of the MHA* planners, in queue order (default:
  /// walk, stairs, and ladder when the scene has a ladder).
  std::vector<FootHeuristicKind> inadmissible;
  std::uint64_t max_expansions = 200000;
  /// Seconds of the whole plan: the goal's fields (when this plan builds them) and the search; +infinity:
  /// none; NaN or <= 0 throws std::invalid_argument. Fields not built in time: status Timeout, not cached.
  double time_limit = 60.0;
  /// Told every heuristics::kFieldProgressSeconds while this plan builds its goal's fields (a large scene).
  heuristics::FieldProgress field_progress;
  bool record_expansions = false;  // keep the expanded states (for drawings)
};

enum class PlanStatus {
  Solved,
  NoSolution,        // the goal cannot be reached from the start (search exhausted, or no route in the anchor field)
  StartUnsupported,  // a start sole is not fully on one horizontal surface
  StartInCollision,  // the start stance hits the world
  Timeout,
  ExpansionLimit,
  Cancelled,
};
[[nodiscard]] const char* to_string(PlanStatus s) noexcept;
/// The plan status of a search's status (InvalidStart: StartUnsupported; InvalidGoal: NoSolution).
[[nodiscard]] PlanStatus plan_status(SearchStatus s) noexcept;

struct PlannedStep {
  Foot foot = Foot::Left;  // the foot that moved onto `pose`
  FootPose pose;
  FootPose from;
  std::string surface;     // SupportSurface::name of `pose`
  double cost = 0.0;       // of this step
  bool executable = true;  // by the walking controller: flat (no height change, off stairs); else tracking is needed
};

struct PlanReport {
  PlanStatus status = PlanStatus::NoSolution;
  std::string message;
  std::string planner;  // Planner::name() of the planner that ran
  FootstepState start;
  std::vector<PlannedStep> steps;
  std::vector<FootstepState> states;  // start ... goal
  double cost = 0.0;
  double bound = 0.0;                   // proven suboptimality factor
  double start_h = 0.0;                 // anchor heuristic at the start
  double field_seconds = 0.0;           // building the goal's fields (0 when cached)
  double plan_seconds = 0.0;            // the search
  SearchResult search;                  // statistics
  std::vector<FootPose> expanded_feet;  // the foot that moved into each expanded state (record_expansions)
};

class FootstepPlanner {
 public:
  /// The graph over `world`: a world::World to borrow or a Scene to build one from (world::WorldHolder);
  /// `robot` (and a borrowed world) must outlive the planner.
  FootstepPlanner(world::WorldHolder world, const robot::Robot& robot, FootstepSet steps, FootstepParams params = {},
                  FieldOptions fields = {});
  /// Plans; throws std::invalid_argument for an unknown goal name or a bad
  /// request.search (PlannerConfig::validate()).
  [[nodiscard]] PlanReport plan(const PlanRequest& request);

  [[nodiscard]] const world::World& world() const noexcept { return world_.get(); }
  [[nodiscard]] FootstepGraph& graph() noexcept { return *graph_; }
  [[nodiscard]] const FootstepGraph& graph() const noexcept { return *graph_; }
  /// The fields of a goal (built on first use; heuristics::FieldTimeout past `deadline`, nothing cached then).
  [[nodiscard]] const GoalFields& fields(const std::string& goal,
                                         std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline,
                                         const heuristics::FieldProgress& progress = {});
  /// Whether a state satisfies the goal.
  [[nodiscard]] bool at_goal(const FootstepState& st, const world::Goal& goal) const;

 private:
  world::WorldHolder world_;
  std::unique_ptr<FootstepGraph> graph_;
  FieldOptions field_options_;
  std::map<std::string, GoalFields> fields_;
};

}  // namespace mrmha::footstep
