#pragma once
// adaptive_plan(): planning with adaptive dimensionality over the multi-representation graph (thesis Fig. 2.2
// and section 2.4; docs/adaptive.md).
//
// The hybrid graph G^ad is the MultiGraph with full-dimensional regions (FullDimRegions, a
// multirep::BipedalEdgeCheck). A region is a ball around lambda(X) (X's anchor point: the stance midpoint).
// Inside it a bipedal edge (one that starts or ends at a stance whose midpoint is in the ball) exists only
// where the full-body motion of its step does: the step's full-body states are made and checked in exact mode
// by fullbody::execute_segment on the one-step tunnel (its start stance lifted, the controller model's
// keyframes, and on stairs, where the controller model cannot execute a step, a full-body search of it within
// AdaptiveParams::step_expansions; on flat surfaces a region keeps only the steps the controller model
// executes: there are many others, and a search of each candidate made planning in a region 100x slower,
// measured). So the planning search expands full-body states inside regions, and the
// next plan avoids what could not be tracked. Outside regions the graph is the low-dimensional one. Ladder and
// crawl edges and the transitions are not checked in full body (their controllers' models run in the tracking
// phase only; a crawl's kneel_down and stand_up have no full-body model).
//
// The loop (Fig. 2.2): plan (request.plan, its time limit per iteration). Not solved: the plan's status ends
// the loop. Track the plan (track_multiplan, request.track per segment). Not tracked: X_end is the stance where
// tracking stopped (tracking_failure); the step X_end -> X_end + 1 is marked infeasible (its tracking search,
// with a larger budget than a region's, found no motion), and a region is added at lambda(X_end), or the region
// holding it grown by region_growth; plan again. Tracked: when c_ad > eps_track x c(plan), a region is added at
// X_r, the stance whose step has the largest full-body cost, or the region holding it grown; else solved.
//
// Costs and the bound. The AD cost of a tracked motion is c_ad = c(plan) + its full-body cost: the tunnel
// keeps the motion on the plan's stances, so its projection lambda(motion) is the plan, and charging each make
// edge (the one that completes a step) the step's footstep cost on top of its own cost gives every full-body
// edge at least the cost of its projection (a make edge projects onto its step, every other edge onto no
// step, cost 0): c(pi(X_i, X_j)) >= c(pi(lambda(X_i), lambda(X_j))) as the thesis requires
// (tests/adaptive checks it on sampled edges). Within one tunnel every motion pays the same footstep costs,
// so minimising the full-body cost minimises c_ad and the tracking search's bound carries over. Region
// checks never change an edge's cost.
//
// Threads: one call per caller thread with its own MultiPlanner; the searches use their requests' threads, and
// FullDimRegions::keep() runs on the planning search's threads (its cache under a mutex).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/adaptive/plan_tracking.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/multirep/multi_graph.h"
#include "mrmha/multirep/planner.h"

namespace mrmha::adaptive {

/// The AD cost of one full-body edge of a tracked motion (see "Costs and the bound" above): its own cost, plus,
/// for a make edge (the one completing step i), `step_cost`, the plan's cost of that step (0 otherwise).
[[nodiscard]] inline double ad_edge_cost(fullbody::PrimitiveKind kind, double fullbody_cost, double step_cost) {
  return fullbody_cost + (kind == fullbody::PrimitiveKind::Make ? step_cost : 0.0);
}

struct Region {
  Eigen::Vector3d center{0.0, 0.0, 0.0};  // lambda(X): a stance midpoint
  double radius = 0.0;                    // metres
  std::size_t iteration = 0;              // the iteration that added it (0: before the first plan)
  std::string reason;
};

struct AdaptiveParams {
  std::size_t max_iterations = 4;  // plans (and tracking phases) at most, >= 1
  /// A tracked plan whose AD cost exceeds eps_track x its planned cost gets a region at X_r (> 1; +infinity,
  /// the default: the tracked cost is not bounded, as measured full-body costs are 5-10x the footstep costs).
  double eps_track = std::numeric_limits<double>::infinity();
  double region_radius = 0.25;  // metres: a new region (0.5 made planning in a region 4x slower, measured)
  double region_growth = 0.25;  // metres: added to a region X_end (or X_r) is already in
  /// Regions at lambda(X_S) and lambda(X_G) before the first plan (Fig. 2.2, lines 2-3), of this radius; 0
  /// (the default): none - the start stance is lifted before planning and the goal's stance by the tracking
  /// phase, and each region check of a stairs step costs a full-body search.
  double start_goal_radius = 0.0;
  /// The full-body search of one step in a region, where the controller model cannot execute it.
  std::uint64_t step_expansions = 150;
  double step_time_limit = 2.0;  // seconds
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// The full-dimensional regions of G^ad and the bipedal edge check they make (see the header comment).
class FullDimRegions final : public multirep::BipedalEdgeCheck {
 public:
  /// `step_request`: the full-body request of one step's check (its budget and time limit are the step's);
  /// world and robot must outlive this.
  /// `steps`: the graph whose stairs need the search (FootstepGraph::on_stairs).
  FullDimRegions(const world::World& world, const robot::Robot& robot, const footstep::FootstepGraph& steps,
                 fullbody::TrackRequest step_request);

