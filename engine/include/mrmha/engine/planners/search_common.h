#pragma once
// Pieces every planner shares: configuration checks, start/goal checks and
// the termination test. Internal to the planners.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"

namespace mrmha::detail {

/// Throws std::invalid_argument unless `w` is a finite number >= 1.
void require_weight(std::string_view planner, std::string_view name, double w);

/// Throws std::invalid_argument unless 1 <= threads <= 256.
void require_threads(std::string_view planner, unsigned threads);

/// InvalidStart / InvalidGoal results for a problem that cannot be searched,
/// or nullopt when the problem is well-formed.
[[nodiscard]] std::optional<SearchResult> check_problem(const Graph& graph, const Problem& problem);

/// Checks cancel and budget on every call and the clock every
/// Termination::kClockStride calls, or on every call for graphs with costly
/// edges (where one expansion can take milliseconds).
class TerminationCheck {
 public:
  TerminationCheck(const Termination& t, const Graph& g)
      : t_(t), stride_(g.costly_edges() ? 1 : Termination::kClockStride) {}
  /// A status to stop with before expansion number `expansions` + 1, or nullopt.
  [[nodiscard]] std::optional<SearchStatus> should_stop(std::uint64_t expansions) {
    if (t_.cancel_requested()) return SearchStatus::Cancelled;
    if (expansions >= t_.expansion_budget()) return SearchStatus::ExpansionLimit;
    if (t_.has_deadline() && (calls_++ % stride_ == 0) && Termination::Clock::now() >= t_.deadline()) {
      return SearchStatus::Timeout;
    }
    return std::nullopt;
  }

 private:
  const Termination& t_;
  std::uint64_t stride_;
  std::uint64_t calls_ = 0;
};

[[nodiscard]] std::string stop_message(SearchStatus s, std::uint64_t expansions);

/// Seconds since `t0` on the steady clock.
[[nodiscard]] inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace mrmha::detail
