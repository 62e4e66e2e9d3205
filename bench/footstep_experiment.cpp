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
// --csv / --json.
//
// One FootstepPlanner serves the whole program: the goal's fields are built
// on the first plan and cached (planning times exclude them), and every plan
// starts from an empty state registry.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/humanoid/robot.h"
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

using mrmha::cli::kMaxRedraws;

using mrmha::cli::Start;

struct Record {
  fs::PlanStatus status = fs::PlanStatus::NoSolution;
  std::string message;
  double cost = std::nan("");
  double bound = std::nan("");
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  double seconds = 0.0;        // the search (fields excluded)
  double field_seconds = 0.0;  // building the goal's fields (first plan only)
  unsigned threads_used = 1;
  unsigned peak_concurrency = 1;
  std::size_t steps = 0;
  [[nodiscard]] bool solved() const { return status == fs::PlanStatus::Solved; }
};

/// The lowest cost any of `runs` (one per start) found for start `i`, folded into `best`.
void fold_best(std::vector<double>& best, const std::vector<Record>& runs) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].solved() && !(runs[i].cost >= best[i])) best[i] = runs[i].cost;  // NaN best: none yet
  }
}

struct Config {
  std::string name;  // wastar, always, on_demand
  fs::PlannerKind planner = fs::PlannerKind::MrMha;
  mrmha::SharingMode sharing = mrmha::SharingMode::Always;
  int threads = 1;
  std::vector<Record> runs;  // one per start
};

std::vector<int> parse_threads(const std::string& list) {
  std::vector<int> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long n = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || end != item.c_str() + item.size() || n < 1 || n > 256) {
      throw UsageError("option --threads-list: '" + item + "' is not a thread count in [1, 256]");
    }
    if (std::find(out.begin(), out.end(), static_cast<int>(n)) == out.end()) out.push_back(static_cast<int>(n));
  }
  if (out.empty()) throw UsageError("option --threads-list: no thread counts in '" + list + "'");
  return out;
}

Record record_of(const fs::PlanReport& r) {
  Record rec;
  rec.status = r.status;
  rec.message = r.message;
  if (r.status == fs::PlanStatus::Solved) rec.cost = r.cost;
  rec.bound = r.bound;
  rec.expansions = r.search.expansions;
  rec.generated = r.search.generated;
  rec.seconds = r.plan_seconds;
  rec.field_seconds = r.field_seconds;
  rec.threads_used = r.search.threads_used;
  rec.peak_concurrency = r.search.peak_concurrency;
  rec.steps = r.steps.size();
  return rec;
}

std::string label(const Config& c) { return c.name + " T" + std::to_string(c.threads); }

/// Progress on stderr: a bar redrawn in place on a terminal, else a line per configuration.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void step(const std::string& what) {
    ++done_;
    if (!tty_) return;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = total_ == 0 ? kWidth : done_ * kWidth / total_;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu %-28s", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), done_, total_, what.c_str());
    if (done_ == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
  void finished(const std::string& what, const std::vector<Record>& runs) {
    if (tty_) return;
    std::size_t solved = 0;
    double seconds = 0.0;
    for (const Record& r : runs) {
      if (r.solved()) ++solved;
      seconds += r.seconds;
    }
    std::fprintf(stderr, "bench_footsteps: %-22s %zu/%zu solved, %.2f s planning (%zu/%zu plans done)\n", what.c_str(),
                 solved, runs.size(), seconds, done_, total_);
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  bool tty_;
};

void write_csv(const std::string& path, const std::vector<Start>& starts, const std::vector<Record>& reference,
               const std::vector<double>& best, const std::vector<Config>& configs) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "config,planner,sharing,threads,start,x,y,yaw,status,cost,reference_cost,cost_ratio,best_cost,best_ratio,"
         "bound,expansions,generated,plan_seconds,threads_used,peak_concurrency,steps\n";
  auto row = [&](const std::string& name, const char* planner, const char* sharing, int threads, std::size_t i,
                 const Record& r) {
    const double ref = reference.empty() ? std::nan("") : reference[i].cost;
    char buf[512];
    std::snprintf(
        buf, sizeof buf, "%s,%s,%s,%d,%zu,%.6f,%.6f,%.6f,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%g,%llu,%llu,%.6f,%u,%u,%zu\n",
        name.c_str(), planner, sharing, threads, i, starts[i].x, starts[i].y, starts[i].yaw, fs::to_string(r.status),
        r.cost, ref, r.cost / ref, best[i], r.cost / best[i], r.bound, static_cast<unsigned long long>(r.expansions),
        static_cast<unsigned long long>(r.generated), r.seconds, r.threads_used, r.peak_concurrency, r.steps);
    out << buf;  // non-finite numbers print as nan
  };
  for (std::size_t i = 0; i < reference.size(); ++i) row("astar", "wastar", "", 1, i, reference[i]);
  for (const Config& c : configs) {
    const std::string sh = c.planner == fs::PlannerKind::MrMha ? std::string(mrmha::to_string(c.sharing)) : "";
    for (std::size_t i = 0; i < c.runs.size(); ++i)
      row(c.name, fs::to_string(c.planner), sh.c_str(), c.threads, i, c.runs[i]);
  }
}

