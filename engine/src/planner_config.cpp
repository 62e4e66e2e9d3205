#include "mrmha/engine/planner_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mrmha/engine/planners/imha_star.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"

namespace mrmha {
namespace {

constexpr unsigned kMaxThreads = kMaxPlannerThreads;

/// The planner's name in messages.
std::string_view display_name(PlannerKind k) noexcept {
  switch (k) {
    case PlannerKind::AStar: return "A*";
    case PlannerKind::WeightedAStar: return "weighted A*";
    case PlannerKind::Imha: return "IMHA*";
    case PlannerKind::Smha: return "SMHA*";
    case PlannerKind::MrMha: return "MR-MHA*";
  }
  return "planner";
}

[[noreturn]] void refuse(PlannerKind k, const std::string& what) {
  throw std::invalid_argument(std::string(display_name(k)) + ": " + what);
}

template <class T>
std::string text(T v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void require_weight(PlannerKind k, const char* field, double w) {
  if (!std::isfinite(w) || w < 1.0)
    refuse(k, std::string("weight ") + field + " must be a finite number >= 1, got " + text(w));
}

void require_positive(PlannerKind k, const char* field, double v) {
  if (!std::isfinite(v) || v <= 0.0) refuse(k, std::string(field) + " must be a finite number > 0, got " + text(v));
}

bool is_mha(PlannerKind k) noexcept {
  return k == PlannerKind::Imha || k == PlannerKind::Smha || k == PlannerKind::MrMha;
}

/// The one list of a single-representation planner (imha, smha).
const std::vector<const Heuristic*>& single_list(const Graph& graph, const HeuristicLists& lists, PlannerKind k) {
  if (graph.representation_count() != 1) {
    refuse(k, "the graph has " + std::to_string(graph.representation_count()) + " representations; " +
                  std::string(to_string(k)) + " needs exactly one (use mrmha)");
  }
  if (lists.inadmissible.size() != 1) {
    refuse(k, "heuristic lists name " + std::to_string(lists.inadmissible.size()) +
                  " representations but the graph has 1");
  }
  return lists.inadmissible.front();
}

}  // namespace

void PlannerConfig::validate() const {
  if (parallel.threads < 1 || parallel.threads > kMaxThreads) {
    refuse(kind,
           "threads must lie in [1, " + std::to_string(kMaxThreads) + "], got " + std::to_string(parallel.threads));
  }
  if (parallel.expansions_in_flight > parallel.threads) {
    refuse(kind, "expansions_in_flight must lie in [0, threads " + std::to_string(parallel.threads) + "], got " +
                     std::to_string(parallel.expansions_in_flight));
  }

  if (kind == PlannerKind::AStar) return;
  if (kind == PlannerKind::WeightedAStar) {
    require_weight(kind, "w", w);
    return;
  }
  require_weight(kind, "w1", w1);
  require_weight(kind, "w2", w2);
  if (kind == PlannerKind::Imha) {
    if (parallel.threads != 1)
      refuse(kind, "threads must be 1 (IMHA* runs serially), got " + std::to_string(parallel.threads));
    return;
  }
  require_positive(kind, "dts.window", dts.window);
  require_positive(kind, "dts.alpha0", dts.alpha0);
  require_positive(kind, "dts.beta0", dts.beta0);
  if (!(on_demand_threshold >= 0.0 && on_demand_threshold <= 1.0)) {
    refuse(kind, "on_demand_threshold must lie in [0, 1], got " + text(on_demand_threshold));
  }
  if (belief_trace_stride < 1) refuse(kind, "belief_trace_stride must be >= 1, got 0");
}

std::string PlannerConfig::describe() const {
  std::ostringstream os;
  os << to_string(kind);
  if (kind == PlannerKind::MrMha) {
    os << ", sharing " << to_string(sharing) << ", scheduler " << to_string(scheduler);
    // Settings at their defaults are left out.
    if (sharing == SharingMode::OnDemand && on_demand_threshold != PlannerConfig{}.on_demand_threshold) {
      os << ", threshold " << on_demand_threshold;
    }
    if (scheduler == QueueScheduler::Thompson && seed != PlannerConfig{}.seed) os << ", seed " << seed;
  }
  if (kind == PlannerKind::WeightedAStar) os << ", w " << w;
  if (is_mha(kind)) os << ", w1 " << w1 << ", w2 " << w2 << " (bound " << w1 * w2 << ")";
  os << ", threads " << parallel.threads;
  if (parallel.threads > 1 && parallel.mode != ParallelMode::Auto)
    os << " (parallel " << to_string(parallel.mode) << ")";
  if (parallel.threads > 1 && !parallel.edge_parallel) os << ", no edge parallelism";
  if (parallel.threads > 1 && parallel.expansions_in_flight != 0)
    os << ", " << parallel.expansions_in_flight << " expansion" << (parallel.expansions_in_flight == 1 ? "" : "s")
       << " in flight";
  return os.str();
}

std::unique_ptr<Planner> make_planner(const Graph& graph, const HeuristicLists& lists, const PlannerConfig& config) {
  config.validate();
  if (lists.anchor == nullptr) refuse(config.kind, "no anchor heuristic");
  switch (config.kind) {
    case PlannerKind::AStar:
    case PlannerKind::WeightedAStar: return std::make_unique<WeightedAStar>(graph, *lists.anchor, config);
    case PlannerKind::Imha:
      return std::make_unique<ImhaStar>(graph, *lists.anchor, single_list(graph, lists, config.kind), config);
    case PlannerKind::Smha:
      return std::make_unique<MrMhaStar>(
          graph, HeuristicLists::single(*lists.anchor, single_list(graph, lists, config.kind)), config);
    case PlannerKind::MrMha: return std::make_unique<MrMhaStar>(graph, lists, config);
  }
  refuse(config.kind, "unknown planner kind");
}

}  // namespace mrmha
