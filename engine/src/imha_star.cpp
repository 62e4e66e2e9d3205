#include "mrmha/engine/planners/imha_star.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "mrmha/engine/detail/node_table.h"
#include "mrmha/engine/detail/path_builder.h"
#include "mrmha/engine/detail/search_common.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/problem.h"

namespace mrmha {

struct ImhaStar::Impl {
  struct Search {
    const Heuristic* h = nullptr;
    detail::NodeTable nodes;
    IndexedHeap open;
    double goal_g = detail::kInfinity;
    StateId goal;
  };

  Impl(const Graph& g, const PlannerConfig& c) : graph(g), config(c), ctx(g.make_context()) {}
  void expand(std::size_t i, StateId s, const Goal& goal, SearchResult& result, SearchObserver* observer);

  const Graph& graph;
  PlannerConfig config;
  std::vector<Search> searches;  // [0] = anchor
  std::unique_ptr<GraphContext> ctx;
  std::vector<Edge> succ;
};

ImhaStar::ImhaStar(const Graph& graph, const Heuristic& anchor, std::vector<const Heuristic*> inadmissible,
                   const PlannerConfig& config)
    : impl_(std::make_unique<Impl>(graph, config)) {
  config.validate();
  if (config.kind != PlannerKind::Imha) {
    throw std::invalid_argument("IMHA*: planner kind '" + std::string(to_string(config.kind)) +
                                "' is not imha (make_planner builds every kind)");
  }
  if (!anchor.consistent()) {
    throw std::invalid_argument("IMHA*: the anchor heuristic '" + anchor.name() +
                                "' is not consistent; the w1*w2 bound needs a consistent anchor");
  }
  if (inadmissible.empty())
    throw std::invalid_argument("IMHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  std::vector<Impl::Search>& searches = impl_->searches;
  searches.resize(1 + inadmissible.size());
  searches[0].h = &anchor;
  for (std::size_t i = 0; i < inadmissible.size(); ++i) {
    if (inadmissible[i] == nullptr) throw std::invalid_argument("IMHA*: null inadmissible heuristic");
    searches[1 + i].h = inadmissible[i];
  }
}

ImhaStar::~ImhaStar() = default;

double ImhaStar::suboptimality_bound() const { return impl_->config.w1 * impl_->config.w2; }

std::string ImhaStar::name() const {
  std::ostringstream os;
  os << "IMHA*(w1=" << impl_->config.w1 << ", w2=" << impl_->config.w2 << ")";
  return os.str();
}

std::uint32_t ImhaStar::expansions_of(std::size_t search, StateId s) const {
  const detail::NodeRecord* r = impl_->searches.at(search).nodes.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}

void ImhaStar::Impl::expand(std::size_t i, StateId s, const Goal& goal, SearchResult& result,
                            SearchObserver* observer) {
  Search& search = searches[i];
  QueueStats& stats = result.queues[i];
  search.open.erase(s);
  detail::NodeRecord& rec = search.nodes.at(s);
  rec.flags |= detail::kClosedAnchor;
  detail::count_expansion(rec.expansions_anchor);
  ++stats.expansions;
  ++result.expansions;
  if (observer != nullptr) observer->on_expand(s, i);
  const double gs = rec.g;
  succ.clear();
  graph.successors(s, *ctx, succ);
  result.generated += succ.size();
  stats.generated += succ.size();
  bool fresh = false;
  for (const Edge& e : succ) {
    detail::NodeRecord& r = search.nodes.touch(e.to, fresh);
    double* hv = search.nodes.h(e.to);
    if (fresh) {
      *hv = search.h->evaluate(e.to);
      if (goal.contains(e.to)) r.flags |= detail::kGoal;
    }
    const double g_new = gs + e.cost;
    if (g_new >= r.g || *hv == detail::kInfinity) continue;
    r.g = g_new;
    r.bp = s;
    r.bp_cost = e.cost;
    if ((r.flags & detail::kGoal) != 0 && g_new < search.goal_g) {
      search.goal_g = g_new;
      search.goal = e.to;
    }
    if ((r.flags & detail::kClosedAnchor) == 0) {
      search.open.push_or_update(e.to, SearchKey{g_new + config.w1 * *hv, *hv});
      ++stats.insertions;
      if (observer != nullptr) observer->on_insert(QueueInsertEvent{i, 0, e.to});
    }
  }
}

SearchResult ImhaStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(impl_->graph, problem)) return *bad;
  const Goal& goal = *problem.goal;
  Impl& m = *impl_;
  std::vector<Impl::Search>& searches = m.searches;
  SearchObserver* obs = observer();
  const double w1 = m.config.w1;
  const double w2 = m.config.w2;

  SearchResult result;
  result.bound = suboptimality_bound();
  result.queues.resize(searches.size());
  bool fresh = false;
  for (std::size_t i = 0; i < searches.size(); ++i) {
    Impl::Search& sr = searches[i];
    result.queues[i].name = (i == 0 ? "anchor:" : "") + sr.h->name();
    sr.nodes.begin_search();
    sr.open.clear();
    sr.goal_g = detail::kInfinity;
    sr.goal = StateId::invalid();
    detail::NodeRecord& st = sr.nodes.touch(problem.start, fresh);
    st.g = 0.0;
    const double h = sr.h->evaluate(problem.start);
    *sr.nodes.h(problem.start) = h;
    if (goal.contains(problem.start)) {
      st.flags |= detail::kGoal;
      sr.goal_g = 0.0;
      sr.goal = problem.start;
    }
    if (h != detail::kInfinity) {
      sr.open.push_or_update(problem.start, SearchKey{w1 * h, h});
      if (obs != nullptr) obs->on_insert(QueueInsertEvent{i, 0, problem.start});
    }
  }

  detail::TerminationCheck stop(termination, m.graph);
  SearchStatus status = SearchStatus::NoSolution;
  std::size_t winner = 0;
  const std::size_t n = searches.size() - 1;
  std::size_t i = 1;
  while (true) {
    Impl::Search& anchor = searches[0];
    if (anchor.open.empty()) {
      status = anchor.goal.valid() ? SearchStatus::Solved : SearchStatus::NoSolution;
      winner = 0;
      break;
    }
    Impl::Search& si = searches[i];
    std::size_t q = 0;
    if (!si.open.empty() && si.open.top().key.primary <= w2 * anchor.open.top().key.primary) q = i;
    Impl::Search& chosen = searches[q];
    if (chosen.goal_g <= chosen.open.top().key.primary) {
      status = SearchStatus::Solved;
      winner = q;
      break;
    }
    if (auto why = stop.should_stop(result.expansions)) {
      status = *why;
      break;
    }
    const auto te = std::chrono::steady_clock::now();
    m.expand(q, chosen.open.top().id, goal, result, obs);
    result.queues[q].seconds += detail::seconds_since(te);
    i = 1 + i % n;
  }

  result.status = status;
  if (status == SearchStatus::Solved) {
    Impl::Search& w = searches[winner];
    detail::build_path(
        problem.start, w.goal, m.graph.state_capacity(),
        [&w](StateId s) {
          const detail::NodeRecord& r = w.nodes.at(s);
          return detail::PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = detail::stop_message(status, result.expansions);
  }
  result.seconds = detail::seconds_since(t0);
  return result;
}

}  // namespace mrmha
