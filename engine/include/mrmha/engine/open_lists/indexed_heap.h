#pragma once
// IndexedHeap: binary min-heap of StateIds with decrease-key and removal.
//
// Each state is in the heap at most once. The heap keeps the position of every
// member in a side table indexed by StateId, so contains(), push-or-update and
// erase() are O(1) lookups followed by an O(log n) sift. Keys are SearchKey
// (see open_list.h); ties are broken by StateId, so the pop order is a pure
// function of the operation sequence.
//
// Copyable and movable (a value type). Not thread-safe: a planner owns its
// heaps; the parallel planners wrap them in their own locks.

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "mrmha/engine/open_list.h"
#include "mrmha/engine/state_id.h"

namespace mrmha {

class IndexedHeap {
 public:
  struct Entry {
    SearchKey key;
    StateId id;
  };

  [[nodiscard]] bool empty() const noexcept { return heap_.empty(); }
  [[nodiscard]] std::size_t size() const noexcept { return heap_.size(); }

  [[nodiscard]] bool contains(StateId id) const noexcept {
    const auto i = id.value();
    return i < pos_.size() && pos_[i] != kAbsent;
  }

  /// The smallest entry. Precondition: !empty().
  [[nodiscard]] const Entry& top() const noexcept { return heap_.front(); }

  /// Key of a member. Precondition: contains(id).
  [[nodiscard]] const SearchKey& key_of(StateId id) const noexcept { return heap_[pos_[id.value()]].key; }

  /// Inserts `id` with `key`, or changes its key when it is already a member
  /// (up or down: this is decrease-key and increase-key in one).
  void push_or_update(StateId id, const SearchKey& key) {
    const auto i = id.value();
    if (i >= pos_.size()) pos_.resize(std::max<std::size_t>({i + 1, pos_.size() * 2, 1024}), kAbsent);
    std::uint32_t p = pos_[i];
    if (p == kAbsent) {
      p = static_cast<std::uint32_t>(heap_.size());
      heap_.push_back(Entry{key, id});
      pos_[i] = p;
      sift_up(p);
      return;
    }
    const bool up = key_less(key, id, heap_[p].key, id);
    heap_[p].key = key;
    if (up) {
      sift_up(p);
    } else {
      sift_down(p);
    }
  }

  /// Removes and returns the smallest entry. Precondition: !empty().
  Entry pop() {
    Entry e = heap_.front();
    remove_at(0);
    return e;
  }

  /// Removes `id` if it is a member; returns whether it was.
  bool erase(StateId id) {
    if (!contains(id)) return false;
    remove_at(pos_[id.value()]);
    return true;
  }

  /// Empties the heap in O(size), keeping the position table's capacity.
  void clear() noexcept {
    for (const Entry& e : heap_) pos_[e.id.value()] = kAbsent;
    heap_.clear();
  }

  /// Reserves room for ids below `n` (avoids growth during a search).
  void reserve_ids(std::size_t n) {
    if (n > pos_.size()) pos_.resize(n, kAbsent);
  }

  /// The entries in heap order (for inspection in tests and statistics).
  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return heap_; }

 private:
  static constexpr std::uint32_t kAbsent = 0xFFFFFFFFu;

  [[nodiscard]] bool less(std::uint32_t a, std::uint32_t b) const noexcept {
    return key_less(heap_[a].key, heap_[a].id, heap_[b].key, heap_[b].id);
  }

  void remove_at(std::uint32_t p) {
    pos_[heap_[p].id.value()] = kAbsent;
    const auto last = static_cast<std::uint32_t>(heap_.size() - 1);
    if (p != last) {
      heap_[p] = heap_[last];
      pos_[heap_[p].id.value()] = p;
      heap_.pop_back();
      if (p > 0 && less(p, (p - 1) / 2)) {
        sift_up(p);
      } else {
        sift_down(p);
      }
    } else {
      heap_.pop_back();
    }
  }

  void sift_up(std::uint32_t p) {
    const Entry e = heap_[p];
    while (p > 0) {
      const std::uint32_t parent = (p - 1) / 2;
      if (!key_less(e.key, e.id, heap_[parent].key, heap_[parent].id)) break;
      heap_[p] = heap_[parent];
      pos_[heap_[p].id.value()] = p;
      p = parent;
    }
    heap_[p] = e;
    pos_[e.id.value()] = p;
  }

  void sift_down(std::uint32_t p) {
    const Entry e = heap_[p];
    const auto n = static_cast<std::uint32_t>(heap_.size());
    while (true) {
      std::uint32_t child = 2 * p + 1;
      if (child >= n) break;
      if (child + 1 < n && key_less(heap_[child + 1].key, heap_[child + 1].id, heap_[child].key, heap_[child].id))
        ++child;
      if (!key_less(heap_[child].key, heap_[child].id, e.key, e.id)) break;
      heap_[p] = heap_[child];
      pos_[heap_[p].id.value()] = p;
      p = child;
    }
    heap_[p] = e;
    pos_[e.id.value()] = p;
  }

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> pos_;
};

}  // namespace mrmha
