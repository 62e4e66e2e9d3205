#pragma once
// Pieces every planner shares: start/goal checks, the termination test, stop
// messages. Internal to the planners (configuration checks live in
// PlannerConfig::validate()).

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"

namespace mrmha::detail {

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

using mrmha::seconds_since;

}  // namespace mrmha::detail
