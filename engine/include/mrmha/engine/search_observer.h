#pragma once
// SearchObserver: what a planner reports while it searches, for tests,
// visualisation and statistics. Set one with Planner::set_observer().
//
// Every planner calls it, serial and parallel:
//  * on_expand(s, queue): s is expanded from `queue` (0 = the anchor, or the
//    only queue of weighted A*; IMHA*: the index of the search). Once per
//    expansion, before its successors are generated.
//  * on_insert(event): a state enters a queue or has its key updated there
//    (the start's insertions included).
//
// Threads: the serial planners call it on the thread that called solve(). The
// parallel engine calls it from its worker threads, always under its search
// lock: calls never overlap and come in one total order, so an observer needs
// no lock of its own, but it holds up every worker while it runs (keep it
// cheap; never block, never call back into the planner). An exception thrown
// by the observer ends the search and leaves solve(). Observers change nothing.

#include <cstddef>
#include <functional>

#include "mrmha/engine/state_id.h"

namespace mrmha {

/// A queue insertion or key update.
struct QueueInsertEvent {
  std::size_t queue = 0;           // 0 = anchor
  RepresentationId queue_rep = 0;  // representation the queue belongs to (anchor: the state's)
  StateId state;
};

class SearchObserver {
 public:
  virtual ~SearchObserver() = default;
  virtual void on_expand(StateId /*s*/, std::size_t /*queue*/) {}
  virtual void on_insert(const QueueInsertEvent& /*event*/) {}
};

/// An observer made of two optional callbacks (empty ones are skipped).
class CallbackObserver final : public SearchObserver {
 public:
  std::function<void(StateId, std::size_t)> expand;
  std::function<void(const QueueInsertEvent&)> insert;

  void on_expand(StateId s, std::size_t queue) override {
    if (expand) expand(s, queue);
  }
  void on_insert(const QueueInsertEvent& event) override {
    if (insert) insert(event);
  }
};

}  // namespace mrmha
