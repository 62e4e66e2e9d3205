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
// (multirep::MultiPlanner):
//   mrmha   MR-MHA*, w1 = 10, w2 = 100 (bound 1000), sharing --sharing, the
//           default inadmissible heuristics of each representation
//   wastar  weighted A* on the joint anchor, w = 100
// each with --threads workers and the budgets --max-expansions and
// --time-limit per plan.
//
// stdout: per planner and goal, the success rate, the planning time and
// expansions (mean, median; solved runs) and the routes the solutions took
// (MultiPlanReport::route, with counts); --markdown prints the same table as
// Markdown (--markdown=FILE writes it to FILE). stderr: progress. Every run
// goes to --csv / --json.
//
// One MultiPlanner serves the whole program: the route fields are built once,
// each goal's fields on its first plan (field_seconds; planning times exclude
// them).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrmha/engine/sharing/sharing_policy.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/multirep/multi_graph.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/multirep/validator.h"
#include "mrmha/world/scene.h"

#include "cli_args.h"
#include "json_writer.h"
#include "plan_common.h"

namespace {

using mrmha::cli::Args;
using mrmha::cli::fixed;
using mrmha::cli::JsonWriter;
using mrmha::cli::mean;
using mrmha::cli::median;
using mrmha::cli::UsageError;
namespace fs = mrmha::footstep;
namespace mr = mrmha::multirep;

constexpr const char* kProgram = "bench_industrial";

using mrmha::cli::Start;

struct Record {
  fs::PlanStatus status = fs::PlanStatus::NoSolution;
  std::string message;
  double cost = std::nan("");  // NaN unless solved
  double bound = std::nan("");
  double start_h = std::nan("");
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  double plan_seconds = 0.0;
  double field_seconds = 0.0;  // building the goal's fields (first plan of a goal only)
  std::string route;
  std::size_t segments = 0;
  std::size_t transitions = 0;
  std::string transition_list;  // "mount_ladder ladder_a; dismount_ladder ladder_a"
  int valid = -1;               // --validate: 1 / 0 whether MultiPlanValidator accepts the plan; -1 not checked
  std::string violation;        // the first violation when not valid
  [[nodiscard]] bool solved() const { return status == fs::PlanStatus::Solved; }
};

Record record_of(const mr::MultiPlanReport& r) {
  Record rec;
  rec.status = r.status;
  rec.message = r.message;
  if (r.status == fs::PlanStatus::Solved) rec.cost = r.cost;
  rec.bound = r.bound;
  rec.start_h = r.start_h;
  rec.expansions = r.search.expansions;
  rec.generated = r.search.generated;
  rec.plan_seconds = r.plan_seconds;
  rec.field_seconds = r.field_seconds;
  rec.route = r.route;
  rec.segments = r.segments.size();
  rec.transitions = r.transitions.size();
  for (const mr::TransitionRecord& t : r.transitions) {
    if (!rec.transition_list.empty()) rec.transition_list += "; ";
    rec.transition_list += std::string(mr::to_string(t.kind)) + " " + t.portal;
  }
  return rec;
}

/// One planner on one goal: a run per start.
struct Config {
  std::string goal;
  fs::PlannerKind planner = fs::PlannerKind::MrMha;
  std::vector<Record> runs;
  [[nodiscard]] std::string label() const { return std::string(fs::to_string(planner)) + "/" + goal; }
  [[nodiscard]] std::size_t solved() const {
    return static_cast<std::size_t>(
        std::count_if(runs.begin(), runs.end(), [](const Record& r) { return r.solved(); }));
  }
};

/// "1:05:03", "4:07", "12s".
std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", s);
  }
  return buf;
}

std::vector<std::string> split_list(const std::string& list, const std::string& option) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty()) throw UsageError("option --" + option + ": empty item in '" + list + "'");
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(item);
  }
  if (out.empty()) throw UsageError("option --" + option + ": no items in '" + list + "'");
  return out;
}

