#pragma once
// bench::TbbStateRegistry: the TBB design of mrmha::ConcurrentStateRegistry, measured against it and
// not kept (docs/engine.md, "ConcurrentStateRegistry"). Two measurements use it: bench_micro
// (BM_ConcurrentRegistry_Tbb) and bench/registry/run.sh, which builds bench_industrial with the
// engine's registry replaced by this one (an alias in a scratch copy of the tree), so that the two
// designs are compared on the industrial plans. No library or test compiles it.
//
// Same interface and guarantees as the engine's registry (intern, get, size, limit, clear; dense ids;
// the limit checked before anything is inserted). Lookups are lock-free
// (tbb::concurrent_unordered_map, a split-ordered list); a registration takes one mutex, appends to a
// tbb::concurrent_vector (never moved) and publishes the new size with release order; get() of a
// published id reads without a lock, get() of an id whose registration is finishing waits on the
// mutex instead of spinning.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include <tbb/concurrent_unordered_map.h>
#include <tbb/concurrent_vector.h>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"

namespace mrmha::bench {

template <class Packed, class Hash = std::hash<Packed>, class Equal = std::equal_to<Packed>>
class TbbStateRegistry : private NonCopyable<TbbStateRegistry<Packed, Hash, Equal>> {
 public:
  explicit TbbStateRegistry(std::size_t limit = kDefaultLimit) : limit_(checked_limit(limit)) {}

  [[nodiscard]] StateId intern(const Packed& p) const {
    if (const auto it = index_.find(p); it != index_.end()) return StateId{it->second};
    std::lock_guard<std::mutex> lk(insert_mutex_);
    if (const auto it = index_.find(p); it != index_.end()) return StateId{it->second};  // registered meanwhile
    const std::size_t n = published_.load(std::memory_order_relaxed);
    if (n >= limit_) {
      throw std::length_error("ConcurrentStateRegistry: the limit of " + std::to_string(limit_) + " states is reached");
    }
    if (states_.size() == n) {  // slot n is unpublished: no reader touches it
      states_.push_back(p);
    } else {
      states_[n] = p;  // left by a registration whose indexing threw
    }
    const auto id = static_cast<StateId::value_type>(n);
    index_.emplace(p, id);
    published_.store(n + 1, std::memory_order_release);
    return StateId{id};
  }

  [[nodiscard]] Packed get(StateId id) const {
    if (id.valid() && id.value() < published_.load(std::memory_order_acquire)) return states_[id.value()];
    std::lock_guard<std::mutex> lk(insert_mutex_);  // a registration of `id` may be finishing
    if (id.valid() && id.value() < published_.load(std::memory_order_relaxed)) return states_[id.value()];
    throw std::out_of_range("ConcurrentStateRegistry::get: unknown StateId " +
                            (id.valid() ? std::to_string(id.value()) : std::string("(invalid)")));
  }

  [[nodiscard]] std::size_t size() const { return published_.load(std::memory_order_acquire); }
  [[nodiscard]] std::size_t limit() const noexcept { return limit_; }
  static constexpr std::size_t kMaxLimit = std::numeric_limits<StateId::value_type>::max();
  static constexpr std::size_t kDefaultLimit = kMaxLimit - 1;

  void clear() {
    std::lock_guard<std::mutex> lk(insert_mutex_);
    index_.clear();
    states_.clear();
    published_.store(0, std::memory_order_release);
  }

 private:
  static std::size_t checked_limit(std::size_t limit) {
    if (limit > kMaxLimit) {
      throw std::invalid_argument("ConcurrentStateRegistry: limit " + std::to_string(limit) + " exceeds 2^32 - 1");
    }
    return limit;
  }

  std::size_t limit_;
  mutable std::mutex insert_mutex_;  // registrations only
  mutable tbb::concurrent_vector<Packed> states_;
  mutable tbb::concurrent_unordered_map<Packed, StateId::value_type, Hash, Equal> index_;
  mutable std::atomic<std::size_t> published_{0};
};

}  // namespace mrmha::bench
