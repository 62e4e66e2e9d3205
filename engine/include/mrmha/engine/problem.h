#pragma once
// Problem: where a search starts and what counts as reaching the goal.

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"

namespace mrmha {

/// A goal condition. contains() is const and thread-safe.
class Goal : private NonCopyable<Goal> {
 public:
  virtual ~Goal() = default;
  [[nodiscard]] virtual bool contains(StateId s) const = 0;
  /// False when the goal can be seen to be empty or invalid up front
  /// (a blocked goal cell, say); planners then report InvalidGoal.
  [[nodiscard]] virtual bool valid() const { return true; }
  [[nodiscard]] virtual std::string describe() const { return "goal"; }
};

/// The goal is one state.
class StateGoal final : public Goal {
 public:
  StateGoal(StateId goal, bool valid) : goal_(goal), valid_(valid && goal.valid()) {}
  [[nodiscard]] bool contains(StateId s) const override { return s == goal_; }
  [[nodiscard]] bool valid() const override { return valid_; }
  [[nodiscard]] std::string describe() const override { return "state " + std::to_string(goal_.value()); }
  [[nodiscard]] StateId state() const noexcept { return goal_; }

 private:
  StateId goal_;
  bool valid_;
};

/// The goal is any state satisfying a predicate.
class PredicateGoal final : public Goal {
 public:
  PredicateGoal(std::function<bool(StateId)> pred, std::string description)
      : pred_(std::move(pred)), description_(std::move(description)) {}
  [[nodiscard]] bool contains(StateId s) const override { return pred_(s); }
  [[nodiscard]] std::string describe() const override { return description_; }

 private:
  std::function<bool(StateId)> pred_;
  std::string description_;
};

/// Borrowed views of start and goal; both must outlive the solve() call.
struct Problem {
  StateId start;
  const Goal* goal = nullptr;
};

}  // namespace mrmha
