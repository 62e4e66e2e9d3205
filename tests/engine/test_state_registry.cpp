#include <array>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "mrmha/engine/state_registry.h"

namespace mrmha {
namespace {

struct ArrayHash {
  std::size_t operator()(const std::array<std::int32_t, 3>& a) const noexcept {
    std::size_t h = 1469598103934665603ULL;
    for (auto v : a) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ULL;
    return h;
  }
};

TEST(StateRegistry, DenseIdsInInsertionOrderAndRoundTrip) {
  StateRegistry<std::array<std::int32_t, 3>, ArrayHash> reg;
  std::map<std::array<std::int32_t, 3>, std::uint32_t> ref;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    const std::array<std::int32_t, 3> s{d(rng), d(rng), d(rng)};
    const auto [id, inserted] = reg.insert(s);
    auto it = ref.find(s);
    if (it == ref.end()) {
      ASSERT_TRUE(inserted);
      ASSERT_EQ(id.value(), ref.size());
      ref[s] = id.value();
    } else {
      ASSERT_FALSE(inserted);
      ASSERT_EQ(id.value(), it->second);
    }
    ASSERT_EQ(reg.lookup(id), s);
  }
  EXPECT_EQ(reg.size(), ref.size());
  for (const auto& [s, id] : ref) EXPECT_EQ(reg.find(s).value(), id);
  EXPECT_FALSE(reg.find({100, 100, 100}).valid());
  EXPECT_THROW((void)reg.lookup(StateId{static_cast<std::uint32_t>(reg.size())}), std::out_of_range);
  EXPECT_THROW((void)reg.lookup(StateId::invalid()), std::out_of_range);
}

TEST(PerState, GrowsOnDemandWithDefault) {
  PerState<double> t(-1.0);
  EXPECT_EQ(t.get(StateId{1000}), -1.0);
  t[StateId{10}] = 3.0;
  EXPECT_EQ(t.get(StateId{10}), 3.0);
  EXPECT_EQ(t.get(StateId{9}), -1.0);
  EXPECT_GE(t.size(), 11U);
  t.reset();
  EXPECT_EQ(t.get(StateId{10}), -1.0);
}

TEST(StateId, DefaultIsInvalidAndOrdered) {
  EXPECT_FALSE(StateId{}.valid());
  EXPECT_TRUE(StateId{0}.valid());
  EXPECT_LT(StateId{1}, StateId{2});
}

}  // namespace
}  // namespace mrmha
