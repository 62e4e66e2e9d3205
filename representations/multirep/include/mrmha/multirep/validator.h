#pragma once
// An independent check of multi-representation plans (MultiPlanReport of
// planner.h). It shares no code with MultiGraph or MultiPlanner (no portals,
// no check_transition(), no anchor_point(), no transition_cost()): the
// segments are re-checked by the per-representation validators
// (footstep::PlanValidator, ladder::LadderValidator, crawl::CrawlPlanValidator),
// the transitions from the scene's definitions (world::Ladder, world::LowPassage)
// and the lift functions of the representations (exact collision geometry).
//
// For a plan states[0] (the start stance) ... states[n] (the goal stance),
// edge i goes from states[i] to states[i + 1] (edge_costs[i]). The rules:
//  1. structure: edge_costs has n entries; every state names a ladder of the
//     scene when on a ladder; the segments are in order, each first < last
//     <= n, all of its states in its representation (a ladder segment: one
//     ladder, element = its name), its cost the sum of its edges' costs;
//     every edge is in exactly one segment or is a transition, never both;
//     there is exactly one TransitionRecord per edge whose states' reps (or
//     ladders) differ and none elsewhere, in order; its kind matches the pair
//     (bipedal -> ladder mount_ladder, ladder -> bipedal dismount_ladder,
//     bipedal -> crawl kneel_down, crawl -> bipedal stand_up; ladder <-> crawl
//     and ladder -> another ladder are no transition); its portal names the
//     ladder or the passage end; its cost is the edge's cost.
//  2. representations: every segment's run of states is validated by its
//     representation's validator (limits, support, every state lifted, exact
//     mode) and every state in no segment alone, and each edge of a segment
//     costs what its representation's definition says (footstep::plan_cost,
//     LadderValidator::plan_cost, crawl::crawl_plan_cost on the 2-state plan)
//     within cost_tolerance.
//  3. transitions, from the scene's definitions (numbers of MultiValidateOptions):
//     * mount_ladder (stance s -> ladder state t on ladder L): the stance
//       midpoint d = mount_min..mount_max behind L's foot (world::Ladder pose)
//       along -axis (axis: the ladder's yaw) and within mount_lateral of the
//       axis; both feet heading L's yaw within mount_yaw and at L's foot height
//       within height_tolerance; t's lower foot on rung 1;
//     * dismount_ladder (ladder state s on L -> stance t): both hands of s on
//       the top two rungs (rungs - 1 .. rungs); t's midpoint beyond the top
//       rung's axis point along the axis by at most dismount_along and within
//       dismount_lateral of the axis, both feet at the top rung's height
//       within height_tolerance and heading L's yaw within mount_yaw;
//     * kneel_down / stand_up (stance and crawl state, either order): the
//       stance midpoint and the crawl COM within passage_xy (x-y) of each other
//       and within passage_end_distance of the end of the low passage the
//       portal names ("<passage> end -1" / "<passage> end +1": the passage's
//       pose -/+ length / 2 along its yaw); the stance heading (circular mean
//       of the feet's yaws) and the crawl heading within passage_yaw;
//     * both sides lift (footstep::lift_stance, ladder::lift_ladder_state,
//       crawl::lift_crawl_state, exact mode) collision-free and stable;
//     * cost = TransitionParams base cost (params.transitions) + 2 |p(s) - p(t)|,
//       p the anchor point recomputed here: bipedal the midpoint of the soles
//       (mean height), ladder the midpoint of the two foot contacts
//       (LadderValidator::contact_pose), crawl the COM frame's origin.
//  4. the first state is bipedal (with a request: its stance midpoint within
//     start_xy of the requested (x, y), both headings within start_yaw of its
//     yaw); the last is bipedal and satisfies the goal (planner.h: midpoint
//     within tolerance_xy, both feet within footstep::kGoalHeightTolerance of
//     its height, both headings within tolerance_yaw); the plan is Solved; the
//     edge costs sum to the report's cost, and so does the recomputed cost
//     (cost_tolerance).
// Each violation names the state and the rule with its numbers, e.g.
// "state 12: mount_ladder: stance midpoint 0.912 m behind the foot of ladder
// 'ladder_v', outside 0.200..0.800".
//
// Threads: validate() may be called from one thread at a time (the validators
// own robot contexts).

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/crawl/posture.h"
#include "mrmha/crawl/validator.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/validator.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/ladder/validator.h"
#include "mrmha/multirep/multi_graph.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

