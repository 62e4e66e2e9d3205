// ConcurrentStateRegistry under threads (label threaded: CI runs it under
// ThreadSanitizer too): several threads intern the same new states at the same
// time (thread t walks the sequence 0, 1, 2, ... shifted by t, so every state
// is raced for) and read states back while others register; afterwards every
// id is dense, each state has exactly one id, and every id a thread saw still
// names its state.
#include <array>
#include <atomic>
#include <cstdint>
#include <latch>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/concurrent_state_registry.h"

namespace mrmha {
namespace {

using Packed = std::array<std::int32_t, 2>;

struct PackedHash {
  std::size_t operator()(const Packed& a) const noexcept {
    const std::uint64_t z = (std::uint64_t{static_cast<std::uint32_t>(a[0])} << 32U) | static_cast<std::uint32_t>(a[1]);
    return static_cast<std::size_t>((z ^ (z >> 29U)) * 0xBF58476D1CE4E5B9ULL);
  }
};

using Registry = ConcurrentStateRegistry<Packed, PackedHash>;

TEST(ConcurrentStateRegistryThreads, IdsStayDenseUniqueAndStableUnderContention) {
  constexpr int kThreads = 4;
  constexpr std::int32_t kOps = 50000;
  Registry reg;
  std::vector<std::vector<std::pair<Packed, StateId>>> seen(kThreads);
  std::latch start(kThreads);  // the threads begin together
  std::atomic<std::uint64_t> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(t));
      start.arrive_and_wait();
      for (std::int32_t i = 0; i < kOps; ++i) {
        const std::int32_t k = i + t;
        const Packed p{k, -k};
        const StateId id = reg.intern(p);
        seen[static_cast<std::size_t>(t)].emplace_back(p, id);
        // Read back a state this thread registered earlier, while others register.
        const auto& mine = seen[static_cast<std::size_t>(t)];
        const auto& [q, qid] = mine[static_cast<std::size_t>(rng() % mine.size())];
        if (reg.get(qid) != q) mismatches.fetch_add(1);
        if (reg.size() <= qid.value()) mismatches.fetch_add(1);
      }
    });
  }
  for (std::thread& th : threads) th.join();

  EXPECT_EQ(mismatches.load(), 0U);
  const std::size_t n = reg.size();
  EXPECT_EQ(n, static_cast<std::size_t>(kOps + kThreads - 1));  // the states 0 .. kOps + kThreads - 2, once each
  // Dense and unique: ids 0..n-1 name n distinct states.
  std::set<Packed> distinct;
  for (std::uint32_t i = 0; i < n; ++i) distinct.insert(reg.get(StateId{i}));
  EXPECT_EQ(distinct.size(), n);
  EXPECT_THROW((void)reg.get(StateId{static_cast<std::uint32_t>(n)}), std::out_of_range);
  // Stable: every (state, id) any thread saw still holds, and interning again gives the same id.
  for (const auto& v : seen) {
    for (const auto& [p, id] : v) {
      ASSERT_EQ(reg.get(id), p);
      ASSERT_EQ(reg.intern(p), id);
    }
  }
}

TEST(ConcurrentStateRegistryThreads, LimitHitByRacingThreadsLeavesNoOrphan) {
  constexpr int kThreads = 4;
  Registry reg(100);
  std::atomic<int> refused{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (std::int32_t k = 0; k < 200; ++k) {
        try {
          (void)reg.intern(Packed{k, t % 2});  // threads 0/2 and 1/3 race for the same states
        } catch (const std::length_error&) {
          refused.fetch_add(1);
        }
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(reg.size(), 100U);
  EXPECT_GT(refused.load(), 0);
  std::set<Packed> distinct;
  for (std::uint32_t i = 0; i < 100; ++i) distinct.insert(reg.get(StateId{i}));
  EXPECT_EQ(distinct.size(), 100U);
  // Every registered state is found again under its id; no refused state got one.
  for (std::uint32_t i = 0; i < 100; ++i) EXPECT_EQ(reg.intern(reg.get(StateId{i})).value(), i);
}

}  // namespace
}  // namespace mrmha
