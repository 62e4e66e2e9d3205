#pragma once
// The planner options of the commands and experiment programs, and THE table
// of their defaults (presets(), in planner_options.cpp: nowhere else is a
// default weight or thread count written).
//
// A command builds its one PlannerConfig (engine/planner_config.h) from its
// preset and its options --planner, --sharing, --scheduler, --w, --w1, --w2,
// --threads and --threshold, spelled in the engine's vocabulary
// (engine/vocabulary.h): planner astar | wastar | imha | smha | mrmha,
// scheduler round_robin (rr) | dts, sharing always | never | on_demand. The
// help text of those options, defaults included, is generated from the
// presets. A bad value is a UsageError naming the option; the numbers are
// checked by PlannerConfig::validate() alone, its message prefixed with the
// option it came from.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/cli/args.h"
#include "mrmha/engine/planner_config.h"

namespace mrmha::cli {

/// The default planner configuration of one command or mode.
struct Preset {
  std::string_view name;      // "plan", "plan/bipedal", "grid", "multi", "bench_footsteps", "bench_industrial"
  std::string_view mode;      // its name in a help text that shows two modes' defaults ("all", "bipedal")
  PlannerConfig config;       // kind, weights, sharing, scheduler, threshold, threads
  std::string_view planners;  // the default planner list of a command that runs several ("" otherwise)
  std::string_view threads;   // the default thread-count list of bench_footsteps ("" otherwise)
  std::string_view note;      // what the command derives from the preset (docs and help)
};

/// The table: one preset per command or mode.
[[nodiscard]] std::span<const Preset> presets();
/// The preset of that name; throws std::logic_error when there is none.
[[nodiscard]] const Preset& preset(std::string_view name);

/// The planner kinds a command can run (it refuses the others by name).
using Kinds = std::vector<PlannerKind>;
/// "astar | wastar | mrmha".
[[nodiscard]] std::string kinds_text(const Kinds& kinds);

/// Declares --NAME, a planner option (planner, planners, sharing, scheduler,
/// w, w1, w2, threads, threads-list, threshold) with `help` and the default of
/// each mode in `modes` (one preset: "(default X)"; two that differ:
/// "(default X all, Y bipedal)").
void declare_planner_option(Args& args, const std::string& name, const std::string& help,
                            const std::vector<const Preset*>& modes);

/// The help of the flag --reproducible, which a command declares itself (args.flag) where it plans on threads.
inline constexpr const char* kReproducibleHelp =
    "the same plan on every run with --threads T: the planning search runs one expansion at a time, in the "
    "one-thread order (no parallel speed-up; the tracking phase still uses its threads)";

/// The configuration of `preset` with every declared planner option that was
/// given applied (--reproducible: expansions_in_flight 1, edge_parallel off), checked (check_config); --planner only
/// when the preset has no planner list (a command that runs several reads its list itself, with accepted_kind()).
/// Throws UsageError.
[[nodiscard]] PlannerConfig planner_config(const Args& args, const Preset& preset, const Kinds& accepted,
                                           std::string_view command);

/// `word` as a planner kind that `command` accepts; UsageError naming `option` otherwise.
[[nodiscard]] PlannerKind accepted_kind(std::string_view word, const Kinds& accepted, std::string_view command,
                                        const std::string& option);

/// PlannerConfig::validate(), its std::invalid_argument turned into a UsageError
/// that names the option of the bad field (--threads or `threads_option`, --w,
/// --w1, --w2, --threshold).
void check_config(const PlannerConfig& config, const std::string& threads_option = "threads");

/// The comma-separated items of an option's list, trimmed, duplicates dropped. Throws UsageError.
[[nodiscard]] std::vector<std::string> split_list(const std::string& list, const std::string& option);

}  // namespace mrmha::cli
