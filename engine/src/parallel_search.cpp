#include "mrmha/engine/detail/parallel_search.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "mrmha/engine/detail/mha_queues.h"
#include "mrmha/engine/detail/node_table.h"
#include "mrmha/engine/detail/path_builder.h"
#include "mrmha/engine/detail/search_common.h"

namespace mrmha::detail {
// The parallel engine's own types (a named namespace: Impl, a member of a
// class with linkage, holds them).
namespace parallel {

constexpr unsigned kBlockBits = 12;  // 4096 states per block
constexpr unsigned kDirBits = 10;    // 1024 blocks per directory, 1024 directories: 2^32 states
constexpr std::size_t kBlockSize = std::size_t{1} << kBlockBits;
constexpr std::size_t kDirSize = std::size_t{1} << kDirBits;
constexpr std::size_t kStripes = 1024;

/// Per-state data shared by all workers. g and flags are atomics because the
/// search lock reads them while a stripe holder may write; everything else is
/// written under the state's stripe lock before the state enters any queue.
struct PNode {
  std::atomic<double> g{kInfinity};
  double bp_cost = 0.0;  // cost of the edge bp -> this state, under the stripe lock
  StateId bp;
  std::uint32_t stamp = 0;
  std::atomic<std::uint8_t> flags{0};
  std::uint16_t expansions_anchor = 0;  // written under the search lock
  std::uint16_t expansions_inad = 0;    // written under the search lock
};

/// Three-level table of PNodes that grows without moving anything:
/// directories of 1024 blocks and blocks of 4096 states are allocated on first
/// touch and published with a CAS, so readers never lock and nothing is ever
/// reallocated under them. A planner costs 8 KiB until it touches states.
class ConcurrentNodeTable : private NonCopyable<ConcurrentNodeTable> {
 public:
  explicit ConcurrentNodeTable(std::size_t stride)
      : stride_(stride), dirs_(std::make_unique<std::atomic<Dir*>[]>(kDirSize)) {}
  ~ConcurrentNodeTable() {
    for (std::size_t d = 0; d < kDirSize; ++d) {
      Dir* dir = dirs_[d].load(std::memory_order_relaxed);
      if (dir == nullptr) continue;
      for (std::size_t b = 0; b < kDirSize; ++b) delete dir->blocks[b].load(std::memory_order_relaxed);
      delete dir;
    }
  }

  PNode& node(StateId s) { return block(s.value() >> kBlockBits).nodes[s.value() & (kBlockSize - 1)]; }
  double* h(StateId s) { return &block(s.value() >> kBlockBits).h[(s.value() & (kBlockSize - 1)) * stride_]; }
  [[nodiscard]] const PNode* find(StateId s, std::uint32_t stamp) const {
    if (!s.valid()) return nullptr;
    const std::size_t bi = s.value() >> kBlockBits;
    const Dir* dir = dirs_[bi >> kDirBits].load(std::memory_order_acquire);
    if (dir == nullptr) return nullptr;
    const Block* b = dir->blocks[bi & (kDirSize - 1)].load(std::memory_order_acquire);
    if (b == nullptr) return nullptr;
    const PNode& n = b->nodes[s.value() & (kBlockSize - 1)];
    return n.stamp == stamp ? &n : nullptr;
  }

 private:
  struct Block {
    explicit Block(std::size_t stride)
        : nodes(std::make_unique<PNode[]>(kBlockSize)), h(std::make_unique<double[]>(kBlockSize * stride)) {}
    std::unique_ptr<PNode[]> nodes;
    std::unique_ptr<double[]> h;
  };

  struct Dir {
    std::atomic<Block*> blocks[kDirSize] = {};
  };

  /// The entry `slot` of an array of atomic pointers, allocating it with
  /// `make` when empty; a thread that loses the CAS deletes its copy.
  template <class T, class Make>
  static T& publish(std::atomic<T*>& slot, Make make) {
    T* p = slot.load(std::memory_order_acquire);
    if (p != nullptr) return *p;
    std::unique_ptr<T> fresh = make();
    T* expected = nullptr;
    if (slot.compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel)) return *fresh.release();
    return *expected;
  }

  Block& block(std::size_t bi) {
    Dir& dir = publish(dirs_[bi >> kDirBits], [] { return std::make_unique<Dir>(); });
    return publish(dir.blocks[bi & (kDirSize - 1)], [this] { return std::make_unique<Block>(stride_); });
  }

