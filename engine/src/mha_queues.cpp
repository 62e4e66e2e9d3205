#include "mrmha/engine/detail/mha_queues.h"

#include <stdexcept>

namespace mrmha::detail {

MhaQueues::MhaQueues(const Graph& graph, const HeuristicLists& lists, const PlannerConfig& config)
    : graph_(graph),
      single_queue_(config.kind == PlannerKind::AStar || config.kind == PlannerKind::WeightedAStar),
      w1_(single_queue_ ? (config.kind == PlannerKind::AStar ? 1.0 : config.w) : config.w1),
      w2_(single_queue_ ? 1.0 : config.w2),
      thompson_(!single_queue_ && config.scheduler == QueueScheduler::Thompson),
      window_(config.dts.window),
      dts_(config.dts),
      seed_(config.seed),
      trace_stride_(config.belief_trace_stride),
      policy_(make_sharing_policy(single_queue_ ? SharingMode::Always : config.sharing, config.on_demand_threshold)),
      rng_(config.seed) {
  if (lists.anchor == nullptr) throw std::invalid_argument("MHA* queues: no anchor heuristic");
  queues_.push_back(QueueInfo{0, 0, lists.anchor});
  rep_queues_.resize(lists.inadmissible.size());
  for (std::size_t r = 0; r < lists.inadmissible.size() && !single_queue_; ++r) {
    stride_ = std::max(stride_, 1 + lists.inadmissible[r].size());
    for (std::size_t k = 0; k < lists.inadmissible[r].size(); ++k) {
      const Heuristic* h = lists.inadmissible[r][k];
      if (h == nullptr)
        throw std::invalid_argument("MR-MHA*: null heuristic in the list of representation " + std::to_string(r));
      rep_queues_[r].push_back(queues_.size());
      queues_.push_back(QueueInfo{static_cast<RepresentationId>(r), 1 + k, h});
    }
  }
  heaps_.resize(queues_.size());
}

void MhaQueues::reset() {
  for (IndexedHeap& h : heaps_) h.clear();
  beliefs_.assign(queues_.size(), DtsBelief(dts_.alpha0, dts_.beta0));
  best_h_.assign(queues_.size(), kInfinity);
  rng_.seed(seed_);
  rr_next_ = 1;
  best_goal_g_ = kInfinity;
  best_goal_ = StateId::invalid();
  expansions_ = 0;
}

std::string MhaQueues::queue_name(std::size_t q) const {
  if (single_queue_) return queues_[q].h->name();
  return q == 0 ? "anchor:" + queues_[q].h->name()
                : graph_.representation_name(queues_[q].rep) + "/" + queues_[q].h->name();
}

void MhaQueues::init_result(SearchResult& result, double bound) const {
  result.bound = bound;
  result.queues.resize(queues_.size());
  for (std::size_t q = 0; q < queues_.size(); ++q) {
    result.queues[q].name = queue_name(q);
    result.queues[q].representation = queues_[q].rep;
  }
  result.representations.resize(graph_.representation_count());
  for (std::size_t r = 0; r < result.representations.size(); ++r) {
    result.representations[r].name = graph_.representation_name(static_cast<RepresentationId>(r));
  }
}

void MhaQueues::close_result(SearchResult& result) const {
  result.expansions = expansions_;
  for (std::size_t q = 1; q < queues_.size(); ++q) {
    if (result.queues[q].expansions > 0) result.queues[q].belief_trace.emplace_back(expansions_, beliefs_[q].mean());
  }
}

void MhaQueues::insert_start(StateId s, RepresentationId rep, const double* hv, SearchObserver* observer) {
  if (hv[0] == kInfinity) return;
  heaps_[0].push_or_update(s, SearchKey{w1_ * hv[0], hv[0]});
  if (observer != nullptr) observer->on_insert(QueueInsertEvent{0, rep, s});
  for (const std::size_t j : rep_queues_[rep]) {
    const double hj = hv[queues_[j].slot];
    if (hj == kInfinity) continue;
    heaps_[j].push_or_update(s, SearchKey{w1_ * hj, hj});
    if (observer != nullptr) observer->on_insert(QueueInsertEvent{j, queues_[j].rep, s});
  }
}

}  // namespace mrmha::detail
