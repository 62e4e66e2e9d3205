// `mrmha grid`: run a planner over the problems of a Moving AI scenario, check
// every path independently, compare each cost with the scenario's optimum.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "mrmha/engine/planners/imha_star.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/grid/path_validation.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"

#include "cli_args.h"
#include "commands.h"
#include "json_writer.h"

namespace mrmha::cli {
namespace {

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

}  // namespace

int grid_command(int argc, char** argv) {
  Args args;
  args.option("map", "FILE", "Moving AI .map file");
  args.option("scen", "FILE", "Moving AI .scen file");
  args.option("planner", "NAME", "astar | wastar | imha | smha", "astar");
  args.option("w", "W", "weight of wastar", "2");
  args.option("w1", "W1", "heuristic inflation of imha/smha", "2");
  args.option("w2", "W2", "anchor factor of imha/smha", "1.5");
  args.option("threads", "T", "worker threads (wastar/astar/smha); cheap grid edges keep the serial engine", "1");
  args.option("first", "K", "solve only the first K problems (0 = all)", "0");
  args.option("connectivity", "N", "8 (Moving AI rules) or 4", "8");
  args.option("seed", "S", "seed of the misleading heuristic", "1");
  args.flag("json", "write the rows and the summary as JSON to stdout, or to FILE with --json=FILE");
  args.flag("quiet", "print only the summary");
  args.flag("help", "this help");
  args.parse(argc, argv, 2);
  if (args.has("help")) {
    std::cout << "usage: mrmha grid --map M --scen S [options]\n" << args.help();
    return 0;
  }

  const std::string planner_name = args.str("planner");
  if (planner_name != "astar" && planner_name != "wastar" && planner_name != "imha" && planner_name != "smha") {
    throw UsageError("option --planner: unknown planner '" + planner_name + "' (expected astar, wastar, imha or smha)");
  }
  const std::uint64_t conn = args.integer("connectivity");
  if (conn != 4 && conn != 8) throw UsageError("option --connectivity: must be 4 or 8, got " + std::to_string(conn));
  const auto connectivity = conn == 8 ? heuristics::Connectivity::Eight : heuristics::Connectivity::Four;
  const auto threads = static_cast<unsigned>(args.integer("threads"));

  const grid::MovingAiMap map = grid::parse_map(args.str("map"));
  std::vector<grid::ScenarioProblem> problems = grid::parse_scenario(args.str("scen"));
  grid::validate_scenario_against_map(problems, map, args.str("scen"));
  const std::uint64_t first = args.integer("first");
  if (first > 0 && first < problems.size()) problems.resize(first);
  const grid::GridGraph graph(map.grid, connectivity);
  const bool optimal_known = connectivity == heuristics::Connectivity::Eight;

  // One planner object for all problems; its heuristics are swapped per goal.
  const auto g0 = problems.empty() ? heuristics::Cell2{0, 0} : problems[0].goal;
  const bool multi = planner_name == "imha" || planner_name == "smha";
  auto hs = std::make_unique<ProblemHeuristics>(graph, g0, args.integer("seed"), multi);
  HeuristicSlot anchor(hs->octile);
  HeuristicSlot inad1(hs->manhattan);
  HeuristicSlot inad2(multi ? static_cast<const Heuristic&>(*hs->misleading) : hs->manhattan);
  std::unique_ptr<Planner> planner;
  if (planner_name == "astar" || planner_name == "wastar") {
    WeightedAStarOptions o;
    o.w = planner_name == "astar" ? 1.0 : args.number("w");
    o.parallel.threads = threads;
    planner = std::make_unique<WeightedAStar>(graph, anchor, o);
  } else if (planner_name == "imha") {
    if (threads != 1) throw UsageError("option --threads: imha runs serially (threads = 1)");
    planner = std::make_unique<ImhaStar>(graph, anchor, std::vector<const Heuristic*>{&inad1, &inad2},
                                         ImhaOptions{args.number("w1"), args.number("w2")});
  } else {
    planner = make_smha_star(graph, anchor, {&inad1, &inad2}, args.number("w1"), args.number("w2"), threads);
  }
  const double bound = planner->suboptimality_bound();

  std::vector<Row> rows;
  std::uint64_t total_exp = 0;
  double total_search_seconds = 0.0;
  double worst_ratio = 0.0;
  std::size_t solved = 0;
  std::size_t failures = 0;
  const bool quiet = args.has("quiet");
  const bool json = args.has("json");
  const auto json_file = args.flag_value("json");
  const bool table = !quiet && !(json && !json_file);
  if (table) std::printf("%6s %12s %12s %9s %10s %10s\n", "index", "cost", "optimal", "ratio", "expansions", "ms");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const grid::ScenarioProblem& p = problems[i];
    if (i > 0) {
      hs = std::make_unique<ProblemHeuristics>(graph, p.goal, args.integer("seed"), multi);
      anchor.set(hs->octile);
      inad1.set(hs->manhattan);
      if (multi) inad2.set(*hs->misleading);
    }
    const StateId start = graph.state_of(p.start);
    const StateId goal_id = graph.state_of(p.goal);
    StateGoal goal(goal_id, graph.is_valid_state(goal_id));
    const SearchResult r = planner->solve(Problem{start, &goal});
    Row row;
    row.index = i;
    row.line = p.line;
    row.status = r.status;
    row.optimal = p.optimal_length;
    row.expansions = r.expansions;
    row.seconds = r.seconds;
    total_exp += r.expansions;
    total_search_seconds += r.seconds;
    if (r.solved()) {
      ++solved;
      row.cost = r.cost;
      row.ratio = p.optimal_length > 0 ? r.cost / p.optimal_length : 1.0;
      if (auto err = grid::validate_path(graph, start, goal_id, r)) row.error = "invalid path: " + *err;
      if (optimal_known && r.cost > bound * p.optimal_length + grid::optimal_tolerance(p.optimal_text) * bound) {
        row.error = "cost " + std::to_string(r.cost) + " breaks the bound " + std::to_string(bound) + " x optimal " +
                    p.optimal_text;
      }
      if (optimal_known) worst_ratio = std::max(worst_ratio, row.ratio);
    } else {
      row.error = std::string(to_string(r.status)) + ": " + r.message;
    }
    if (!row.error.empty()) ++failures;
    if (table) {
      std::printf("%6zu %12.5f %12s %9.5f %10llu %10.3f%s%s\n", i, row.cost, p.optimal_text.c_str(), row.ratio,
                  static_cast<unsigned long long>(row.expansions), row.seconds * 1e3, row.error.empty() ? "" : "  ",
                  row.error.c_str());
    } else if (!row.error.empty()) {
      std::fprintf(stderr, "problem %zu (%s:%zu): %s\n", i, args.str("scen").c_str(), p.line, row.error.c_str());
    }
    rows.push_back(std::move(row));
  }