  std::size_t stride_;
  std::unique_ptr<std::atomic<Dir*>[]> dirs_;
};

struct alignas(64) Stripe {
  std::mutex m;
};

struct InFlight {
  StateId s;
  double key0;
  std::size_t queue;
};

struct Work {
  StateId s;
  std::size_t queue = 0;
  RepresentationId rep = 0;
};

struct Improved {
  StateId s;
  double g;
  RepresentationId rep;
};

/// The process-wide arena for a given concurrency (capped at the machine's).
/// Arenas are shared and never destroyed: a TBB worker that served a
/// destroyed arena is measured here to take a few hundred milliseconds to
/// join a new one, which would make every fresh planner single-threaded for
/// its first searches. Searches in one arena are isolated from each other.
tbb::task_arena& shared_arena(unsigned threads) {
  static std::mutex mutex;
  static auto* arenas = new std::vector<std::pair<int, std::unique_ptr<tbb::task_arena>>>();  // never freed
  const int n = std::min(static_cast<int>(threads), tbb::info::default_concurrency());
  std::lock_guard<std::mutex> lk(mutex);
  for (auto& [c, a] : *arenas) {
    if (c == n) return *a;
  }
  arenas->emplace_back(n, std::make_unique<tbb::task_arena>(n));
  return *arenas->back().second;
}

}  // namespace parallel
using namespace parallel;  // NOLINT(google-build-using-namespace): this file's own types

struct ParallelSearch::Impl {
  explicit Impl(ParallelSpec s)
      : spec(std::move(s)),
        queues(*spec.graph, spec.lists, spec.config),
        nodes(queues.heuristics_per_state()),
        arena(shared_arena(spec.config.parallel.threads)),
        contexts([g = spec.graph] { return g->make_context(); }) {}

  ParallelSpec spec;
  MhaQueues queues;  // guarded by `open_mutex`
  ConcurrentNodeTable nodes;
  std::array<Stripe, kStripes> stripes;
  std::uint32_t stamp = 0;  // written before the workers start

  // Everything below is guarded by `open_mutex` (the search lock).
  std::mutex open_mutex;
  std::vector<char> busy;
  std::vector<InFlight> in_flight;
  std::uint64_t clock_calls = 0;
  std::uint64_t clock_stride = Termination::kClockStride;
  unsigned active_workers = 0;
  unsigned expanding_now = 0;
  unsigned peak = 0;
  bool done = false;
  SearchStatus status = SearchStatus::NoSolution;
  std::exception_ptr error;
  SearchResult* result = nullptr;
  const Goal* goal = nullptr;
  const Termination* term = nullptr;
  SearchObserver* observer = nullptr;
  tbb::task_group* group = nullptr;

  std::atomic<bool> stop_flag{false};  // mirror of `done` for lock-free checks
  tbb::task_arena& arena;
  tbb::enumerable_thread_specific<std::unique_ptr<GraphContext>> contexts;

  std::mutex& stripe(StateId s) { return stripes[s.value() % kStripes].m; }

  void finish_locked(SearchStatus st) {
    if (done) return;
    done = true;
    status = st;
    stop_flag.store(true, std::memory_order_release);
  }

  [[nodiscard]] double in_flight_min_locked() const {
    double m = kInfinity;
    for (const InFlight& f : in_flight) m = std::min(m, f.key0);
    return m;
  }

  void take_locked(std::size_t q, Work& w) {
    const StateId s = queues.top(q).id;
    PNode& n = nodes.node(s);
    const double* hv = nodes.h(s);
    const RepresentationId rep = spec.graph->representation_of(s);
    if (q == 0) {
      n.flags.fetch_or(kClosedAnchor);
      count_expansion(n.expansions_anchor);
    } else {
      n.flags.fetch_or(kClosedInad);
      count_expansion(n.expansions_inad);
    }
    queues.on_expanded(s, q, rep, hv, *result);
    if (observer != nullptr) observer->on_expand(s, q);
    in_flight.push_back(InFlight{s, n.g.load() + queues.w1() * hv[0], q});
    busy[q] = 1;
    ++expanding_now;
    peak = std::max(peak, expanding_now);
    w = Work{s, q, rep};
  }

  /// Reserves the next expansion for the calling worker, or returns false
  /// (nothing this worker may expand now, or the search is over).
  bool acquire_locked(Work& w) {
    if (done) return false;
    if (term->cancel_requested()) {
      finish_locked(SearchStatus::Cancelled);
      return false;
    }
    if (queues.expansions() >= term->expansion_budget()) {
      finish_locked(SearchStatus::ExpansionLimit);
      return false;
    }
    if (term->has_deadline() && clock_calls++ % clock_stride == 0 && Termination::Clock::now() >= term->deadline()) {
      finish_locked(SearchStatus::Timeout);
      return false;
    }
    if (queues.empty(0) && in_flight.empty()) {
      finish_locked(queues.best_goal().valid() ? SearchStatus::Solved : SearchStatus::NoSolution);
      return false;
    }
    const MhaQueues::Choice c = queues.choose(&busy, in_flight_min_locked());
    if (c.kind == MhaQueues::Choice::Kind::Solved) {
      finish_locked(SearchStatus::Solved);
      return false;
    }
    if (c.kind == MhaQueues::Choice::Kind::Wait) return false;
    take_locked(c.queue, w);
    return true;
  }

