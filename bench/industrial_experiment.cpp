// bench_industrial: the planning-phase experiment of thesis Tables 2.1-2.3 on
// the industrial scene (scenes/industrial.yaml; docs/multirep.md).
//
// One run draws `starts` valid random starts on the ground: uniform in the
// scene's start region, yaw uniform in [-pi, pi), seeded std::mt19937_64 (x,
// y, yaw per draw, as bench_footsteps and `mrmha plan --random-starts`); a
// draw is valid when MultiGraph::add_start accepts it (StartStatus::Ok), and
// an invalid draw is redrawn. The same starts serve every goal and planner.
// Every start is then planned to every goal with every planner, one plan after
// another, over the bipedal, ladder and crawl representations at once
// (multirep::MultiPlanner), with the preset "bench_industrial" of
// mrmha/cli/planner_options.h and the options over it:
//   mrmha   MR-MHA*, w1 10, w2 100 (bound 1000), sharing --sharing, the
//           default inadmissible heuristics of each representation
//   wastar  weighted A* on the joint anchor, w 100
// each with --threads workers and the budgets --max-expansions and
// --time-limit per plan.
//
// stdout: per planner and goal, the success rate, the planning time and
// expansions (mean, median; solved runs) and the routes the solutions took
// (MultiPlanReport::route, with counts); --markdown prints the same table as
// Markdown (--markdown=FILE writes it to FILE). stderr: progress. Every run
// goes to --csv / --json. The harness is mrmha/cli/experiment.h.
//
// --track runs both phases (thesis Fig. 2.2, Tables 2.1-2.3 complete): each plan is made inside the
// adaptive-dimensionality loop (adaptive::adaptive_plan, docs/adaptive.md) and tracked in full body, every
// motion validated; a run succeeds when the loop ends solved or partial. Planning time and expansions are
// then summed over the loop's iterations, and tracking time, tracking expansions, total time and
// iterations are reported beside them.
//
// One MultiPlanner serves the whole program: the route fields are built once,
// each goal's fields on its first plan (field_seconds; planning times exclude
// them).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/adaptive/adaptive.h"
#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/experiment.h"
#include "mrmha/cli/humanoid.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/multi_planner.h"
#include "mrmha/cli/planner_options.h"
#include "mrmha/cli/starts.h"
#include "mrmha/cli/stats.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/multirep/multi_graph.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/multirep/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "experiment_plot.h"

