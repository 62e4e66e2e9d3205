#include "mrmha/engine/planners/imha_star.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "mrmha/engine/planners/path_builder.h"
#include "mrmha/engine/planners/search_common.h"
#include "mrmha/engine/problem.h"

namespace mrmha {

ImhaStar::ImhaStar(const Graph& graph, const Heuristic& anchor, std::vector<const Heuristic*> inadmissible,
                   ImhaOptions options)
    : graph_(graph), options_(options), ctx_(graph.make_context()) {
  detail::require_weight("IMHA*", "w1", options_.w1);
  detail::require_weight("IMHA*", "w2", options_.w2);
  if (!anchor.consistent()) {
    throw std::invalid_argument("IMHA*: the anchor heuristic '" + anchor.name() +
                                "' is not consistent; the w1*w2 bound needs a consistent anchor");
  }
  if (inadmissible.empty())
    throw std::invalid_argument("IMHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  searches_.resize(1 + inadmissible.size());
  searches_[0].h = &anchor;
  for (std::size_t i = 0; i < inadmissible.size(); ++i) {
    if (inadmissible[i] == nullptr) throw std::invalid_argument("IMHA*: null inadmissible heuristic");
    searches_[1 + i].h = inadmissible[i];
  }
}

std::string ImhaStar::name() const {
  std::ostringstream os;
  os << "IMHA*(w1=" << options_.w1 << ", w2=" << options_.w2 << ")";
  return os.str();
}

std::uint32_t ImhaStar::expansions_of(std::size_t search, StateId s) const {
  const detail::NodeRecord* r = searches_.at(search).nodes.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}

void ImhaStar::expand(Search& search, StateId s, const Goal& goal, SearchResult& result, QueueStats& stats) {
  search.open.erase(s);
  detail::NodeRecord& rec = search.nodes.at(s);
  rec.flags |= detail::kClosedAnchor;
  detail::count_expansion(rec.expansions_anchor);
  ++stats.expansions;
  ++result.expansions;
  const double gs = rec.g;
  succ_.clear();
  graph_.successors(s, *ctx_, succ_);
  result.generated += succ_.size();
  stats.generated += succ_.size();
  bool fresh = false;
  for (const Edge& e : succ_) {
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
      search.open.push_or_update(e.to, SearchKey{g_new + options_.w1 * *hv, *hv});
      ++stats.insertions;
    }
  }
}

SearchResult ImhaStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(graph_, problem)) return *bad;
  const Goal& goal = *problem.goal;

  SearchResult result;
  result.bound = suboptimality_bound();
  result.queues.resize(searches_.size());
  bool fresh = false;
  for (std::size_t i = 0; i < searches_.size(); ++i) {
    Search& sr = searches_[i];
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
    if (h != detail::kInfinity) sr.open.push_or_update(problem.start, SearchKey{options_.w1 * h, h});
  }

  detail::TerminationCheck stop(termination, graph_);
  SearchStatus status = SearchStatus::NoSolution;
  std::size_t winner = 0;
  const std::size_t n = searches_.size() - 1;
  std::size_t i = 1;
  while (true) {
    Search& anchor = searches_[0];
    if (anchor.open.empty()) {
      status = anchor.goal.valid() ? SearchStatus::Solved : SearchStatus::NoSolution;
      winner = 0;
      break;
    }
    Search& si = searches_[i];
    std::size_t q = 0;
    if (!si.open.empty() && si.open.top().key.primary <= options_.w2 * anchor.open.top().key.primary) q = i;
    Search& chosen = searches_[q];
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
    expand(chosen, chosen.open.top().id, goal, result, result.queues[q]);
    result.queues[q].seconds += detail::seconds_since(te);
    i = 1 + i % n;
  }

  result.status = status;
  if (status == SearchStatus::Solved) {
    Search& w = searches_[winner];
    detail::build_path(
        problem.start, w.goal, graph_.state_capacity(),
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
