#pragma once
// The heuristics of the multi-representation graph (thesis Fig. 2.5 and
// section 2.5.3): one consistent anchor over all representations (h_0^ld)
// and per-representation lists of inadmissible heuristics.
//  JointAnchor (consistent, admissible, every representation):
//    h(s) = 2 max(0, |p(s) - g| - r), p = MultiGraph::anchor_point(), g the
//    goal's stance midpoint, r = sqrt(tolerance_xy^2 + 0.05^2); every edge
//    costs at least 2 |dp| (each representation's costs, the transitions' by
//    definition) and x -> 2 max(0, |x - g| - r) is 2-Lipschitz. +inf on the
//    states the reachability analysis (JointReach) finds dead, a set closed
//    under predecessors: an unreachable goal ends as no_solution at once.
//  Inadmissible (JointHeuristicKind): bipedal walk, walk_heading, walk_stairs,
//    heading_field and heading_stairs (the goal's heuristics::HeadingField on its
//    floor, walk_heading / walk_stairs elsewhere), via_ladder, via_passage; ladder ladder_dijkstra; crawl
//    crawl_dijkstra; goal-independent fields in RouteFields (built once per graph), the goal's in JointGoalFields,
//    whose route constants chain portals (any sequence of ladders and passages, relaxed over the graph of portals).
// The proof edge by edge and every heuristic's definition: docs/multirep.md,
// "Heuristics".
// Thread safety: immutable after construction; evaluate() is thread-safe.

#include <chrono>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/crawl/heuristics.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/footstep/heuristics.h"
#include "mrmha/heuristics/distance_field.h"
#include "mrmha/ladder/heuristics.h"
#include "mrmha/multirep/multi_graph.h"

namespace mrmha::multirep {

/// A point of the reachability analysis: a ladder portal's approach or top point, or a passage portal's point,
/// with the anchor field from it.
struct ReachPoint {
  enum class Kind { LadderFoot, LadderTop, Passage };
  Kind kind = Kind::LadderFoot;
  std::size_t portal = 0;  // into ladder_portals() or passage_portals()
  Eigen::Vector3d point{0.0, 0.0, 0.0};
  std::unique_ptr<heuristics::AnchorField> field;
};

/// Which states can reach a goal at all, conservatively (what no representation and transition can reach is
/// certainly unreachable; the rest may be). A bipedal state is live when a live field is finite at one of its
/// feet: the goal's anchor field, or the field of a live portal point. A portal point is live when a live field
/// is finite at it; both points of a ladder are live together (a ladder state can climb up or down), and all
/// passage points are (a crawl state may crawl to any). A ladder state is live when its ladder's points are,
/// a crawl state when the passage points are. Closed under predecessors: every edge's source is live when its
/// target is (a step moves a foot at most max_hop, within which the anchor fields' finiteness carries over;
/// transitions start and end within a step of their portal's point), so +inf on the dead states keeps the
/// joint anchor consistent. The proof: docs/multirep.md, "Reachability".
struct JointReach {
  std::vector<const heuristics::AnchorField*> live_fields;  // the goal's anchor field, then the live points'
  std::vector<bool> ladder_live;                            // [scene ladder]
  bool crawl_live = false;
  std::size_t live_points = 0;
  std::size_t points = 0;
  /// Whether `s` may reach the goal.
  [[nodiscard]] bool live(const JointState& s) const;
};

/// Fields that do not depend on the goal: built once per graph.
struct RouteFields {
  std::vector<std::unique_ptr<heuristics::WalkField>> approach;  // [ladder portal] walk field to its approach point
  std::vector<std::unique_ptr<ladder::LadderGoalFields>> ladder_top;  // [ladder portal] ladder fields to the top region
  std::vector<double> ladder_climb;  // [ladder portal] mount + dijkstra at the first mount state
  std::vector<std::unique_ptr<heuristics::WalkField>> stand;  // [passage portal] walk field to its standing point
  std::vector<crawl::CrawlGoalFields> crawl_to;               // [passage portal] crawl field to its crawl point
  /// The reachability analysis (JointReach): an anchor field (steps between support cells, obstacles
  /// ignored) from every portal point. Empty, with reach_complete false, when one could not be built.
  std::vector<ReachPoint> reach;
  bool reach_complete = false;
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
  /// The heading-aware field of the goal's floor (heuristics::HeadingField; heading_field); null when it could not
  /// be built (the goal off the scene's bounds), and heading_field falls back to walk_heading.
  std::unique_ptr<heuristics::HeadingField> heading;
  // Route constants, through any sequence of portals (the walk to the goal, or to another portal and on):
  std::vector<double> after_ladder;   // [ladder portal] dismount + onward from the top stance (+inf: none)
  std::vector<double> after_passage;  // [passage portal] stand + onward from its out stance (+inf: none)
  std::vector<double> via_passage;    // [passage portal] kneel + crawl to the best far end + its after_passage
  std::optional<JointReach> reach;    // none when the route fields' reachability analysis is incomplete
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
  /// `reach` (may be null: never infinite): +inf on the states it finds dead (JointReach); must outlive this.
  JointAnchor(const MultiGraph& graph, const Eigen::Vector3d& goal, double radius, const JointReach* reach = nullptr)
      : graph_(graph), goal_(goal), radius_(radius), reach_(reach) {}
  [[nodiscard]] double evaluate(StateId s) const override { return evaluate(graph_.state(s)); }
  [[nodiscard]] double evaluate(const JointState& s) const;
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] bool consistent() const override { return true; }
  [[nodiscard]] std::string name() const override { return "joint_anchor"; }

 private:
  const MultiGraph& graph_;
  Eigen::Vector3d goal_;
  double radius_;
  const JointReach* reach_;
};

enum class JointHeuristicKind {
  Walk,
  WalkHeading,
  WalkStairs,
  ViaLadder,
  ViaPassage,
  LadderDijkstra,
  CrawlDijkstra,
  HeadingField,
  HeadingStairs
};
/// "walk", "walk_heading", "walk_stairs", "via_ladder", "via_passage", "ladder_dijkstra", "crawl_dijkstra",
/// "heading_field", "heading_stairs".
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
  [[nodiscard]] double walk_heading(const footstep::FootstepState& s) const;
  /// The heading field's value of a stance on the floor it covers; nullopt elsewhere (or without the field).
  [[nodiscard]] std::optional<double> on_heading_floor(const footstep::FootstepState& b) const;
  const MultiGraph& graph_;
  const RouteFields& routes_;
  const JointGoalFields& goal_;
  JointHeuristicKind kind_;
  std::unique_ptr<footstep::FootHeuristic> walk_;  // Walk or WalkStairs
  std::vector<std::unique_ptr<ladder::LadderHeuristic>> ladder_;
};

/// The kinds that make sense on this graph, per representation (bipedal:
/// heading_field, heading_stairs, via_ladder with a ladder portal, via_passage with a passage
/// portal; ladder: ladder_dijkstra with a ladder portal; crawl: crawl_dijkstra
/// with a passage portal).
[[nodiscard]] std::vector<std::vector<JointHeuristicKind>> default_heuristic_kinds(const MultiGraph& graph);

}  // namespace mrmha::multirep