  const double eps = total_search_seconds > 0 ? static_cast<double>(total_exp) / total_search_seconds : 0.0;
  if (!(json && !json_file)) {
    std::printf("\nplanner      %s\n", planner->name().c_str());
    std::printf("map          %s (%dx%d), scenario %s\n", map.name.c_str(), graph.width(), graph.height(),
                args.str("scen").c_str());
    std::printf("solved       %zu/%zu\n", solved, problems.size());
    if (optimal_known) {
      std::printf("worst ratio  %.6f (cost / optimal)\n", worst_ratio);
    } else {
      std::printf("worst ratio  n/a (the scenario's optima are 8-connected)\n");
    }
    std::printf("bound        %.6g (proven)\n", bound);
    std::printf("expansions   %llu\n", static_cast<unsigned long long>(total_exp));
    std::printf("search time  %.3f s\n", total_search_seconds);
    std::printf("exp/s        %.0f\n", eps);
    std::printf("failures     %zu%s\n", failures, failures == 0 ? "" : " (invalid path, bound broken or unsolved)");
  }
  if (json) {
    OutputStream out(json_file);
    std::ostream& os = out.stream();
    JsonWriter w(os);
    w.begin_object();
    w.field("planner", planner->name()).field("map", map.name).field("scenario", args.str("scen"));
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
    w.field("solved", static_cast<std::uint64_t>(solved)).field("total", static_cast<std::uint64_t>(problems.size()));
    w.field("worst_ratio", optimal_known ? worst_ratio : std::nan(""));
    w.field("bound", bound).field("expansions", total_exp).field("search_seconds", total_search_seconds);
    w.field("expansions_per_second", eps).field("failures", static_cast<std::uint64_t>(failures));
    w.end_object().end_object();
    os << "\n";
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace mrmha::cli