namespace mrmha::multirep {

struct MultiValidateOptions {
  /// The graph's params (MultiGraph::params()): ladder limits and costs, crawl
  /// costs and limits, the transitions' base costs.
  MultiGraphParams params;
  /// The per-representation validators' options (their lifts are forced to exact mode).
  footstep::ValidateOptions footstep;
  ladder::LadderValidateOptions ladder;  // its params, and its lift's posture, are replaced by params.ladder's
  crawl::CrawlValidateOptions crawl;
  /// The crawling posture (CrawlGraph::posture()); none: crawl::make_crawl_posture(robot)
  /// when the scene has a low passage.
  std::optional<crawl::CrawlPosture> posture;
  double cost_tolerance = 1e-6;
  // mount_ladder / dismount_ladder (metres, radians)
  double mount_min = 0.2;  // stance midpoint behind the ladder's foot, along -axis
  double mount_max = 0.8;
  double mount_lateral = 0.2;
  double mount_yaw = 0.35;
  double height_tolerance = 0.05;
  double dismount_along = 1.0;  // beyond the top rung's axis point
  double dismount_lateral = 0.2;
  // kneel_down / stand_up: the robot may shift while it kneels or stands up
  // (MultiGraph accepts a source within 0.12 m and 0.3 rad of the portal's
  // fixed target, and prices the shift: 2 |dp|); these bounds are the
  // validator's own, a little wider.
  double passage_xy = 0.15;
  double passage_end_distance = 2.0;
  double passage_yaw = 0.35;
  // the start (validate with a request)
  double start_xy = 0.1;
  double start_yaw = 0.2;
};

struct MultiViolation {
  std::size_t state = 0;  // index into the plan's states
  std::string what;       // "state 12: mount_ladder: stance midpoint ..."
};

/// One segment (or one run of states in no segment) as its representation's validator saw it.
struct SegmentCheck {
  Rep rep = Rep::Bipedal;
  std::size_t first = 0;
  std::size_t last = 0;
  bool in_plan = true;  // false: states in no segment, validated as a run of their own
  bool ok = true;       // the representation's validator found nothing
  std::size_t violations = 0;
  std::size_t lifted = 0;  // states lifted successfully by that validator
  double cost = 0.0;       // recomputed from the representation's definition
};

struct MultiValidationReport {
  bool ok = true;
  std::vector<MultiViolation> violations;
  std::vector<SegmentCheck> segments;           // in the plan's order (states in no segment in between)
  std::array<std::size_t, kRepCount> lifted{};  // states lifted by the validators, by Rep
  std::size_t transitions = 0;                  // transition records checked
  std::size_t transition_lifts = 0;             // transition sides lifted successfully
  std::vector<double> edge_costs;               // recomputed (NaN where the edge could not be costed)
  double cost = 0.0;                            // their sum
  /// Every violation, one per line ("" when ok).
  [[nodiscard]] std::string summary() const;
  /// Whether a violation at `state` contains `text`.
  [[nodiscard]] bool has(std::size_t state, const std::string& text) const;
};

/// Holds the per-representation validators of one scene (one per ladder).
class MultiPlanValidator {
 public:
  /// `robot` must outlive the validator; throws std::invalid_argument for an
  /// invalid scene or set (as the representations' validators do).
  MultiPlanValidator(world::Scene scene, const humanoid::Robot& robot, footstep::FootstepSet steps,
                     MultiValidateOptions options = {});
  ~MultiPlanValidator();
  MultiPlanValidator(const MultiPlanValidator&) = delete;
  MultiPlanValidator& operator=(const MultiPlanValidator&) = delete;

  /// Rules 1-4 for a goal of the scene (std::invalid_argument when unknown).
  [[nodiscard]] MultiValidationReport validate(const MultiPlanReport& plan, const std::string& goal) const;
  /// Also the start of the request (rule 4), for its goal.
  [[nodiscard]] MultiValidationReport validate(const MultiPlanReport& plan, const MultiPlanRequest& request) const;

  /// The anchor point of a state, from the definitions (see the header comment).
  [[nodiscard]] Eigen::Vector3d anchor_point(const JointState& s) const;
  [[nodiscard]] const MultiValidateOptions& options() const noexcept { return options_; }

 private:
  struct Start {
    double x, y, yaw;
  };
  [[nodiscard]] MultiValidationReport run(const MultiPlanReport& plan, const std::string& goal,
                                          const std::optional<Start>& start) const;

  world::Scene scene_;
  const humanoid::Robot& robot_;
  footstep::FootstepSet steps_;
  MultiValidateOptions options_;
  std::unique_ptr<footstep::PlanValidator> bipedal_;
  std::vector<std::unique_ptr<ladder::LadderValidator>> ladders_;  // [scene ladder]
  std::unique_ptr<crawl::CrawlPlanValidator> crawl_;               // null without a low passage
  std::optional<crawl::CrawlPosture> posture_;
  std::unique_ptr<world::CollisionWorld> world_;
  std::vector<std::vector<std::size_t>> rung_solids_;  // [scene ladder][rung - 1]: index into world_->solids()
  std::unique_ptr<humanoid::RobotContext> ctx_;
};

}  // namespace mrmha::multirep
