#include "mrmha/engine/planners/mr_mha_star.h"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mrmha/engine/detail/mha_queues.h"
#include "mrmha/engine/detail/node_table.h"
#include "mrmha/engine/detail/parallel_search.h"
#include "mrmha/engine/detail/path_builder.h"
#include "mrmha/engine/detail/search_common.h"

namespace mrmha {
namespace {

/// The configuration MR-MHA* runs with: validated, and for kind smha with
/// sharing always and round robin (what SMHA* is).
PlannerConfig mha_config(const Graph& graph, PlannerConfig c) {
  c.validate();
  if (c.kind == PlannerKind::Smha) {
    if (graph.representation_count() != 1) {
      throw std::invalid_argument("SMHA*: the graph has " + std::to_string(graph.representation_count()) +
                                  " representations; smha needs exactly one (use mrmha)");
    }
    c.sharing = SharingMode::Always;
    c.scheduler = QueueScheduler::RoundRobin;
  } else if (c.kind != PlannerKind::MrMha) {
    throw std::invalid_argument("MR-MHA*: planner kind '" + std::string(to_string(c.kind)) +
                                "' is not smha or mrmha (make_planner builds every kind)");
  }
  return c;
}

HeuristicLists checked(const Graph& graph, HeuristicLists lists) {
  if (lists.anchor == nullptr) throw std::invalid_argument("MR-MHA*: no anchor heuristic");
  if (!lists.anchor->consistent()) {
    throw std::invalid_argument("MR-MHA*: the anchor heuristic '" + lists.anchor->name() +
                                "' is not consistent; the w1*w2 bound needs a consistent anchor");
  }
  if (lists.inadmissible.size() != graph.representation_count()) {
    throw std::invalid_argument("MR-MHA*: heuristic lists name " + std::to_string(lists.inadmissible.size()) +
                                " representations but the graph has " + std::to_string(graph.representation_count()));
  }
  if (lists.inadmissible_count() == 0) {
    throw std::invalid_argument("MR-MHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  }
  return lists;
}

}  // namespace

struct MrMhaStar::Impl {
  Impl(const Graph& g, HeuristicLists l, const PlannerConfig& c)
      : graph(g),
        config(mha_config(g, c)),
        lists(checked(g, std::move(l))),
        queues(g, lists, config),
        nodes(queues.heuristics_per_state()),
        ctx(g.make_context()),
        use_parallel(config.parallel.threads > 1 &&
                     (config.parallel.mode == ParallelMode::Always || g.costly_edges())) {}

  void expand(StateId s, std::size_t q, const Goal& goal, SearchResult& result, SearchObserver* observer);
  void insert_start(StateId start, const Goal& goal, SearchObserver* observer);
  SearchResult solve_serial(const Problem& problem, const Termination& termination, SearchObserver* observer);

  const Graph& graph;
  PlannerConfig config;
  HeuristicLists lists;
  detail::MhaQueues queues;
  detail::NodeTable nodes;
  std::unique_ptr<GraphContext> ctx;
  std::vector<Edge> succ;
  bool use_parallel = false;
  std::unique_ptr<detail::ParallelSearch> parallel;
};

MrMhaStar::MrMhaStar(const Graph& graph, HeuristicLists lists, const PlannerConfig& config)
    : impl_(std::make_unique<Impl>(graph, std::move(lists), config)) {}
MrMhaStar::~MrMhaStar() = default;

std::string MrMhaStar::name() const {
  const PlannerConfig& c = impl_->config;
  std::ostringstream os;
  os << (impl_->graph.representation_count() > 1 ? "MR-MHA*" : "SMHA*") << "(w1=" << c.w1 << ", w2=" << c.w2
     << ", sharing=" << to_string(c.sharing) << ", scheduler=" << to_string(c.scheduler) << ")";
  return os.str();
}

double MrMhaStar::suboptimality_bound() const { return impl_->config.w1 * impl_->config.w2; }

std::size_t MrMhaStar::queue_count() const noexcept { return impl_->queues.size(); }
RepresentationId MrMhaStar::queue_representation(std::size_t i) const { return impl_->queues.info(i).rep; }
const IndexedHeap& MrMhaStar::queue(std::size_t i) const {
  if (impl_->use_parallel && impl_->parallel) return impl_->parallel->queue(i);
  return impl_->queues.heap(i);
}

std::uint32_t MrMhaStar::anchor_expansions_of(StateId s) const {
  if (impl_->use_parallel) return impl_->parallel ? impl_->parallel->anchor_expansions_of(s) : 0;
  const detail::NodeRecord* r = impl_->nodes.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}
std::uint32_t MrMhaStar::inadmissible_expansions_of(StateId s) const {
  if (impl_->use_parallel) return impl_->parallel ? impl_->parallel->inadmissible_expansions_of(s) : 0;
  const detail::NodeRecord* r = impl_->nodes.find(s);
  return r == nullptr ? 0 : r->expansions_inad;
}

void MrMhaStar::Impl::expand(StateId s, std::size_t q, const Goal& goal, SearchResult& result,
                             SearchObserver* observer) {
  const RepresentationId rep = graph.representation_of(s);
  detail::NodeRecord& rec = nodes.at(s);
  if (q == 0) {
    rec.flags |= detail::kClosedAnchor;
    detail::count_expansion(rec.expansions_anchor);
  } else {
    rec.flags |= detail::kClosedInad;
    detail::count_expansion(rec.expansions_inad);
  }
  queues.on_expanded(s, q, rep, nodes.h(s), result);
  if (observer != nullptr) observer->on_expand(s, q);

  const double gs = rec.g;
  succ.clear();
  graph.successors(s, *ctx, succ);
  result.generated += succ.size();
  result.queues[q].generated += succ.size();
  bool fresh = false;
  for (const Edge& e : succ) {
    detail::NodeRecord& r = nodes.touch(e.to, fresh);
    double* hv = nodes.h(e.to);
    const RepresentationId rep2 = graph.representation_of(e.to);
    if (fresh) {
      hv[0] = lists.anchor->evaluate(e.to);
      const auto& list = lists.inadmissible[rep2];
      for (std::size_t k = 0; k < list.size(); ++k) hv[1 + k] = list[k]->evaluate(e.to);
      if (hv[0] == detail::kInfinity) r.flags |= detail::kDeadEnd;
      if (goal.contains(e.to)) r.flags |= detail::kGoal;
    }
    ++result.representations[rep2].generated;
    if ((r.flags & detail::kDeadEnd) != 0) continue;
    const double g_new = gs + e.cost;
    if (g_new >= r.g) continue;
    r.g = g_new;
    r.bp = s;
    r.bp_cost = e.cost;
    if ((r.flags & detail::kGoal) != 0) queues.offer_goal(e.to, g_new);
    queues.insert_successor(e.to, g_new, rep2, hv, (r.flags & detail::kClosedAnchor) != 0,
                            (r.flags & detail::kClosedInad) != 0, q, rep2 != rep, result, observer);
  }
}

void MrMhaStar::Impl::insert_start(StateId start, const Goal& goal, SearchObserver* observer) {
  bool fresh = false;
  detail::NodeRecord& rec = nodes.touch(start, fresh);
  rec.g = 0.0;
  const RepresentationId srep = graph.representation_of(start);
  double* hs = nodes.h(start);
  hs[0] = lists.anchor->evaluate(start);
  for (std::size_t k = 0; k < lists.inadmissible[srep].size(); ++k)
    hs[1 + k] = lists.inadmissible[srep][k]->evaluate(start);
  if (goal.contains(start)) {
    rec.flags |= detail::kGoal;
    queues.offer_goal(start, 0.0);
  }
  queues.insert_start(start, srep, hs, observer);
}

SearchResult MrMhaStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(impl_->graph, problem)) return *bad;
  Impl& m = *impl_;
  if (m.use_parallel) {
    if (!m.parallel) {
      m.parallel = std::make_unique<detail::ParallelSearch>(
          detail::ParallelSpec{&m.graph, m.lists, m.config, suboptimality_bound()});
    }
    return m.parallel->solve(problem, termination, observer());
  }
  SearchResult result = m.solve_serial(problem, termination, observer());
  result.seconds = detail::seconds_since(t0);
  result.thread_stats.push_back(ThreadStats{result.expansions, result.seconds});
  return result;
}

SearchResult MrMhaStar::Impl::solve_serial(const Problem& problem, const Termination& termination,
                                           SearchObserver* observer) {
  SearchResult result;
  queues.init_result(result, config.w1 * config.w2);
  nodes.begin_search();
  queues.reset();
  const Goal& goal = *problem.goal;
  // Start: g = 0, into OPEN_0 and every queue of its representation (lines 20-26).
  insert_start(problem.start, goal, observer);

  detail::TerminationCheck stop(termination, graph);
  SearchStatus status = SearchStatus::NoSolution;
  while (true) {
    if (queues.empty(0)) {
      status = queues.best_goal().valid() ? SearchStatus::Solved : SearchStatus::NoSolution;
      break;
    }
    const detail::MhaQueues::Choice c = queues.choose(nullptr, detail::kInfinity);
    if (c.kind == detail::MhaQueues::Choice::Kind::Solved) {
      status = SearchStatus::Solved;
      break;
    }
    if (auto why = stop.should_stop(queues.expansions())) {
      status = *why;
      break;
    }
    const StateId s = queues.top(c.queue).id;
    const auto te = std::chrono::steady_clock::now();
    expand(s, c.queue, goal, result, observer);
    result.queues[c.queue].seconds += detail::seconds_since(te);
  }

  result.status = status;
  if (status == SearchStatus::Solved) {
    detail::build_path(
        problem.start, queues.best_goal(), graph.state_capacity(),
        [this](StateId s) {
          const detail::NodeRecord& r = nodes.at(s);
          return detail::PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = detail::stop_message(status, queues.expansions());
  }
  queues.close_result(result);
  return result;
}

}  // namespace mrmha
