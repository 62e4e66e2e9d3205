// bench_footsteps: the footstep experiment of thesis Fig. 2.11 (docs/plan.md).
//
// One run draws `starts` valid random starts in the scene's start region
// (seeded; the same starts for every planner, and the same as
// `mrmha plan --random-starts N --seed S`), then plans every start with each
// planner configuration at each thread count, one plan after another:
//   wastar      wA* on the anchor heuristic with w = w1 * w2 (the same bound as MR-MHA*'s)
//   always      MR-MHA*, anchor + walk + stairs heuristics, sharing always
//   on_demand   MR-MHA*, the same heuristics, Sharing-on-Demand
// and, only with --reference-expansions N > 0 (off by default: A* rarely
// finishes on these problems within a budget), each start's optimal cost with
// A* (wA* with w = 1 on the consistent anchor). It prints per configuration
// the solved runs, planning time and expansions (median, mean), the mean cost
// ratio to the best cost found for the start (by any configuration or the
// reference: best known, not proven optimal), the mean and worst cost ratio
// to A* with the runs within the proven bound (when the reference solved),
// and the median time ratio to the first thread count. Every run goes to
// --csv / --json. The defaults are the preset "bench_footsteps" of
// mrmha/cli/planner_options.h; the harness is mrmha/cli/experiment.h.
//
// One FootstepPlanner serves the whole program: the goal's fields are built
// on the first plan and cached (planning times exclude them), and every plan
// starts from an empty state registry.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/experiment.h"
#include "mrmha/cli/humanoid.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/cli/starts.h"
#include "mrmha/cli/stats.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