/// The routes of the solved runs with their counts, most frequent first: "stairs_a 150, ladder_a 60".
std::vector<std::pair<std::string, std::size_t>> route_counts(const Config& c) {
  std::map<std::string, std::size_t> counts;
  for (const Record& r : c.runs) {
    if (r.solved()) ++counts[r.route.empty() ? "(none)" : r.route];
  }
  std::vector<std::pair<std::string, std::size_t>> out(counts.begin(), counts.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

/// The statuses of the runs not solved with their counts: "expansion_limit 5, timeout 2".
std::vector<std::pair<std::string, std::size_t>> failure_counts(const Config& c) {
  std::map<std::string, std::size_t> counts;
  for (const Record& r : c.runs) {
    if (!r.solved()) ++counts[fs::to_string(r.status)];
  }
  std::vector<std::pair<std::string, std::size_t>> out(counts.begin(), counts.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

std::string join_counts(const std::vector<std::pair<std::string, std::size_t>>& counts) {
  if (counts.empty()) return "-";
  std::string s;
  for (const auto& [name, n] : counts) s += (s.empty() ? "" : "; ") + name + " " + std::to_string(n);
  return s;
}

/// One line of the summary, as text.
struct SummaryRow {
  std::string planner, goal, solved, percent, mean_s, median_s, mean_exp, median_exp, routes, failures, valid;
};

SummaryRow summarise(const Config& c) {
  std::vector<double> secs, exps;
  for (const Record& r : c.runs) {
    if (!r.solved()) continue;
    secs.push_back(r.plan_seconds);
    exps.push_back(static_cast<double>(r.expansions));
  }
  const std::size_t solved = c.solved();
  SummaryRow row;
  row.planner = fs::to_string(c.planner);
  row.goal = c.goal;
  row.solved = std::to_string(solved) + "/" + std::to_string(c.runs.size());
  row.percent =
      c.runs.empty() ? "n/a" : fixed(100.0 * static_cast<double>(solved) / static_cast<double>(c.runs.size()), 1) + "%";
  row.mean_s = fixed(mean(secs), 3);
  row.median_s = fixed(median(secs), 3);
  row.mean_exp = fixed(mean(exps), 0);
  row.median_exp = fixed(median(exps), 0);
  row.routes = join_counts(route_counts(c));
  row.failures = join_counts(failure_counts(c));
  std::size_t checked = 0;
  std::size_t valid = 0;
  for (const Record& r : c.runs) {
    if (r.valid < 0) continue;
    ++checked;
    if (r.valid == 1) ++valid;
  }
  row.valid = checked == 0 ? "-" : std::to_string(valid) + "/" + std::to_string(checked);
  return row;
}

/// Progress on stderr: a bar redrawn in place on a terminal, else a line every 10 %.
class Progress {
 public:
  explicit Progress(std::size_t total)
      : total_(total), tty_(isatty(STDERR_FILENO) != 0), t0_(std::chrono::steady_clock::now()) {}

  void step(const std::vector<Config>& configs) {
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double eta = elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
    std::string counts;
    for (const Config& c : configs) {
      counts += (counts.empty() ? "" : " ") + c.label() + " " + std::to_string(c.solved()) + "/" +
                std::to_string(c.runs.size());
    }
    if (tty_) {
      constexpr std::size_t kWidth = 24;
      const std::size_t filled = total_ == 0 ? kWidth : done_ * kWidth / total_;
      std::fprintf(stderr, "\r\033[K[%s%s] %zu/%zu %s elapsed, ETA %s | solved %s", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), done_, total_, duration(elapsed).c_str(),
                   duration(eta).c_str(), counts.c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      // A line each time another tenth of the plans is done (and at the end).
      const std::size_t tenth = done_ * 10 / std::max<std::size_t>(total_, 1);
      if (tenth <= reported_ && done_ != total_) return;
      reported_ = tenth;
      std::fprintf(stderr, "%s: %3zu%% %zu/%zu plans, %s elapsed, ETA %s; solved %s\n", kProgram,
                   done_ * 100 / std::max<std::size_t>(total_, 1), done_, total_, duration(elapsed).c_str(),
                   duration(eta).c_str(), counts.c_str());
    }
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t reported_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
};

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

void write_csv(const std::string& path, const std::vector<Start>& starts, const std::vector<Config>& configs) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "start,x,y,yaw,goal,planner,status,cost,expansions,generated,plan_seconds,field_seconds,route,segments,"
         "transitions,bound,start_h,transition_list,message,valid,violation\n";
  // Start by start (the order the plans ran in).
  for (std::size_t i = 0; i < starts.size(); ++i) {
    for (const Config& c : configs) {
      if (i >= c.runs.size()) continue;
      const Record& r = c.runs[i];
      char buf[512];
      std::snprintf(buf, sizeof buf, "%zu,%.6f,%.6f,%.6f,%s,%s,%s,%.6f,%llu,%llu,%.6f,%.6f,", i, starts[i].x,
                    starts[i].y, starts[i].yaw, c.goal.c_str(), fs::to_string(c.planner), fs::to_string(r.status),
                    r.cost, static_cast<unsigned long long>(r.expansions), static_cast<unsigned long long>(r.generated),
                    r.plan_seconds, r.field_seconds);
      out << buf << csv_field(r.route);
      std::snprintf(buf, sizeof buf, ",%zu,%zu,%g,%.6f,", r.segments, r.transitions, r.bound, r.start_h);
      out << buf << csv_field(r.transition_list) << "," << csv_field(r.message) << ","  // NaN prints as nan
          << (r.valid < 0 ? std::string() : std::to_string(r.valid)) << "," << csv_field(r.violation) << "\n";
    }
  }
}

void write_summary_text(std::ostream& os, const std::vector<SummaryRow>& rows) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-7s %-6s %9s %6s %9s %9s %9s %9s %9s  %s\n", "planner", "goal", "solved", "%",
                "mean s", "median s", "mean exp", "med exp", "valid", "routes (solved runs)");
  os << buf;
  for (const SummaryRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%-7s %-6s %9s %6s %9s %9s %9s %9s %9s  %s\n", r.planner.c_str(), r.goal.c_str(),
                  r.solved.c_str(), r.percent.c_str(), r.mean_s.c_str(), r.median_s.c_str(), r.mean_exp.c_str(),
                  r.median_exp.c_str(), r.valid.c_str(), r.routes.c_str());
    os << buf;
  }
}

void write_summary_markdown(std::ostream& os, const std::vector<SummaryRow>& rows) {
  os << "| planner | goal | solved | success | time mean (s) | time median (s) | expansions mean | expansions median "
        "| valid | routes (solved runs) | not solved |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  for (const SummaryRow& r : rows) {
    os << "| " << r.planner << " | " << r.goal << " | " << r.solved << " | " << r.percent << " | " << r.mean_s << " | "
       << r.median_s << " | " << r.mean_exp << " | " << r.median_exp << " | " << r.valid << " | " << r.routes << " | "
       << r.failures << " |\n";
  }
}

