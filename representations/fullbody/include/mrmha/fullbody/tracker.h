#pragma once
// track_segment(): the tracking phase of thesis Fig. 2.2 for one segment of
// a low-dimensional plan. It builds the segment's Tunnel and FullBodyGraph,
// checks every foothold of the tunnel once in exact mode (a foothold whose
// sole, raised by sole_clearance, hits the world, or that no surface
// supports, ends the tunnel before it), lifts stance 0 to the start
// configuration (footstep::lift_stance, exact mode), and runs the engine's
// planner (make_planner, default MR-MHA* with the full-body anchor and the
// six heuristics of heuristics.h) to double support at the last stance.
//
// Long segments are tracked in windows of TrackRequest::window steps (a
// fresh search per window, joined by checked double-support transfers).
// Outcomes (TrackStatus): tracked; tunnel_exhausted when the tunnel holds no
// solution - a blocked foothold (found before the search: the search then
// runs to the stance before it, and that is X_end) or the search space of
// the tunnel exhausted (X_end: the expanded state furthest along the tunnel,
// fewest contact events left, then the lowest anchor value); timeout,
// expansion_limit, cancelled (X_end as for an exhausted search); invalid_start
// when stance 0 does not lift. Only `tracked` has a trajectory; every status
// but invalid_start has `furthest` (X_end of Fig. 2.2, which adaptive
// dimensionality needs).
// Threads: one call per caller thread; inside, the search uses
// request.search.parallel.threads workers (edge-parallel: the candidates of
// one expansion, with their IK and collision checks, are checked
// concurrently). threads = 1 is the serial search.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"
#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/fullbody/heuristics.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/world/distance_field.h"

