#include "mrmha/cli/planner_options.h"

#include <algorithm>
#include <array>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mrmha/cli/stats.h"

namespace mrmha::cli {
namespace {

struct Weights {
  double w, w1, w2;
};

PlannerConfig make(PlannerKind kind, Weights weights, SharingMode sharing, unsigned threads) {
  PlannerConfig c = PlannerConfig::defaults(kind);
  c.w = weights.w;
  c.w1 = weights.w1;
  c.w2 = weights.w2;
  c.sharing = sharing;
  c.scheduler = QueueScheduler::RoundRobin;
  c.on_demand_threshold = 0.5;
  c.parallel.threads = threads;
  return c;
}

// THE defaults of every command (docs/plan.md, README.md and the help texts show them from here).
// The humanoid weights are those of the thesis: Table 2.1 over all representations (the joint anchor is
// Euclidean, so a small w2 holds the inadmissible queues back), bound 10 for footsteps (Fig. 2.11).
const std::array<Preset, 6> kPresets = {{
    {"plan", "all", make(PlannerKind::MrMha, {100.0, 10.0, 100.0}, SharingMode::Always, 1), "", "", ""},
    {"plan/bipedal", "bipedal", make(PlannerKind::MrMha, {5.0, 5.0, 2.0}, SharingMode::Always, 1), "", "",
     "wA* w 5: the inflation MR-MHA*'s queues use"},
    {"grid", "", make(PlannerKind::AStar, {2.0, 2.0, 1.5}, SharingMode::Always, 1), "", "", ""},
    {"multi", "", make(PlannerKind::MrMha, {10.0, 10.0, 100.0}, SharingMode::OnDemand, 1), "wastar,smha,mrmha", "",
     "wastar runs with w = w1; smha is MR-MHA* with sharing always and round robin"},
    {"bench_footsteps", "", make(PlannerKind::MrMha, {10.0, 5.0, 2.0}, SharingMode::Always, 1), "", "1,2",
     "wastar runs with w = w1 * w2, the bound of MR-MHA*"},
    {"bench_industrial", "", make(PlannerKind::MrMha, {100.0, 10.0, 100.0}, SharingMode::Always, 2), "mrmha,wastar", "",
     ""},
}};

/// The default of option `name` in `p`, as the help shows it.
std::string default_text(const Preset& p, const std::string& name) {
  const PlannerConfig& c = p.config;
  if (name == "planner" || name == "planners")
    return p.planners.empty() ? std::string(to_string(c.kind)) : std::string(p.planners);
  if (name == "sharing") return std::string(to_string(c.sharing));
  if (name == "scheduler") return std::string(to_string(c.scheduler));
  if (name == "w") return number_text(c.w);
  if (name == "w1") return number_text(c.w1);
  if (name == "w2") return number_text(c.w2);
  if (name == "threads") return std::to_string(c.parallel.threads);
  if (name == "threads-list") return std::string(p.threads);
  if (name == "threshold") return number_text(c.on_demand_threshold);
  throw std::logic_error("declare_planner_option: '" + name + "' is not a planner option");
}

const char* value_name(const std::string& name) {
  if (name == "planner") return "NAME";
  if (name == "planners" || name == "threads-list") return "LIST";
  if (name == "sharing") return "MODE";
  if (name == "scheduler") return "NAME";
  if (name == "threads") return "T";
  if (name == "threshold") return "P";
  return name == "w" ? "W" : name == "w1" ? "W1" : "W2";
}

template <class Parse>
auto parse_word(const Args& args, const std::string& option, Parse parse) {
  try {
    return parse(args.str(option));
  } catch (const std::invalid_argument& e) {
    throw UsageError("option --" + option + ": " + e.what());
  }
}

/// PlannerConfig::validate() checks the range (per planner: imha runs 1); a value beyond every planner's
/// limit is refused here, before the narrowing to unsigned could wrap it (4294967297 was 1 thread).
unsigned thread_count(const Args& args) {
  const std::uint64_t n = args.integer("threads");
  if (n > kMaxPlannerThreads) {
    throw UsageError("option --threads: threads must lie in [1, " + std::to_string(kMaxPlannerThreads) + "], got " +
                     std::to_string(n));
  }
  return static_cast<unsigned>(n);
}

}  // namespace

std::span<const Preset> presets() { return kPresets; }

const Preset& preset(std::string_view name) {
  for (const Preset& p : kPresets)
    if (p.name == name) return p;
  throw std::logic_error("no planner preset '" + std::string(name) + "'");
}

std::string kinds_text(const Kinds& kinds) {
  std::string s;
  for (const PlannerKind k : kinds) s += (s.empty() ? "" : " | ") + std::string(to_string(k));
  return s;
}

void declare_planner_option(Args& args, const std::string& name, const std::string& help,
                            const std::vector<const Preset*>& modes) {
  std::vector<std::string> values;
  for (const Preset* p : modes) values.push_back(default_text(*p, name));
  const char* value = name == "planner" && !modes.front()->planners.empty() ? "LIST" : value_name(name);
  if (std::all_of(values.begin(), values.end(), [&](const std::string& v) { return v == values.front(); })) {
    args.option(name, value, help, values.front());
    return;
  }
  std::string text;
  for (std::size_t i = 0; i < modes.size(); ++i)
    text += (i == 0 ? "" : ", ") + values[i] + " " + std::string(modes[i]->mode);
  args.option(name, value, help + " (default " + text + ")");
}

PlannerKind accepted_kind(std::string_view word, const Kinds& accepted, std::string_view command,
                          const std::string& option) {
  PlannerKind k{};
  try {
    k = parse_planner_kind(word);
  } catch (const std::invalid_argument& e) {
    throw UsageError("option --" + option + ": " + e.what());
  }
  if (std::find(accepted.begin(), accepted.end(), k) == accepted.end()) {
    throw UsageError("option --" + option + ": " + std::string(command) + " cannot run '" + std::string(word) +
                     "' (it accepts " + kinds_text(accepted) + ")");
  }
  return k;
}

PlannerConfig planner_config(const Args& args, const Preset& preset, const Kinds& accepted, std::string_view command) {
  PlannerConfig c = preset.config;
  const auto given = [&args](const char* o) { return args.declares(o) && args.has(o); };
  // A command that runs a list of planners (preset.planners) reads the list itself.
  if (preset.planners.empty() && given("planner"))
    c.kind = accepted_kind(args.str("planner"), accepted, command, "planner");
  if (given("sharing")) c.sharing = parse_word(args, "sharing", parse_sharing_mode);
  if (given("scheduler")) c.scheduler = parse_word(args, "scheduler", parse_queue_scheduler);
  if (given("w")) c.w = args.number("w");
  if (given("w1")) c.w1 = args.number("w1");
  if (given("w2")) c.w2 = args.number("w2");
  if (given("threshold")) c.on_demand_threshold = args.number("threshold");
  if (given("threads")) c.parallel.threads = thread_count(args);
  // One expansion at a time, picked as the serial search picks, its candidate edges checked in order: the same
  // plan on every run. With the candidates checked on several threads the successors get their state numbers in
  // the order the threads finish, and the open lists break ties by state number, so the expansion order (and
  // the plan) could differ (docs/threading.md, "Reproducible plans").
  if (given("reproducible")) {
    c.parallel.expansions_in_flight = 1;
    c.parallel.edge_parallel = false;
  }
  check_config(c);
  return c;
}

void check_config(const PlannerConfig& config, const std::string& threads_option) {
  try {
    config.validate();
  } catch (const std::invalid_argument& whole) {
    // The option of the bad field: each field alone on top of the (valid) defaults of the kind.
    using Field = void (*)(PlannerConfig&, const PlannerConfig&);
    const std::array<std::pair<const char*, Field>, 5> fields = {{
        {"threads", [](PlannerConfig& t, const PlannerConfig& c) { t.parallel.threads = c.parallel.threads; }},
        {"w", [](PlannerConfig& t, const PlannerConfig& c) { t.w = c.w; }},
        {"w1", [](PlannerConfig& t, const PlannerConfig& c) { t.w1 = c.w1; }},
        {"w2", [](PlannerConfig& t, const PlannerConfig& c) { t.w2 = c.w2; }},
        {"threshold", [](PlannerConfig& t, const PlannerConfig& c) { t.on_demand_threshold = c.on_demand_threshold; }},
    }};
    for (const auto& [option, apply] : fields) {
      PlannerConfig probe = PlannerConfig::defaults(config.kind);
      apply(probe, config);
      try {
        probe.validate();
      } catch (const std::invalid_argument& e) {
        const std::string name = std::string(option) == "threads" ? threads_option : std::string(option);
        throw UsageError("option --" + name + ": " + e.what());
      }
    }
    throw UsageError(whole.what());
  }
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

}  // namespace mrmha::cli
