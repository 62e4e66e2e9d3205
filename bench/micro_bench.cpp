// bench_micro: the two data structures every planner leans on, in isolation.
//
//  * IndexedHeap (open_lists/indexed_heap.h): push, pop, decrease-key
//    (push_or_update of a member with a smaller key) and erase, on heaps of
//    1k .. 1M states with seeded random keys and ids in random order.
//  * StateRegistry (state_registry.h): insert and lookup of packed lattice
//    states std::array<int32_t, 3> (x, y, heading) with a mixing hash.
//  * The thread-safe registry (concurrent_state_registry.h: one shared_mutex)
//    against a TBB-container design, on the footstep graph's pattern: each
//    "expansion" reads one state and interns 8 successors, 70 % of them known;
//    1 and 2 threads on one registry, 400 iterations of 256 expansions per
//    thread (a fixed amount of work, so the registry ends the same size in
//    every run), real time (BM_ConcurrentRegistry_*).
//
// Each benchmark times one batch of N operations per iteration; the heap or
// registry is rebuilt for the next batch with the timer paused. The
// items_per_second counter is operations per second (interns + gets).
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <random>
#include <stdexcept>
#include <vector>

#include <benchmark/benchmark.h>

#include "mrmha/engine/concurrent_state_registry.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/state_registry.h"

#include "registry/tbb_state_registry.h"

namespace {

using mrmha::IndexedHeap;
using mrmha::SearchKey;
using mrmha::StateId;

constexpr std::uint64_t kSeed = 20240611;

/// N states in random order, each with a random key (f in [0, 1e4), tie-breaker h in [0, 1e3)).
struct HeapInput {
  std::vector<StateId> ids;
  std::vector<SearchKey> keys;     // keys[i] belongs to ids[i]
  std::vector<SearchKey> smaller;  // a strictly smaller key for ids[i] (decrease-key)
  std::vector<StateId> erase_order;
};

HeapInput make_heap_input(std::size_t n) {
  std::mt19937_64 rng(kSeed + n);
  std::uniform_real_distribution<double> f(0.0, 1e4);
  std::uniform_real_distribution<double> h(0.0, 1e3);
  std::uniform_real_distribution<double> frac(0.05, 0.95);
  HeapInput in;
  in.ids.resize(n);
  for (std::size_t i = 0; i < n; ++i) in.ids[i] = StateId{static_cast<StateId::value_type>(i)};
  std::shuffle(in.ids.begin(), in.ids.end(), rng);
  in.keys.resize(n);
  in.smaller.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    in.keys[i] = SearchKey{f(rng), h(rng)};
    in.smaller[i] = SearchKey{in.keys[i].primary * frac(rng), in.keys[i].secondary};
  }
  in.erase_order = in.ids;
  std::shuffle(in.erase_order.begin(), in.erase_order.end(), rng);
  return in;
}

void fill(IndexedHeap& heap, const HeapInput& in) {
  heap.clear();
  for (std::size_t i = 0; i < in.ids.size(); ++i) heap.push_or_update(in.ids[i], in.keys[i]);
}

void set_items(benchmark::State& state, std::size_t n) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

/// The shape of every IndexedHeap benchmark (the fixture): a heap over N random
/// states; per iteration `setup` untimed, then `body` timed.
template <class Setup, class Body>
void heap_benchmark(benchmark::State& state, Setup setup, Body body) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const HeapInput in = make_heap_input(n);
  IndexedHeap heap;
  heap.reserve_ids(n);
  for (auto _ : state) {
    state.PauseTiming();
    setup(heap, in);
    state.ResumeTiming();
    body(heap, in);
    benchmark::ClobberMemory();
  }
  set_items(state, n);
}

void BM_IndexedHeap_Push(benchmark::State& state) {
  heap_benchmark(
      state, [](IndexedHeap& heap, const HeapInput&) { heap.clear(); },
      [](IndexedHeap& heap, const HeapInput& in) {
        for (std::size_t i = 0; i < in.ids.size(); ++i) heap.push_or_update(in.ids[i], in.keys[i]);
        benchmark::DoNotOptimize(heap.top());
      });
}

