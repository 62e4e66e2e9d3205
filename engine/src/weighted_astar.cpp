#include "mrmha/engine/planners/weighted_astar.h"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mrmha/engine/detail/node_table.h"
#include "mrmha/engine/detail/parallel_search.h"
#include "mrmha/engine/detail/path_builder.h"
#include "mrmha/engine/detail/search_common.h"
#include "mrmha/engine/open_lists/indexed_heap.h"

namespace mrmha {

struct WeightedAStar::Impl {
  Impl(const Graph& g, const Heuristic& heuristic, const PlannerConfig& c)
      : graph(g), h(heuristic), config(c), reopen(h.admissible() && !h.consistent()), ctx(g.make_context()) {
    config.validate();
    if (config.kind != PlannerKind::AStar && config.kind != PlannerKind::WeightedAStar) {
      throw std::invalid_argument("weighted A*: planner kind '" + std::string(to_string(config.kind)) +
                                  "' is not astar or wastar (make_planner builds every kind)");
    }
    w = config.kind == PlannerKind::AStar ? 1.0 : config.w;
    use_parallel = config.parallel.threads > 1 && (config.parallel.mode == ParallelMode::Always || g.costly_edges());
    if (use_parallel && reopen) {
      throw std::invalid_argument(
          "weighted A*: threads > 1 needs a consistent heuristic (the parallel engine never "
          "reopens states), but '" +
          h.name() + "' is admissible and inconsistent");
    }
  }

  [[nodiscard]] double bound() const { return h.admissible() ? w : detail::kInfinity; }
  SearchResult solve_serial(const Problem& problem, const Termination& termination, SearchObserver* observer);

  const Graph& graph;
  const Heuristic& h;
  PlannerConfig config;
  double w = 1.0;
  bool reopen;
  detail::NodeTable nodes;
  IndexedHeap open;
  std::unique_ptr<GraphContext> ctx;
  std::vector<Edge> succ;
  bool use_parallel = false;
  std::unique_ptr<detail::ParallelSearch> parallel;
};

WeightedAStar::WeightedAStar(const Graph& graph, const Heuristic& h, const PlannerConfig& config)
    : impl_(std::make_unique<Impl>(graph, h, config)) {}
WeightedAStar::~WeightedAStar() = default;

std::string WeightedAStar::name() const {
  std::ostringstream os;
  if (impl_->w == 1.0) {
    os << "A*(" << impl_->h.name() << ")";
  } else {
    os << "wA*(w=" << impl_->w << ", " << impl_->h.name() << ")";
  }
  return os.str();
}

double WeightedAStar::suboptimality_bound() const { return impl_->bound(); }

std::uint32_t WeightedAStar::expansions_of(StateId s) const {
  if (impl_->use_parallel) return impl_->parallel ? impl_->parallel->anchor_expansions_of(s) : 0;
  const detail::NodeRecord* r = impl_->nodes.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}

SearchResult WeightedAStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(impl_->graph, problem)) return *bad;
  Impl& m = *impl_;
  if (m.use_parallel) {
    if (!m.parallel) {
      HeuristicLists lists;
      lists.anchor = &m.h;
      lists.inadmissible.assign(m.graph.representation_count(), {});
      m.parallel = std::make_unique<detail::ParallelSearch>(
          detail::ParallelSpec{&m.graph, std::move(lists), m.config, m.bound()});
    }
    return m.parallel->solve(problem, termination, observer());
  }
  SearchResult result = m.solve_serial(problem, termination, observer());
  result.seconds = detail::seconds_since(t0);
  result.queues.front().seconds = result.seconds;
  result.thread_stats.push_back(ThreadStats{result.expansions, result.seconds});
  return result;
}

SearchResult WeightedAStar::Impl::solve_serial(const Problem& problem, const Termination& termination,
                                               SearchObserver* observer) {
  const Goal& goal = *problem.goal;
  nodes.begin_search();
  open.clear();

  SearchResult result;
  result.bound = bound();
  QueueStats stats;
  stats.name = h.name();

  bool fresh = false;
  detail::NodeRecord& start = nodes.touch(problem.start, fresh);
  start.g = 0.0;
  const double hs = h.evaluate(problem.start);
  *nodes.h(problem.start) = hs;
  if (hs != detail::kInfinity) {
    open.push_or_update(problem.start, SearchKey{w * hs, hs});
    ++stats.insertions;
    if (observer != nullptr)
      observer->on_insert(QueueInsertEvent{0, graph.representation_of(problem.start), problem.start});
  }

  detail::TerminationCheck stop(termination, graph);
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  StateId found = StateId::invalid();
  SearchStatus status = SearchStatus::NoSolution;

  while (!open.empty()) {
    if (auto why = stop.should_stop(expansions)) {
      status = *why;
      break;
    }
    const StateId s = open.pop().id;
    detail::NodeRecord& rec = nodes.at(s);
    if (goal.contains(s)) {
      found = s;
      status = SearchStatus::Solved;
      break;
    }
    rec.flags |= detail::kClosedAnchor;
    ++expansions;
    detail::count_expansion(rec.expansions_anchor);
    if (observer != nullptr) observer->on_expand(s, 0);

    const double gs = rec.g;
    succ.clear();
    graph.successors(s, *ctx, succ);
    generated += succ.size();
    for (const Edge& e : succ) {
      detail::NodeRecord& r = nodes.touch(e.to, fresh);
      double* hv = nodes.h(e.to);
      if (fresh) *hv = h.evaluate(e.to);
      const double g_new = gs + e.cost;
      if (g_new >= r.g) continue;
      if ((r.flags & detail::kClosedAnchor) != 0) {
        if (!reopen) continue;
        r.flags = static_cast<std::uint8_t>(r.flags & ~detail::kClosedAnchor);
      }
      if (*hv == detail::kInfinity) continue;
      r.g = g_new;
      r.bp = s;
      r.bp_cost = e.cost;
      open.push_or_update(e.to, SearchKey{g_new + w * *hv, *hv});
      ++stats.insertions;
      if (observer != nullptr) observer->on_insert(QueueInsertEvent{0, graph.representation_of(e.to), e.to});
    }
  }

  stats.expansions = expansions;
  stats.generated = generated;
  result.expansions = expansions;
  result.generated = generated;
  result.status = status;
  if (status == SearchStatus::Solved) {
    detail::build_path(
        problem.start, found, graph.state_capacity(),
        [this](StateId s) {
          const detail::NodeRecord& r = nodes.at(s);
          return detail::PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = detail::stop_message(status, expansions);
  }
  result.queues.push_back(std::move(stats));
  return result;
}

}  // namespace mrmha
