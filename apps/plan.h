#pragma once
// `mrmha plan` inside the tool: what plan_command.cpp parses and loads, and the
// two modes that run it (docs/plan.md): plan_bipedal() (footsteps only,
// footstep::FootstepPlanner) and plan_multi() (bipedal, ladder and crawl with
// transitions, multirep::MultiPlanner), plus the drawing pieces they share.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/adaptive/adaptive.h"
#include "mrmha/cli/humanoid.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/cli/starts.h"
#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/types.h"
#include "mrmha/macro/pursuit.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/svg.h"

#include "viewer_html.h"

namespace mrmha::cli {

/// At most this many expanded states are drawn in the SVG and the 3D page (evenly thinned beyond).
constexpr std::size_t kMaxDrawnExpansions = 20000;

/// The options of one `mrmha plan`, parsed and checked.
struct PlanSetup {
  std::string goal;
  std::optional<Start> given;       // --start
  std::uint64_t random_starts = 0;  // --random-starts (0: --start)
  std::uint64_t seed = 1;
  PlannerConfig search;             // the planner of every plan
  Budget budget;                    // of each plan
  std::optional<std::string> json;  // "-": standard output (and no text)
  std::optional<std::string> svg;
  std::optional<std::string> html;  // --html: the 3D page (viewer_html.h) of the first run
  ViewerScripts viewer_scripts;     // three.js, read before planning when --html is given
  double ppm = 50.0;
  bool quiet = false;
  /// The tracking phase (plan_track.h; --no-track: off): each segment's search budget and time limit.
  bool track = true;
  unsigned track_threads = 1;  // --track-threads (default: --threads): segments at once, workers per search
  std::uint64_t track_max_expansions = 200000;
  double track_time_limit = 60.0;
  std::uint64_t track_window_expansions = 2000;  // fullbody::TrackRequest::window_max_expansions
  /// --macro-actions LEFT,RIGHT: the models' pursuit heuristic and snap actions in every tracking search
  /// (docs/macro_actions.md); the set is loaded with the robot.
  std::optional<std::string> macro_actions;
  std::shared_ptr<const macro::MacroActionSet> macro;
  /// The adaptive-dimensionality loop around the two phases (--iterations, --eps-track, --region-radius,
  /// --region-growth, --start-goal-region, --region-step-expansions).
  adaptive::AdaptiveParams adaptive;
  [[nodiscard]] bool text() const { return !(json && *json == "-"); }
};

/// `mrmha plan --representations bipedal`; returns the exit code (0 all solved, 3 some not).
int plan_bipedal(const PlanSetup& setup, const HumanoidInputs& in);
/// `mrmha plan --representations all`; returns the exit code (0 all solved, 3 some not).
int plan_multi(const PlanSetup& setup, const HumanoidInputs& in);

/// The seeded starts of `setup` (one given, or N random ones), `valid` telling a valid start.
[[nodiscard]] Starts plan_starts(const PlanSetup& setup, const world::Scene& scene,
                                 const std::function<bool(const Start&)>& valid);
/// The header lines every plan prints: scene and robot.
void print_scene_and_robot(const HumanoidInputs& in);

/// The robot's capsules at configuration q, drawn thin and grey.
void draw_robot(world::SvgOverlay& overlay, const robot::Robot& robot, const robot::Configuration& q,
                robot::RobotContext& ctx);
/// A sole polygon at a foot pose.
[[nodiscard]] world::OverlayPolyline sole_outline(const footstep::FootPose& pose,
                                                  const std::vector<Eigen::Vector2d>& sole, const std::string& colour,
                                                  const std::string& label = "");
/// Every k-th point, k = size / max + 1 (evenly thinned: at most `max`, all when fewer); the SVG and the 3D
/// viewer draw the expanded states thinned by it.
[[nodiscard]] std::vector<Eigen::Vector3d> thin_points(const std::vector<Eigen::Vector3d>& points, std::size_t max);
/// Small red dots at the expanded states, at most kMaxDrawnExpansions (evenly thinned); returns how many.
std::size_t draw_expanded(world::SvgOverlay& overlay, const std::vector<Eigen::Vector3d>& points);
/// The search's queues as a JSON array (name, expansions, generated, insertions, skipped_by_sharing[, seconds]).
void write_queues(JsonWriter& w, const SearchResult& search, bool with_seconds);
/// "queue NAME N expansions M generated" lines.
void print_queues(const SearchResult& search);
/// The JSON fields of the planner configuration (planner, sharing, scheduler, w, w1, w2, threads) and the budgets.
void write_planner_fields(JsonWriter& w, const PlanSetup& setup);

}  // namespace mrmha::cli
