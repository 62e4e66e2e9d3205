#include "mrmha/engine/planners/mr_mha_star.h"

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "mrmha/engine/planners/path_builder.h"
#include "mrmha/engine/planners/search_common.h"

namespace mrmha {

std::string_view to_string(QueueScheduler s) noexcept {
  switch (s) {
    case QueueScheduler::RoundRobin: return "round_robin";
    case QueueScheduler::Thompson: return "dts";
  }
  return "unknown";
}

QueueScheduler parse_queue_scheduler(std::string_view s) {
  if (s == "round_robin") return QueueScheduler::RoundRobin;
  if (s == "dts") return QueueScheduler::Thompson;
  throw std::invalid_argument("unknown queue scheduler '" + std::string(s) + "' (expected round_robin or dts)");
}

namespace {

std::size_t max_list_size(const HeuristicLists& l) {
  std::size_t m = 0;
  for (const auto& v : l.inadmissible) m = std::max(m, v.size());
  return m;
}

}  // namespace

MrMhaStar::MrMhaStar(const Graph& graph, HeuristicLists lists, MrMhaOptions options)
    : graph_(graph),
      lists_(std::move(lists)),
      options_(options),
      nodes_(1 + max_list_size(lists_)),
      ctx_(graph.make_context()),
      rng_(options.seed) {
  detail::require_weight("MR-MHA*", "w1", options_.w1);
  detail::require_weight("MR-MHA*", "w2", options_.w2);
  validate(options_.dts);
  if (!(options_.on_demand_threshold >= 0.0 && options_.on_demand_threshold <= 1.0)) {
    throw std::invalid_argument("MR-MHA*: on_demand_threshold must lie in [0, 1], got " +
                                std::to_string(options_.on_demand_threshold));
  }
  if (lists_.anchor == nullptr) throw std::invalid_argument("MR-MHA*: no anchor heuristic");
  if (!lists_.anchor->consistent()) {
    throw std::invalid_argument("MR-MHA*: the anchor heuristic '" + lists_.anchor->name() +
                                "' is not consistent; the w1*w2 bound needs a consistent anchor");
  }
  if (lists_.inadmissible.size() != graph_.representation_count()) {
    throw std::invalid_argument("MR-MHA*: heuristic lists name " + std::to_string(lists_.inadmissible.size()) +
                                " representations but the graph has " + std::to_string(graph_.representation_count()));
  }
  if (lists_.inadmissible_count() == 0) {
    throw std::invalid_argument("MR-MHA*: no inadmissible heuristics (use weighted A* for the anchor alone)");
  }
  policy_ = make_sharing_policy(options_.sharing, options_.on_demand_threshold);

  queues_.push_back(QueueInfo{0, 0, lists_.anchor});
  rep_queues_.resize(lists_.inadmissible.size());
  for (std::size_t r = 0; r < lists_.inadmissible.size(); ++r) {
    for (std::size_t k = 0; k < lists_.inadmissible[r].size(); ++k) {
      const Heuristic* h = lists_.inadmissible[r][k];
      if (h == nullptr)
        throw std::invalid_argument("MR-MHA*: null heuristic in the list of representation " + std::to_string(r));
      rep_queues_[r].push_back(queues_.size());
      queues_.push_back(QueueInfo{static_cast<RepresentationId>(r), 1 + k, h});
    }
  }
  heaps_.resize(queues_.size());
  detail::require_threads("MR-MHA*", options_.parallel.threads);
  use_parallel_ =
      options_.parallel.threads > 1 && (options_.parallel.mode == ParallelMode::Always || graph_.costly_edges());
}

std::string MrMhaStar::name() const {
  std::ostringstream os;
  os << (graph_.representation_count() > 1 ? "MR-MHA*" : "SMHA*") << "(w1=" << options_.w1 << ", w2=" << options_.w2
     << ", sharing=" << to_string(options_.sharing) << ", scheduler=" << to_string(options_.scheduler) << ")";
  return os.str();
}

std::uint32_t MrMhaStar::anchor_expansions_of(StateId s) const {
  if (use_parallel_) return parallel_ ? parallel_->anchor_expansions_of(s) : 0;
  const detail::NodeRecord* r = nodes_.find(s);
  return r == nullptr ? 0 : r->expansions_anchor;
}
std::uint32_t MrMhaStar::inadmissible_expansions_of(StateId s) const {
  if (use_parallel_) return parallel_ ? parallel_->inadmissible_expansions_of(s) : 0;
  const detail::NodeRecord* r = nodes_.find(s);
  return r == nullptr ? 0 : r->expansions_inad;
}

std::size_t MrMhaStar::pick_queue() {
  const std::size_t n = heaps_.size() - 1;
  if (options_.scheduler == QueueScheduler::RoundRobin) {
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t q = 1 + (rr_next_ - 1 + t) % n;
      if (!heaps_[q].empty()) {
        rr_next_ = 1 + q % n;
        return q;
      }
    }
    return 0;
  }
  std::size_t best = 0;
  double best_draw = -1.0;
  for (std::size_t q = 1; q <= n; ++q) {
    if (heaps_[q].empty()) continue;
    const double d = beliefs_[q].sample(rng_);
    if (d > best_draw) {
      best_draw = d;
      best = q;
    }
  }
  return best;
}

