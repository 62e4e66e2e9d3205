#pragma once
// The heuristics of the multi-representation graph (thesis Fig. 2.5 and
// section 2.5.3): one consistent anchor over all representations (h_0^ld)
// and per-representation lists of inadmissible heuristics.
//  JointAnchor (consistent, admissible, never infinite, every representation):
//    h(s) = 2 max(0, |p(s) - g| - r), p = MultiGraph::anchor_point(), g the
//    goal's stance midpoint, r = sqrt(tolerance_xy^2 + 0.05^2); every edge
//    costs at least 2 |dp| (each representation's costs, the transitions' by
//    definition) and x -> 2 max(0, |x - g| - r) is 2-Lipschitz.
//  Inadmissible (JointHeuristicKind): bipedal walk, walk_heading, walk_stairs,
//    via_ladder, via_passage; ladder ladder_dijkstra; crawl crawl_dijkstra;
//    goal-independent fields in RouteFields (built once per graph), the goal's
//    in JointGoalFields, whose route constants chain portals (any sequence of
//    ladders and passages, relaxed over the graph of portals).
// The proof edge by edge and every heuristic's definition: docs/multirep.md,
// "Heuristics".
// Thread safety: immutable after construction; evaluate() is thread-safe.

#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/crawl/heuristics.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/footstep/heuristics.h"
#include "mrmha/ladder/heuristics.h"
#include "mrmha/multirep/multi_graph.h"

namespace mrmha::multirep {

/// Fields that do not depend on the goal: built once per graph.
struct RouteFields {
  std::vector<std::unique_ptr<heuristics::WalkField>> approach;  // [ladder portal] walk field to its approach point
  std::vector<std::unique_ptr<ladder::LadderGoalFields>> ladder_top;  // [ladder portal] ladder fields to the top region
  std::vector<double> ladder_climb;  // [ladder portal] mount + dijkstra at the first mount state
  std::vector<std::unique_ptr<heuristics::WalkField>> stand;  // [passage portal] walk field to its standing point
  std::vector<crawl::CrawlGoalFields> crawl_to;               // [passage portal] crawl field to its crawl point
  double build_seconds = 0.0;
};
/// The deadline and progress of building the route fields (a whole-scene walk field per ladder and passage
/// portal): heuristics::FieldTimeout past the deadline.
struct RouteFieldLimits {
  std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline;
  heuristics::FieldProgress progress;
};
[[nodiscard]] RouteFields make_route_fields(const MultiGraph& graph, const RouteFieldLimits& limits = {});

/// The fields and route constants of one goal.
struct JointGoalFields {
  std::string goal;
  Eigen::Vector3d point{0.0, 0.0, 0.0};
  double radius = 0.0;  // r of the anchor
  footstep::GoalFields bipedal;
  // Route constants, through any sequence of portals (the walk to the goal, or to another portal and on):
  std::vector<double> after_ladder;   // [ladder portal] dismount + onward from the top stance (+inf: none)
  std::vector<double> after_passage;  // [passage portal] stand + onward from its out stance (+inf: none)
  std::vector<double> via_passage;    // [passage portal] kneel + crawl to the best far end + its after_passage
  double build_seconds = 0.0;
};
/// Throws std::invalid_argument for an unknown goal, heuristics::FieldTimeout past `deadline`.
[[nodiscard]] JointGoalFields make_joint_goal_fields(
    const MultiGraph& graph, const RouteFields& routes, const std::string& goal,
    std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline,
    const heuristics::FieldProgress& progress = {});

/// The walk_heading heuristic's price of turning, per radian: turning in
/// place takes two steps (about 0.3 each) per primitive turn of 0.39 rad.
inline constexpr double kTurnCostPerRadian = 1.5;

class JointAnchor final : public Heuristic {
 public:
  JointAnchor(const MultiGraph& graph, const Eigen::Vector3d& goal, double radius)
      : graph_(graph), goal_(goal), radius_(radius) {}
  [[nodiscard]] double evaluate(StateId s) const override { return evaluate(graph_.state(s)); }
  [[nodiscard]] double evaluate(const JointState& s) const;
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] bool consistent() const override { return true; }
  [[nodiscard]] std::string name() const override { return "joint_anchor"; }

 private:
  const MultiGraph& graph_;
  Eigen::Vector3d goal_;
  double radius_;
};

enum class JointHeuristicKind { Walk, WalkHeading, WalkStairs, ViaLadder, ViaPassage, LadderDijkstra, CrawlDijkstra };
/// "walk", "walk_heading", "walk_stairs", "via_ladder", "via_passage", "ladder_dijkstra", "crawl_dijkstra".
[[nodiscard]] const char* to_string(JointHeuristicKind k) noexcept;
/// The representation a kind belongs to.
[[nodiscard]] Rep rep_of(JointHeuristicKind k) noexcept;

/// One inadmissible heuristic; defined on the states of its representation
/// (+inf on the others: MR-MHA* never asks, a successor enters only its own
/// representation's queues).
class JointHeuristic final : public Heuristic {
 public:
  JointHeuristic(const MultiGraph& graph, const RouteFields& routes, const JointGoalFields& goal,
                 JointHeuristicKind kind);
  [[nodiscard]] double evaluate(StateId s) const override { return evaluate(graph_.state(s)); }
  [[nodiscard]] double evaluate(const JointState& s) const;
  [[nodiscard]] bool admissible() const override { return false; }
  [[nodiscard]] bool consistent() const override { return false; }
  [[nodiscard]] std::string name() const override { return to_string(kind_); }
  [[nodiscard]] JointHeuristicKind kind() const noexcept { return kind_; }

 private:
  const MultiGraph& graph_;
  const RouteFields& routes_;
  const JointGoalFields& goal_;
  JointHeuristicKind kind_;
  std::unique_ptr<footstep::FootHeuristic> walk_;  // Walk or WalkStairs
  std::vector<std::unique_ptr<ladder::LadderHeuristic>> ladder_;
};

/// The kinds that make sense on this graph, per representation (bipedal:
/// walk, walk_stairs, via_ladder with a ladder portal, via_passage with a passage
/// portal; ladder: ladder_dijkstra with a ladder portal; crawl: crawl_dijkstra
/// with a passage portal).
[[nodiscard]] std::vector<std::vector<JointHeuristicKind>> default_heuristic_kinds(const MultiGraph& graph);

}  // namespace mrmha::multirep