namespace mrmha::fullbody {

enum class TrackStatus { Tracked, TunnelExhausted, Timeout, ExpansionLimit, Cancelled, InvalidStart };
/// "tracked", "tunnel_exhausted", "timeout", "expansion_limit", "cancelled", "invalid_start".
[[nodiscard]] const char* to_string(TrackStatus s) noexcept;

/// The default search of the tracking phase: MR-MHA*, w1 10, w2 100, round robin, sharing always, one
/// expansion in flight (ParallelOptions::expansions_in_flight: threads check the candidates of that expansion).
[[nodiscard]] PlannerConfig default_tracking_search();

/// An extra inadmissible heuristic of a tracking search (the macro-actions' pure pursuit, docs/macro_actions.md):
/// called once per search window with that window's graph and tunnel; its heuristic is queued after the
/// listed ones (the anchor and the bound are unchanged). Called from the thread that runs the window; the
/// heuristic must be thread-safe to evaluate (Heuristic's contract).
using ExtraHeuristicFactory = std::function<std::unique_ptr<Heuristic>(const FullBodyGraph&, const Tunnel&)>;
/// Extra successor candidates of a tracking search (the macro-actions' snap actions, docs/macro_actions.md):
/// called once per search window with that window's graph and tunnel, before its search; the candidates are
/// added to the graph (FullBodyGraph::add_extra_candidates: checked as every edge, in the state's phase, so the
/// anchor and the bound are unchanged); their edges are of kind Snap in the result, each expanded into the
/// waypoints of its held motion (FullBodyGraph::extra_motion).
using ExtraCandidatesFactory =
    std::function<std::shared_ptr<const ExtraCandidates>(const FullBodyGraph&, const Tunnel&)>;

struct TrackRequest {
  PlannerConfig search = default_tracking_search();
  std::vector<FullBodyHeuristicKind> heuristics = all_fullbody_heuristics();
  /// Extra inadmissible heuristics, each after `heuristics` (empty: none, the default).
  std::vector<ExtraHeuristicFactory> extra_heuristics;
  /// Extra successor candidates of every state (empty: the primitives alone, the default).
  std::vector<ExtraCandidatesFactory> extra_candidates;
  FullBodyParams graph;
  FullBodyHeuristicParams heuristic;
  std::uint64_t max_expansions = 200000;
  double time_limit = 60.0;  // seconds; +infinity: none
  /// Nominal speeds for the time stamps: each waypoint follows the previous
  /// one after the longest of base travel / base_speed, swing-foot travel /
  /// foot_speed and largest joint change / joint_speed, at least min_dt.
  double base_speed = 0.2;   // m/s
  double foot_speed = 0.4;   // m/s
  double joint_speed = 0.8;  // rad/s
  double min_dt = 0.05;      // s
  /// Steps per search: 0 tracks the segment in one search; w > 0 (default 1) in windows of at most w steps,
  /// each a fresh search (its own graph, anchor and fields) over Tunnel::window. A window after the first
  /// starts from a fresh lift of its first stance (footstep::lift_stance, exact mode, the tracking posture),
  /// reached from where the previous window ended by FullBodyGraph::transfer; when the lift or the transfer
  /// fails, it starts where the previous one ended. Measured: stairs.yaml's flight 2 806 expansions in one
  /// search, 757 in windows of 1 (docs/fullbody.md, "Windows"). The expansion budget and the time limit are
  /// the segment's, shared by its windows.
  std::size_t window = 1;
  /// Expansions of one window at most (0, the default: the segment's budget left). A window that needs far
  /// more than the others is stuck (a step the tunnel does not admit); with a cap the segment ends
  /// `expansion_limit` there soon, and adaptive dimensionality plans again (`mrmha plan` sets 2000: measured
  /// windows of tracked segments take 20-600). execute_segment's searched steps have the same cap.
  std::uint64_t window_max_expansions = 0;
  /// Optional: cancel from another thread (Termination::request_cancel on a copy).
  std::optional<Termination> termination;
  /// Optional: start here instead of at stance 0 lifted (a configuration in double support on stance 0's
  /// footholds, e.g. where the previous segment ended: track_plan). track_segment starts its search from it
  /// snapped to the lattice (the trajectory's first waypoint is the snapped one); execute_segment from it.
  std::optional<robot::Configuration> start;
  /// Whether track_plan, track_multiplan and adaptive_plan give the graphs the World's distance field for
  /// their sphere-mode checks when graph.field is null (FullBodyParams::field; use_distance_field).
  bool distance_field = true;
};

/// When request.distance_field and request.graph.field is null: points request.graph.field at world.field()
/// (built on first use and shared by every graph over the World; world.h). A scene whose field would exceed
/// DistanceFieldOptions::max_cells gets none (the checks then go to exact mode directly). Otherwise does nothing.
void use_distance_field(const world::World& world, TrackRequest& request);

struct TrackedState {
  std::size_t stance = 0;
  bool swinging = false;
  robot::Configuration q;
  std::size_t events_left = 0;
};

/// One search of a tracked segment (TrackRequest::window).
struct TrackWindow {
  std::size_t first = 0;  // stances first..last of the segment
  std::size_t last = 0;
  std::uint64_t expansions = 0;
  double setup_seconds = 0.0;  // fresh lift, graph, transfer, anchor, fields
  double search_seconds = 0.0;
  SearchStatus status = SearchStatus::NoSolution;
  /// Waypoints of the double-support transfer that joined it to the previous window (0: it started where
  /// that one ended; the first window starts from the lifted stance 0), and why there is none.
  std::size_t transfer_waypoints = 0;
  std::string transfer_message;
};

struct TrackResult {
  TrackStatus status = TrackStatus::InvalidStart;
  std::string message;
  FullBodyTrajectory trajectory;          // tracked only
  std::vector<PrimitiveKind> edge_kinds;  // per edge of the trajectory
  std::vector<double> edge_costs;
  double cost = 0.0;
  /// The search's bound: cost <= bound x optimal within the tunnel for one window; with several windows, each
  /// window's cost is within it of the optimal of that window from where the previous one ended.
  double bound = 0.0;
  double start_h = 0.0;                  // the anchor at the start
  std::optional<TrackedState> furthest;  // X_end (see above)
  /// The first stance whose foothold failed the exact check (blocked tread), if any.
  std::optional<std::size_t> blocked_stance;
  double setup_seconds = 0.0;  // footholds, start lift, fields
  double search_seconds = 0.0;
  /// Expansions, per queue, per thread, summed over the windows (no path: the windows' state ids differ).
  SearchResult search;
  std::vector<TrackWindow> windows;  // in order; the last one is where a failed search stopped
  /// execute_segment: the steps the controller model could not execute ("step 14 (plan states 14 -> 15): why"),
  /// each then searched (one window each, in `windows`).
  std::vector<std::string> controller_failures;
};

/// Tracks `tunnel` (see above). Throws std::invalid_argument for bad
/// parameters (FullBodyParams::validate, TunnelParams::validate,
/// PlannerConfig::validate, time_limit NaN or <= 0).
[[nodiscard]] TrackResult track_segment(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
                                        const TrackRequest& request = {});

/// The controller model of a segment (issue 14's controller segments; docs/fullbody.md, "The controller
/// model"): stance 0 lifted (exact mode, the walking posture), then for every step a transfer to a fresh lift
/// of its stance (when one is found) and FullBodyGraph::controller_step. A step the controller model cannot
/// execute is searched in full body (adaptive dimensionality inside the segment: one tracking window over
/// Tunnel::window(i, i + 1) from where the controller stopped, within request.max_expansions and time_limit
/// for the segment; listed in controller_failures and windows). `tracked` with the trajectory (edge kinds
/// transfer, break, swing, make, and the searched steps' kinds) when every step has a motion; otherwise the
/// searched step's outcome (tunnel_exhausted, timeout, ...) with X_end = the stance before it ("the controller
/// model cannot execute step i: ...; the search of that step ends ..."); `invalid_start` as track_segment's.
[[nodiscard]] TrackResult execute_segment(const world::World& world, const robot::Robot& robot, const Tunnel& tunnel,
                                          const TrackRequest& request = {});

/// Tracks the segments of one plan (thesis Fig. 2.2, line 9, "in parallel"): up to `concurrency` of them at once
/// (a tbb::task_group in a task arena of that many slots), each by track_segment(world, robot, tunnels[i],
/// request) with request.search.parallel.threads workers of its own. The first segment that is not tracked
/// stops the others at once (request_cancel on the termination they share: they end as `cancelled`; segments
/// not yet started are not run and end `cancelled` with the message "not run: segment K was not tracked").
/// Results in the order of `tunnels`. concurrency = 1 tracks them in order and stops at the first failure; a
/// segment tracked at any concurrency equals its track_segment result (tests/fullbody, threaded). Throws what
/// track_segment throws, and std::invalid_argument for concurrency 0. `starts`, when not empty, gives each
/// tunnel's TrackRequest::start (nullopt: stance 0 lifted; std::invalid_argument unless one per tunnel).
[[nodiscard]] std::vector<TrackResult> track_segments(
    const world::World& world, const robot::Robot& robot, const std::vector<Tunnel>& tunnels,
    const TrackRequest& request = {}, unsigned concurrency = 2,
    const std::vector<std::optional<robot::Configuration>>& starts = {});

/// One segment of a plan for track_plan(): its tunnel, and whether the planner marked it executable by a
/// controller (multirep::Segment::executable).
struct PlanSegment {
  Tunnel tunnel;
  bool executable = false;
};

enum class SegmentMotion { Controller, Tracked };
/// "controller", "tracked".
[[nodiscard]] const char* to_string(SegmentMotion m) noexcept;

struct SegmentTrack {
  /// How its motion was made: the controller model (execute_segment, which searches the steps it cannot
  /// execute) for an executable segment, the tracking search (track_segment) otherwise, and for an executable
  /// segment whose start the controller model cannot lift (it is then treated as not executable; why in
  /// controller_message).
  SegmentMotion motion = SegmentMotion::Tracked;
  std::string controller_message;
  /// The segment's outcome. When the whole plan is tracked, a segment after the first has the double-support
  /// transfer that joins it to the previous segment's end prepended: its trajectory starts where the previous
  /// one ends (time 0), `join_waypoints` transfer waypoints follow (edge kind transfer, costs in cost), then
  /// its own motion. validate_trajectory(world, robot, tunnel, result.trajectory) checks all of it.
  TrackResult result;
  std::size_t join_waypoints = 0;
  /// The transfer from the previous segment's end to this segment's own start failed, so the segment was
  /// made again from that end (TrackRequest::start; serial, after the others).
  bool restarted = false;
  double seconds = 0.0;  // wall time of its controller model and its search
};

struct PlanTrackResult {
  bool tracked = false;  // every segment has a motion and consecutive ones join
  std::string message;   // why not: the first segment that failed, or the join that did
  /// The segment k whose join to segment k - 1 failed (its transfer, and the segment made again from the
  /// previous end), when that is why the plan is not tracked.
  std::optional<std::size_t> failed_join;
  std::vector<SegmentTrack> segments;
  /// The whole motion when tracked: the segments' trajectories in order (each from its second waypoint on,
  /// the first being the previous one's last), times continuous; edge kinds and costs per edge.
  FullBodyTrajectory trajectory;
  std::vector<PrimitiveKind> edge_kinds;
  std::vector<double> edge_costs;
  std::vector<std::size_t> first_waypoint;  // per segment: its first waypoint in `trajectory`
  double cost = 0.0;
  double seconds = 0.0;  // wall time of the whole phase
};

/// The tracking phase of one plan (thesis Fig. 2.2, lines 7-9): `segments` are consecutive bipedal segments,
/// segment k+1's stance 0 the last stance of segment k (std::invalid_argument otherwise). The executable ones
/// get the controller model (execute_segment, up to `concurrency` at once); the others, and an executable one
/// whose start the controller model cannot lift, are tracked by track_segments(world, robot, ..., request,
/// concurrency) (the first failure stops the others); a search right after a segment the controller model
/// executed starts where that one ended. When all have a motion, each is joined to the previous one's end by
/// FullBodyGraph::transfer at its stance 0 (checked as graph edges are); where that transfer fails, the segment
/// is made again from the previous one's end (SegmentTrack::restarted). Then the whole trajectory is stitched.
/// concurrency = 1 does it all serially, in order; any concurrency gives the same segments (each equals its
/// execute_segment or track_segment result). Throws what track_segment throws.
[[nodiscard]] PlanTrackResult track_plan(const world::World& world, const robot::Robot& robot,
                                         const std::vector<PlanSegment>& segments, const TrackRequest& request = {},
                                         unsigned concurrency = 2);

}  // namespace mrmha::fullbody
