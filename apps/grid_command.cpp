// `mrmha grid`: run a planner over the problems of a Moving AI scenario, check
// every path independently, compare each cost with the scenario's optimum.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "mrmha/cli/args.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/outputs.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/engine/planner_config.h"
#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/grid/path_validation.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"

#include "commands.h"

namespace mrmha::cli {
namespace {

const Kinds kGridKinds = {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::Imha, PlannerKind::Smha,
                          PlannerKind::MrMha};

struct Row {
  std::size_t index = 0;
  std::size_t line = 0;
  SearchStatus status = SearchStatus::NoSolution;
  double cost = 0.0;
  double optimal = 0.0;
  double ratio = 0.0;
  std::uint64_t expansions = 0;
  double seconds = 0.0;
  std::string error;  // path invalid or bound broken
};

/// The heuristics of one problem (they depend on the goal). The misleading
/// heuristic tabulates the whole map, so it is built only for the MHA* planners.
struct ProblemHeuristics {
  ProblemHeuristics(const grid::GridGraph& g, heuristics::Cell2 goal, std::uint64_t seed, bool multi)
      : octile(g, goal), manhattan(g, goal, g.connectivity()) {
    if (multi) {
      heuristics::MisleadingOptions o;
      o.seed = seed;
      misleading = std::make_unique<heuristics::MisleadingHeuristic>(g, g.grid(), goal, o);
    }
  }
  heuristics::OctileDistance octile;
  heuristics::ManhattanDistance manhattan;
  std::unique_ptr<heuristics::MisleadingHeuristic> misleading;
};

void declare(Args& args) {
  const std::vector<const Preset*> grid = {&preset("grid")};
  args.option("map", "FILE", "Moving AI .map file");
  args.option("scen", "FILE", "Moving AI .scen file");
  declare_planner_option(args, "planner", kinds_text(kGridKinds), grid);
  declare_planner_option(args, "w", "weight of wastar", grid);
  declare_planner_option(args, "w1", "heuristic inflation of imha/smha/mrmha", grid);
  declare_planner_option(args, "w2", "anchor factor of imha/smha/mrmha", grid);
  declare_planner_option(args, "sharing", "always | never | on_demand (mrmha)", grid);
  declare_planner_option(args, "scheduler", "round_robin (rr) | dts (mrmha)", grid);
  declare_planner_option(args, "threads", "worker threads (imha: 1); cheap grid edges keep the serial engine", grid);
  args.option("first", "K", "solve only the first K problems (0 = all)", "0");
  args.option("connectivity", "N", "8 (Moving AI rules) or 4", "8");
  args.option("seed", "S", "seed of the misleading heuristic", "1");
  args.flag("json", "write the rows and the summary as JSON to stdout, or to FILE with --json=FILE");
  args.flag("quiet", "print only the summary");
  args.flag("help", "this help");
}

/// The totals over the problems.
struct Totals {
  std::uint64_t expansions = 0;
  double search_seconds = 0.0;
  double worst_ratio = 0.0;
  std::size_t solved = 0;
  std::size_t failures = 0;
  [[nodiscard]] double rate() const {
    return search_seconds > 0 ? static_cast<double>(expansions) / search_seconds : 0.0;
  }
};

/// One problem solved and checked.
Row solve(const grid::GridGraph& graph, Planner& planner, const grid::ScenarioProblem& p, bool optimal_known) {
  const StateId start = graph.state_of(p.start);
  const StateId goal_id = graph.state_of(p.goal);
  StateGoal goal(goal_id, graph.is_valid_state(goal_id));
  const SearchResult r = planner.solve(Problem{start, &goal});
  const double bound = planner.suboptimality_bound();
  Row row;
  row.line = p.line;
  row.status = r.status;
  row.optimal = p.optimal_length;
  row.expansions = r.expansions;
  row.seconds = r.seconds;
  if (!r.solved()) {
    row.error = std::string(to_string(r.status)) + ": " + r.message;
    return row;
  }
  row.cost = r.cost;
  row.ratio = p.optimal_length > 0 ? r.cost / p.optimal_length : 1.0;
  if (auto err = grid::validate_path(graph, start, goal_id, r)) row.error = "invalid path: " + *err;
  if (optimal_known && r.cost > bound * p.optimal_length + grid::optimal_tolerance(p.optimal_text) * bound) {
    row.error = "cost " + std::to_string(r.cost) + " breaks the bound " + std::to_string(bound) + " x optimal " +
                p.optimal_text;
  }
  return row;
}

void write_json(std::ostream& os, const Planner& planner, const std::string& map, const std::string& scen,
                const std::vector<Row>& rows, const Totals& t, bool optimal_known) {
  JsonWriter w(os);
  w.begin_object();
  w.field("planner", planner.name()).field("map", map).field("scenario", scen);
  w.key("rows").begin_array();
  for (const Row& r : rows) {
    w.begin_object()
        .field("index", static_cast<std::uint64_t>(r.index))
        .field("line", static_cast<std::uint64_t>(r.line))
        .field("status", to_string(r.status))
        .field("cost", r.cost)
        .field("optimal", r.optimal)
        .field("ratio", r.ratio)
        .field("expansions", r.expansions)
        .field("seconds", r.seconds);
    if (!r.error.empty()) w.field("error", r.error);
    w.end_object();
  }
  w.end_array();
  w.key("summary").begin_object();
  w.field("solved", static_cast<std::uint64_t>(t.solved)).field("total", static_cast<std::uint64_t>(rows.size()));
  w.field("worst_ratio", optimal_known ? t.worst_ratio : std::nan(""));
  w.field("bound", planner.suboptimality_bound()).field("expansions", t.expansions);
  w.field("search_seconds", t.search_seconds);
  w.field("expansions_per_second", t.rate()).field("failures", static_cast<std::uint64_t>(t.failures));
  w.end_object().end_object();
  os << "\n";
}

void print_summary(const Planner& planner, const grid::MovingAiMap& map, const grid::GridGraph& graph,
                   const std::string& scen, std::size_t problems, const Totals& t, bool optimal_known) {
  std::printf("\nplanner      %s\n", planner.name().c_str());
  std::printf("map          %s (%dx%d), scenario %s\n", map.name.c_str(), graph.width(), graph.height(), scen.c_str());
  std::printf("solved       %zu/%zu\n", t.solved, problems);
  if (optimal_known) {
    std::printf("worst ratio  %.6f (cost / optimal)\n", t.worst_ratio);
  } else {
    std::printf("worst ratio  n/a (the scenario's optima are 8-connected)\n");
  }
  std::printf("bound        %.6g (proven)\n", planner.suboptimality_bound());
  std::printf("expansions   %llu\n", static_cast<unsigned long long>(t.expansions));
  std::printf("search time  %.3f s\n", t.search_seconds);
  std::printf("exp/s        %.0f\n", t.rate());
  std::printf("failures     %zu%s\n", t.failures, t.failures == 0 ? "" : " (invalid path, bound broken or unsolved)");
}

}  // namespace

int grid_command(int argc, char** argv) {
  Args args;
  declare(args);
  if (args.parse_help(argc, argv, 2, "usage: mrmha grid --map M --scen S [options]")) return 0;
  const PlannerConfig config = planner_config(args, preset("grid"), kGridKinds, "mrmha grid");
  const std::uint64_t conn = args.integer("connectivity");
  if (conn != 4 && conn != 8) throw UsageError("option --connectivity: must be 4 or 8, got " + std::to_string(conn));
  const auto connectivity = conn == 8 ? heuristics::Connectivity::Eight : heuristics::Connectivity::Four;
  const std::uint64_t seed = args.integer("seed");
  const bool quiet = args.has("quiet");
  const std::optional<std::string> json_file = args.flag_value("json");
  const bool json_stdout = args.has("json") && !json_file;

  check_outputs(args);
  const grid::MovingAiMap map = grid::parse_map(args.str("map"));
  const std::string scen = args.str("scen");
  std::vector<grid::ScenarioProblem> problems = grid::parse_scenario(scen);
  grid::validate_scenario_against_map(problems, map, scen);
  const std::uint64_t first = args.integer("first");
  if (first > 0 && first < problems.size()) problems.resize(first);
  const grid::GridGraph graph(map.grid, connectivity);
  const bool optimal_known = connectivity == heuristics::Connectivity::Eight;

  // One planner object for all problems; its heuristics are swapped per goal.
  const bool multi =
      config.kind == PlannerKind::Imha || config.kind == PlannerKind::Smha || config.kind == PlannerKind::MrMha;
  const auto g0 = problems.empty() ? heuristics::Cell2{0, 0} : problems[0].goal;
  auto hs = std::make_unique<ProblemHeuristics>(graph, g0, seed, multi);
  HeuristicSlot anchor(hs->octile);
  HeuristicSlot inad1(hs->manhattan);
  HeuristicSlot inad2(multi ? static_cast<const Heuristic&>(*hs->misleading) : hs->manhattan);
  const std::unique_ptr<Planner> planner =
      make_planner(graph, HeuristicLists::single(anchor, {&inad1, &inad2}), config);

  std::vector<Row> rows;
  Totals t;
  const bool table = !quiet && !json_stdout;
  if (table) std::printf("%6s %12s %12s %9s %10s %10s\n", "index", "cost", "optimal", "ratio", "expansions", "ms");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const grid::ScenarioProblem& p = problems[i];
    if (i > 0) {
      hs = std::make_unique<ProblemHeuristics>(graph, p.goal, seed, multi);
      anchor.set(hs->octile);
      inad1.set(hs->manhattan);
      if (multi) inad2.set(*hs->misleading);
    }
    Row row = solve(graph, *planner, p, optimal_known);
    row.index = i;
    t.expansions += row.expansions;
    t.search_seconds += row.seconds;
    if (row.status == SearchStatus::Solved) {
      ++t.solved;
      if (optimal_known) t.worst_ratio = std::max(t.worst_ratio, row.ratio);
    }
    if (!row.error.empty()) ++t.failures;
    if (table) {
      std::printf("%6zu %12.5f %12s %9.5f %10llu %10.3f%s%s\n", i, row.cost, p.optimal_text.c_str(), row.ratio,
                  static_cast<unsigned long long>(row.expansions), row.seconds * 1e3, row.error.empty() ? "" : "  ",
                  row.error.c_str());
    } else if (!row.error.empty()) {
      std::fprintf(stderr, "problem %zu (%s:%zu): %s\n", i, scen.c_str(), p.line, row.error.c_str());
    }
    rows.push_back(std::move(row));
  }
  if (!json_stdout) print_summary(*planner, map, graph, scen, problems.size(), t, optimal_known);
  if (args.has("json")) {
    OutputStream out(json_file);
    write_json(out.stream(), *planner, map.name, scen, rows, t, optimal_known);
    out.commit();
  }
  return t.failures == 0 ? 0 : 1;
}

}  // namespace mrmha::cli
