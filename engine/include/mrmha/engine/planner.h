#pragma once
// Planner: the interface of every search algorithm in engine/planners/.
//
// A planner borrows its graph and heuristics (const&; they must outlive it)
// and owns its search data. solve() may be called again and again on the same
// object with other problems; each call starts from scratch. A planner object
// is not itself thread-safe: one solve() at a time per object.

#include <string>

#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"

namespace mrmha {

class Planner {
 public:
  Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;
  virtual ~Planner() = default;

  [[nodiscard]] virtual SearchResult solve(const Problem& problem, const Termination& termination) = 0;
  [[nodiscard]] SearchResult solve(const Problem& problem) { return solve(problem, Termination{}); }

  [[nodiscard]] virtual std::string name() const = 0;
  /// The suboptimality factor a solution of this planner is proven within.
  [[nodiscard]] virtual double suboptimality_bound() const = 0;
};

}  // namespace mrmha