void write_record(JsonWriter& w, const Record& r, double reference, double best) {
  w.begin_object().field("status", fs::to_string(r.status)).field("message", r.message).field("cost", r.cost);
  w.field("cost_ratio", r.cost / reference).field("best_ratio", r.cost / best);
  w.field("bound", r.bound).field("expansions", r.expansions);
  w.field("generated", r.generated).field("seconds", r.seconds).field("field_seconds", r.field_seconds);
  w.field("threads_used", r.threads_used).field("peak_concurrency", r.peak_concurrency);
  w.field("steps", static_cast<std::uint64_t>(r.steps)).end_object();
}

int run(int argc, char** argv) {
  const std::filesystem::path src{MRMHA_SOURCE_DIR};
  Args args;
  args.option("scene", "FILE", "humanoid scene", (src / "scenes/stairs.yaml").string());
  args.option("goal", "NAME", "goal of the scene", "upstairs");
  args.option("robot", "FILE", "robot description", (src / "robots/atlas_v3.yaml").string());
  args.option("footsteps", "FILE", "footstep set (default: derived from the robot's legs)");
  args.option("starts", "N", "valid random starts in the scene's start region", "20");
  args.option("seed", "S", "seed of the starts", "1");
  args.option("threads-list", "LIST", "comma-separated thread counts; ratios are to the first", "1,2");
  args.option("w1", "W1", "heuristic inflation of MR-MHA*; wA* uses w = w1 * w2", "5");
  args.option("w2", "W2", "anchor factor of MR-MHA*", "2");
  args.option("max-expansions", "N", "expansion budget of each plan", "200000");
  args.option("time-limit", "SEC", "time limit of each plan", "60");
  args.option("reference-expansions", "N",
              "expansion budget of the optional A* (w = 1) reference; 0: none (it rarely finishes on these problems)",
              "0");
  args.option("reference-time-limit", "SEC", "time limit of the A* reference", "60");
  args.option("csv", "FILE", "every run as CSV");
  args.option("json", "FILE", "every run and the summaries as JSON");
  args.flag("help", "this help");
  args.parse(argc, argv, 1);
  if (args.has("help")) {
    std::cout << "usage: bench_footsteps [options]   (the footstep experiment, thesis Fig. 2.11; docs/plan.md)\n"
              << args.help();
    return 0;
  }
  const std::uint64_t n_starts = args.integer("starts");
  if (n_starts == 0) throw UsageError("option --starts: must be at least 1");
  const std::uint64_t seed = args.integer("seed");
  const std::vector<int> threads = parse_threads(args.str("threads-list"));
  const double w1 = args.number("w1");
  const double w2 = args.number("w2");
  if (!(w1 >= 1.0) || !(w2 >= 1.0)) throw UsageError("options --w1 and --w2 must be >= 1");
  const std::uint64_t max_exp = args.integer("max-expansions");
  const double time_limit = args.number("time-limit");
  const std::uint64_t ref_exp = args.integer("reference-expansions");
  const double ref_time = args.number("reference-time-limit");
  if (max_exp == 0) throw UsageError("option --max-expansions: must be at least 1");
  if (!(time_limit > 0.0) || !(ref_time > 0.0)) throw UsageError("time limits must be > 0");

  const mrmha::world::Scene scene = mrmha::world::load_scene(args.str("scene"));
  if (scene.find_goal(args.str("goal")) == nullptr) {
    std::string names;
    for (const auto& g : scene.goals) names += (names.empty() ? "" : ", ") + g.name;
    throw std::runtime_error(scene.file + ": scene '" + scene.name + "' has no goal '" + args.str("goal") +
                             "' (goals: " + (names.empty() ? "none" : names) + ")");
  }
  if (!scene.start) throw std::runtime_error(scene.file + ": the scene has no start region");
  const mrmha::humanoid::Robot robot = mrmha::humanoid::load_robot(args.str("robot"));
  fs::FootstepSet set =
      args.has("footsteps") ? fs::load_footstep_set(args.str("footsteps")) : fs::default_footstep_set(robot);
  const std::string set_name = set.name;
  fs::FootstepPlanner planner(scene, robot, set);  // checks the starts and makes every plan (fields cached)

  // The starts (the same draws as `mrmha plan --random-starts`: apps/plan_common.h).
  int redrawn = 0;
  std::size_t never_valid = 0;
  const std::vector<Start> starts = mrmha::cli::make_starts(
      scene, std::nullopt, n_starts, seed,
      [&](const Start& s) { return planner.graph().add_start(s.x, s.y, s.z, s.yaw).status == fs::StartStatus::Ok; },
      redrawn, never_valid);

  std::vector<Config> configs;
  for (const int t : threads) {
    configs.push_back(Config{"wastar", fs::PlannerKind::WeightedAStar, mrmha::SharingMode::Always, t, {}});
    configs.push_back(Config{"always", fs::PlannerKind::MrMha, mrmha::SharingMode::Always, t, {}});
    configs.push_back(Config{"on_demand", fs::PlannerKind::MrMha, mrmha::SharingMode::OnDemand, t, {}});
  }
  // Grouped by planner, thread counts in the given order (the table reads down a planner).
  std::stable_sort(configs.begin(), configs.end(), [](const Config& a, const Config& b) {
    auto rank = [](const Config& c) { return c.name == "wastar" ? 0 : c.name == "always" ? 1 : 2; };
    return rank(a) < rank(b);
  });

  auto request = [&](const Start& s) {
    fs::PlanRequest r;
    r.goal = args.str("goal");
    r.x = s.x;
    r.y = s.y;
    r.z = s.z;
    r.yaw = s.yaw;
    r.w1 = w1;
    r.w2 = w2;
    r.w = w1 * w2;
    r.max_expansions = max_exp;
    r.time_limit = time_limit;
    r.inadmissible = {fs::FootHeuristicKind::Walk, fs::FootHeuristicKind::Stairs};
    return r;
  };

  std::printf("scene %s (%s), goal '%s'; robot %s, footsteps %s\n", scene.name.c_str(), scene.file.c_str(),
              args.str("goal").c_str(), args.str("robot").c_str(), set_name.c_str());
  std::printf(
      "%zu starts, seed %llu (%d invalid draws redrawn%s); w1 %g, w2 %g: MR-MHA* bound %g, wA* w = w1*w2 = %g\n",
      starts.size(), static_cast<unsigned long long>(seed), redrawn,
      never_valid == 0 ? "" : (", " + std::to_string(never_valid) + " starts still invalid").c_str(), w1, w2, w1 * w2,
      w1 * w2);
  std::fflush(stdout);

  const std::size_t total = starts.size() * (configs.size() + (ref_exp > 0 ? 1 : 0));
  Progress progress(total);
  double field_seconds = 0.0;
  std::vector<Record> reference;
  const auto t_all = std::chrono::steady_clock::now();
  for (Config& c : configs) {
    for (const Start& s : starts) {
      fs::PlanRequest r = request(s);
      r.planner = c.planner;
      r.sharing = c.sharing;
      r.threads = c.threads;
      c.runs.push_back(record_of(planner.plan(r)));
      field_seconds += c.runs.back().field_seconds;
      progress.step(label(c));
    }
    progress.finished(label(c), c.runs);
  }
  if (ref_exp > 0) {
    for (std::size_t i = 0; i < starts.size(); ++i) {
      fs::PlanRequest r = request(starts[i]);
      r.planner = fs::PlannerKind::WeightedAStar;
      r.w = 1.0;
      r.max_expansions = ref_exp;
      r.time_limit = ref_time;
      reference.push_back(record_of(planner.plan(r)));
      field_seconds += reference.back().field_seconds;
      progress.step("A* reference");
    }
    progress.finished("A* reference", reference);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();

  // The best cost found for each start, by any configuration or the reference (best known, not proven optimal).
  std::vector<double> best(starts.size(), std::nan(""));
  for (const Config& c : configs) fold_best(best, c.runs);
  fold_best(best, reference);
  std::uint64_t total_expansions = 0;
  for (const Config& c : configs) {
    for (const Record& r : c.runs) total_expansions += r.expansions;
  }
  for (const Record& r : reference) total_expansions += r.expansions;

  // The table.
  std::size_t ref_solved = 0;
  for (const Record& r : reference) {
    if (r.solved()) ++ref_solved;
  }
  if (ref_exp > 0) {
    std::vector<double> ms, ex;
    for (const Record& r : reference) {
      if (!r.solved()) continue;
      ms.push_back(r.seconds * 1e3);
      ex.push_back(static_cast<double>(r.expansions));
    }
    std::printf(
        "A* reference (w = 1, budget %llu expansions, %g s): %zu/%zu solved, median %s ms, median %s expansions\n",
        static_cast<unsigned long long>(ref_exp), ref_time, ref_solved, reference.size(), fixed(median(ms), 1).c_str(),
        fixed(median(ex), 0).c_str());
  } else {
    std::printf("A* reference: off (--reference-expansions N > 0 runs it)\n");
  }
  std::printf("\n%-10s %3s %7s %10s %10s %10s %10s %10s %10s %9s %9s %9s\n", "planner", "T", "solved", "median ms",
              "mean ms", "median exp", "mean exp", "ratio best", "ratio A*", "worst A*", "bound ok", "time/T1");
  bool bound_broken = false;
  for (const Config& c : configs) {
    std::vector<double> ms, ex, to_best, ratios;
    std::size_t solved = 0, within = 0;
    double worst = std::nan("");
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const Record& r = c.runs[i];
      if (!r.solved()) continue;
      ++solved;
      ms.push_back(r.seconds * 1e3);
      ex.push_back(static_cast<double>(r.expansions));
      to_best.push_back(r.cost / best[i]);  // best[i] <= r.cost: finite
      if (!reference.empty() && reference[i].solved()) {
        const double q = r.cost / reference[i].cost;
        ratios.push_back(q);
        worst = std::isnan(worst) ? q : std::max(worst, q);
        if (q <= r.bound * (1.0 + 1e-9) + 1e-9) {
          ++within;
        } else {
          bound_broken = true;
        }
      }
    }
    // Median time against the same planner at the first thread count, over the starts both solved.
    std::string vs = "-";
    if (c.threads != threads.front()) {
      const auto base = std::find_if(configs.begin(), configs.end(),
                                     [&](const Config& b) { return b.name == c.name && b.threads == threads.front(); });
      std::vector<double> tc, tb;
      for (std::size_t i = 0; i < c.runs.size(); ++i) {
        if (!c.runs[i].solved() || !base->runs[i].solved()) continue;
        tc.push_back(c.runs[i].seconds);
        tb.push_back(base->runs[i].seconds);
      }
      vs = tb.empty() || !(median(tb) > 0.0) ? "n/a" : fixed(median(tc) / median(tb), 3);
    }
    char ok[32] = "n/a";
    if (!ratios.empty()) std::snprintf(ok, sizeof ok, "%zu/%zu", within, ratios.size());
    char solved_text[32];
    std::snprintf(solved_text, sizeof solved_text, "%zu/%zu", solved, c.runs.size());
    std::printf("%-10s %3d %7s %10s %10s %10s %10s %10s %10s %9s %9s %9s\n", c.name.c_str(), c.threads, solved_text,
                fixed(median(ms), 1).c_str(), fixed(mean(ms), 1).c_str(), fixed(median(ex), 0).c_str(),
                fixed(mean(ex), 1).c_str(), fixed(mean(to_best), 4).c_str(), fixed(mean(ratios), 4).c_str(),
                fixed(worst, 4).c_str(), ok, vs.c_str());
  }
  std::printf("\nfields %.3f s (built once for the goal), all plans %.1f s wall, %llu expansions in total\n",
              field_seconds, wall, static_cast<unsigned long long>(total_expansions));
  std::printf(
      "solved = runs solved of the starts; times (planning, fields excluded) and expansions over solved runs\n"
      "ratio best = mean cost / best cost found for the start by any configuration%s, over solved runs: "
      "best known, not proven optimal (1 = always the best found)\n"
      "ratio A*, worst A* = mean and largest cost / A* (optimal) cost over solved runs whose reference solved; "
      "bound ok = of those, runs within the proven bound (cost <= bound * A* cost)%s\n"
      "time/T1 = median time / median time of the same planner at T%d, over the starts both solved\n",
      reference.empty() ? "" : " or the A* reference when it solved",
      reference.empty() ? "; n/a: no A* reference (--reference-expansions N)" : "; n/a: no such run", threads.front());

  if (args.has("csv")) write_csv(args.str("csv"), starts, reference, best, configs);
  if (args.has("json")) {
    std::ofstream out(args.str("json"));
    if (!out) throw std::runtime_error(args.str("json") + ": cannot open for writing");
    JsonWriter w(out);
    w.begin_object().field("scene", scene.file).field("goal", args.str("goal")).field("robot", args.str("robot"));
    w.field("seed", seed).field("w1", w1).field("w2", w2).field("max_expansions", max_exp);
    w.field("reference_expansions", ref_exp)
        .field("reference_time_limit", ref_time)
        .field("field_seconds", field_seconds)
        .field("redrawn", redrawn);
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
    for (const Config& c : configs) {
      w.begin_object().field("planner", c.name).field("kind", fs::to_string(c.planner));
      w.field("sharing", c.planner == fs::PlannerKind::MrMha ? std::string(mrmha::to_string(c.sharing)) : "");
      w.field("threads", c.threads).key("runs").begin_array();
      for (std::size_t i = 0; i < c.runs.size(); ++i) {
        write_record(w, c.runs[i], reference.empty() ? std::nan("") : reference[i].cost, best[i]);
      }
      w.end_array().end_object();
    }
    w.end_array().end_object();
    out << "\n";
  }
  return bound_broken ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "bench_footsteps: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_footsteps: %s\n", e.what());
    return 1;
  }
}
