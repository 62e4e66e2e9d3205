#pragma once
// Heuristic: an estimate of the cost from a state to the goal.
//
// evaluate() is const and must be thread-safe (no mutable state; tables are
// built in the constructor). A value of +infinity means "the goal cannot be
// reached from here": planners do not insert such states into that queue (the
// anchor prunes them, which is sound only when the heuristic says so
// truthfully, i.e. is admissible).
//
// The flags are promises the planners and tests rely on:
//  * admissible(): h(s) <= h*(s) for every s.
//  * consistent(): h(s) <= c(s, s') + h(s') on every edge and h(goal) = 0.
// MHA* needs a consistent anchor and throws when given one that is not.

#include <string>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"

namespace mrmha {

class Heuristic : private NonCopyable<Heuristic> {
 public:
  virtual ~Heuristic() = default;

  [[nodiscard]] virtual double evaluate(StateId s) const = 0;
  [[nodiscard]] virtual bool admissible() const = 0;
  [[nodiscard]] virtual bool consistent() const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
};

/// h = 0 everywhere: consistent, turns A* into Dijkstra's algorithm.
class ZeroHeuristic final : public Heuristic {
 public:
  [[nodiscard]] double evaluate(StateId /*s*/) const override { return 0.0; }
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] bool consistent() const override { return true; }
  [[nodiscard]] std::string name() const override { return "zero"; }
};

/// Forwards to another heuristic that the owner may swap between solve()
/// calls (never during one), so that one planner object, with its memory, can
/// serve many problems whose goal-dependent heuristics differ. The flags are
/// the current target's; swap only to targets with the same flags.
class HeuristicSlot final : public Heuristic {
 public:
  explicit HeuristicSlot(const Heuristic& target) : target_(&target) {}
  void set(const Heuristic& target) noexcept { target_ = &target; }
  [[nodiscard]] double evaluate(StateId s) const override { return target_->evaluate(s); }
  [[nodiscard]] bool admissible() const override { return target_->admissible(); }
  [[nodiscard]] bool consistent() const override { return target_->consistent(); }
  [[nodiscard]] std::string name() const override { return target_->name(); }

 private:
  const Heuristic* target_;
};

}  // namespace mrmha