namespace {

namespace cli = mrmha::cli;
namespace fs = mrmha::footstep;
using cli::fixed;
using cli::mean;
using cli::median;
using cli::Start;
using cli::UsageError;
using mrmha::PlannerConfig;
using mrmha::PlannerKind;

struct Record : cli::PlanRecord {
  unsigned threads_used = 1;
  unsigned peak_concurrency = 1;
  std::size_t steps = 0;
};
using Trial = cli::Trial<Record>;

Record record_of(const fs::PlanReport& r) {
  Record rec;
  cli::record_plan(rec, r, r.status == fs::PlanStatus::Solved);
  rec.threads_used = r.search.threads_used;
  rec.peak_concurrency = r.search.peak_concurrency;
  rec.steps = r.steps.size();
  return rec;
}

/// The options, checked.
struct Settings {
  std::string goal;
  std::uint64_t starts = 0;
  std::uint64_t seed = 1;
  std::vector<unsigned> threads;  // ratios are to the first
  PlannerConfig mrmha;            // w1, w2 (wA*: w = w1 * w2)
  cli::Budget budget;
  cli::Budget reference;  // max_expansions 0: no A* reference
};

void declare(cli::Args& args) {
  const std::vector<const cli::Preset*> preset = {&cli::preset("bench_footsteps")};
  args.option("scene", "FILE", "humanoid scene", "scenes/stairs.yaml");
  args.option("goal", "NAME", "goal of the scene", "upstairs");
  args.option("robot", "FILE", "robot description", "robots/atlas_v3.yaml");
  args.option("footsteps", "FILE", "footstep set (default: derived from the robot's legs)");
  args.option("starts", "N", "valid random starts in the scene's start region", "20");
  args.option("seed", "S", "seed of the starts", "1");
  cli::declare_planner_option(args, "threads-list", "comma-separated thread counts; ratios are to the first", preset);
  cli::declare_planner_option(args, "w1", "heuristic inflation of MR-MHA*; wA* uses w = w1 * w2", preset);
  cli::declare_planner_option(args, "w2", "anchor factor of MR-MHA*", preset);
  args.option("max-expansions", "N", "expansion budget of each plan", "200000");
  args.option("time-limit", "SEC", "time limit of each plan", "60");
  args.option("reference-expansions", "N",
              "expansion budget of the optional A* (w = 1) reference; 0: none (it rarely finishes on these problems)",
              "0");
  args.option("reference-time-limit", "SEC", "time limit of the A* reference", "60");
  args.option("csv", "FILE", "every run as CSV");
  args.option("json", "FILE", "every run and the summaries as JSON");
  args.flag("help", "this help");
}

Settings parse(const cli::Args& args) {
  Settings s;
  s.goal = args.str("goal");
  s.starts = args.integer("starts", 1, cli::kMaxStarts);
  s.seed = args.integer("seed");
  for (const std::string& item : cli::split_list(args.str("threads-list"), "threads-list")) {
    char* end = nullptr;
    const unsigned long n = std::strtoul(item.c_str(), &end, 10);
    if (end != item.c_str() + item.size() || item[0] == '-' || n > 100000) {
      throw UsageError("option --threads-list: '" + item + "' is not a thread count");
    }
    s.threads.push_back(static_cast<unsigned>(n));
  }
  s.mrmha = cli::preset("bench_footsteps").config;
  s.mrmha.w1 = args.number("w1");
  s.mrmha.w2 = args.number("w2");
  for (const unsigned t : s.threads) {
    PlannerConfig c = s.mrmha;
    c.parallel.threads = t;
    cli::check_config(c, "threads-list");  // the weights and each thread count
  }
  s.budget = {args.integer("max-expansions"), args.number("time-limit")};
  s.reference = {args.integer("reference-expansions"), args.number("reference-time-limit")};
  if (s.budget.max_expansions == 0) throw UsageError("option --max-expansions: must be at least 1");
  if (!(s.budget.time_limit > 0.0) || !(s.reference.time_limit > 0.0)) throw UsageError("time limits must be > 0");
  return s;
}

/// wastar, always, on_demand at each thread count, grouped by planner; the A* reference last.
std::vector<Trial> make_trials(const Settings& s) {
  std::vector<Trial> trials;
  for (const char* name : {"wastar", "always", "on_demand"}) {
    for (const unsigned t : s.threads) {
      PlannerConfig c = s.mrmha;
      c.parallel.threads = t;
      if (std::string(name) == "wastar") {
        c.kind = PlannerKind::WeightedAStar;
        c.w = c.w1 * c.w2;  // the bound of MR-MHA*
      }
      if (std::string(name) == "on_demand") c.sharing = mrmha::SharingMode::OnDemand;
      trials.push_back(Trial{name, s.goal, c, s.budget, {}});
    }
  }
  if (s.reference.max_expansions > 0) {
    PlannerConfig a = PlannerConfig::defaults(PlannerKind::WeightedAStar);
    a.w = 1.0;
    trials.push_back(Trial{"astar", s.goal, a, s.reference, {}});
  }
  return trials;
}

std::string label(const Trial& t) {
  return t.name == "astar" ? "A* reference" : t.name + " T" + std::to_string(t.search.parallel.threads);
}

/// The sharing column: the mode for MR-MHA*, empty for wA*.
std::string sharing_of(const Trial& t) {
  return t.search.kind == PlannerKind::MrMha ? std::string(mrmha::to_string(t.search.sharing)) : "";
}

void write_csv(const std::string& path, const std::vector<Start>& starts, const std::vector<Record>& reference,
               const std::vector<double>& best, const std::vector<Trial>& configs) {
  cli::CsvFile csv(path,
                   "config,planner,sharing,threads,start,x,y,yaw,status,cost,reference_cost,cost_ratio,best_cost,"
                   "best_ratio,bound,expansions,generated,plan_seconds,threads_used,peak_concurrency,steps");
  const auto row = [&](const std::string& name, const Trial& t, std::size_t i, const Record& r) {
    const double ref = reference.empty() ? std::nan("") : reference[i].cost;
    csv.text(name).text(std::string(mrmha::to_string(t.search.kind))).text(sharing_of(t));
    csv.integer(t.search.parallel.threads).integer(i);
    csv.number(starts[i].x).number(starts[i].y).number(starts[i].yaw).text(r.status);
    csv.number(r.cost).number(ref).number(r.cost / ref).number(best[i]).number(r.cost / best[i]).general(r.bound);
    csv.integer(r.expansions).integer(r.generated).number(r.plan_seconds).integer(r.threads_used);
    csv.integer(r.peak_concurrency).integer(r.steps);
    csv.end_row();
  };
  for (const Trial& t : configs) {
    if (t.name != "astar") continue;
    for (std::size_t i = 0; i < t.runs.size(); ++i) row("astar", t, i, t.runs[i]);
  }
  for (const Trial& t : configs) {
    if (t.name == "astar") continue;
    for (std::size_t i = 0; i < t.runs.size(); ++i) row(t.name, t, i, t.runs[i]);
  }
  csv.commit();
}

void write_record(cli::JsonWriter& w, const Record& r, double reference, double best) {
  w.begin_object().field("status", r.status).field("message", r.message).field("cost", r.cost);
  w.field("cost_ratio", r.cost / reference).field("best_ratio", r.cost / best);
  w.field("bound", r.bound).field("expansions", r.expansions);
  w.field("generated", r.generated).field("seconds", r.plan_seconds).field("field_seconds", r.field_seconds);
  w.field("threads_used", r.threads_used).field("peak_concurrency", r.peak_concurrency);
  w.field("steps", static_cast<std::uint64_t>(r.steps)).end_object();
}

/// What the program reports besides the runs.
struct Context {
  const mrmha::world::Scene& scene;
  const std::string& robot;  // the robot file
  const Settings& settings;
  int redrawn = 0;
  double field_seconds = 0.0;
};

void write_json(const std::string& path, const Context& cx, const std::vector<Start>& starts,
                const std::vector<Record>& reference, const std::vector<double>& best,
                const std::vector<Trial>& configs) {
  cli::OutputStream file(path);  // all or nothing, checked
  std::ostream& out = file.stream();
  const Settings& s = cx.settings;
  cli::JsonWriter w(out);
  w.begin_object().field("scene", cx.scene.file).field("goal", s.goal).field("robot", cx.robot);
  w.field("seed", s.seed)
      .field("w1", s.mrmha.w1)
      .field("w2", s.mrmha.w2)
      .field("max_expansions", s.budget.max_expansions);
  w.field("reference_expansions", s.reference.max_expansions)
      .field("reference_time_limit", s.reference.time_limit)
      .field("field_seconds", cx.field_seconds)
      .field("redrawn", cx.redrawn);
  w.key("starts").begin_array();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    w.begin_object().field("x", starts[i].x).field("y", starts[i].y).field("z", starts[i].z);
    w.field("yaw", starts[i].yaw).field("redrawn", starts[i].redrawn).field("best_cost", best[i]);
    if (!reference.empty()) {
      w.key("reference");
      write_record(w, reference[i], std::nan(""), best[i]);
    }
    w.end_object();
  }
  w.end_array().key("configs").begin_array();
  for (const Trial& c : configs) {
    if (c.name == "astar") continue;
    w.begin_object().field("planner", c.name).field("kind", mrmha::to_string(c.search.kind));
    w.field("sharing", sharing_of(c));
    w.field("threads", c.search.parallel.threads).key("runs").begin_array();
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      write_record(w, c.runs[i], reference.empty() ? std::nan("") : reference[i].cost, best[i]);
    w.end_array().end_object();
  }
  w.end_array().end_object();
  out << "\n";
  file.commit();
}

