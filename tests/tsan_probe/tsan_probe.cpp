// TSan probe for the instrumented libtbb: race-free use of task_arena + task_group + parallel_for
// (+ parallel_reduce, an atomic and a mutex). Built with TSAN_PROBE_PLANT_RACE=1 it adds one
// unsynchronised shared counter, which TSan must report. Prints which libtbb is mapped at run time.
#include <dlfcn.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>
#include <oneapi/tbb/version.h>

#ifndef TSAN_PROBE_PLANT_RACE
#define TSAN_PROBE_PLANT_RACE 0
#endif

namespace {

constexpr int kArenaThreads = 4;  // more than the cores of a small CI machine: oversubscribed
constexpr std::size_t kN = 1 << 14;
constexpr int kMixSteps = 256;  // enough work per round that all arena threads join in

long planted_counter = 0;  // only touched when the race is planted

// Pure per-element work, long enough that several threads take part in every parallel_for.
long mix(std::uint64_t x) {
  for (int k = 0; k < kMixSteps; ++k) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
  }
  return static_cast<long>(x & 0xffff);
}

unsigned run_round(tbb::task_arena& arena, int round) {
  std::vector<long> data(kN);
  std::atomic<unsigned> fill_threads{0};  // bit i: arena slot i ran a fill chunk
  std::atomic<long> atomic_sum{0};
  std::mutex mutex;
  long locked_sum = 0;
  long reduced = 0;

  arena.execute([&] {
    tbb::task_group group;
    // Task 1: fill disjoint slices of `data`.
    group.run([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kN, 64), [&](const auto& r) {
        const int slot = tbb::this_task_arena::current_thread_index();
        fill_threads.fetch_or(1u << (slot & 31), std::memory_order_relaxed);
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          data[i] = mix(i + 1 + static_cast<std::uint64_t>(round) * kN);
#if TSAN_PROBE_PLANT_RACE
          // Planted data race: every element, on every thread, increments it without any
          // synchronisation. The empty asm only stops the compiler from merging the increments
          // (TSan does not treat it as synchronisation).
          ++planted_counter;
          asm volatile("" ::: "memory");
#endif
        }
      });
    });
    // Task 2, concurrently: an atomic and a mutex-protected sum.
    group.run([&] {
      tbb::parallel_for(0, 1000, [&](int i) {
        atomic_sum.fetch_add(i, std::memory_order_relaxed);
        std::lock_guard lock(mutex);
        locked_sum += i;
      });
    });
    group.wait();  // happens-before: all writes above are visible after wait()
    reduced = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, kN), 0L,
        [&](const auto& r, long acc) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) acc += data[i];
          return acc;
        },
        std::plus<long>());
  });

  long expected = 0;
  for (std::size_t i = 0; i < kN; ++i) expected += mix(i + 1 + static_cast<std::uint64_t>(round) * kN);
  if (reduced != expected || atomic_sum.load() != 499500 || locked_sum != 499500) {
    std::fprintf(stderr, "round %d: wrong result %ld (expected %ld), %ld, %ld\n", round, reduced, expected,
                 atomic_sum.load(), locked_sum);
    std::exit(2);
  }
  return fill_threads.load();
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // keep the lines even if TSan halts the process
  // Allow kArenaThreads workers even on a 2-core machine, so that interleavings happen.
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, kArenaThreads);

  // Which libtbb is really mapped at run time (ldd only says what the loader would pick).
  Dl_info info{};
  const bool found = dladdr(reinterpret_cast<void*>(&TBB_runtime_version), &info) != 0;
  std::printf("tsan_probe: TBB %s, interface %d, plant_race=%d\n", TBB_runtime_version(),
              TBB_runtime_interface_version(), TSAN_PROBE_PLANT_RACE);
  std::printf("tsan_probe: libtbb loaded from %s\n", found && info.dli_fname != nullptr ? info.dli_fname : "?");

  int max_threads = 0;
  int multi_thread_rounds = 0;
  constexpr int kRounds = 20;
  tbb::task_arena arena(kArenaThreads);
  for (int round = 0; round < kRounds; ++round) {
    const int used = std::popcount(run_round(arena, round));
    max_threads = used > max_threads ? used : max_threads;
    multi_thread_rounds += used > 1 ? 1 : 0;
  }
  std::printf("tsan_probe: ok; fill ran on up to %d threads, on >1 thread in %d of %d rounds\n", max_threads,
              multi_thread_rounds, kRounds);
  return 0;
}
