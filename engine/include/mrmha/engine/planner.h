#pragma once
// Planner: the interface of every search algorithm in engine/planners/.
//
// A planner borrows its graph and heuristics (const&; they must outlive it)
// and owns its search data. solve() may be called again and again on the same
// object with other problems; each call starts from scratch. A planner object
// is not itself thread-safe: one solve() at a time per object. Planners are
// built from a PlannerConfig (planner_config.h: make_planner()).
//
// set_observer() borrows an observer (search_observer.h) that every later
// solve() reports its expansions and queue insertions to; nullptr: none.

#include <string>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_observer.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/termination.h"

namespace mrmha {

class Planner : private NonCopyable<Planner> {
 public:
  virtual ~Planner() = default;

  [[nodiscard]] virtual SearchResult solve(const Problem& problem, const Termination& termination) = 0;
  [[nodiscard]] SearchResult solve(const Problem& problem) { return solve(problem, Termination{}); }

  [[nodiscard]] virtual std::string name() const = 0;
  /// The suboptimality factor a solution of this planner is proven within.
  [[nodiscard]] virtual double suboptimality_bound() const = 0;

  /// Borrows `observer` (it must outlive every solve() that uses it); nullptr: none.
  void set_observer(SearchObserver* observer) noexcept { observer_ = observer; }
  [[nodiscard]] SearchObserver* observer() const noexcept { return observer_; }

 private:
  SearchObserver* observer_ = nullptr;
};

}  // namespace mrmha