/// The lowest cost any of `runs` (one per start) found for start `i`, folded into `best`.
void fold_best(std::vector<double>& best, const std::vector<Record>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].solved() && !(runs[i].cost >= best[i])) best[i] = runs[i].cost;  // NaN best: none yet
  }
}

/// Median time against the same planner at the first thread count, over the starts both solved.
std::string time_ratio(const Trial& c, const std::vector<Trial>& configs, unsigned first_threads) {
  if (c.search.parallel.threads == first_threads) return "-";
  const auto base = std::find_if(configs.begin(), configs.end(), [&](const Trial& b) {
    return b.name == c.name && b.search.parallel.threads == first_threads;
  });
  std::vector<double> tc, tb;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    if (!c.runs[i].solved() || !base->runs[i].solved()) continue;
    tc.push_back(c.runs[i].plan_seconds);
    tb.push_back(base->runs[i].plan_seconds);
  }
  return tb.empty() || !(median(tb) > 0.0) ? "n/a" : fixed(median(tc) / median(tb), 3);
}

/// One row of the table; `bound_broken` is set when a run beat the reference by more than its bound allows.
std::vector<std::string> table_row(const Trial& c, const std::vector<Trial>& configs,
                                   const std::vector<Record>& reference, const std::vector<double>& best,
                                   unsigned first_threads, bool& bound_broken) {
  std::vector<double> ms, ex, to_best, ratios;
  std::size_t solved = 0, within = 0;
  double worst = std::nan("");
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const Record& r = c.runs[i];
    if (!r.solved()) continue;
    ++solved;
    ms.push_back(r.plan_seconds * 1e3);
    ex.push_back(static_cast<double>(r.expansions));
    to_best.push_back(r.cost / best[i]);  // best[i] <= r.cost: finite
    if (reference.empty() || !reference[i].solved()) continue;
    const double q = r.cost / reference[i].cost;
    ratios.push_back(q);
    worst = std::isnan(worst) ? q : std::max(worst, q);
    if (q <= r.bound * (1.0 + 1e-9) + 1e-9) {
      ++within;
    } else {
      bound_broken = true;
    }
  }
  const std::string ok = ratios.empty() ? "n/a" : std::to_string(within) + "/" + std::to_string(ratios.size());
  return {c.name,
          std::to_string(c.search.parallel.threads),
          std::to_string(solved) + "/" + std::to_string(c.runs.size()),
          fixed(median(ms), 1),
          fixed(mean(ms), 1),
          fixed(median(ex), 0),
          fixed(mean(ex), 1),
          fixed(mean(to_best), 4),
          fixed(mean(ratios), 4),
          fixed(worst, 4),
          ok,
          time_ratio(c, configs, first_threads)};
}

