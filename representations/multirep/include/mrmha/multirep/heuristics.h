#pragma once
// The heuristics of the multi-representation graph (thesis Fig. 2.5 and
// section 2.5.3): one consistent anchor over all representations (h_0^ld)
// and per-representation lists of inadmissible heuristics.
//
//  JointAnchor (consistent, admissible, every representation):
//      h(s) = 2 max(0, |p(s) - g| - r),
//    p(s) = MultiGraph::anchor_point(s), g the goal point (the stance
//    midpoint of the goal on its surface), r = sqrt(tolerance_xy^2 + 0.05^2).
//    Proof, edge by edge (c = the edge's cost):
//      * bipedal step: one foot moves by d (3D), so the midpoint p moves by
//        d / 2, and c >= step + d > 2 |dp|;
//      * ladder move: a hand's move leaves p unchanged; a foot's move by d
//        moves p by d / 2, and c = move_cost + d > 2 |dp|;
//      * crawl move: c >= move + costs.distance |dp| >= 2 |dp| (the graph
//        refuses costs.distance < 2);
//      * transition: c = base + 2 |dp| by definition (multi_graph.h).
//    x -> 2 max(0, |x - g| - r) is 2-Lipschitz, so h(s) <= 2 |dp| + h(s') <=
//    c(s, s') + h(s'). A goal state (bipedal, midpoint within tolerance_xy,
//    both feet within 0.05 m of the goal's height) has |p - g| <= r: h = 0.
//    Hence consistent and admissible. Never infinite. (Weaker than the
//    footstep anchor field, which knows where the stairs are; that field is
//    not a lower bound across a ladder or a passage, so it cannot be the
//    joint anchor: docs/multirep.md.)
//
//  Inadmissible, per representation (RouteFields: goal-independent fields
//  built once per graph; JointGoalFields: per goal):
//    bipedal:
//      "walk": footstep FootHeuristic Walk (sum over the feet of the walk
//          field to the goal: a 3D grid Dijkstra around obstacles);
//      "walk_heading": walk + kTurnCostPerRadian x the angle between the
//          stance's heading (the feet's mean yaw) and the direction in which
//          the walk field falls fastest around the stance midpoint (the best of
//          16 directions, 0.3 m out): a stance facing away from its way pays
//          for the turn it has to make (no penalty where no direction falls);
//      "walk_stairs": footstep FootHeuristic Stairs (sum over the feet of the
//          walk field to the goal, inflated at the sides of stairs);
//      "via_ladder" (scenes with a ladder): min over ladders of
//          sum over the feet of W_app(p_f) + R_ladder, W_app a walk field to
//          the ladder's approach point and R_ladder = mount + ladder
//          heuristic at the first mount state + the rest after the ladder;
//      "via_passage" (scenes with a low passage): min over passage ends e of
//          sum over the feet of W_e(p_f) + R_e (kneel + crawl to the far end
//          + the rest after standing up there).
//    ladder: "ladder_dijkstra": ladder::LadderHeuristic Dijkstra towards the
//          top region + dismount + the rest after the ladder (walk field to
//          the goal at the dismount stance).
//    crawl:  "crawl_dijkstra": min over passage ends e of costs.distance x
//          C_e(p) + stand + the rest after standing up at e, C_e a crawl walk
//          field (headroom of the crawling posture) to e's crawl point.
//    "The rest" after a portal is the walk heuristic of the goal at the
//    portal's target stance (+inf where walking cannot reach the goal: that
//    route then gives +inf). Routes through two portals (a passage, then a
//    ladder) are not estimated: such a state keys on the heuristics that stay
//    finite (documented limitation).
//
// Thread safety: immutable after construction; evaluate() is thread-safe.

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
  std::vector<std::unique_ptr<footstep::WalkField>> approach;  // [ladder portal] walk field to its approach point
  std::vector<std::unique_ptr<ladder::LadderGoalFields>> ladder_top;  // [ladder portal] ladder fields to the top region
  std::vector<double> ladder_climb;                         // [ladder portal] mount + dijkstra at the first mount state
  std::vector<std::unique_ptr<footstep::WalkField>> stand;  // [passage portal] walk field to its standing point
  std::vector<crawl::CrawlGoalFields> crawl_to;             // [passage portal] crawl field to its crawl point
  double build_seconds = 0.0;
};
[[nodiscard]] RouteFields make_route_fields(const MultiGraph& graph);

/// The fields and route constants of one goal.
struct JointGoalFields {
  std::string goal;
  Eigen::Vector3d point{0.0, 0.0, 0.0};
  double radius = 0.0;  // r of the anchor
  footstep::GoalFields bipedal;
  std::vector<double> after_ladder;   // [ladder portal] dismount + walk at the top stance (+inf: none)
  std::vector<double> after_passage;  // [passage portal] stand + walk at its out stance (+inf: none)
  std::vector<double> via_passage;    // [passage portal] kneel + crawl to the best far end + its after_passage
  double build_seconds = 0.0;
};
/// Throws std::invalid_argument for an unknown goal.
[[nodiscard]] JointGoalFields make_joint_goal_fields(const MultiGraph& graph, const RouteFields& routes,
                                                     const std::string& goal);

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
