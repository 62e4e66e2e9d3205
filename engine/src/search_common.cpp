#include "mrmha/engine/planners/search_common.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrmha::detail {

void require_weight(std::string_view planner, std::string_view name, double w) {
  if (std::isnan(w) || !std::isfinite(w) || w < 1.0) {
    std::ostringstream os;
    os << planner << ": weight " << name << " must be a finite number >= 1, got " << w;
    throw std::invalid_argument(os.str());
  }
}

void require_threads(std::string_view planner, unsigned threads) {
  if (threads < 1 || threads > 256) {
    throw std::invalid_argument(std::string(planner) + ": threads must lie in [1, 256], got " +
                                std::to_string(threads));
  }
}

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