void print_reference(const Settings& s, const std::vector<Record>& reference) {
  if (s.reference.max_expansions == 0) {
    std::printf("A* reference: off (--reference-expansions N > 0 runs it)\n");
    return;
  }
  std::vector<double> ms, ex;
  std::size_t solved = 0;
  for (const Record& r : reference) {
    if (!r.solved()) continue;
    ++solved;
    ms.push_back(r.plan_seconds * 1e3);
    ex.push_back(static_cast<double>(r.expansions));
  }
  std::printf(
      "A* reference (w = 1, budget %llu expansions, %g s): %zu/%zu solved, median %s ms, median %s expansions\n",
      static_cast<unsigned long long>(s.reference.max_expansions), s.reference.time_limit, solved, reference.size(),
      fixed(median(ms), 1).c_str(), fixed(median(ex), 0).c_str());
}

/// The table and its footer; returns whether a run broke its bound.
bool print_table(const Settings& s, const std::vector<Trial>& trials, const std::vector<Record>& reference,
                 const std::vector<double>& best) {
  print_reference(s, reference);
  std::printf("\n");
  cli::Table table({{"planner", 10, true, 0, ""},
                    {"T", 3},
                    {"solved", 7},
                    {"median ms", 10},
                    {"mean ms", 10},
                    {"median exp", 10},
                    {"mean exp", 10},
                    {"ratio best", 10},
                    {"ratio A*", 10},
                    {"worst A*", 9},
                    {"bound ok", 9},
                    {"time/T1", 9}});
  bool bound_broken = false;
  for (const Trial& c : trials)
    if (c.name != "astar") table.add(table_row(c, trials, reference, best, s.threads.front(), bound_broken));
  std::fflush(stdout);
  table.write_text(std::cout);
  std::cout.flush();
  return bound_broken;
}

