// `mrmha multi`: random starts on a multi-level scene (scenes/*.txt), every
// planner on the same seeded start/goal pairs, with the optimum of each pair
// from an exact backward Dijkstra; per planner the success rate, median and
// mean expansions and time, and the worst cost ratio to the optimum.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "mrmha/cli/args.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/cli/starts.h"
#include "mrmha/cli/stats.h"
#include "mrmha/multilevel/experiment.h"
#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

#include "commands.h"

namespace mrmha::cli {
namespace {

// A multi-level graph has several representations: imha (and the engine's smha) need one.
// "smha" here is SMHA* in the form such a graph admits: MR-MHA* with sharing always and round robin.
const Kinds kMultiKinds = {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Smha, PlannerKind::MrMha};

struct PlannerSpec {
  std::string label;
  multilevel::MultiRunConfig config;
};

/// The configuration of one item of --planner: KIND, or mrmha:SHARING[:SCHEDULER].
PlannerConfig item_config(const std::string& item, const PlannerConfig& base) {
  std::vector<std::string> parts;
  std::stringstream is(item);
  std::string part;
  while (std::getline(is, part, ':')) parts.push_back(part);
  PlannerConfig c = base;
  c.kind = accepted_kind(parts[0], kMultiKinds, "mrmha multi", "planner");
  if (parts.size() > 1 && c.kind != PlannerKind::MrMha) {
    throw UsageError("option --planner: '" + item + "': only mrmha takes :sharing[:scheduler]");
  }
  if (parts.size() > 3) throw UsageError("option --planner: '" + item + "' has too many ':' parts");
  try {
    if (parts.size() > 1) c.sharing = parse_sharing_mode(parts[1]);
    if (parts.size() > 2) c.scheduler = parse_queue_scheduler(parts[2]);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --planner: ") + e.what());
  }
  if (c.kind == PlannerKind::WeightedAStar) c.w = c.w1;  // the preset's rule: wastar runs with w = w1
  if (c.kind == PlannerKind::Smha) {
    c.kind = PlannerKind::MrMha;
    c.sharing = SharingMode::Always;
    c.scheduler = QueueScheduler::RoundRobin;
  }
  check_config(c);
  return c;
}

/// "wastar", "smha", "mrmha" (with --sharing/--scheduler) or "mrmha:SHARING[:SCHEDULER]", comma-separated.
std::vector<PlannerSpec> parse_planners(const std::string& list, const multilevel::MultiRunConfig& base) {
  std::vector<PlannerSpec> out;
  for (const std::string& item : split_list(list, "planner")) {
    PlannerSpec p{item, base};
    p.config.search = item_config(item, base.search);
    const PlannerConfig& c = p.config.search;
    if (item.rfind("mrmha", 0) == 0)
      p.label = "mrmha:" + std::string(to_string(c.sharing)) + ":" + std::string(to_string(c.scheduler));
    out.push_back(std::move(p));
  }
  return out;
}

void declare_multi_options(Args& args) {
  const std::vector<const Preset*> multi = {&preset("multi")};
  args.option("scene", "FILE", "multi-level scene (scenes/*.txt, format in docs/multilevel_scenes.md)");
  declare_planner_option(args, "planner", "comma-separated: " + kinds_text(kMultiKinds) + ", mrmha:SHARING[:SCHEDULER]",
                         multi);
  declare_planner_option(args, "sharing", "always | never | on_demand (for plain 'mrmha')", multi);
  declare_planner_option(args, "scheduler", "round_robin (rr) | dts (for plain 'mrmha')", multi);
  declare_planner_option(args, "w1", "heuristic inflation (also the weight of wastar)", multi);
  declare_planner_option(args, "w2", "anchor factor of the MHA* planners", multi);
  declare_planner_option(args, "threshold", "Sharing-on-Demand belief threshold", multi);
  args.option("starts", "N", "random start states on the first level (at most " + std::to_string(kMaxStarts) + ")",
              "50");
  args.option("seed", "S", "seed of the start/goal pairs (and of the dts scheduler)", "1");
  declare_planner_option(args, "threads", "worker threads of the planners", multi);
  args.option("goal", "POINT", "goal point of the scene", "goal");
  args.flag("random-goals", "draw a random goal on the top level for every run instead of --goal");
  args.flag("json", "write every run and the summaries as JSON to stdout, or to FILE with --json=FILE");
  args.flag("help", "this help");
}

multilevel::MultiRunConfig parse_base(const Args& args) {
  multilevel::MultiRunConfig base;
  base.search = planner_config(args, preset("multi"), kMultiKinds, "mrmha multi");
  base.starts = args.integer("starts", 1, kMaxStarts);
  base.seed = args.integer("seed");
  base.search.seed = base.seed;
  base.goal_point = args.str("goal");
  base.random_goals = args.has("random-goals");
  return base;
}

/// Runs unsolved or beyond their bound.
int failures_of(const std::vector<multilevel::RunRecord>& recs) {
  int n = 0;
  for (const auto& r : recs) {
    if (r.status == SearchStatus::Solved && r.cost > r.bound * r.optimal * (1 + 1e-9) + 1e-9) ++n;
    if (r.status != SearchStatus::Solved) ++n;
  }
  return n;
}

void print_table(const multilevel::Scene& scene, const multilevel::MultiLevelGraph& graph,
                 const multilevel::MultiRunConfig& base, const std::vector<PlannerSpec>& planners,
                 const std::vector<std::vector<multilevel::RunRecord>>& all) {
  std::printf("scene %s: %zu representations, %zu states; %zu starts, seed %llu, w1 %g, w2 %g\n\n", scene.file.c_str(),
              graph.representation_count(), graph.state_capacity(), base.starts,
              static_cast<unsigned long long>(base.seed), base.search.w1, base.search.w2);
  std::printf("%-28s %8s %12s %12s %10s %10s %11s %7s\n", "planner", "success", "median exp", "mean exp", "median ms",
              "mean ms", "worst ratio", "bound");
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const auto& recs = all[i];
    const multilevel::RunSummary sum = multilevel::summarize(recs);
    std::vector<double> ms;
    for (const auto& r : recs) ms.push_back(r.seconds * 1e3);
    const double bound = recs.empty() ? 0.0 : recs.front().bound;
    std::printf("%-28s %7.1f%% %12.1f %12.1f %10.3f %10.3f %11.4f %7g\n", planners[i].label.c_str(),
                100.0 * static_cast<double>(sum.solved) / static_cast<double>(std::max<std::size_t>(1, sum.runs)),
                sum.median_expansions, sum.mean_expansions, ms.empty() ? 0.0 : median(ms), sum.mean_seconds * 1e3,
                sum.max_suboptimality, bound);
  }
}

void write_run(JsonWriter& w, const multilevel::MultiLevelGraph& graph, const multilevel::RunRecord& r) {
  w.begin_object()
      .field("run", static_cast<std::uint64_t>(r.run))
      .field("start", graph.describe(r.start))
      .field("goal", graph.describe(r.goal))
      .field("status", to_string(r.status))
      .field("cost", r.cost)
      .field("optimal", r.optimal)
      .field("bound", r.bound)
      .field("expansions", r.expansions)
      .field("seconds", r.seconds);
  w.key("queues").begin_object();
  for (const auto& [name, n] : r.queue_expansions) w.field(name, n);
  w.end_object().end_object();
}

void write_json(std::ostream& os, const multilevel::Scene& scene, const multilevel::MultiLevelGraph& graph,
                const multilevel::MultiRunConfig& base, const std::vector<PlannerSpec>& planners,
                const std::vector<std::vector<multilevel::RunRecord>>& all) {
  JsonWriter w(os);
  w.begin_object().field("scene", scene.file).field("starts", static_cast<std::uint64_t>(base.starts));
  w.field("seed", base.seed).field("w1", base.search.w1).field("w2", base.search.w2);
  w.key("planners").begin_array();
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const multilevel::RunSummary sum = multilevel::summarize(all[i]);
    w.begin_object().field("planner", planners[i].label);
    w.key("summary").begin_object();
    w.field("runs", static_cast<std::uint64_t>(sum.runs)).field("solved", static_cast<std::uint64_t>(sum.solved));
    w.field("median_expansions", sum.median_expansions).field("mean_expansions", sum.mean_expansions);
    w.field("mean_seconds", sum.mean_seconds).field("max_suboptimality", sum.max_suboptimality);
    w.end_object();
    w.key("runs").begin_array();
    for (const auto& r : all[i]) write_run(w, graph, r);
    w.end_array().end_object();
  }
  w.end_array().end_object();
  os << "\n";
}

}  // namespace

int multi_command(int argc, char** argv) {
  Args args;
  declare_multi_options(args);
  if (args.parse_help(argc, argv, 2, "usage: mrmha multi --scene F [options]")) return 0;
  const multilevel::MultiRunConfig base = parse_base(args);
  const std::vector<PlannerSpec> planners = parse_planners(args.str("planner"), base);
  check_outputs(args);
  const multilevel::Scene scene = multilevel::parse_scene(args.str("scene"));
  const multilevel::MultiLevelGraph graph(scene);

  const std::optional<std::string> json_file = args.flag_value("json");
  const bool json_stdout = args.has("json") && !json_file;
  std::vector<std::vector<multilevel::RunRecord>> all;
  int failures = 0;
  for (const PlannerSpec& p : planners) {
    all.push_back(multilevel::run_random_starts(graph, p.config));
    failures += failures_of(all.back());
  }
  if (!json_stdout) print_table(scene, graph, base, planners, all);
  if (args.has("json")) {
    OutputStream out(json_file);
    write_json(out.stream(), scene, graph, base, planners, all);
    out.commit();
  }
  if (failures > 0) std::fprintf(stderr, "mrmha multi: %d runs unsolved or beyond their bound\n", failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace mrmha::cli