void write_record(JsonWriter& w, std::size_t start, const Start& s, const Config& c, const Record& r) {
  w.begin_object().field("start", static_cast<std::uint64_t>(start)).field("x", s.x).field("y", s.y);
  w.field("z", s.z).field("yaw", s.yaw).field("goal", c.goal).field("planner", fs::to_string(c.planner));
  w.field("status", fs::to_string(r.status)).field("message", r.message).field("cost", r.cost);
  w.field("expansions", r.expansions).field("generated", r.generated);
  w.field("plan_seconds", r.plan_seconds).field("field_seconds", r.field_seconds);
  w.field("route", r.route).field("segments", static_cast<std::uint64_t>(r.segments));
  w.field("transitions", static_cast<std::uint64_t>(r.transitions)).field("transition_list", r.transition_list);
  w.field("bound", r.bound).field("start_h", r.start_h);
  if (r.valid >= 0) w.field("valid", r.valid == 1).field("violation", r.violation);
  w.end_object();
}

void declare(Args& args) {
  const std::filesystem::path src{MRMHA_SOURCE_DIR};
  args.option("scene", "FILE", "humanoid scene", (src / "scenes/industrial.yaml").string());
  args.option("goals", "LIST", "comma-separated goals of the scene", "goal1,goal2");
  args.option("planners", "LIST", "comma-separated planners: mrmha (MR-MHA*), wastar (weighted A*)", "mrmha,wastar");
  args.option("robot", "FILE", "robot description", (src / "robots/atlas_v3.yaml").string());
  args.option("footsteps", "FILE", "footstep set (default: derived from the robot's legs)");
  args.option("starts", "N", "valid random starts on the ground, in the scene's start region", "220");
  args.option("seed", "S", "seed of the starts", "1");
  args.option("threads", "T", "search threads of each plan", "2");
  args.option("sharing", "MODE", "MR-MHA* sharing: always, never, on_demand", "always");
  args.option("w1", "W1", "heuristic inflation of MR-MHA*", "10");
  args.option("w2", "W2", "anchor factor of MR-MHA*", "100");
  args.option("w", "W", "inflation of weighted A*", "100");
  args.option("max-expansions", "N", "expansion budget of each plan", "30000");
  args.option("time-limit", "SEC", "time limit of each plan", "20");
  args.option("csv", "FILE", "every run as CSV");
  args.option("json", "FILE", "every run and the summary as JSON");
  args.flag("markdown", "also print the summary as a Markdown table (--markdown=FILE: write it to FILE)");
  args.flag("validate", "check every solved plan with the independent validator (multirep/validator.h)");
  args.flag("help", "this help");
}