void print_footer(const Context& cx, double wall, std::uint64_t total_expansions, bool with_reference) {
  std::printf("\nfields %.3f s (built once for the goal), all plans %.1f s wall, %llu expansions in total\n",
              cx.field_seconds, wall, static_cast<unsigned long long>(total_expansions));
  std::printf(
      "solved = runs solved of the starts; times (planning, fields excluded) and expansions over solved runs\n"
      "ratio best = mean cost / best cost found for the start by any configuration%s, over solved runs: "
      "best known, not proven optimal (1 = always the best found)\n"
      "ratio A*, worst A* = mean and largest cost / A* (optimal) cost over solved runs whose reference solved; "
      "bound ok = of those, runs within the proven bound (cost <= bound * A* cost)%s\n"
      "time/T1 = median time / median time of the same planner at T%u, over the starts both solved\n",
      with_reference ? " or the A* reference when it solved" : "",
      with_reference ? "; n/a: no such run" : "; n/a: no A* reference (--reference-expansions N)",
      cx.settings.threads.front());
}

int run(int argc, char** argv) {
  cli::Args args;
  declare(args);
  if (args.parse_help(argc, argv, 1,
                      "usage: bench_footsteps [options]   (the footstep experiment, thesis Fig. 2.11; docs/plan.md)"))
    return 0;
  const Settings s = parse(args);
  const cli::HumanoidInputs in = cli::load_humanoid(args);
  const mrmha::world::Scene& scene = in.scene;
  cli::require_goal(scene, s.goal);
  if (!scene.start) throw std::runtime_error(scene.file + ": the scene has no start region");
  fs::FootstepPlanner planner(scene, in.robot, in.steps);  // checks the starts and makes every plan (fields cached)

  // The starts (the same draws as `mrmha plan --random-starts`: mrmha/cli/starts.h).
  const cli::Starts drawn = cli::make_starts(scene, std::nullopt, s.starts, s.seed, [&](const Start& st) {
    return planner.graph().add_start(st.x, st.y, st.z, st.yaw).status == fs::StartStatus::Ok;
  });
  const double w = s.mrmha.w1 * s.mrmha.w2;
  std::printf("scene %s (%s), goal '%s'; robot %s, footsteps %s\n", scene.name.c_str(), scene.file.c_str(),
              s.goal.c_str(), in.robot_file.c_str(), in.steps.name.c_str());
  const std::string never =
      drawn.never_valid == 0 ? "" : ", " + std::to_string(drawn.never_valid) + " starts still invalid";
  std::printf(
      "%zu starts, seed %llu (%d invalid draws redrawn%s); w1 %g, w2 %g: MR-MHA* bound %g, wA* w = w1*w2 = %g\n",
      drawn.starts.size(), static_cast<unsigned long long>(s.seed), drawn.redrawn, never.c_str(), s.mrmha.w1,
      s.mrmha.w2, w, w);
  std::fflush(stdout);

  cli::Experiment<Record> experiment("bench_footsteps", drawn.starts);
  for (Trial& t : make_trials(s)) experiment.add(std::move(t));
  const double wall = experiment.run(
      cli::RunOrder::TrialByTrial,
      [&](const Trial& t, const Start& st) {
        auto r = cli::make_request<fs::PlanRequest>(t.problem, st, t.search, t.budget);
        r.inadmissible = {fs::FootHeuristicKind::Walk, fs::FootHeuristicKind::Stairs};
        return record_of(planner.plan(r));
      },
      label);

  const std::vector<Trial>& trials = experiment.trials();
  const std::vector<Record> none;
  const std::vector<Record>& reference = trials.back().name == "astar" ? trials.back().runs : none;
  Context cx{scene, in.robot_file, s};
  cx.redrawn = drawn.redrawn;
  // The best cost found for each start, by any configuration or the reference (best known, not proven optimal).
  std::vector<double> best(drawn.starts.size(), std::nan(""));
  std::uint64_t total_expansions = 0;
  for (const Trial& t : trials) {
    fold_best(best, t.runs);
    for (const Record& r : t.runs) {
      total_expansions += r.expansions;
      cx.field_seconds += r.field_seconds;
    }
  }
  const bool bound_broken = print_table(s, trials, reference, best);
  print_footer(cx, wall, total_expansions, !reference.empty());
  if (args.has("csv")) write_csv(args.str("csv"), drawn.starts, reference, best, trials);
  if (args.has("json")) write_json(args.str("json"), cx, drawn.starts, reference, best, trials);
  return bound_broken ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return mrmha::cli::run_guarded("bench_footsteps", [&] { return run(argc, argv); });
}