  [[nodiscard]] bool spare_work_locked() const {
    for (std::size_t q = 0; q < queues.size(); ++q) {
      if (busy[q] == 0 && !queues.empty(q)) return true;
    }
    return false;
  }

  /// Starts one more worker when a slot is free, every active worker is busy
  /// expanding, and some queue has work nobody is taking.
  void spawn_locked() {
    const unsigned most = spec.config.parallel.expansions_in_flight;
    const unsigned limit = most == 0 ? spec.config.parallel.threads : most;
    if (done || active_workers >= limit || active_workers > expanding_now || !spare_work_locked()) return;
    ++active_workers;
    group->run([this] { worker(); });
  }

  GraphContext& local_context() {
    auto& c = contexts.local();
    return *c;
  }

  void init_node_locked_stripe(PNode& r, double* hv, StateId s, RepresentationId rep) {
    r.g.store(kInfinity, std::memory_order_relaxed);
    r.bp = StateId::invalid();
    r.stamp = stamp;
    r.expansions_anchor = 0;
    r.expansions_inad = 0;
    std::uint8_t f = 0;
    hv[0] = spec.lists.anchor->evaluate(s);
    const auto& list = spec.lists.inadmissible[rep];
    for (std::size_t k = 0; k < list.size(); ++k) hv[1 + k] = list[k]->evaluate(s);
    if (hv[0] == kInfinity) f |= kDeadEnd;
    if (goal->contains(s)) f |= kGoal;
    r.flags.store(f, std::memory_order_relaxed);
  }

  void expand(const Work& w, std::vector<Edge>& succ, std::vector<Edge>& cand, std::vector<char>& valid,
              std::vector<Improved>& improved) {
    const auto t0 = std::chrono::steady_clock::now();
    double gs = kInfinity;
    {
      std::lock_guard<std::mutex> lk(stripe(w.s));
      gs = nodes.node(w.s).g.load();
    }
    succ.clear();
    const Graph& graph = *spec.graph;
    const std::size_t k = spec.config.parallel.edge_parallel ? graph.candidate_count(w.s) : 0;
    if (k > 0) {
      cand.assign(k, Edge{});
      valid.assign(k, 0);
      tbb::this_task_arena::isolate([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 1), [&](const tbb::blocked_range<std::size_t>& r) {
          GraphContext& ctx = local_context();
          for (std::size_t i = r.begin(); i != r.end(); ++i) {
            if (stop_flag.load(std::memory_order_acquire)) return;
            valid[i] = graph.evaluate_candidate(w.s, i, ctx, cand[i]) ? 1 : 0;
          }
        });
      });
      for (std::size_t i = 0; i < k; ++i) {
        if (valid[i] != 0) succ.push_back(cand[i]);
      }
    } else {
      graph.successors(w.s, local_context(), succ);
    }

    improved.clear();
    for (const Edge& e : succ) {
      const RepresentationId rep2 = graph.representation_of(e.to);
      std::lock_guard<std::mutex> lk(stripe(e.to));
      PNode& r = nodes.node(e.to);
      double* hv = nodes.h(e.to);
      if (r.stamp != stamp) init_node_locked_stripe(r, hv, e.to, rep2);
      if ((r.flags.load(std::memory_order_relaxed) & kDeadEnd) != 0) continue;
      const double g_new = gs + e.cost;
      if (g_new >= r.g.load(std::memory_order_relaxed)) continue;
      r.g.store(g_new, std::memory_order_release);
      r.bp = w.s;
      r.bp_cost = e.cost;
      improved.push_back(Improved{e.to, g_new, rep2});
    }
    const double dt = seconds_since(t0);

    std::lock_guard<std::mutex> lk(open_mutex);
    SearchResult& res = *result;
    res.generated += succ.size();
    res.queues[w.queue].generated += succ.size();
    for (const Edge& e : succ) ++res.representations[graph.representation_of(e.to)].generated;
    for (const Improved& imp : improved) {
      PNode& r = nodes.node(imp.s);
      if (r.g.load(std::memory_order_acquire) != imp.g) continue;  // a better g was found; its finder inserts it
      const std::uint8_t flags = r.flags.load(std::memory_order_acquire);
      if ((flags & kGoal) != 0) queues.offer_goal(imp.s, imp.g);
      queues.insert_successor(imp.s, imp.g, imp.rep, nodes.h(imp.s), (flags & kClosedAnchor) != 0,
                              (flags & kClosedInad) != 0, w.queue, imp.rep != w.rep, res, observer);
    }
    for (std::size_t i = 0; i < in_flight.size(); ++i) {
      if (in_flight[i].s == w.s && in_flight[i].queue == w.queue) {
        in_flight[i] = in_flight.back();
        in_flight.pop_back();
        break;
      }
    }
    busy[w.queue] = 0;
    --expanding_now;
    res.queues[w.queue].seconds += dt;
    const int slot = tbb::this_task_arena::current_thread_index();
    if (slot >= 0 && static_cast<std::size_t>(slot) < res.thread_stats.size()) {
      ++res.thread_stats[static_cast<std::size_t>(slot)].expansions;
      res.thread_stats[static_cast<std::size_t>(slot)].busy_seconds += dt;
    }
    spawn_locked();
  }

  /// Resets the search state for `problem` and inserts its start.
  void begin(const Problem& problem, const Termination& termination, SearchObserver* obs, SearchResult& res);

  void worker() {
    std::vector<Edge> succ;
    std::vector<Edge> cand;
    std::vector<char> valid;
    std::vector<Improved> improved;
    try {
      while (true) {
        Work w;
        {
          std::lock_guard<std::mutex> lk(open_mutex);
          if (!acquire_locked(w)) {
            --active_workers;
            return;
          }
          spawn_locked();
        }
        expand(w, succ, cand, valid, improved);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(open_mutex);
      if (!error) error = std::current_exception();
      finish_locked(SearchStatus::Cancelled);
      --active_workers;
    }
  }
};

