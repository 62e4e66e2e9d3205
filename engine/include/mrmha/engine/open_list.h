#pragma once
// Open lists: priority queues of states keyed by a search key.
//
// The open list is its own component (Fast Downward style); planners compose
// them. The implementation in open_lists/indexed_heap.h is an indexed binary
// min-heap with decrease-key, the workhorse of every planner here. A key is
// compared lexicographically: primary (the f-like value of the planner), then
// secondary (a tie-breaker, smaller first), then the StateId, so that every
// run with the same inputs pops states in the same order.

#include <compare>

#include "mrmha/engine/state_id.h"

namespace mrmha {

struct SearchKey {
  double primary = 0.0;
  double secondary = 0.0;

  friend constexpr bool operator==(const SearchKey&, const SearchKey&) = default;
};

/// Strict weak order of (key, id): primary, then secondary, then id.
[[nodiscard]] constexpr bool key_less(const SearchKey& a, StateId ida, const SearchKey& b, StateId idb) noexcept {
  if (a.primary != b.primary) return a.primary < b.primary;
  if (a.secondary != b.secondary) return a.secondary < b.secondary;
  return ida < idb;
}

}  // namespace mrmha
