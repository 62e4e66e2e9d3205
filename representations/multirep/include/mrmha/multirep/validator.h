#pragma once
// An independent check of multi-representation plans (MultiPlanReport of
// planner.h). It shares no checking code with MultiGraph or MultiPlanner (only
// the enums' names): the segments are re-checked by the per-representation
// validators (footstep::PlanValidator, ladder::LadderValidator,
// crawl::CrawlPlanValidator), the transitions from the scene's definitions
// (world::Ladder, world::LowPassage) and the lifts (exact geometry), every
// edge's cost from its definition. The rules, by family (run() calls them in
// this order): 1 structure (sizes, states, transition records, segments),
// 2 representations, 3 transitions, 4 start, goal and totals; in full, with
// their numbers (MultiValidateOptions): docs/multirep.md, "The validator".
// Each violation names the state and the rule with its numbers, e.g. "state
// 12: mount_ladder: stance midpoint 0.912 m behind the foot of ladder
// 'ladder_v', outside 0.200..0.800".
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
#include "mrmha/ladder/validator.h"
#include "mrmha/multirep/multi_graph.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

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

/// Holds the per-representation validators of one scene (one per ladder), all over one world
/// (borrowed, or built from a Scene: world::WorldHolder).
class MultiPlanValidator {
 public:
  /// `robot` (and a borrowed world) must outlive the validator; throws std::invalid_argument for an
  /// invalid scene or set (as the representations' validators do).
  MultiPlanValidator(world::WorldHolder world, const robot::Robot& robot, footstep::FootstepSet steps,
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
  struct Pass;      // the working state of one validation (validator.cpp)
  struct StateRun;  // a run of states for one representation's validator
  [[nodiscard]] MultiValidationReport run(const MultiPlanReport& plan, const std::string& goal,
                                          const std::optional<Start>& start) const;
  // The families of checks, in the order run() calls them (the header comment's rules).
  void check_states(Pass& p) const;           // rule 1: sizes, representations
  void check_records(Pass& p) const;          // rule 1: transition records
  void check_segments(Pass& p) const;         // rule 1: segments
  void check_representations(Pass& p) const;  // rule 2
  [[nodiscard]] SegmentCheck check_run(Pass& p, const StateRun& r) const;
  void check_transitions(Pass& p) const;  // rule 3
  void check_mount(Pass& p, std::size_t i, const TransitionRecord* record) const;
  void check_dismount(Pass& p, std::size_t i, const TransitionRecord* record) const;
  void check_passage(Pass& p, std::size_t i, TransitionKind kind, const TransitionRecord* record) const;
  void check_feet(Pass& p, std::size_t j, const std::string& kind, const footstep::FootstepState& st, double height,
                  double yaw, const std::string& where) const;
  void lift_side(Pass& p, std::size_t j, const std::string& kind) const;
  void check_edge_costs(Pass& p) const;                                // rules 2 and 3: costs
  void check_start(Pass& p, const std::optional<Start>& start) const;  // rule 4
  void check_goal(Pass& p, const world::Goal& goal) const;             // rule 4
  void check_totals(Pass& p) const;                                    // rule 4

  world::WorldHolder world_;
  const world::Scene& scene_;  // world_.get().scene()
  const robot::Robot& robot_;
  footstep::FootstepSet steps_;
  MultiValidateOptions options_;
  std::unique_ptr<footstep::PlanValidator> bipedal_;
  std::vector<std::unique_ptr<ladder::LadderValidator>> ladders_;  // [scene ladder]
  std::unique_ptr<crawl::CrawlPlanValidator> crawl_;               // null without a low passage
  std::optional<crawl::CrawlPosture> posture_;
  std::unique_ptr<robot::RobotContext> ctx_;
};

}  // namespace mrmha::multirep
