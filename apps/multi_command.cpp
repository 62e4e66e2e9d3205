// `mrmha multi`: random starts on a multi-level scene (scenes/*.txt), every
// planner on the same seeded start/goal pairs, with the optimum of each pair
// from an exact backward Dijkstra; per planner the success rate, median and
// mean expansions and time, and the worst cost ratio to the optimum.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "mrmha/multilevel/experiment.h"
#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

#include "cli_args.h"
#include "commands.h"
#include "json_writer.h"

namespace mrmha::cli {
namespace {

struct PlannerSpec {
  std::string label;
  multilevel::MultiRunConfig config;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// "wastar", "smha", "mrmha" (with --sharing/--scheduler) or
/// "mrmha:SHARING[:SCHEDULER]", comma-separated.
std::vector<PlannerSpec> parse_planners(const std::string& list, const multilevel::MultiRunConfig& base) {
  std::vector<PlannerSpec> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw UsageError("option --planner: empty planner name in '" + list + "'");
    PlannerSpec p{item, base};
    std::vector<std::string> parts;
    std::stringstream is(item);
    std::string part;
    while (std::getline(is, part, ':')) parts.push_back(part);
    p.config.planner = parts[0];
    if (parts[0] != "wastar" && parts[0] != "smha" && parts[0] != "mrmha") {
      throw UsageError("option --planner: unknown planner '" + parts[0] + "' (expected wastar, smha or mrmha)");
    }
    if (parts.size() > 1 && parts[0] != "mrmha") {
      throw UsageError("option --planner: '" + item + "': only mrmha takes :sharing[:scheduler]");
    }
    try {
      if (parts.size() > 1) p.config.sharing = parse_sharing_mode(parts[1]);
      if (parts.size() > 2) p.config.scheduler = parse_queue_scheduler(parts[2]);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("option --planner: ") + e.what());
    }
    if (parts.size() > 3) throw UsageError("option --planner: '" + item + "' has too many ':' parts");
    if (p.config.planner == "mrmha") {
      p.label = "mrmha:" + std::string(to_string(p.config.sharing)) + ":" + std::string(to_string(p.config.scheduler));
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

int multi_command(int argc, char** argv) {
  Args args;
  args.option("scene", "FILE", "multi-level scene (scenes/*.txt, format in docs/multilevel_scenes.md)");
  args.option("planner", "LIST", "comma-separated: wastar, smha, mrmha, mrmha:SHARING[:SCHEDULER]",
              "wastar,smha,mrmha");
  args.option("sharing", "MODE", "always | never | on_demand (for plain 'mrmha')", "on_demand");
  args.option("scheduler", "NAME", "round_robin | dts (for plain 'mrmha')", "round_robin");
  args.option("w1", "W1", "heuristic inflation (also the weight of wastar)", "10");
  args.option("w2", "W2", "anchor factor of the MHA* planners", "100");
  args.option("threshold", "T", "Sharing-on-Demand belief threshold", "0.5");
  args.option("starts", "N", "random start states on the first level", "50");
  args.option("seed", "S", "seed of the start/goal pairs (and of the dts scheduler)", "1");
  args.option("threads", "T", "worker threads of the planners", "1");
  args.option("goal", "POINT", "goal point of the scene", "goal");
  args.flag("random-goals", "draw a random goal on the top level for every run instead of --goal");
  args.flag("json", "write every run and the summaries as JSON to stdout, or to FILE with --json=FILE");
  args.flag("help", "this help");
  args.parse(argc, argv, 2);
  if (args.has("help")) {
    std::cout << "usage: mrmha multi --scene F [options]\n" << args.help();
    return 0;
  }
  const multilevel::Scene scene = multilevel::parse_scene(args.str("scene"));
  const multilevel::MultiLevelGraph graph(scene);

  multilevel::MultiRunConfig base;
  try {
    base.sharing = parse_sharing_mode(args.str("sharing"));
    base.scheduler = parse_queue_scheduler(args.str("scheduler"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  base.w1 = args.number("w1");
  base.w2 = args.number("w2");
  base.on_demand_threshold = args.number("threshold");
  base.starts = args.integer("starts");
  base.seed = args.integer("seed");
  base.threads = static_cast<unsigned>(args.integer("threads"));
  base.goal_point = args.str("goal");
  base.random_goals = args.has("random-goals");
  if (base.starts == 0) throw UsageError("option --starts: must be at least 1");
  const std::vector<PlannerSpec> planners = parse_planners(args.str("planner"), base);

  const auto json_file = args.flag_value("json");
  const bool json_stdout = args.has("json") && !json_file;
  std::vector<std::vector<multilevel::RunRecord>> all;
  for (const PlannerSpec& p : planners) all.push_back(multilevel::run_random_starts(graph, p.config));

  int failures = 0;
  if (!json_stdout) {
    std::printf("scene %s: %zu representations, %zu states; %zu starts, seed %llu, w1 %g, w2 %g\n\n",
                scene.file.c_str(), graph.representation_count(), graph.state_capacity(), base.starts,
                static_cast<unsigned long long>(base.seed), base.w1, base.w2);
    std::printf("%-28s %8s %12s %12s %10s %10s %11s %7s\n", "planner", "success", "median exp", "mean exp", "median ms",
                "mean ms", "worst ratio", "bound");
  }
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const auto& recs = all[i];
    const multilevel::RunSummary sum = multilevel::summarize(recs);
    std::vector<double> ms;
    for (const auto& r : recs) ms.push_back(r.seconds * 1e3);
    const double bound = recs.empty() ? 0.0 : recs.front().bound;
    for (const auto& r : recs) {
      if (r.status == SearchStatus::Solved && r.cost > r.bound * r.optimal * (1 + 1e-9) + 1e-9) ++failures;
      if (r.status != SearchStatus::Solved) ++failures;
    }
    if (!json_stdout) {
      std::printf("%-28s %7.1f%% %12.1f %12.1f %10.3f %10.3f %11.4f %7g\n", planners[i].label.c_str(),
                  100.0 * static_cast<double>(sum.solved) / static_cast<double>(std::max<std::size_t>(1, sum.runs)),
                  sum.median_expansions, sum.mean_expansions, median(ms), sum.mean_seconds * 1e3, sum.max_suboptimality,
                  bound);
    }
  }
  if (args.has("json")) {
    OutputStream out(json_file);
    std::ostream& os = out.stream();
    JsonWriter w(os);
    w.begin_object().field("scene", scene.file).field("starts", static_cast<std::uint64_t>(base.starts));
    w.field("seed", base.seed).field("w1", base.w1).field("w2", base.w2);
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
      for (const auto& r : all[i]) {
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
      w.end_array().end_object();
    }
    w.end_array().end_object();
    os << "\n";
  }
  if (failures > 0) std::fprintf(stderr, "mrmha multi: %d runs unsolved or beyond their bound\n", failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace mrmha::cli