void BM_IndexedHeap_Pop(benchmark::State& state) {
  heap_benchmark(state, fill, [](IndexedHeap& heap, const HeapInput&) {
    while (!heap.empty()) {
      const IndexedHeap::Entry e = heap.pop();
      benchmark::DoNotOptimize(e);
    }
  });
}

void BM_IndexedHeap_DecreaseKey(benchmark::State& state) {
  // Every member once, in the (random) insertion order, to a smaller key.
  heap_benchmark(state, fill, [](IndexedHeap& heap, const HeapInput& in) {
    for (std::size_t i = 0; i < in.ids.size(); ++i) heap.push_or_update(in.ids[i], in.smaller[i]);
    benchmark::DoNotOptimize(heap.top());
  });
}

void BM_IndexedHeap_Erase(benchmark::State& state) {
  heap_benchmark(state, fill, [](IndexedHeap& heap, const HeapInput& in) {
    for (const StateId id : in.erase_order) benchmark::DoNotOptimize(heap.erase(id));
  });
}

// --- StateRegistry ---

using Packed = std::array<std::int32_t, 3>;

/// SplitMix64's finaliser over (x, y) packed into 64 bits, then the heading
/// mixed in: every input bit reaches every output bit.
struct PackedHash {
  static std::uint64_t mix(std::uint64_t z) noexcept {
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  std::size_t operator()(const Packed& s) const noexcept {
    const std::uint64_t xy =
        (std::uint64_t{static_cast<std::uint32_t>(s[0])} << 32U) | std::uint64_t{static_cast<std::uint32_t>(s[1])};
    return static_cast<std::size_t>(mix(mix(xy) ^ std::uint64_t{static_cast<std::uint32_t>(s[2])}));
  }
};

using Registry = mrmha::StateRegistry<Packed, PackedHash>;

/// N distinct lattice states (x, y, heading in 0..15) of a square box around
/// the origin, in random order, and the same states in another random order
/// for the lookups.
struct RegistryInput {
  std::vector<Packed> insert_order;
  std::vector<Packed> lookup_order;
  std::vector<Packed> missing;  // states never inserted (heading 16..31)
};

RegistryInput make_registry_input(std::size_t n) {
  constexpr std::int32_t kHeadings = 16;
  const std::size_t cells = (n + kHeadings - 1) / kHeadings;
  auto side = static_cast<std::int32_t>(std::ceil(std::sqrt(static_cast<double>(cells))));
  RegistryInput in;
  in.insert_order.reserve(n);
  for (std::int32_t y = 0; y < side && in.insert_order.size() < n; ++y) {
    for (std::int32_t x = 0; x < side && in.insert_order.size() < n; ++x) {
      for (std::int32_t t = 0; t < kHeadings && in.insert_order.size() < n; ++t) {
        in.insert_order.push_back(Packed{x - side / 2, y - side / 2, t});
      }
    }
  }
  std::mt19937_64 rng(kSeed + n);
  std::shuffle(in.insert_order.begin(), in.insert_order.end(), rng);
  in.lookup_order = in.insert_order;
  std::shuffle(in.lookup_order.begin(), in.lookup_order.end(), rng);
  in.missing = in.lookup_order;
  for (Packed& p : in.missing) p[2] += kHeadings;
  return in;
}

void BM_StateRegistry_Insert(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RegistryInput in = make_registry_input(n);
  for (auto _ : state) {
    // Construction (a 16-slot table) is part of the measured cost, as is every
    // rehash while the registry grows from empty to n states.
    Registry reg;
    for (const Packed& p : in.insert_order) benchmark::DoNotOptimize(reg.insert(p));
    benchmark::DoNotOptimize(reg.size());
    state.PauseTiming();
    {
      Registry dead = std::move(reg);  // free the tables outside the timed region
    }
    state.ResumeTiming();
  }
  set_items(state, n);
}

void BM_StateRegistry_Lookup(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RegistryInput in = make_registry_input(n);
  Registry reg;
  for (const Packed& p : in.insert_order) static_cast<void>(reg.insert(p));
  for (auto _ : state) {
    for (const Packed& p : in.lookup_order) benchmark::DoNotOptimize(reg.find(p));
  }
  set_items(state, n);
}

void BM_StateRegistry_LookupMiss(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const RegistryInput in = make_registry_input(n);
  Registry reg;
  for (const Packed& p : in.insert_order) static_cast<void>(reg.insert(p));
  for (auto _ : state) {
    for (const Packed& p : in.missing) benchmark::DoNotOptimize(reg.find(p));
  }
  set_items(state, n);
}

// --- Thread-safe registries ---

// The TBB design (bench/registry/tbb_state_registry.h) against the engine's (one shared_mutex).

constexpr std::uint64_t kKnownStates = 1 << 16;  // registered before the timing; the hits are among them
constexpr int kSuccessors = 8;                   // interns per expansion
constexpr std::uint64_t kHitPercent = 70;
constexpr int kExpansionsPerIteration = 256;

/// SplitMix64: a cheap, seeded stream of 64-bit numbers.
struct SplitMix {
  std::uint64_t x;
  std::uint64_t next() noexcept { return PackedHash::mix(x += 0x9E3779B97F4A7C15ULL); }
};

/// Distinct lattice states for distinct k.
Packed key_of(std::uint64_t k) {
  return Packed{static_cast<std::int32_t>(k & 0xFFFFFU), static_cast<std::int32_t>(k >> 20U) - 2048,
                static_cast<std::int32_t>(k % 16)};
}

template <class Registry>
void BM_ConcurrentRegistry(benchmark::State& state) {
  static Registry* reg = nullptr;  // one registry shared by the benchmark's threads
  if (state.thread_index() == 0) {
    reg = new Registry();
    for (std::uint64_t k = 0; k < kKnownStates; ++k) benchmark::DoNotOptimize(reg->intern(key_of(k)));
  }
  // (Google Benchmark starts the threads' loops together, after the setup above.)
  SplitMix rng{kSeed + static_cast<std::uint64_t>(state.thread_index())};
  const auto stride = static_cast<std::uint64_t>(state.threads());
  std::uint64_t fresh = kKnownStates + static_cast<std::uint64_t>(state.thread_index());  // this thread's new states
  for (auto _ : state) {
    for (int e = 0; e < kExpansionsPerIteration; ++e) {
      benchmark::DoNotOptimize(reg->get(StateId{static_cast<std::uint32_t>(rng.next() % kKnownStates)}));
      for (int i = 0; i < kSuccessors; ++i) {
        std::uint64_t k = fresh;
        if (rng.next() % 100 < kHitPercent) {
          k = rng.next() % kKnownStates;
        } else {
          fresh += stride;
        }
        benchmark::DoNotOptimize(reg->intern(key_of(k)));
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kExpansionsPerIteration * (1 + kSuccessors));
  if (state.thread_index() == 0) {  // after the loops' common end
    delete reg;
    reg = nullptr;
  }
}

void BM_ConcurrentRegistry_SharedMutex(benchmark::State& state) {  // the kept design
  BM_ConcurrentRegistry<mrmha::ConcurrentStateRegistry<Packed, PackedHash>>(state);
}
void BM_ConcurrentRegistry_Tbb(benchmark::State& state) {
  BM_ConcurrentRegistry<mrmha::bench::TbbStateRegistry<Packed, PackedHash>>(state);
}

void sizes(benchmark::internal::Benchmark* b) { b->RangeMultiplier(4)->Range(1 << 10, 1 << 20); }

}  // namespace

BENCHMARK(BM_IndexedHeap_Push)->Apply(sizes);
BENCHMARK(BM_IndexedHeap_Pop)->Apply(sizes);
BENCHMARK(BM_IndexedHeap_DecreaseKey)->Apply(sizes);
BENCHMARK(BM_IndexedHeap_Erase)->Apply(sizes);
BENCHMARK(BM_StateRegistry_Insert)->Apply(sizes);
BENCHMARK(BM_StateRegistry_Lookup)->Apply(sizes);
BENCHMARK(BM_StateRegistry_LookupMiss)->Apply(sizes);
BENCHMARK(BM_ConcurrentRegistry_Tbb)->Threads(1)->Threads(2)->Iterations(400)->UseRealTime();
BENCHMARK(BM_ConcurrentRegistry_SharedMutex)->Threads(1)->Threads(2)->Iterations(400)->UseRealTime();

BENCHMARK_MAIN();
