#pragma once
// Termination: when a search must give up (OMPL's PlannerTerminationCondition).
//
//  * deadline: a wall-clock time point on std::chrono::steady_clock (never
//    CPU time, which is meaningless with several threads);
//  * expansion budget: the search stops with ExpansionLimit after that many
//    expansions (all queues, all threads together);
//  * cancel: request_cancel() may be called from any thread at any time, on
//    the Termination object or on any copy of it (copies share the flag).
//
// Planners check the cancel flag on every expansion and the clock every few
// dozen expansions (kClockStride; every expansion on graphs with costly
// edges), so a deadline is honoured to within the time of that many
// expansions (of one expansion on costly graphs).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace mrmha {

/// Seconds since `t0` on the steady clock (for timing reports).
[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class Termination {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::uint64_t kClockStride = 32;
  static constexpr double kNoDeadlineBeyond = 365.0 * 24 * 3600;  // seconds: a year

  Termination() : cancel_(std::make_shared<std::atomic<bool>>(false)) {}

  /// Stop at `deadline`.
  Termination& with_deadline(Clock::time_point deadline) {
    deadline_ = deadline;
    has_deadline_ = true;
    return *this;
  }
  /// Stop `timeout` from now.
  template <class Rep, class Period>
  Termination& with_timeout(std::chrono::duration<Rep, Period> timeout) {
    return with_deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout));
  }
  /// Stop `seconds` from now, given as a double (the planners' request fields): +infinity, or
  /// anything beyond a year, sets no deadline. Throws std::invalid_argument for NaN or a value <= 0.
  Termination& with_time_limit(double seconds) {
    if (!(seconds > 0.0)) {
      throw std::invalid_argument("time limit must be a positive number of seconds, got " + std::to_string(seconds));
    }
    if (seconds > kNoDeadlineBeyond) return *this;
    return with_timeout(std::chrono::duration<double>(seconds));
  }
  /// Stop after `n` expansions.
  Termination& with_expansion_budget(std::uint64_t n) {
    max_expansions_ = n;
    return *this;
  }

  /// Thread-safe; idempotent.
  void request_cancel() const noexcept { cancel_->store(true, std::memory_order_release); }
  [[nodiscard]] bool cancel_requested() const noexcept { return cancel_->load(std::memory_order_acquire); }

  [[nodiscard]] bool has_deadline() const noexcept { return has_deadline_; }
  [[nodiscard]] Clock::time_point deadline() const noexcept { return deadline_; }
  [[nodiscard]] bool deadline_passed() const { return has_deadline_ && Clock::now() >= deadline_; }
  [[nodiscard]] std::uint64_t expansion_budget() const noexcept { return max_expansions_; }

 private:
  std::shared_ptr<std::atomic<bool>> cancel_;
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
  std::uint64_t max_expansions_ = kUnlimited;
};

}  // namespace mrmha