ParallelSearch::ParallelSearch(ParallelSpec spec) : impl_(std::make_unique<Impl>(std::move(spec))) {}
ParallelSearch::~ParallelSearch() = default;

std::uint32_t ParallelSearch::anchor_expansions_of(StateId s) const {
  const PNode* n = impl_->nodes.find(s, impl_->stamp);
  return n == nullptr ? 0 : n->expansions_anchor;
}
std::uint32_t ParallelSearch::inadmissible_expansions_of(StateId s) const {
  const PNode* n = impl_->nodes.find(s, impl_->stamp);
  return n == nullptr ? 0 : n->expansions_inad;
}
const IndexedHeap& ParallelSearch::queue(std::size_t i) const { return impl_->queues.heap(i); }

void ParallelSearch::Impl::begin(const Problem& problem, const Termination& termination, SearchObserver* obs,
                                 SearchResult& res) {
  const Graph& graph = *spec.graph;
  queues.init_result(res, spec.bound);
  // The workers run in the arena's slots: that many threads, at most.
  res.threads_used = static_cast<unsigned>(std::max(1, arena.max_concurrency()));
  res.thread_stats.assign(res.threads_used, ThreadStats{});
  res.edge_parallel = spec.config.parallel.edge_parallel && graph.costly_edges();

  ++stamp;
  queues.reset();
  busy.assign(queues.size(), 0);
  in_flight.clear();
  clock_calls = 0;
  clock_stride = graph.costly_edges() ? 1 : Termination::kClockStride;
  active_workers = 0;
  expanding_now = 0;
  peak = 0;
  done = false;
  status = SearchStatus::NoSolution;
  error = nullptr;
  result = &res;
  goal = problem.goal;
  term = &termination;
  observer = obs;
  stop_flag.store(false);

  // The start state (no workers yet).
  const RepresentationId srep = graph.representation_of(problem.start);
  PNode& sn = nodes.node(problem.start);
  double* hs = nodes.h(problem.start);
  init_node_locked_stripe(sn, hs, problem.start, srep);
  sn.g.store(0.0);
  if ((sn.flags.load() & kGoal) != 0) queues.offer_goal(problem.start, 0.0);
  queues.insert_start(problem.start, srep, hs, observer);
}

SearchResult ParallelSearch::solve(const Problem& problem, const Termination& termination, SearchObserver* observer) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  SearchResult result;
  m.begin(problem, termination, observer, result);

  tbb::task_group group;
  m.group = &group;
  m.arena.execute([&] {
    tbb::this_task_arena::isolate([&] {
      {
        std::lock_guard<std::mutex> lk(m.open_mutex);
        m.active_workers = 1;
        group.run([&m] { m.worker(); });
      }
      group.wait();
    });
  });
  m.group = nullptr;
  m.observer = nullptr;
  if (m.error) std::rethrow_exception(m.error);

  result.status = m.status;
  result.peak_concurrency = m.peak;
  if (m.status == SearchStatus::Solved) {
    build_path(
        problem.start, m.queues.best_goal(), m.spec.graph->state_capacity(),
        [&m](StateId s) {
          const PNode& r = m.nodes.node(s);
          return PathLink{r.bp, r.bp_cost};
        },
        result);
  } else {
    result.message = stop_message(m.status, m.queues.expansions());
  }
  m.queues.close_result(result);
  m.result = nullptr;
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace mrmha::detail
