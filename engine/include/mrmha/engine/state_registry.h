#pragma once
// StateRegistry: packed discrete state <-> StateId.
//
// Design (after Fast Downward's state_registry.h):
//  * A representation discretises its states into a small, trivially copyable
//    value (the "packed state", e.g. std::array<int32_t, 6> of lattice
//    coordinates). The registry stores each distinct packed state once, in the
//    order of first insertion, and hands out dense StateIds 0, 1, 2, ...
//  * Only the registry creates ids for packed states; an id is valid for the
//    lifetime of the registry. Nothing is ever removed, so ids never dangle.
//  * Everything a planner knows about a state (g-value, back pointer, heap
//    position, closed flags) lives in side tables indexed by StateId
//    (PerState<T> below), not in the registry and not in node structs. Several
//    planners may run over one registry, each with its own side tables.
//  * Lookup is an open-addressing hash table of 32-bit ids over the dense
//    state array (no per-entry allocation, one cache line per probe in the
//    common case).
//
// Thread safety: const member functions may be called concurrently; insert()
// must not run concurrently with anything else on the same registry.

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mrmha/engine/state_id.h"

namespace mrmha {

template <class PackedState, class Hash = std::hash<PackedState>, class Equal = std::equal_to<PackedState>>
class StateRegistry {
 public:
  StateRegistry() { rehash(16); }

  /// Returns the id of `s`, inserting it if it is new. `inserted` tells which.
  std::pair<StateId, bool> insert(const PackedState& s) {
    if ((states_.size() + 1) * 4 > slots_.size() * 3) rehash(slots_.size() * 2);
    std::size_t i = Hash{}(s)&mask_;
    while (true) {
      const std::uint32_t slot = slots_[i];
      if (slot == kEmpty) {
        if (states_.size() >= static_cast<std::size_t>(kEmpty))
          throw std::length_error("StateRegistry: more than 2^32-1 states");
        const auto id = static_cast<std::uint32_t>(states_.size());
        states_.push_back(s);
        slots_[i] = id;
        return {StateId{id}, true};
      }
      if (Equal{}(states_[slot], s)) return {StateId{slot}, false};
      i = (i + 1) & mask_;
    }
  }

  /// The id of `s`, or StateId::invalid() when it was never inserted.
  [[nodiscard]] StateId find(const PackedState& s) const {
    std::size_t i = Hash{}(s)&mask_;
    while (true) {
      const std::uint32_t slot = slots_[i];
      if (slot == kEmpty) return StateId::invalid();
      if (Equal{}(states_[slot], s)) return StateId{slot};
      i = (i + 1) & mask_;
    }
  }

  [[nodiscard]] const PackedState& lookup(StateId id) const {
    if (!id.valid() || id.value() >= states_.size()) throw std::out_of_range("StateRegistry::lookup: unknown StateId");
    return states_[id.value()];
  }

  [[nodiscard]] std::size_t size() const noexcept { return states_.size(); }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

  void rehash(std::size_t n) {
    n = std::bit_ceil(n);
    slots_.assign(n, kEmpty);
    mask_ = n - 1;
    for (std::uint32_t id = 0; id < states_.size(); ++id) {
      std::size_t i = Hash{}(states_[id]) & mask_;
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = id;
    }
  }

  std::vector<PackedState> states_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
};

/// A side table: one T per StateId, grown on demand, default-filled.
template <class T>
class PerState {
 public:
  explicit PerState(T default_value = T{}) : default_(std::move(default_value)) {}

  /// Access, growing the table when `id` is past its end.
  T& operator[](StateId id) {
    const std::size_t i = id.value();
    if (i >= data_.size()) data_.resize(std::max<std::size_t>(i + 1, data_.size() * 2), default_);
    return data_[i];
  }
  /// Read access; ids past the end read as the default value.
  [[nodiscard]] const T& get(StateId id) const {
    const std::size_t i = id.value();
    return i < data_.size() ? data_[i] : default_;
  }
  void reserve(std::size_t n) {
    if (n > data_.size()) data_.resize(n, default_);
  }
  void reset() { std::fill(data_.begin(), data_.end(), default_); }
  [[nodiscard]] std::size_t size() const noexcept { return data_.size(); }

 private:
  T default_;
  std::vector<T> data_;
};

}  // namespace mrmha
