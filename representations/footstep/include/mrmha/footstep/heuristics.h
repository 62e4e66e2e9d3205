#pragma once
// The heuristics of the bipedal representation (thesis 2.5.3) over a
// FootstepGraph, for one goal (GoalFields: built once, shared by every
// heuristic and thread):
//  anchor (consistent, admissible): sum over both feet of max(0, A(p_f) - K),
//         A the heuristics::AnchorField of the goal, K = goal radius + A's
//         quantisation; +inf only where no sequence of steps reaches the goal,
//         so pruning those states is sound (the proof: docs/footsteps.md,
//         "Heuristics"; make_goal_fields() refuses a set whose step cost is
//         below the quantisation).
//  walk   (inadmissible): sum over both feet of W(p_f), W the heuristics::WalkField.
//  stairs (inadmissible): sum of heuristics::StairInflation(p_f) * W(p_f).
//  ladder (inadmissible): sum of heuristics::LadderPlatformInflation(p_f) * W(p_f).
// All are immutable after construction; evaluate() is thread-safe (the
// graph's state() takes its shared lock).

#include <memory>
#include <string>

#include "mrmha/engine/heuristic.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/heuristics/distance_field.h"
#include "mrmha/heuristics/heading_field.h"
#include "mrmha/heuristics/inflation.h"

namespace mrmha::footstep {

/// The fields of one goal, computed once and shared by every heuristic and thread.
struct GoalFields {
  Eigen::Vector3d goal{0.0, 0.0, 0.0};
  double goal_radius = 0.0;  // every foot of a goal state is within this of `goal`
  std::unique_ptr<heuristics::AnchorField> anchor;
  std::unique_ptr<heuristics::WalkField> walk;
  std::unique_ptr<heuristics::StairInflation> stairs;
  std::unique_ptr<heuristics::LadderPlatformInflation> ladder;
};

/// WalkFieldOptions whose headroom (0) walk_field_options() derives from the robot (and the body clearance when
/// set below 0).
[[nodiscard]] inline heuristics::WalkFieldOptions body_walk_options() {
  heuristics::WalkFieldOptions w;
  w.headroom = 0.0;
  w.body_clearance = 0.0;  // not derived by default: see walk_field_options()
  return w;
}

struct FieldOptions {
  heuristics::AnchorFieldOptions anchor;                    // max_hop and max_rise are set from the footstep set
  heuristics::WalkFieldOptions walk = body_walk_options();  // see walk_field_options()
  double stair_gain = 4.0;
  double ladder_gain = 4.0;
};

/// The anchor field's options for `set` (max_hop: the longest foot travel of a primitive, at least
/// `goal_radius`; max_rise: a step up plus a step down), the rest from `base`.
[[nodiscard]] heuristics::AnchorFieldOptions anchor_field_options(const FootstepSet& set, double goal_radius,
                                                                  heuristics::AnchorFieldOptions base = {});

/// The walk field's options for `graph`'s robot and footstep set, the rest from `base`: max_rise at most the
/// set's larger step (up or down); when base.headroom <= 0, the headroom from the robot's body: the top of
/// its body box above the soles (BodyVolumes::body_max.z, Atlas 1.92 m) less two voxels (the box's 3 cm margin
/// and the voxels' quantisation), so that the field never drops a column the body passes under, and keeps
/// the search out from under decks, landings and cable trays it cannot pass (with a fixed 1.0 m it piled up
/// there until its budget ran out). When base.body_clearance < 0, the body clearance from the robot's body too:
/// how far its body box reaches beyond a foot (sideways its half width less half the stance, Atlas 0.24 m;
/// sideways walking its half depth, 0.49 m; the smaller), kept from obstacles between the knees and the headroom.
/// Not the default (body_walk_options() leaves it 0): measured in docs/heuristics.md, it solves hard industrial
/// starts in a tenth of the expansions but changes the main job's goal2 plan on stairs_b into one the tracking
/// phase does not track within its budget.
[[nodiscard]] heuristics::WalkFieldOptions walk_field_options(const FootstepGraph& graph,
                                                              heuristics::WalkFieldOptions base = body_walk_options());

/// The heading field's options for `graph`'s robot and footstep set (docs/heuristics.md, "HeadingField"), the
/// rest from `base`: the body box (BodyVolumes::body_min/max) and its sway at the nominal stance (nominal_width / 2
/// - kSwayInset), the legs' rectangle (both soles at the nominal stance, above the step height: max_step_up), the
/// headings of the lattice (FootstepParams::headings), and the costs in the walk field's units (the sum over both
/// feet: 2 per metre walked forwards), the others in the footstep set's ratio to walking forwards: its longest
/// forward and backward steps, its widest sideways step (two steps per sidestep) and its largest turn in place (two
/// steps per turn), each step costing costs.step + the foot's travel.
[[nodiscard]] heuristics::HeadingFieldOptions heading_field_options(const FootstepGraph& graph,
                                                                    heuristics::HeadingFieldOptions base = {});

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