std::string usage() {
  Args args;
  declare(args);
  return std::string("usage: ") + kProgram +
         " [options]   (planning phase of thesis Tables 2.1-2.3 on the industrial scene)\n" + args.help();
}

int run(int argc, char** argv) {
  Args args;
  declare(args);
  args.parse(argc, argv, 1);
  if (args.has("help")) {
    std::cout << usage();
    return 0;
  }
  const std::uint64_t n_starts = args.integer("starts");
  if (n_starts == 0) throw UsageError("option --starts: must be at least 1");
  const std::uint64_t seed = args.integer("seed");
  const std::uint64_t threads = args.integer("threads");
  if (threads < 1 || threads > 256) throw UsageError("option --threads: must be in [1, 256]");
  mrmha::SharingMode sharing = mrmha::SharingMode::Always;
  try {
    sharing = mrmha::parse_sharing_mode(args.str("sharing"));
  } catch (const std::invalid_argument&) {
    throw UsageError("option --sharing: '" + args.str("sharing") + "' is not always, never or on_demand");
  }
  const double w1 = args.number("w1");
  const double w2 = args.number("w2");
  const double w = args.number("w");
  if (!(w1 >= 1.0) || !(w2 >= 1.0) || !(w >= 1.0)) throw UsageError("options --w1, --w2 and --w must be >= 1");
  const std::uint64_t max_exp = args.integer("max-expansions");
  if (max_exp == 0) throw UsageError("option --max-expansions: must be at least 1");
  const double time_limit = args.number("time-limit");
  if (!(time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  std::vector<fs::PlannerKind> planners;
  for (const std::string& p : split_list(args.str("planners"), "planners")) {
    try {
      planners.push_back(fs::parse_planner_kind(p));
    } catch (const std::invalid_argument&) {
      throw UsageError("option --planners: unknown planner '" + p + "' (planners: mrmha, wastar)");
    }
  }
  const std::vector<std::string> goals = split_list(args.str("goals"), "goals");
  const std::optional<std::string> markdown = args.flag_value("markdown");
  if (args.has("markdown") && markdown && markdown->empty()) throw UsageError("option --markdown=FILE: empty FILE");

  const mrmha::world::Scene scene = mrmha::world::load_scene(args.str("scene"));
  for (const std::string& g : goals) {
    if (scene.find_goal(g) != nullptr) continue;
    std::string names;
    for (const auto& sg : scene.goals) names += (names.empty() ? "" : ", ") + sg.name;
    throw std::runtime_error(scene.file + ": scene '" + scene.name + "' has no goal '" + g +
                             "' (goals: " + (names.empty() ? "none" : names) + ")");
  }
  if (!scene.start) throw std::runtime_error(scene.file + ": the scene has no start region");
  const mrmha::humanoid::Robot robot = mrmha::humanoid::load_robot(args.str("robot"));
  fs::FootstepSet set =
      args.has("footsteps") ? fs::load_footstep_set(args.str("footsteps")) : fs::default_footstep_set(robot);
  const std::string set_name = set.name;

  const auto t_build = std::chrono::steady_clock::now();
  mr::MultiPlanner planner(scene, robot, std::move(set));  // the graph, its portals and the route fields
  const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();

  // The starts: the same draws as `mrmha plan --random-starts` (apps/plan_common.h).
  int redrawn = 0;
  std::size_t never_valid = 0;
  const std::vector<Start> starts = mrmha::cli::make_starts(
      scene, std::nullopt, n_starts, seed,
      [&](const Start& s) { return planner.graph().add_start(s.x, s.y, s.z, s.yaw).status == fs::StartStatus::Ok; },
      redrawn, never_valid);
  if (never_valid > 0)
    throw std::runtime_error(scene.file + ": " + std::to_string(never_valid) +
                             " of the starts found no valid draw in " + std::to_string(mrmha::cli::kMaxRedraws + 1) +
                             " draws each");
  planner.graph().clear_states();  // the draws registered states; every plan starts afresh anyway

  std::vector<Config> configs;  // goal by goal, planners in the given order
  for (const std::string& g : goals) {
    for (const fs::PlannerKind p : planners) configs.push_back(Config{g, p, {}});
  }

  std::printf("scene %s (%s), goals %s; robot %s, footsteps %s\n", scene.name.c_str(), scene.file.c_str(),
              args.str("goals").c_str(), args.str("robot").c_str(), set_name.c_str());
  std::printf("graph: %zu ladder portals, %zu passage portals; graph and route fields %.2f s (route fields %.2f s)\n",
              planner.graph().ladder_portals().size(), planner.graph().passage_portals().size(), build_seconds,
              planner.route_seconds());
  std::printf("%zu starts, seed %llu (%d invalid draws redrawn); MR-MHA* w1 %g, w2 %g, sharing %s; wA* w %g\n",
              starts.size(), static_cast<unsigned long long>(seed), redrawn, w1, w2,
              std::string(mrmha::to_string(sharing)).c_str(), w);
  std::printf("%llu threads, budget %llu expansions and %g s per plan\n", static_cast<unsigned long long>(threads),
              static_cast<unsigned long long>(max_exp), time_limit);
  std::fflush(stdout);

  const std::size_t total = starts.size() * configs.size();
  Progress progress(total);
  double field_seconds = 0.0;
  std::unique_ptr<mr::MultiPlanValidator> validator;
  if (args.has("validate")) {
    mr::MultiValidateOptions vo;
    vo.params = planner.graph().params();
    if (planner.graph().has_crawl()) vo.posture = planner.graph().posture();
    validator = std::make_unique<mr::MultiPlanValidator>(scene, robot, planner.graph().bipedal().footsteps(), vo);
  }
  const auto t_all = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Start& s = starts[i];
    for (Config& c : configs) {
      mr::MultiPlanRequest r;
      r.goal = c.goal;
      r.x = s.x;
      r.y = s.y;
      r.z = s.z;
      r.yaw = s.yaw;
      r.planner = c.planner;
      r.sharing = sharing;
      r.w = w;
      r.w1 = w1;
      r.w2 = w2;
      r.threads = static_cast<int>(threads);
      r.max_expansions = max_exp;
      r.time_limit = time_limit;
      const mr::MultiPlanReport rep = planner.plan(r);
      c.runs.push_back(record_of(rep));
      if (validator && rep.status == fs::PlanStatus::Solved) {
        const mr::MultiValidationReport v = validator->validate(rep, r);
        c.runs.back().valid = v.ok ? 1 : 0;
        if (!v.ok && !v.violations.empty()) c.runs.back().violation = v.violations.front().what;
      }
      field_seconds += c.runs.back().field_seconds;
      progress.step(configs);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  std::uint64_t total_expansions = 0;
  for (const Config& c : configs) {
    for (const Record& r : c.runs) total_expansions += r.expansions;
  }

  std::vector<SummaryRow> rows;
  for (const Config& c : configs) rows.push_back(summarise(c));
  std::cout << "\n";
  write_summary_text(std::cout, rows);
  std::cout << "\nnot solved:";
  for (const SummaryRow& r : rows) std::cout << "  " << r.planner << "/" << r.goal << " " << r.failures;
  std::printf(
      "\n\nsolved = runs solved of the starts; times (planning, goal fields excluded) and expansions over solved runs; "
      "routes = MultiPlanReport::route of the solved runs\n"
      "goal fields %.2f s (once per goal), all plans %.1f s wall, %llu expansions in total\n",
      field_seconds, wall, static_cast<unsigned long long>(total_expansions));
  if (args.has("markdown")) {
    if (markdown) {
      std::ofstream out(*markdown);
      if (!out) throw std::runtime_error(*markdown + ": cannot open for writing");
      write_summary_markdown(out, rows);
    } else {
      std::cout << "\n";
      write_summary_markdown(std::cout, rows);
    }
  }
  std::cout.flush();

  if (args.has("csv")) write_csv(args.str("csv"), starts, configs);
  if (args.has("json")) {
    std::ofstream out(args.str("json"));
    if (!out) throw std::runtime_error(args.str("json") + ": cannot open for writing");
    JsonWriter jw(out);
    jw.begin_object().field("scene", scene.file).field("robot", args.str("robot")).field("footsteps", set_name);
    jw.field("seed", seed).field("threads", threads).field("sharing", std::string(mrmha::to_string(sharing)));
    jw.field("w1", w1).field("w2", w2).field("w", w).field("max_expansions", max_exp).field("time_limit", time_limit);
    jw.field("build_seconds", build_seconds).field("route_seconds", planner.route_seconds());
    jw.field("field_seconds", field_seconds).field("wall_seconds", wall).field("redrawn", redrawn);
    jw.key("portal_log").begin_array();
    for (const std::string& line : planner.graph().portal_log()) jw.value(line);
    jw.end_array().key("starts").begin_array();
    for (std::size_t i = 0; i < starts.size(); ++i) {
      jw.begin_object().field("start", static_cast<std::uint64_t>(i)).field("x", starts[i].x);
      jw.field("y", starts[i].y).field("z", starts[i].z).field("yaw", starts[i].yaw);
      jw.field("redrawn", starts[i].redrawn).end_object();
    }
    jw.end_array().key("runs").begin_array();
    for (std::size_t i = 0; i < starts.size(); ++i) {
      for (const Config& c : configs) write_record(jw, i, starts[i], c, c.runs[i]);
    }
    jw.end_array().key("summary").begin_array();
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const Config& c = configs[k];
      std::vector<double> secs, exps;
      for (const Record& r : c.runs) {
        if (!r.solved()) continue;
        secs.push_back(r.plan_seconds);
        exps.push_back(static_cast<double>(r.expansions));
      }
      jw.begin_object().field("planner", fs::to_string(c.planner)).field("goal", c.goal);
      jw.field("runs", static_cast<std::uint64_t>(c.runs.size()))
          .field("solved", static_cast<std::uint64_t>(c.solved()));
      jw.field("success_rate", static_cast<double>(c.solved()) / static_cast<double>(c.runs.size()));
      jw.field("plan_seconds_mean", mean(secs)).field("plan_seconds_median", median(secs));
      jw.field("expansions_mean", mean(exps)).field("expansions_median", median(exps));
      jw.key("routes").begin_object();
      for (const auto& [route, n] : route_counts(c)) jw.field(route, static_cast<std::uint64_t>(n));
      jw.end_object().key("not_solved").begin_object();
      for (const auto& [status, n] : failure_counts(c)) jw.field(status, static_cast<std::uint64_t>(n));
      jw.end_object().end_object();
    }
    jw.end_array().end_object();
    out << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n%s", kProgram, e.what(), usage().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return 1;
  }
}
