#include "mrmha/multilevel/experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "mrmha/engine/planner_config.h"

namespace mrmha::multilevel {

namespace {

constexpr int kMaxDraws = 10000;

std::size_t level_by_name(const MultiLevelGraph& graph, const std::string& name, std::size_t fallback) {
  if (name.empty()) return fallback;
  const std::ptrdiff_t l = graph.scene().level_index(name);
  if (l < 0) throw std::invalid_argument("scene '" + graph.scene().file + "' has no level '" + name + "'");
  return static_cast<std::size_t>(l);
}

}  // namespace

std::vector<std::pair<StateId, StateId>> sample_start_goal_pairs(const MultiLevelGraph& graph,
                                                                 const MultiRunConfig& config) {
  const std::size_t start_level = level_by_name(graph, config.start_level, 0);
  const std::size_t goal_level = level_by_name(graph, config.goal_level, graph.top_level());
  StateId fixed_goal;
  std::unique_ptr<ExactDistance> fixed_h;
  if (!config.random_goals) {
    fixed_goal = graph.point_state(config.goal_point);
    fixed_h = std::make_unique<ExactDistance>(graph, fixed_goal);
  }
  SplitMix64 rng(config.seed);
  std::vector<std::pair<StateId, StateId>> pairs;
  pairs.reserve(config.starts);
  for (std::size_t run = 0; run < config.starts; ++run) {
    StateId goal = fixed_goal;
    std::unique_ptr<ExactDistance> random_h;
    const ExactDistance* h = fixed_h.get();
    if (config.random_goals) {
      goal = graph.sample_walk_state(rng, goal_level);
      if (!goal.valid())
        throw std::runtime_error("level '" + graph.scene().levels[goal_level].name + "' has no walkable cell");
      random_h = std::make_unique<ExactDistance>(graph, goal);
      h = random_h.get();
    }
    StateId start;
    for (int draw = 0; draw < kMaxDraws; ++draw) {
      const StateId s = graph.sample_walk_state(rng, start_level);
      if (!s.valid()) break;
      if (s != goal && std::isfinite(h->evaluate(s))) {
        start = s;
        break;
      }
    }
    if (!start.valid()) {
      throw std::runtime_error("no start on level '" + graph.scene().levels[start_level].name + "' reaches the goal " +
                               graph.describe(goal));
    }
    pairs.emplace_back(start, goal);
  }
  return pairs;
}

std::vector<RunRecord> run_random_starts(const MultiLevelGraph& graph, const MultiRunConfig& config) {
  const std::vector<std::pair<StateId, StateId>> pairs = sample_start_goal_pairs(graph, config);
  std::vector<RunRecord> records;
  records.reserve(pairs.size());
  StateId current_goal;
  SceneHeuristics h;
  std::unique_ptr<ExactDistance> exact;
  std::unique_ptr<Planner> planner;
  for (std::size_t run = 0; run < pairs.size(); ++run) {
    const auto [start, goal] = pairs[run];
    if (goal != current_goal) {
      planner.reset();
      h = make_scene_heuristics(graph, goal, config.anchor);
      exact = std::make_unique<ExactDistance>(graph, goal);
      planner = make_planner(graph, h.lists(), config.search);
      current_goal = goal;
    }
    StateGoal g(goal, true);
    Termination t;
    t.with_expansion_budget(config.expansion_budget);
    if (config.timeout_seconds > 0.0) t.with_timeout(std::chrono::duration<double>(config.timeout_seconds));
    const SearchResult r = planner->solve(Problem{start, &g}, t);
    RunRecord rec;
    rec.run = run;
    rec.start = start;
    rec.goal = goal;
    rec.status = r.status;
    rec.cost = r.cost;
    rec.optimal = exact->evaluate(start);
    rec.bound = r.bound;
    rec.expansions = r.expansions;
    rec.generated = r.generated;
    rec.seconds = r.seconds;
    rec.path_states = r.path.size();
    for (const QueueStats& q : r.queues) rec.queue_expansions.emplace_back(q.name, q.expansions);
    records.push_back(std::move(rec));
  }
  return records;
}

RunSummary summarize(const std::vector<RunRecord>& records) {
  RunSummary s;
  s.runs = records.size();
  if (records.empty()) return s;
  std::vector<double> exp;
  double sum_sub = 0.0;
  for (const RunRecord& r : records) {
    exp.push_back(static_cast<double>(r.expansions));
    s.mean_expansions += static_cast<double>(r.expansions);
    s.mean_seconds += r.seconds;
    if (r.status == SearchStatus::Solved) {
      ++s.solved;
      sum_sub += r.suboptimality();
      s.max_suboptimality = std::max(s.max_suboptimality, r.suboptimality());
    }
  }
  const auto n = static_cast<double>(records.size());
  s.mean_expansions /= n;
  s.mean_seconds /= n;
  s.mean_suboptimality = s.solved > 0 ? sum_sub / static_cast<double>(s.solved) : 0.0;
  std::sort(exp.begin(), exp.end());
  const std::size_t m = exp.size() / 2;
  s.median_expansions = exp.size() % 2 == 1 ? exp[m] : 0.5 * (exp[m - 1] + exp[m]);
  return s;
}

}  // namespace mrmha::multilevel
