#pragma once
// ConcurrentStateRegistry: packed discrete state <-> dense StateId, filled by
// several threads at once (graphs that discover states during successor
// generation: footstep, ladder, crawl).
//
//  * intern(p): the id of p, registered if new. Ids are dense (registration
//    order), unique (one per distinct p under Equal) and stable until clear().
//    Thread-safe and logically const (concurrent with get, size, intern).
//  * get(id): a copy of the state; std::out_of_range for an id not handed out.
//    Thread-safe; never sees a half-written entry.
//  * The state limit (constructor; default 2^32 - 2, at most 2^32 - 1) is
//    checked before anything is inserted: intern() of a new state into a full
//    registry throws std::length_error and changes nothing.
//  * clear(): not thread-safe, never during a search.
// Design: one std::shared_mutex over an unordered_map index and a vector of
// states; lookups and get() share it, a registration takes it exclusively for
// the insert only; nothing blocks or spins under it. A TBB design (lock-free
// lookups) was measured no faster, in a micro-benchmark and on the industrial
// plans at 1 and 2 threads (bench/registry/, docs/engine.md).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"

namespace mrmha {

template <class Packed, class Hash = std::hash<Packed>, class Equal = std::equal_to<Packed>>
class ConcurrentStateRegistry : private NonCopyable<ConcurrentStateRegistry<Packed, Hash, Equal>> {
 public:
  /// The most states a registry can hold: every id but StateId::invalid().
  static constexpr std::size_t kMaxLimit = std::numeric_limits<StateId::value_type>::max();
  /// The default limit (that of the registries this one replaces).
  static constexpr std::size_t kDefaultLimit = kMaxLimit - 1;

  /// Throws std::invalid_argument when `limit` exceeds kMaxLimit.
  explicit ConcurrentStateRegistry(std::size_t limit = kDefaultLimit) : limit_(limit) {
    if (limit > kMaxLimit) {
      throw std::invalid_argument("ConcurrentStateRegistry: limit " + std::to_string(limit) + " exceeds 2^32 - 1");
    }
  }

  /// The id of `p`, registered if new. Throws std::length_error when `p` is
  /// new and the registry holds `limit` states (nothing is changed then).
  [[nodiscard]] StateId intern(const Packed& p) const {
    {
      std::shared_lock<std::shared_mutex> lk(mutex_);
      if (const auto it = index_.find(p); it != index_.end()) return StateId{it->second};
    }
    std::unique_lock<std::shared_mutex> lk(mutex_);
    if (const auto it = index_.find(p); it != index_.end()) return StateId{it->second};  // registered meanwhile
    if (states_.size() >= limit_) {
      throw std::length_error("ConcurrentStateRegistry: the limit of " + std::to_string(limit_) + " states is reached");
    }
    const auto id = static_cast<StateId::value_type>(states_.size());
    states_.push_back(p);
    try {
      index_.emplace(p, id);
    } catch (...) {
      states_.pop_back();  // out of memory: leave the registry as it was
      throw;
    }
    return StateId{id};
  }

  /// A copy of state `id`. Throws std::out_of_range for an id not handed out.
  [[nodiscard]] Packed get(StateId id) const {
    std::shared_lock<std::shared_mutex> lk(mutex_);
    if (!id.valid() || id.value() >= states_.size()) {
      throw std::out_of_range("ConcurrentStateRegistry::get: unknown StateId " +
                              (id.valid() ? std::to_string(id.value()) : std::string("(invalid)")));
    }
    return states_[id.value()];
  }

  /// States registered so far (a snapshot while others register).
  [[nodiscard]] std::size_t size() const {
    std::shared_lock<std::shared_mutex> lk(mutex_);
    return states_.size();
  }
  [[nodiscard]] std::size_t limit() const noexcept { return limit_; }

  /// Forgets every state. Not thread-safe: never during a search.
  void clear() {
    std::unique_lock<std::shared_mutex> lk(mutex_);
    index_.clear();
    states_.clear();
  }

 private:
  std::size_t limit_;
  mutable std::shared_mutex mutex_;  // lookups shared, registrations exclusive
  mutable std::vector<Packed> states_;
  mutable std::unordered_map<Packed, StateId::value_type, Hash, Equal> index_;
};

}  // namespace mrmha