void MrMhaStar::expand(StateId s, std::size_t q, const Goal& goal, SearchResult& result) {
  const RepresentationId rep = graph_.representation_of(s);
  heaps_[0].erase(s);
  for (const std::size_t j : rep_queues_[rep]) heaps_[j].erase(s);

  detail::NodeRecord& rec = nodes_.at(s);
  if (q == 0) {
    rec.flags |= detail::kClosedAnchor;
    detail::count_expansion(rec.expansions_anchor);
  } else {
    rec.flags |= detail::kClosedInad;
    detail::count_expansion(rec.expansions_inad);
    const double hq = nodes_.h(s)[queues_[q].slot];
    const double reward = hq < best_h_[q] ? 1.0 : 0.0;
    if (hq < best_h_[q]) best_h_[q] = hq;
    beliefs_[q].update(reward, options_.dts.window);
  }
  ++expansions_;
  QueueStats& qs = result.queues[q];
  ++qs.expansions;
  if (q != 0 && (qs.expansions % options_.belief_trace_stride == 1 || options_.belief_trace_stride == 1)) {
    qs.belief_trace.emplace_back(expansions_, beliefs_[q].mean());
  }
  ++result.representations[rep].expansions;

  const double gs = rec.g;
  const double w1 = options_.w1;
  const double w2 = options_.w2;
  succ_.clear();
  graph_.successors(s, *ctx_, succ_);
  result.generated += succ_.size();
  qs.generated += succ_.size();
  bool fresh = false;
  for (const Edge& e : succ_) {
    detail::NodeRecord& r = nodes_.touch(e.to, fresh);
    double* hv = nodes_.h(e.to);
    const RepresentationId rep2 = graph_.representation_of(e.to);
    if (fresh) {
      hv[0] = lists_.anchor->evaluate(e.to);
      const auto& list = lists_.inadmissible[rep2];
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
    if ((r.flags & detail::kGoal) != 0 && g_new < best_goal_g_) {
      best_goal_g_ = g_new;
      best_goal_ = e.to;
    }
    const double k0 = g_new + w1 * hv[0];
    if ((r.flags & detail::kClosedAnchor) == 0) {
      heaps_[0].push_or_update(e.to, SearchKey{k0, hv[0]});
      ++result.queues[0].insertions;
      if (observer_) observer_(QueueInsertEvent{0, rep2, e.to});
    }
    if ((r.flags & detail::kClosedInad) != 0) continue;
    for (const std::size_t j : rep_queues_[rep2]) {
      const double hj = hv[queues_[j].slot];
      if (hj == detail::kInfinity) continue;
      const double kj = g_new + w1 * hj;
      if (kj > w2 * k0) continue;
      if (!policy_->accepts(j, q, beliefs_, rep2 != rep, heaps_[j].empty())) {
        ++result.queues[j].skipped_by_sharing;
        continue;
      }
      heaps_[j].push_or_update(e.to, SearchKey{kj, hj});
      ++result.queues[j].insertions;
      if (observer_) observer_(QueueInsertEvent{j, queues_[j].rep, e.to});
    }
  }
}

SearchResult MrMhaStar::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = std::chrono::steady_clock::now();
  if (auto bad = detail::check_problem(graph_, problem)) return *bad;
  const Goal& goal = *problem.goal;
  if (use_parallel_) {
    if (!parallel_) {
      detail::ParallelSpec spec;
      spec.graph = &graph_;
      spec.anchor = lists_.anchor;
      spec.lists = lists_.inadmissible;
      for (std::size_t q = 0; q < queues_.size(); ++q) {
        spec.queues.push_back(detail::ParallelQueueSpec{queues_[q].rep, queues_[q].slot, queues_[q].h, queue_name(q)});
      }
      spec.rep_queues = rep_queues_;
      spec.w1 = options_.w1;
      spec.w2 = options_.w2;
      spec.policy = policy_.get();
      spec.thompson_scheduler = options_.scheduler == QueueScheduler::Thompson;
      spec.dts = options_.dts;
      spec.seed = options_.seed;
      spec.belief_trace_stride = options_.belief_trace_stride;
      spec.threads = options_.parallel.threads;
      spec.edge_parallel = options_.parallel.edge_parallel;
      spec.bound = suboptimality_bound();
      parallel_ = std::make_unique<detail::ParallelSearch>(std::move(spec));
    }
    return parallel_->solve(problem, termination);
  }

  SearchResult result;
  result.bound = suboptimality_bound();
  result.queues.resize(queues_.size());
  for (std::size_t q = 0; q < queues_.size(); ++q) {
    result.queues[q].name = queue_name(q);
    result.queues[q].representation = queues_[q].rep;
  }
  result.representations.resize(graph_.representation_count());
  for (std::size_t r = 0; r < result.representations.size(); ++r) {
    result.representations[r].name = graph_.representation_name(static_cast<RepresentationId>(r));
  }

  nodes_.begin_search();
  for (IndexedHeap& h : heaps_) h.clear();
  beliefs_.assign(queues_.size(), DtsBelief(options_.dts.alpha0, options_.dts.beta0));
  best_h_.assign(queues_.size(), detail::kInfinity);
  rng_.seed(options_.seed);
  rr_next_ = 1;
  best_goal_g_ = detail::kInfinity;
  best_goal_ = StateId::invalid();
  expansions_ = 0;

  // Start: g = 0, into OPEN_0 and every queue of its representation (lines 20-26).
  bool fresh = false;
  detail::NodeRecord& start = nodes_.touch(problem.start, fresh);
  start.g = 0.0;
  const RepresentationId srep = graph_.representation_of(problem.start);
  double* hs = nodes_.h(problem.start);
  hs[0] = lists_.anchor->evaluate(problem.start);
  for (std::size_t k = 0; k < lists_.inadmissible[srep].size(); ++k)
    hs[1 + k] = lists_.inadmissible[srep][k]->evaluate(problem.start);
  if (goal.contains(problem.start)) {
    start.flags |= detail::kGoal;
    best_goal_g_ = 0.0;
    best_goal_ = problem.start;
  }
  if (hs[0] != detail::kInfinity) {
    heaps_[0].push_or_update(problem.start, SearchKey{options_.w1 * hs[0], hs[0]});
    for (const std::size_t j : rep_queues_[srep]) {
      const double hj = hs[queues_[j].slot];
      if (hj != detail::kInfinity) heaps_[j].push_or_update(problem.start, SearchKey{options_.w1 * hj, hj});
    }
  }

  detail::TerminationCheck stop(termination, graph_);
  SearchStatus status = SearchStatus::NoSolution;
  while (true) {
    if (heaps_[0].empty()) {
      status = best_goal_.valid() ? SearchStatus::Solved : SearchStatus::NoSolution;
      break;
    }
    const std::size_t picked = pick_queue();
    const double anchor_min = heaps_[0].top().key.primary;
    std::size_t q = 0;
    if (picked != 0 && heaps_[picked].top().key.primary <= options_.w2 * anchor_min) q = picked;
    // A picked queue whose best key fails the w2 test made no progress this
    // turn: a failure for its belief (otherwise a queue stuck above the bound
    // keeps a high belief forever and, with Sharing-on-Demand, refuses the
    // anchor's states that would free it).
    if (picked != 0 && q == 0) beliefs_[picked].update(0.0, options_.dts.window);
    if (best_goal_g_ <= heaps_[q].top().key.primary) {
      status = SearchStatus::Solved;
      break;
    }
    if (auto why = stop.should_stop(expansions_)) {
      status = *why;
      break;
    }
    const StateId s = heaps_[q].top().id;
    const auto te = std::chrono::steady_clock::now();
    expand(s, q, goal, result);
    result.queues[q].seconds += detail::seconds_since(te);
  }

  result.expansions = expansions_;
  result.status = status;
  if (status == SearchStatus::Solved) {
    detail::build_path(
        problem.start, best_goal_, graph_.state_capacity(),
        [this](StateId s) {
          const detail::NodeRecord& r = nodes_.at(s);
          return detail::PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = detail::stop_message(status, expansions_);
  }
  for (std::size_t q = 1; q < queues_.size(); ++q) {
    if (result.queues[q].expansions > 0) result.queues[q].belief_trace.emplace_back(expansions_, beliefs_[q].mean());
  }
  result.seconds = detail::seconds_since(t0);
  result.thread_stats.push_back(ThreadStats{expansions_, result.seconds});
  return result;
}

std::string MrMhaStar::queue_name(std::size_t q) const {
  return q == 0 ? "anchor:" + queues_[q].h->name()
                : graph_.representation_name(queues_[q].rep) + "/" + queues_[q].h->name();
}

std::unique_ptr<MrMhaStar> make_smha_star(const Graph& graph, const Heuristic& anchor,
                                          std::vector<const Heuristic*> inadmissible, double w1, double w2,
                                          unsigned threads) {
  if (graph.representation_count() != 1) {
    throw std::invalid_argument("SMHA*: the graph has " + std::to_string(graph.representation_count()) +
                                " representations; SMHA* needs exactly one (use MrMhaStar)");
  }
  MrMhaOptions o;
  o.w1 = w1;
  o.w2 = w2;
  o.sharing = SharingMode::Always;
  o.scheduler = QueueScheduler::RoundRobin;
  o.parallel.threads = threads;
  return std::make_unique<MrMhaStar>(graph, HeuristicLists::single(anchor, std::move(inadmissible)), o);
}

}  // namespace mrmha