namespace {

namespace cli = mrmha::cli;
namespace fs = mrmha::footstep;
namespace mr = mrmha::multirep;
using cli::fixed;
using cli::mean;
using cli::median;
using cli::Start;
using mrmha::PlannerConfig;
using mrmha::PlannerKind;

constexpr const char* kProgram = "bench_industrial";
constexpr const char* kUsage =
    "usage: bench_industrial [options]   (planning phase of thesis Tables 2.1-2.3 on the industrial scene)";
// A multi-representation graph: imha and smha need one representation.
const cli::Kinds kKinds = {PlannerKind::AStar, PlannerKind::WeightedAStar, PlannerKind::MrMha};

struct Record : cli::PlanRecord {
  double start_h = std::nan("");
  std::string route;
  std::size_t segments = 0;
  std::size_t transitions = 0;
  std::string transition_list;  // "mount_ladder ladder_a; dismount_ladder ladder_a"
  int valid = -1;               // --validate: 1 / 0 whether MultiPlanValidator accepts the plan; -1 not checked
  std::string violation;        // the first violation when not valid
  // --track: the loop (plan_seconds and expansions are then summed over its iterations).
  std::string plan_status;  // the last plan's status
  std::size_t iterations = 0;
  std::size_t regions = 0;
  double track_seconds = std::nan("");
  std::uint64_t track_expansions = 0;
  [[nodiscard]] double total_seconds() const {
    return plan_seconds + (std::isnan(track_seconds) ? 0.0 : track_seconds);
  }
};
using Trial = cli::Trial<Record>;

Record record_of(const mr::MultiPlanReport& r) {
  Record rec;
  cli::record_plan(rec, r, r.status == fs::PlanStatus::Solved);
  rec.start_h = r.start_h;
  rec.route = r.route;
  rec.segments = r.segments.size();
  rec.transitions = r.transitions.size();
  for (const mr::TransitionRecord& t : r.transitions) {
    if (!rec.transition_list.empty()) rec.transition_list += "; ";
    rec.transition_list += std::string(mr::to_string(t.kind)) + " " + t.portal;
  }
  return rec;
}

/// Whether the run's first plan proved that no path exists (the search exhausted the graph: no_solution, in the
/// first iteration with --track): a correct answer of the planner about the start, not a failure of it.
bool no_path(const Record& r) { return r.status == "no_solution" && r.iterations <= 1; }
std::size_t no_path_count(const Trial& c) {
  return static_cast<std::size_t>(std::count_if(c.runs.begin(), c.runs.end(), no_path));
}
/// Solved runs over the runs without a proven no_solution, percent ("n/a" when none).
std::string solvable_success(const Trial& c) {
  const std::size_t n = c.runs.size() - no_path_count(c);
  return n == 0 ? "n/a" : fixed(100.0 * static_cast<double>(c.solved()) / static_cast<double>(n), 1) + "%";
}

/// The planner's name in the tables: its kind's, "mrmha_sod" for MR-MHA* with Sharing-on-Demand.
std::string planner_of(const Trial& t) {
  if (t.search.kind == PlannerKind::MrMha && t.search.sharing == mrmha::SharingMode::OnDemand) return "mrmha_sod";
  return std::string(mrmha::to_string(t.search.kind));
}
std::string label(const Trial& t) { return planner_of(t) + "/" + t.problem; }

/// Counts, most frequent first: "stairs_a 150; ladder_a 60" (join_counts).
using Counts = std::vector<std::pair<std::string, std::size_t>>;

Counts sorted_counts(const std::map<std::string, std::size_t>& counts) {
  Counts out(counts.begin(), counts.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

/// The routes of the solved runs with their counts.
Counts route_counts(const Trial& c) {
  std::map<std::string, std::size_t> counts;
  for (const Record& r : c.runs)
    if (r.solved()) ++counts[r.route.empty() ? "(none)" : r.route];
  return sorted_counts(counts);
}

/// The statuses of the runs not solved with their counts.
Counts failure_counts(const Trial& c) {
  std::map<std::string, std::size_t> counts;
  for (const Record& r : c.runs)
    if (!r.solved()) ++counts[r.status];
  return sorted_counts(counts);
}

std::string join_counts(const Counts& counts) {
  if (counts.empty()) return "-";
  std::string s;
  for (const auto& [name, n] : counts) s += (s.empty() ? "" : "; ") + name + " " + std::to_string(n);
  return s;
}

/// The planning seconds and expansions of the solved runs.
void solved_values(const Trial& c, std::vector<double>& secs, std::vector<double>& exps) {
  for (const Record& r : c.runs) {
    if (!r.solved()) continue;
    secs.push_back(r.plan_seconds);
    exps.push_back(static_cast<double>(r.expansions));
  }
}

/// --track: the tracking seconds, tracking expansions, total seconds and iterations of the solved runs.
struct PhaseValues {
  std::vector<double> track_s, track_exp, total_s, iterations;
};
PhaseValues phase_values(const Trial& c) {
  PhaseValues v;
  for (const Record& r : c.runs) {
    if (!r.solved()) continue;
    v.track_s.push_back(r.track_seconds);
    v.track_exp.push_back(static_cast<double>(r.track_expansions));
    v.total_s.push_back(r.total_seconds());
    v.iterations.push_back(static_cast<double>(r.iterations));
  }
  return v;
}

/// The summary table (text and Markdown): a row per planner and goal; with --track (`track`) the tracking
/// phase's columns too, and "solved" counts runs whose loop ended solved or partial.
cli::Table summary_table(const std::vector<Trial>& trials, bool track) {
  std::vector<cli::Table::Column> cols = {{"planner", 7, true, 1, "planner"},
                                          {"goal", 6, true, 1, "goal"},
                                          {"solved", 9, false, 1, "solved"},
                                          {"%", 6, false, 1, "success"},
                                          {"no path", 7, false, 1, "proven no_solution"},
                                          {"% rest", 7, false, 1, "success without them"},
                                          {"mean s", 9, false, 1, track ? "planning mean (s)" : "time mean (s)"},
                                          {"median s", 9, false, 1, track ? "planning median (s)" : "time median (s)"},
                                          {"mean exp", 9, false, 1, "expansions mean"},
                                          {"med exp", 9, false, 1, "expansions median"}};
  if (track) {
    cols.push_back({"trk mean", 9, false, 1, "tracking mean (s)"});
    cols.push_back({"trk med", 9, false, 1, "tracking median (s)"});
    cols.push_back({"trk exp", 9, false, 1, "tracking expansions mean"});
    cols.push_back({"tot mean", 9, false, 1, "total mean (s)"});
    cols.push_back({"tot med", 9, false, 1, "total median (s)"});
    cols.push_back({"iters", 6, false, 1, "iterations mean"});
  }
  cols.push_back({"valid", 9, false, 1, "valid"});
  cols.push_back({"routes (solved runs)", 0, true, 2, "routes (solved runs)"});
  cols.push_back({"", 0, true, 1, "not solved"});
  cli::Table table(cols);
  for (const Trial& c : trials) {
    std::vector<double> secs, exps;
    solved_values(c, secs, exps);
    const std::size_t solved = c.solved();
    std::size_t checked = 0;
    std::size_t valid = 0;
    for (const Record& r : c.runs) {
      if (r.valid < 0) continue;
      ++checked;
      if (r.valid == 1) ++valid;
    }
    std::vector<std::string> row = {
        planner_of(c),
        c.problem,
        std::to_string(solved) + "/" + std::to_string(c.runs.size()),
        c.runs.empty() ? "n/a"
                       : fixed(100.0 * static_cast<double>(solved) / static_cast<double>(c.runs.size()), 1) + "%",
        std::to_string(no_path_count(c)),
        solvable_success(c),
        fixed(mean(secs), 3),
        fixed(median(secs), 3),
        fixed(mean(exps), 0),
        fixed(median(exps), 0)};
    if (track) {
      const PhaseValues v = phase_values(c);
      for (const std::string& x :
           {fixed(mean(v.track_s), 3), fixed(median(v.track_s), 3), fixed(mean(v.track_exp), 0),
            fixed(mean(v.total_s), 3), fixed(median(v.total_s), 3), fixed(mean(v.iterations), 2)})
        row.push_back(x);
    }
    row.push_back(checked == 0 ? "-" : std::to_string(valid) + "/" + std::to_string(checked));
    row.push_back(join_counts(route_counts(c)));
    row.push_back(join_counts(failure_counts(c)));
    table.add(row);
  }
  return table;
}

void write_csv(const std::string& path, const std::vector<Start>& starts, const std::vector<Trial>& trials) {
  cli::CsvFile csv(path,
                   "start,x,y,yaw,goal,planner,status,cost,expansions,generated,plan_seconds,field_seconds,route,"
                   "segments,transitions,bound,start_h,transition_list,message,valid,violation,plan_status,iterations,"
                   "regions,track_seconds,track_expansions,total_seconds");
  // Start by start (the order the plans ran in).
  for (std::size_t i = 0; i < starts.size(); ++i) {
    for (const Trial& c : trials) {
      if (i >= c.runs.size()) continue;
      const Record& r = c.runs[i];
      csv.integer(i).number(starts[i].x).number(starts[i].y).number(starts[i].yaw).text(c.problem);
      csv.text(planner_of(c)).text(r.status).number(r.cost).integer(r.expansions);
      csv.integer(r.generated).number(r.plan_seconds).number(r.field_seconds).text(r.route).integer(r.segments);
      csv.integer(r.transitions).general(r.bound).number(r.start_h).text(r.transition_list).text(r.message);
      csv.text(r.valid < 0 ? std::string() : std::to_string(r.valid)).text(r.violation);
      csv.text(r.plan_status).integer(r.iterations).integer(r.regions).number(r.track_seconds);
      csv.integer(r.track_expansions).number(r.total_seconds());
      csv.end_row();
    }
  }
  csv.commit();
}

void write_record(cli::JsonWriter& w, std::size_t start, const Start& s, const Trial& c, const Record& r) {
  w.begin_object().field("start", static_cast<std::uint64_t>(start)).field("x", s.x).field("y", s.y);
  w.field("z", s.z).field("yaw", s.yaw).field("goal", c.problem).field("planner", planner_of(c));
  w.field("status", r.status).field("message", r.message).field("cost", r.cost);
  w.field("expansions", r.expansions).field("generated", r.generated);
  w.field("plan_seconds", r.plan_seconds).field("field_seconds", r.field_seconds);
  w.field("route", r.route).field("segments", static_cast<std::uint64_t>(r.segments));
  w.field("transitions", static_cast<std::uint64_t>(r.transitions)).field("transition_list", r.transition_list);
  w.field("bound", r.bound).field("start_h", r.start_h);
  if (r.valid >= 0) w.field("valid", r.valid == 1).field("violation", r.violation);
  if (r.iterations > 0) {
    w.field("plan_status", r.plan_status).field("iterations", static_cast<std::uint64_t>(r.iterations));
    w.field("regions", static_cast<std::uint64_t>(r.regions)).field("track_seconds", r.track_seconds);
    w.field("track_expansions", r.track_expansions).field("total_seconds", r.total_seconds());
  }
  w.end_object();
}

void write_summary(cli::JsonWriter& jw, const Trial& c, bool track) {
  std::vector<double> secs, exps;
  solved_values(c, secs, exps);
  jw.begin_object().field("planner", planner_of(c)).field("goal", c.problem);
  jw.field("runs", static_cast<std::uint64_t>(c.runs.size())).field("solved", static_cast<std::uint64_t>(c.solved()));
  jw.field("success_rate", static_cast<double>(c.solved()) / static_cast<double>(c.runs.size()));
  const std::size_t rest = c.runs.size() - no_path_count(c);
  jw.field("proven_no_solution", static_cast<std::uint64_t>(no_path_count(c)));
  jw.field("success_rate_without_no_solution",
           rest == 0 ? std::nan("") : static_cast<double>(c.solved()) / static_cast<double>(rest));
  jw.field("plan_seconds_mean", mean(secs)).field("plan_seconds_median", median(secs));
  jw.field("expansions_mean", mean(exps)).field("expansions_median", median(exps));
  if (track) {
    const PhaseValues v = phase_values(c);
    jw.field("track_seconds_mean", mean(v.track_s)).field("track_seconds_median", median(v.track_s));
    jw.field("track_expansions_mean", mean(v.track_exp)).field("total_seconds_mean", mean(v.total_s));
    jw.field("total_seconds_median", median(v.total_s)).field("iterations_mean", mean(v.iterations));
  }
  jw.key("routes").begin_object();
  for (const auto& [route, n] : route_counts(c)) jw.field(route, static_cast<std::uint64_t>(n));
  jw.end_object().key("not_solved").begin_object();
  for (const auto& [status, n] : failure_counts(c)) jw.field(status, static_cast<std::uint64_t>(n));
  jw.end_object().end_object();
}

/// The options, checked.
struct Settings {
  std::vector<std::string> goals;
  /// The planners in the given order, each with the sharing mode it runs with (mrmha_sod: on_demand).
  std::vector<std::pair<PlannerKind, mrmha::SharingMode>> planners;
  std::uint64_t starts = 0;
  std::uint64_t seed = 1;
  PlannerConfig search;  // every planner's weights, sharing, scheduler and threads
  cli::Budget budget;
  double route_fields_time_limit = 600.0;  // seconds
  std::optional<std::string> markdown;     // --markdown=FILE
  bool track = false;                      // --track: both phases in the adaptive-dimensionality loop
  mrmha::fullbody::TrackRequest track_request;
  unsigned track_threads = 1;
  mrmha::adaptive::AdaptiveParams adaptive;
};

/// What the program reports besides the runs.
struct Context {
  const mrmha::world::Scene& scene;
  const std::string& robot;  // the robot file
  const std::string& footsteps;
  const Settings& settings;
  const mr::MultiPlanner& planner;
  double build_seconds = 0.0;
  double field_seconds = 0.0;
  double wall = 0.0;
  int redrawn = 0;
};

void write_json(const std::string& path, const Context& cx, const cli::Experiment<Record>& experiment) {
  cli::OutputStream file(path);  // all or nothing, checked
  std::ostream& out = file.stream();
  const PlannerConfig& c = cx.settings.search;
  const std::vector<Start>& starts = experiment.starts();
  cli::JsonWriter jw(out);
  jw.begin_object().field("scene", cx.scene.file).field("robot", cx.robot).field("footsteps", cx.footsteps);
  jw.field("seed", cx.settings.seed).field("threads", c.parallel.threads).field("sharing", to_string(c.sharing));
  jw.field("scheduler", to_string(c.scheduler));
  jw.field("w1", c.w1).field("w2", c.w2).field("w", c.w).field("max_expansions", cx.settings.budget.max_expansions);
  jw.field("time_limit", cx.settings.budget.time_limit);
  jw.field("build_seconds", cx.build_seconds).field("route_seconds", cx.planner.route_seconds());
  jw.field("field_seconds", cx.field_seconds).field("wall_seconds", cx.wall).field("redrawn", cx.redrawn);
  jw.key("portal_log").begin_array();
  for (const std::string& line : cx.planner.graph().portal_log()) jw.value(line);
  jw.end_array().key("starts").begin_array();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    jw.begin_object().field("start", static_cast<std::uint64_t>(i)).field("x", starts[i].x);
    jw.field("y", starts[i].y).field("z", starts[i].z).field("yaw", starts[i].yaw);
    jw.field("redrawn", starts[i].redrawn).end_object();
  }
  jw.end_array().key("runs").begin_array();
  for (std::size_t i = 0; i < starts.size(); ++i)
    for (const Trial& t : experiment.trials()) write_record(jw, i, starts[i], t, t.runs[i]);
  jw.end_array().key("summary").begin_array();
  for (const Trial& t : experiment.trials()) write_summary(jw, t, cx.settings.track);
  jw.end_array().end_object();
  out << "\n";
  file.commit();
}

void declare(cli::Args& args) {
  const std::vector<const cli::Preset*> preset = {&cli::preset("bench_industrial")};
  args.option("scene", "FILE", "humanoid scene", "scenes/industrial.yaml");
  args.option("goals", "LIST", "comma-separated goals of the scene", "goal1,goal2");
  cli::declare_planner_option(args, "planners",
                              "comma-separated planners: " + cli::kinds_text(kKinds) +
                                  " | mrmha_sod (MR-MHA* with sharing on_demand, beside mrmha's --sharing)",
                              preset);
  args.option("robot", "FILE", "robot description", "robots/atlas_v3.yaml");
  args.option("footsteps", "FILE", "footstep set (default: derived from the robot's legs)");
  args.option("starts", "N", "valid random starts on the ground, in the scene's start region", "220");
  args.option("seed", "S", "seed of the starts", "1");
  cli::declare_planner_option(args, "threads", "search threads of each plan", preset);
  args.flag("reproducible", cli::kReproducibleHelp);
  cli::declare_planner_option(args, "sharing", "MR-MHA* sharing: always, never, on_demand", preset);
  cli::declare_planner_option(args, "scheduler", "MR-MHA* queue scheduler: round_robin (rr), dts", preset);
  cli::declare_planner_option(args, "w1", "heuristic inflation of MR-MHA*", preset);
  cli::declare_planner_option(args, "w2", "anchor factor of MR-MHA*", preset);
  cli::declare_planner_option(args, "w", "inflation of weighted A*", preset);
  args.option("volume-checks", "MODE",
              "field | fcl: the footstep and crawl volumes against the scene's distance field or FCL "
              "(FootstepParams, CrawlParams)",
              "field");
  args.option("max-expansions", "N", "expansion budget of each plan", "30000");
  args.option("time-limit", "SEC", "time limit of each plan", "20");
  args.option("route-fields-time-limit", "SEC",
              "time limit of building the scene's route fields (once, before the first plan; exit 3 past it)", "600");
  args.option("csv", "FILE", "every run as CSV");
  args.option("json", "FILE", "every run and the summary as JSON");
  args.option("svg", "FILE",
              "a plot of the success rates and the time distributions per phase, the thesis's values beside them");
  args.flag("markdown", "also print the summary as a Markdown table (--markdown=FILE: write it to FILE)");
  args.flag("validate", "check every solved plan with the independent validator (multirep/validator.h)");
  args.flag("track",
            "both phases: every plan inside the adaptive-dimensionality loop, tracked in full body and validated "
            "(docs/adaptive.md)");
  args.option("track-threads", "T",
              "--track: segments tracked at once and workers of each search (default: --threads)");
  args.option("track-max-expansions", "N", "--track: expansion budget of each segment's tracking search", "200000");
  args.option("track-time-limit", "SEC", "--track: time limit of each segment's tracking search", "20");
  args.option("track-window-expansions", "N", "--track: expansion budget of one window (step) of a tracking search",
              "2000");
  args.option("iterations", "N", "--track: plans of the adaptive-dimensionality loop at most", "4");
  args.flag("help", "this help");
}

std::string usage() {
  cli::Args args;
  declare(args);
  return std::string(kUsage) + "\n" + args.help();
}

Settings parse(const cli::Args& args) {
  Settings s;
  s.starts = args.integer("starts", 1, cli::kMaxStarts);
  s.seed = args.integer("seed");
  s.search = cli::planner_config(args, cli::preset("bench_industrial"), kKinds, kProgram);
  for (const std::string& p : cli::split_list(args.str("planners"), "planners")) {
    if (p == "mrmha_sod") {
      s.planners.emplace_back(PlannerKind::MrMha, mrmha::SharingMode::OnDemand);
    } else {
      try {
        (void)mrmha::parse_planner_kind(p);
      } catch (const std::invalid_argument&) {
        throw cli::UsageError("option --planners: unknown planner '" + p + "' (expected " + cli::kinds_text(kKinds) +
                              " or mrmha_sod)");
      }
      s.planners.emplace_back(cli::accepted_kind(p, kKinds, kProgram, "planners"), s.search.sharing);
    }
    PlannerConfig c = s.search;
    c.kind = s.planners.back().first;
    c.sharing = s.planners.back().second;
    cli::check_config(c);
  }
  s.budget = {args.integer("max-expansions"), args.number("time-limit")};
  if (s.budget.max_expansions == 0) throw cli::UsageError("option --max-expansions: must be at least 1");
  if (!(s.budget.time_limit > 0.0)) throw cli::UsageError("option --time-limit: must be > 0");
  s.route_fields_time_limit = args.number("route-fields-time-limit");
  if (!(s.route_fields_time_limit > 0.0)) throw cli::UsageError("option --route-fields-time-limit: must be > 0");
  s.goals = cli::split_list(args.str("goals"), "goals");
  s.markdown = args.flag_value("markdown");
  s.track = args.has("track");
  s.track_threads = args.has("track-threads")
                        ? static_cast<unsigned>(args.integer("track-threads", 1, mrmha::kMaxPlannerThreads))
                        : s.search.parallel.threads;
  s.track_request.search.parallel.threads = s.track_threads;
  s.track_request.max_expansions = args.integer("track-max-expansions", 1, UINT64_MAX);
  s.track_request.time_limit = args.number("track-time-limit");
  if (!(s.track_request.time_limit > 0.0)) throw cli::UsageError("option --track-time-limit: must be > 0");
  s.track_request.window_max_expansions = args.integer("track-window-expansions");
  s.adaptive.max_iterations = args.integer("iterations", 1, 1000);
  if (args.has("markdown") && s.markdown && s.markdown->empty())
    throw cli::UsageError("option --markdown=FILE: empty FILE");
  return s;
}

void print_header(const Context& cx, const std::vector<Start>& starts, const cli::Args& args) {
  const PlannerConfig& c = cx.settings.search;
  std::printf("scene %s (%s), goals %s; robot %s, footsteps %s\n", cx.scene.name.c_str(), cx.scene.file.c_str(),
              args.str("goals").c_str(), cx.robot.c_str(), cx.footsteps.c_str());
  std::printf("graph: %zu ladder portals, %zu passage portals; graph and route fields %.2f s (route fields %.2f s)\n",
              cx.planner.graph().ladder_portals().size(), cx.planner.graph().passage_portals().size(), cx.build_seconds,
              cx.planner.route_seconds());
  std::printf("%zu starts, seed %llu (%d invalid draws redrawn); MR-MHA* w1 %g, w2 %g, sharing %s; wA* w %g\n",
              starts.size(), static_cast<unsigned long long>(cx.settings.seed), cx.redrawn, c.w1, c.w2,
              std::string(mrmha::to_string(c.sharing)).c_str(), c.w);
  std::printf("%u threads, budget %llu expansions and %g s per plan; volume checks %s\n", c.parallel.threads,
              static_cast<unsigned long long>(cx.settings.budget.max_expansions), cx.settings.budget.time_limit,
              mrmha::world::to_string(cx.planner.graph().params().footstep.volume_checks));
  std::fflush(stdout);
}

void print_summary(const Context& cx, const std::vector<Trial>& trials, bool markdown) {
  std::uint64_t total_expansions = 0;
  for (const Trial& t : trials)
    for (const Record& r : t.runs) total_expansions += r.expansions;
  const cli::Table table = summary_table(trials, cx.settings.track);
  std::cout << "\n";
  table.write_text(std::cout);
  std::cout << "\nnot solved:";
  for (const Trial& t : trials) std::cout << "  " << label(t) << " " << join_counts(failure_counts(t));
  std::cout.flush();
  if (cx.settings.track)
    std::printf(
        "\n\nboth phases (--track): solved = runs whose adaptive-dimensionality loop ended solved or partial (every "
        "bipedal segment tracked and validated); planning time and expansions summed over the iterations; tracking "
        "(trk), total (tot) and iterations over solved runs");
  std::printf(
      "\n\nsolved = runs solved of the starts; times (planning, goal fields excluded) and expansions over solved runs; "
      "no path = runs whose (first) plan proved that no path exists (no_solution: the search exhausted the graph; "
      "a correct answer, e.g. a start boxed in between crates), %% rest = solved of the other runs; "
      "routes = MultiPlanReport::route of the solved runs\n"
      "goal fields %.2f s (once per goal), all plans %.1f s wall, %llu expansions in total\n",
      cx.field_seconds, cx.wall, static_cast<unsigned long long>(total_expansions));
  std::fflush(stdout);
  if (!markdown) return;
  if (cx.settings.markdown) {
    cli::OutputStream out(*cx.settings.markdown);  // all or nothing, checked
    table.write_markdown(out.stream());
    out.commit();
  } else {
    std::cout << "\n";
    table.write_markdown(std::cout);
  }
  std::cout.flush();
}

/// --svg: the plot of experiment_plot.h.
void write_plot(const std::string& path, const Context& cx, const std::vector<Trial>& trials, std::size_t starts) {
  std::vector<mrmha::bench::PlotRow> rows;
  for (const Trial& t : trials) {
    mrmha::bench::PlotRow row;
    row.planner = planner_of(t);
    row.goal = t.problem;
    row.runs = t.runs.size();
    row.solved = t.solved();
    for (const Record& r : t.runs) {
      if (!r.solved()) continue;
      row.planning.push_back(r.plan_seconds);
      if (cx.settings.track) {
        row.tracking.push_back(r.track_seconds);
        row.total.push_back(r.total_seconds());
      }
    }
    row.thesis = mrmha::bench::thesis_values(cx.scene.name, row.planner, row.goal);
    rows.push_back(std::move(row));
  }
  const PlannerConfig& c = cx.settings.search;
  mrmha::bench::PlotOptions o;
  o.track = cx.settings.track;
  o.title = std::string(kProgram) + " on " + cx.scene.name + (o.track ? ": both phases" : ": planning phase") +
            " (thesis Tables 2.1-2.2 beside)";
  char b[320];
  std::snprintf(b, sizeof b,
                "%zu starts, seed %llu; %u threads; MR-MHA* w1 %g, w2 %g, sharing %s; wA* w %g; %llu expansions "
                "and %g s per plan; all runs %.0f s wall",
                starts, static_cast<unsigned long long>(cx.settings.seed), c.parallel.threads, c.w1, c.w2,
                std::string(mrmha::to_string(c.sharing)).c_str(), c.w,
                static_cast<unsigned long long>(cx.settings.budget.max_expansions), cx.settings.budget.time_limit,
                cx.wall);
  o.subtitle = b;
  cli::OutputStream file(path);  // all or nothing, checked
  file.stream() << mrmha::bench::render_experiment_svg(rows, o);
  file.commit();
}

int run(int argc, char** argv) {
  cli::Args args;
  declare(args);
  if (args.parse_help(argc, argv, 1, kUsage)) return 0;
  const Settings s = parse(args);
  const cli::HumanoidInputs in = cli::load_humanoid(args);
  const mrmha::world::Scene& scene = in.scene;
  const mrmha::robot::Robot& robot = in.robot;
  for (const std::string& g : s.goals) cli::require_goal(scene, g);
  if (!scene.start) throw std::runtime_error(scene.file + ": the scene has no start region");

  const auto t_build = std::chrono::steady_clock::now();
  // The graph, its portals and the route fields.
  mr::MultiGraphParams graph_params;
  try {
    graph_params.footstep.volume_checks = fs::parse_volume_checks(args.str("volume-checks"), "--volume-checks");
    graph_params.crawl.volume_checks = graph_params.footstep.volume_checks;
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(std::string("option ") + e.what());
  }
  mr::MultiPlanner planner =
      cli::make_multi_planner(in, s.route_fields_time_limit, "--route-fields-time-limit", graph_params);
  Context cx{scene, in.robot_file, in.steps.name, s, planner};
  cx.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();

  // The starts: the same draws as `mrmha plan --random-starts` (mrmha/cli/starts.h).
  const cli::Starts drawn = cli::make_starts(scene, std::nullopt, s.starts, s.seed, [&](const Start& st) {
    return planner.graph().add_start(st.x, st.y, st.z, st.yaw).status == fs::StartStatus::Ok;
  });
  if (drawn.never_valid > 0)
    throw std::runtime_error(scene.file + ": " + std::to_string(drawn.never_valid) +
                             " of the starts found no valid draw in " + std::to_string(cli::kMaxRedraws + 1) +
                             " draws each");
  planner.graph().clear_states();  // the draws registered states; every plan starts afresh anyway
  cx.redrawn = drawn.redrawn;
  print_header(cx, drawn.starts, args);

  cli::Experiment<Record> experiment(kProgram, drawn.starts);
  for (const std::string& g : s.goals) {  // goal by goal, planners in the given order
    for (const auto& [k, sharing] : s.planners) {
      PlannerConfig c = s.search;
      c.kind = k;
      c.sharing = sharing;
      experiment.add(Trial{"", g, c, s.budget, {}});
    }
  }
  std::unique_ptr<mr::MultiPlanValidator> validator;
  if (args.has("validate")) {
    mr::MultiValidateOptions vo;
    vo.params = planner.graph().params();
    if (planner.graph().has_crawl()) vo.posture = planner.graph().posture();
    validator =
        std::make_unique<mr::MultiPlanValidator>(planner.world(), robot, planner.graph().bipedal().footsteps(), vo);
  }
  cx.wall = experiment.run(
      cli::RunOrder::StartByStart,
      [&](const Trial& t, const Start& st) {
        const auto r = cli::make_request<mr::MultiPlanRequest>(t.problem, st, t.search, t.budget);
        if (s.track) {
          mrmha::adaptive::AdaptiveRequest a;
          a.plan = r;
          a.track = s.track_request;
          a.track_concurrency = s.track_threads;
          a.params = s.adaptive;
          const mrmha::adaptive::AdaptiveResult ad = mrmha::adaptive::adaptive_plan(planner, a);
          const mr::MultiPlanReport& rep = ad.last().plan;
          Record rec = record_of(rep);
          rec.plan_status = rec.status;
          rec.status = mrmha::adaptive::to_string(ad.status);
          rec.solved_plan = ad.status == mrmha::adaptive::AdaptiveStatus::Solved ||
                            ad.status == mrmha::adaptive::AdaptiveStatus::Partial;
          if (!rec.solved_plan) rec.message = ad.message;
          rec.iterations = ad.iterations.size();
          rec.regions = ad.regions.size();
          rec.plan_seconds = ad.plan_seconds;
          rec.track_seconds = ad.track_seconds;
          rec.expansions = 0;
          for (const mrmha::adaptive::AdaptiveIteration& it : ad.iterations) {
            rec.expansions += it.plan.search.expansions;
            if (it.tracking) rec.track_expansions += it.tracking->expansions;
          }
          if (validator && rep.status == fs::PlanStatus::Solved) {
            const mr::MultiValidationReport v = validator->validate(rep, r);
            rec.valid = v.ok ? 1 : 0;
            if (!v.ok && !v.violations.empty()) rec.violation = v.violations.front().what;
          }
          return rec;
        }
        const mr::MultiPlanReport rep = planner.plan(r);
        Record rec = record_of(rep);
        if (validator && rep.status == fs::PlanStatus::Solved) {
          const mr::MultiValidationReport v = validator->validate(rep, r);
          rec.valid = v.ok ? 1 : 0;
          if (!v.ok && !v.violations.empty()) rec.violation = v.violations.front().what;
        }
        return rec;
      },
      label);
  for (const Trial& t : experiment.trials())
    for (const Record& r : t.runs) cx.field_seconds += r.field_seconds;

  print_summary(cx, experiment.trials(), args.has("markdown"));
  if (args.has("csv")) write_csv(args.str("csv"), drawn.starts, experiment.trials());
  if (args.has("json")) write_json(args.str("json"), cx, experiment);
  if (args.has("svg")) write_plot(args.str("svg"), cx, experiment.trials(), drawn.starts.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return mrmha::cli::run_guarded(
      kProgram, [&] { return run(argc, argv); }, usage());
}
