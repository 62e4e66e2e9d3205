// ConcurrentStateRegistry, one thread: dense ids in registration order, round
// trips, unknown ids, the state limit (checked before anything is inserted),
// clear().
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "mrmha/engine/concurrent_state_registry.h"

namespace mrmha {
namespace {

using Packed = std::array<std::int32_t, 3>;

struct PackedHash {
  std::size_t operator()(const Packed& a) const noexcept {
    std::size_t h = 1469598103934665603ULL;
    for (auto v : a) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ULL;
    return h;
  }
};

using Registry = ConcurrentStateRegistry<Packed, PackedHash>;

TEST(ConcurrentStateRegistry, DenseIdsInRegistrationOrderAndRoundTrip) {
  Registry reg;
  std::map<Packed, std::uint32_t> ref;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    const Packed s{d(rng), d(rng), d(rng)};
    const StateId id = reg.intern(s);
    const auto [it, fresh] = ref.try_emplace(s, static_cast<std::uint32_t>(ref.size()));
    ASSERT_EQ(id.value(), it->second) << (fresh ? "new" : "known") << " state " << i;
    ASSERT_EQ(reg.size(), ref.size());
  }
  for (const auto& [s, id] : ref) EXPECT_EQ(reg.get(StateId{id}), s);
}

TEST(ConcurrentStateRegistry, UnknownIdsThrowOutOfRange) {
  Registry reg;
  EXPECT_THROW((void)reg.get(StateId{0}), std::out_of_range);
  (void)reg.intern(Packed{1, 2, 3});
  EXPECT_EQ(reg.get(StateId{0}), (Packed{1, 2, 3}));
  EXPECT_THROW((void)reg.get(StateId{1}), std::out_of_range);
  EXPECT_THROW((void)reg.get(StateId::invalid()), std::out_of_range);
}

TEST(ConcurrentStateRegistry, LimitIsCheckedBeforeAnythingIsInserted) {
  Registry reg(3);
  EXPECT_EQ(reg.limit(), 3U);
  const Packed a{0, 0, 0};
  const Packed b{1, 0, 0};
  const Packed c{2, 0, 0};
  const Packed d{3, 0, 0};
  EXPECT_EQ(reg.intern(a).value(), 0U);
  EXPECT_EQ(reg.intern(b).value(), 1U);
  EXPECT_EQ(reg.intern(c).value(), 2U);
  for (int attempt = 0; attempt < 2; ++attempt) {  // the failed state left no trace: it fails again
    try {
      (void)reg.intern(d);
      ADD_FAILURE() << "no exception";
    } catch (const std::length_error& e) {
      EXPECT_STREQ(e.what(), "ConcurrentStateRegistry: the limit of 3 states is reached");
    }
    EXPECT_EQ(reg.size(), 3U);
    EXPECT_THROW((void)reg.get(StateId{3}), std::out_of_range);
    // Known states are still found, and still map to their ids.
    EXPECT_EQ(reg.intern(a).value(), 0U);
    EXPECT_EQ(reg.intern(c).value(), 2U);
    EXPECT_EQ(reg.get(StateId{1}), b);
  }
  EXPECT_THROW(Registry(Registry::kMaxLimit + 1), std::invalid_argument);
  EXPECT_EQ(Registry().limit(), (std::size_t{1} << 32U) - 2);
}

TEST(ConcurrentStateRegistry, ClearForgetsEverything) {
  Registry reg;
  for (std::int32_t i = 0; i < 100; ++i) (void)reg.intern(Packed{i, i, i});
  reg.clear();
  EXPECT_EQ(reg.size(), 0U);
  EXPECT_THROW((void)reg.get(StateId{0}), std::out_of_range);
  EXPECT_EQ(reg.intern(Packed{5, 5, 5}).value(), 0U);
  EXPECT_EQ(reg.intern(Packed{0, 0, 0}).value(), 1U);
  EXPECT_EQ(reg.get(StateId{0}), (Packed{5, 5, 5}));
}

}  // namespace
}  // namespace mrmha
