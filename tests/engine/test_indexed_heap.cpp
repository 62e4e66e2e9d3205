// Conformance of IndexedHeap against a reference multiset under random operations.
#include <map>
#include <random>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "mrmha/engine/open_lists/indexed_heap.h"

namespace mrmha {
namespace {

using Ref = std::set<std::tuple<double, double, std::uint32_t>>;

void check_same(const IndexedHeap& h, const Ref& ref) {
  ASSERT_EQ(h.size(), ref.size());
  if (ref.empty()) {
    EXPECT_TRUE(h.empty());
    return;
  }
  const auto& [p, s, id] = *ref.begin();
  EXPECT_EQ(h.top().key.primary, p);
  EXPECT_EQ(h.top().key.secondary, s);
  EXPECT_EQ(h.top().id.value(), id);
}

TEST(IndexedHeap, RandomOperationsMatchReferenceMultiset) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    IndexedHeap h;
    Ref ref;
    std::map<std::uint32_t, std::pair<double, double>> key_of;
    std::uniform_int_distribution<std::uint32_t> ids(0, 199);
    std::uniform_int_distribution<int> keys(0, 50);  // many ties on purpose
    std::uniform_int_distribution<int> op(0, 9);
    for (int step = 0; step < 5000; ++step) {
      const int o = op(rng);
      if (o < 5) {  // push or update (decrease or increase)
        const std::uint32_t id = ids(rng);
        const double p = keys(rng);
        const double s = keys(rng) % 3;
        if (auto it = key_of.find(id); it != key_of.end()) ref.erase({it->second.first, it->second.second, id});
        key_of[id] = {p, s};
        ref.insert({p, s, id});
        h.push_or_update(StateId{id}, SearchKey{p, s});
      } else if (o < 8) {  // pop
        if (ref.empty()) continue;
        const auto e = h.pop();
        const auto& [p, s, id] = *ref.begin();
        ASSERT_EQ(e.id.value(), id) << "seed " << seed << " step " << step;
        ASSERT_EQ(e.key.primary, p);
        ASSERT_EQ(e.key.secondary, s);
        key_of.erase(id);
        ref.erase(ref.begin());
      } else {  // erase an arbitrary id (member or not)
        const std::uint32_t id = ids(rng);
        const bool member = key_of.count(id) != 0;
        ASSERT_EQ(h.erase(StateId{id}), member);
        if (member) {
          ref.erase({key_of[id].first, key_of[id].second, id});
          key_of.erase(id);
        }
      }
      check_same(h, ref);
      for (const auto& [id, k] : key_of) {
        ASSERT_TRUE(h.contains(StateId{id}));
        ASSERT_EQ(h.key_of(StateId{id}).primary, k.first);
      }
    }
    h.clear();
    EXPECT_TRUE(h.empty());
    for (std::uint32_t id = 0; id < 200; ++id) EXPECT_FALSE(h.contains(StateId{id}));
  }
}

TEST(IndexedHeap, DecreaseKeyMovesToTop) {
  IndexedHeap h;
  for (std::uint32_t i = 0; i < 100; ++i) h.push_or_update(StateId{i}, SearchKey{100.0 + i, 0});
  h.push_or_update(StateId{77}, SearchKey{1.0, 0});
  EXPECT_EQ(h.top().id, StateId{77});
  h.push_or_update(StateId{77}, SearchKey{1000.0, 0});  // increase-key
  EXPECT_EQ(h.top().id, StateId{0});
  EXPECT_EQ(h.size(), 100U);
}

TEST(IndexedHeap, TiesBrokenBySecondaryThenId) {
  IndexedHeap h;
  h.push_or_update(StateId{5}, SearchKey{1.0, 2.0});
  h.push_or_update(StateId{3}, SearchKey{1.0, 2.0});
  h.push_or_update(StateId{9}, SearchKey{1.0, 1.0});
  EXPECT_EQ(h.pop().id, StateId{9});
  EXPECT_EQ(h.pop().id, StateId{3});
  EXPECT_EQ(h.pop().id, StateId{5});
}

}  // namespace
}  // namespace mrmha
