#include "mrmha/engine/detail/search_common.h"

namespace mrmha::detail {

std::optional<SearchResult> check_problem(const Graph& graph, const Problem& problem) {
  SearchResult r;
  if (!problem.start.valid() || problem.start.value() >= graph.state_capacity() ||
      !graph.is_valid_state(problem.start)) {
    r.status = SearchStatus::InvalidStart;
    r.message = problem.start.valid() ? "start " + graph.describe(problem.start) + " is not a valid state"
                                      : std::string("start is not set");
    return r;
  }
  if (problem.goal == nullptr || !problem.goal->valid()) {
    r.status = SearchStatus::InvalidGoal;
    r.message =
        problem.goal == nullptr ? std::string("goal is not set") : "goal " + problem.goal->describe() + " is not valid";
    return r;
  }
  return std::nullopt;
}

std::string stop_message(SearchStatus s, std::uint64_t expansions) {
  const std::string n = std::to_string(expansions);
  switch (s) {
    case SearchStatus::Cancelled: return "cancelled after " + n + " expansions";
    case SearchStatus::ExpansionLimit: return "expansion budget exhausted after " + n + " expansions";
    case SearchStatus::Timeout: return "deadline passed after " + n + " expansions";
    case SearchStatus::NoSolution: return "search space exhausted after " + n + " expansions: no path to the goal";
    default: return {};
  }
}

}  // namespace mrmha::detail
