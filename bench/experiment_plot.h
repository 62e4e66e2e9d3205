#pragma once
// The SVG plot of bench_industrial's experiment (--svg FILE; docs/multirep.md, "The experiment"): per planner and
// goal, the success rate as a bar and the time distributions per phase (planning, and with --track tracking and
// total) on a log scale: a box from the first to the third quartile, the median as a bar across it, whiskers to
// the smallest and largest time, every run as a dot, the mean as a ring. Beside them the thesis's values where it
// has them (Tables 2.1 and 2.2: success rate and mean times, MR-MHA* and wA* to goal1 and goal2 of the industrial
// scene) as black diamonds. Times are over the solved runs, as the tables'.

#include <optional>
#include <string>
#include <vector>

namespace mrmha::bench {

/// The thesis's values of one planner and goal (Tables 2.1, 2.2); absent where it reports none (wA* to goal2 solved
/// no run).
struct ThesisValues {
  double success_percent = 0.0;
  std::optional<double> planning_mean;  // seconds
  std::optional<double> tracking_mean;
  std::optional<double> total_mean;
};

/// The thesis's values for `planner` ("mrmha", "wastar") and `goal` ("goal1", "goal2") on the scene named
/// `scene` ("industrial"); nullopt for anything else.
[[nodiscard]] std::optional<ThesisValues> thesis_values(const std::string& scene, const std::string& planner,
                                                        const std::string& goal);

struct PlotRow {
  std::string planner;  // "mrmha", "wastar", ...
  std::string goal;
  std::size_t runs = 0;
  std::size_t solved = 0;
  std::vector<double> planning;  // seconds, one per solved run
  std::vector<double> tracking;  // --track only
  std::vector<double> total;     // --track only
  std::optional<ThesisValues> thesis;
};

struct PlotOptions {
  std::string title;     // the first line
  std::string subtitle;  // the second (settings)
  bool track = false;    // the tracking and total rows
};

/// The plot as SVG text (times under 1 ms are drawn at the axis' left end). std::invalid_argument for no rows, a
/// row with solved > runs, or a time that is not finite or negative.
[[nodiscard]] std::string render_experiment_svg(const std::vector<PlotRow>& rows, const PlotOptions& options);

}  // namespace mrmha::bench
