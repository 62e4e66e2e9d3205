#pragma once
// The heuristics of the bipedal representation (thesis 2.5.3) over a
// FootstepGraph, for one goal:
//
//  anchor  (consistent):  sum over both feet of max(0, A(p_f) - K), with A the
//          AnchorField of the goal and K = goal radius + A's quantisation.
//          Proof: a step moves one foot from p to p' (|p - p'| <= max_hop,
//          |dz| <= max_rise by the step limits), so A(p) - A(p') <= |p - p'| +
//          q <= c(s, s') because the step cost is >= q (checked); max(0, . - K)
//          keeps that, and the other foot's term does not change. Every foot of
//          a goal state is within the goal radius R of the goal point, so A <=
//          R + q = K there and h(goal) = 0. A = +inf only where no sequence
//          of steps can reach the goal (the field's graph has an edge for every
//          possible step), so pruning those states is sound.
//  walk    (inadmissible): sum over both feet of W(p_f), W the WalkField (3D
//          grid Dijkstra over the voxel grid, around obstacles).
//  stairs  (inadmissible): sum of StairInflation(p_f) * W(p_f).
//  ladder  (inadmissible): sum of LadderPlatformInflation(p_f) * W(p_f).
//
// All are immutable after construction; evaluate() is thread-safe (the
// graph's state() takes its shared lock).

#include <memory>
#include <string>

#include "mrmha/engine/heuristic.h"
#include "mrmha/footstep/distance_field.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/inflation.h"

namespace mrmha::footstep {

/// The fields of one goal, computed once and shared by every heuristic and thread.
struct GoalFields {
  Eigen::Vector3d goal{0.0, 0.0, 0.0};
  double goal_radius = 0.0;  // every foot of a goal state is within this of `goal`
  std::unique_ptr<AnchorField> anchor;
  std::unique_ptr<WalkField> walk;
  std::unique_ptr<StairInflation> stairs;
  std::unique_ptr<LadderPlatformInflation> ladder;
};

struct FieldOptions {
  AnchorFieldOptions anchor;  // max_hop and max_rise are set from the footstep set
  WalkFieldOptions walk;
  double stair_gain = 4.0;
  double ladder_gain = 4.0;
};

/// Builds the fields for `goal` (the point between the feet on its surface).
/// Throws std::invalid_argument when the set's step cost is below the anchor
/// field's quantisation (the anchor would not be consistent).
[[nodiscard]] GoalFields make_goal_fields(const FootstepGraph& graph, const Eigen::Vector3d& goal, double goal_radius,
                                          const FieldOptions& options = {});

enum class FootHeuristicKind { Anchor, Walk, Stairs, Ladder };

class FootHeuristic final : public Heuristic {
 public:
  FootHeuristic(const FootstepGraph& graph, const GoalFields& fields, FootHeuristicKind kind);
  [[nodiscard]] double evaluate(StateId s) const override;
  /// The same for a state given as poses.
  [[nodiscard]] double evaluate(const FootstepState& st) const;
  [[nodiscard]] bool admissible() const override { return kind_ == FootHeuristicKind::Anchor; }
  [[nodiscard]] bool consistent() const override { return kind_ == FootHeuristicKind::Anchor; }
  [[nodiscard]] std::string name() const override;

 private:
  [[nodiscard]] double foot_term(const FootPose& p) const;
  const FootstepGraph& graph_;
  const GoalFields& fields_;
  FootHeuristicKind kind_;
  double offset_ = 0.0;  // K of the anchor
};

}  // namespace mrmha::footstep