  /// Adds a region, or grows the first one holding `center` by `growth`; returns its index. Not during a search.
  std::size_t add_or_grow(const Eigen::Vector3d& center, double radius, double growth, std::size_t iteration,
                          const std::string& reason, bool* grown = nullptr);
  [[nodiscard]] const std::vector<Region>& regions() const noexcept { return regions_; }
  /// The first region holding p.
  [[nodiscard]] std::optional<std::size_t> region_of(const Eigen::Vector3d& p) const;
  /// Marks the step from -> to infeasible in full body (a failed tracking search); not during a search.
  void forbid(const footstep::FootstepState& from, const footstep::FootstepState& to);
  /// Marks the step from -> to feasible (the tracking phase tracked it), unless it is marked already.
  void allow(const footstep::FootstepState& from, const footstep::FootstepState& to);

  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] bool keep(const footstep::FootstepState& from, const footstep::FootstepState& to,
                          GraphContext& ctx) const override;

  /// Edge checks inside regions so far: made (each step once; later ones from the cache), kept, and the
  /// seconds they took (summed over threads).
  struct Stats {
    std::uint64_t checked = 0;
    std::uint64_t kept = 0;
    std::uint64_t cached = 0;
    double seconds = 0.0;
  };
  [[nodiscard]] Stats stats() const;

 private:
  using Key = std::vector<std::int64_t>;
  [[nodiscard]] static Key key_of(const footstep::FootstepState& from, const footstep::FootstepState& to);
  [[nodiscard]] bool inside(const footstep::FootstepState& s) const;

  const world::World& world_;
  const robot::Robot& robot_;
  const footstep::FootstepGraph& steps_;
  fullbody::TrackRequest request_;  // stairs steps: the search's budget
  fullbody::TrackRequest flat_;     // flat steps: no search
  std::vector<Region> regions_;
  mutable std::mutex mutex_;           // guards cache_
  mutable std::map<Key, bool> cache_;  // a step's check: kept or not
  mutable std::atomic<std::uint64_t> checked_{0}, kept_{0}, cached_{0}, nanoseconds_{0};
};

enum class AdaptiveStatus {
  Solved,                  // every segment tracked, c_ad within eps_track
  Partial,                 // every bipedal segment tracked; a ladder or crawl segment's model failed or is incomplete
  NoSolution,              // the planning phase: no plan in G^ad
  StartUnsupported,        // ... the start stance stands on no surface
  StartInCollision,        // ... it hits the world
  PlanningTimeout,         // ... its time limit
  PlanningExpansionLimit,  // ... its expansion budget
  Cancelled,
  NotTracked,       // max_iterations plans, the last not tracked
  TrackingTimeout,  // ... the last not tracked because a tracking search ran out of time
  BoundExceeded,    // max_iterations plans, the last tracked with c_ad > eps_track x c(plan)
  Invalid,          // the validator found a violation in a tracked motion (a bug; reported, never returned as solved)
};
/// "solved", "partial", "no_solution", "start_unsupported", "start_in_collision", "planning_timeout",
/// "planning_expansion_limit", "cancelled", "not_tracked", "tracking_timeout", "bound_exceeded", "invalid".
[[nodiscard]] const char* to_string(AdaptiveStatus s) noexcept;
/// Whether a status has a validated full-body motion of every bipedal segment (solved, partial, bound_exceeded).
[[nodiscard]] bool has_motion(AdaptiveStatus s) noexcept;

struct AdaptiveRequest {
  multirep::MultiPlanRequest plan;  // each iteration's (time_limit and max_expansions per iteration)
  fullbody::TrackRequest track;     // each segment's, per iteration
  unsigned track_concurrency = 2;   // segments tracked at once
  AdaptiveParams params;
};

struct AdaptiveIteration {
  multirep::MultiPlanReport plan;
  std::optional<PlanTracking> tracking;                       // solved plans
  std::optional<TrackingFailure> failure;                     // X_end, when not tracked
  double ad_cost = std::numeric_limits<double>::quiet_NaN();  // tracked: c(plan) + full-body cost
  std::string region_change;            // what this iteration did to G^ad ("" when it ended the loop)
  FullDimRegions::Stats region_checks;  // region edge checks made by this iteration's planning search
};

struct AdaptiveResult {
  AdaptiveStatus status = AdaptiveStatus::NoSolution;
  std::string message;
  std::vector<AdaptiveIteration> iterations;  // the last one is the answer
  std::vector<Region> regions;
  double plan_seconds = 0.0;   // summed over iterations
  double track_seconds = 0.0;  // summed over iterations
  double seconds = 0.0;        // wall time of the whole loop
  [[nodiscard]] const AdaptiveIteration& last() const { return iterations.back(); }
};

/// Runs the loop (see the header comment) with `planner` (whose graph gets the regions' edge check for the
/// call, and none again after it). Throws what MultiPlanner::plan and track_multiplan throw, and
/// std::invalid_argument for invalid params.
[[nodiscard]] AdaptiveResult adaptive_plan(multirep::MultiPlanner& planner, const AdaptiveRequest& request);

}  // namespace mrmha::adaptive
