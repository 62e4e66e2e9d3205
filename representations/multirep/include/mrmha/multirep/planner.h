#pragma once
// MultiPlanner: the planning phase of thesis 2.5 (Tables 2.1-2.3) on a scene
// for a robot: MR-MHA* over the bipedal, ladder and crawl representations at
// once (MultiGraph, heuristics.h), or weighted A* with the joint anchor; the
// entry point of `mrmha plan --representations all` and of the industrial
// experiment (bench_industrial).
//
// A goal is a named goal of the scene, reached standing (bipedal): the
// midpoint of the soles within tolerance_xy of the goal, both feet within
// footstep::kGoalHeightTolerance of its height, both headings within
// tolerance_yaw (footstep::FootstepPlanner::at_goal's rule).
//
// The plan is cut into segments: maximal runs of edges in one representation
// with one executable flag (bipedal: executable by the walking controller on
// flat ground off stairs, not on stairs; ladder and crawl: executable), and
// the transitions between them.
//
// Threads: one MultiPlanner per caller thread; inside a plan the search uses
// request.search.parallel.threads workers.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/multirep/heuristics.h"
#include "mrmha/multirep/multi_graph.h"

namespace mrmha::multirep {

using footstep::PlanStatus;

struct MultiPlanRequest {
  std::string goal;
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;  // the start stance (footstep::FootstepGraph::add_start)
  /// The planner (make_planner(): astar and wastar search with the joint
  /// anchor, mrmha with every list; imha and smha need one representation and
  /// are refused), its weights and threads; checked by PlannerConfig::validate().
  /// Thesis Table 2.1 runs mrmha with w1 10, w2 100 and wastar with w 100.
  PlannerConfig search;
  /// Inadmissible heuristics per representation (default: default_heuristic_kinds()).
  std::vector<std::vector<JointHeuristicKind>> inadmissible;
  std::uint64_t max_expansions = 100000;
  /// Seconds of the whole plan: the goal's fields (when this plan builds them) and the search; +infinity:
  /// none; NaN or <= 0 throws std::invalid_argument. Fields not built in time: status Timeout, not cached.
  double time_limit = 60.0;
  /// Told every heuristics::kFieldProgressSeconds while this plan builds its goal's fields (a large scene).
  heuristics::FieldProgress field_progress;
  bool record_expansions = false;  // keep the expanded states' anchor points and representations (drawings)
};

/// A maximal run of edges in one representation with one executable flag.
struct Segment {
  Rep rep = Rep::Bipedal;
  std::string element;    // what it uses: a staircase, ladder or passage name, or the surface walked on
  std::size_t first = 0;  // index into MultiPlanReport::states of its first state
  std::size_t last = 0;   // ... and of its last (last > first)
  double cost = 0.0;
  bool executable = true;  // by that representation's controller (the tracking phase runs where not)
};

/// An edge between two representations.
struct TransitionRecord {
  TransitionKind kind = TransitionKind::MountLadder;
  std::string portal;    // ladder name or "<passage> end +1"
  std::size_t from = 0;  // index of the source state (the target is from + 1)
  double cost = 0.0;
};

struct MultiPlanReport {
  PlanStatus status = PlanStatus::NoSolution;
  std::string message;
  std::string planner;             // Planner::name() of the planner that ran
  std::vector<JointState> states;  // start ... goal
  std::vector<double> edge_costs;  // states.size() - 1
  std::vector<Segment> segments;
  std::vector<TransitionRecord> transitions;
  std::string route;  // the elements crossed between levels, in order: "stairs_a", "ladder_a", "crawl_duct, stairs_b"
  double cost = 0.0;
  double bound = 0.0;
  double start_h = 0.0;        // the joint anchor at the start
  double field_seconds = 0.0;  // building the goal's fields (0 when cached)
  double plan_seconds = 0.0;
  SearchResult search;
  std::vector<Eigen::Vector3d> expanded;  // anchor points of the expanded states, every representation's
  std::vector<Rep> expanded_rep;          // ... and their representations (record_expansions)
};

/// Whether the walking controller executes a step (flat, on and off no stairs).
[[nodiscard]] bool step_executable(const MultiGraph& graph, const footstep::FootstepState& from,
                                   const footstep::FootstepState& to);
/// Fills segments, transitions and route of a report from its states and edge costs.
void describe_plan(const MultiGraph& graph, MultiPlanReport& report);

class MultiPlanner {
 public:
  /// Builds the graph over `world` (a world::World to borrow or a Scene to build one from: world::WorldHolder)
  /// and the route fields (seconds: see route_seconds()) within `limits` (heuristics::FieldTimeout past its
  /// deadline); `robot` (and a borrowed world) must outlive the planner.
  MultiPlanner(world::WorldHolder world, const robot::Robot& robot, footstep::FootstepSet steps,
               MultiGraphParams params = {}, const RouteFieldLimits& limits = {});
  /// Plans; throws std::invalid_argument for an unknown goal, bad heuristic
  /// lists or a bad request.search (PlannerConfig::validate(), make_planner()).
  [[nodiscard]] MultiPlanReport plan(const MultiPlanRequest& request);

  [[nodiscard]] const world::World& world() const noexcept { return world_.get(); }
  [[nodiscard]] MultiGraph& graph() noexcept { return *graph_; }
  [[nodiscard]] const MultiGraph& graph() const noexcept { return *graph_; }
  [[nodiscard]] const RouteFields& routes() const noexcept { return routes_; }
  /// The fields of a goal (built on first use; heuristics::FieldTimeout past `deadline`, nothing cached then).
  [[nodiscard]] const JointGoalFields& fields(
      const std::string& goal, std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline,
      const heuristics::FieldProgress& progress = {});
  [[nodiscard]] bool at_goal(const JointState& s, const world::Goal& goal) const;
  [[nodiscard]] double route_seconds() const noexcept { return routes_.build_seconds; }

 private:
  world::WorldHolder world_;
  std::unique_ptr<MultiGraph> graph_;
  RouteFields routes_;
  std::map<std::string, std::unique_ptr<JointGoalFields>> fields_;
};

}  // namespace mrmha::multirep
