#include "mrmha/engine/planners/weighted_astar.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mrmha/engine/planners/path_builder.h"
#include "mrmha/engine/planners/search_common.h"

namespace mrmha {

WeightedAStar::WeightedAStar(const Graph& graph, const Heuristic& h, WeightedAStarOptions options)
    : graph_(graph), h_(h), options_(options), reopen_(h.admissible() && !h.consistent()), ctx_(graph.make_context()) {
  detail::require_weight("weighted A*", "w", options_.w);
  detail::require_threads("weighted A*", options_.parallel.threads);
  use_parallel_ =
      options_.parallel.threads > 1 && (options_.parallel.mode == ParallelMode::Always || graph_.costly_edges());
  if (use_parallel_ && reopen_) {
    throw std::invalid_argument(
        "weighted A*: threads > 1 needs a consistent heuristic (the parallel engine never "
        "reopens states), but '" +
        h_.name() + "' is admissible and inconsistent");
  }
}

std::string WeightedAStar::name() const {
  std::ostringstream os;
  if (options_.w == 1.0) {
    os << "A*(" << h_.name() << ")";
  } else {
    os << "wA*(w=" << options_.w << ", " << h_.name() << ")";
  }
  return os.str();
}

double WeightedAStar::suboptimality_bound() const { return h_.admissible() ? options_.w : detail::kInfinity; }

std::uint32_t WeightedAStar::expansions_of(StateId s) const {
  if (use_parallel_) return parallel_ ? parallel_->anchor_expansions_of(s) : 0;
  const detail::NodeRecord* r = nodes_.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}

SearchResult WeightedAStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(graph_, problem)) return *bad;
  if (use_parallel_) {
    if (!parallel_) {
      detail::ParallelSpec spec;
      spec.graph = &graph_;
      spec.anchor = &h_;
      spec.lists.assign(graph_.representation_count(), {});
      spec.queues.push_back(detail::ParallelQueueSpec{0, 0, &h_, h_.name()});
      spec.rep_queues.assign(graph_.representation_count(), {});
      spec.w1 = options_.w;
      spec.w2 = 1.0;
      spec.threads = options_.parallel.threads;
      spec.edge_parallel = options_.parallel.edge_parallel;
      spec.bound = suboptimality_bound();
      parallel_ = std::make_unique<detail::ParallelSearch>(std::move(spec));
    }
    return parallel_->solve(problem, termination);
  }

  const double w = options_.w;
  const Goal& goal = *problem.goal;
  nodes_.begin_search();
  open_.clear();

  SearchResult result;
  result.bound = suboptimality_bound();
  QueueStats stats;
  stats.name = h_.name();

  bool fresh = false;
  detail::NodeRecord& start = nodes_.touch(problem.start, fresh);
  start.g = 0.0;
  const double hs = h_.evaluate(problem.start);
  *nodes_.h(problem.start) = hs;
  if (hs != detail::kInfinity) {
    open_.push_or_update(problem.start, SearchKey{w * hs, hs});
    ++stats.insertions;
  }

  detail::TerminationCheck stop(termination, graph_);
  std::uint64_t expansions = 0;
  std::uint64_t generated = 0;
  StateId found = StateId::invalid();
  SearchStatus status = SearchStatus::NoSolution;

  while (!open_.empty()) {
    if (auto why = stop.should_stop(expansions)) {
      status = *why;
      break;
    }
    const StateId s = open_.pop().id;
    detail::NodeRecord& rec = nodes_.at(s);
    if (goal.contains(s)) {
      found = s;
      status = SearchStatus::Solved;
      break;
    }
    rec.flags |= detail::kClosedAnchor;
    ++expansions;
    detail::count_expansion(rec.expansions_anchor);

    const double gs = rec.g;
    succ_.clear();
    graph_.successors(s, *ctx_, succ_);
    generated += succ_.size();
    for (const Edge& e : succ_) {
      detail::NodeRecord& r = nodes_.touch(e.to, fresh);
      double* hv = nodes_.h(e.to);
      if (fresh) *hv = h_.evaluate(e.to);
      const double g_new = gs + e.cost;
      if (g_new >= r.g) continue;
      if ((r.flags & detail::kClosedAnchor) != 0) {
        if (!reopen_) continue;
        r.flags = static_cast<std::uint8_t>(r.flags & ~detail::kClosedAnchor);
      }
      if (*hv == detail::kInfinity) continue;
      r.g = g_new;
      r.bp = s;
      r.bp_cost = e.cost;
      open_.push_or_update(e.to, SearchKey{g_new + w * *hv, *hv});
      ++stats.insertions;
    }
  }

  stats.expansions = expansions;
  stats.generated = generated;
  result.expansions = expansions;
  result.generated = generated;
  result.status = status;
  if (status == SearchStatus::Solved) {
    detail::build_path(
        problem.start, found, graph_.state_capacity(),
        [this](StateId s) {
          const detail::NodeRecord& r = nodes_.at(s);
          return detail::PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = detail::stop_message(status, expansions);
  }
  result.seconds = detail::seconds_since(t0);
  stats.seconds = result.seconds;
  result.queues.push_back(std::move(stats));
  result.thread_stats.push_back(ThreadStats{expansions, result.seconds});
  return result;
}

}  // namespace mrmha
