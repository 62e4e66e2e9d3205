#pragma once
// Graph: the state space a planner searches.
//
// The graph generates successors and checks their validity; heuristics
// estimate cost-to-go; a Problem names start and goal; a planner searches.
// Contract:
//  * Edge costs are finite and >= min_edge_cost() > 0 (section 2.2: the bound
//    proofs need costs bounded below by a positive delta).
//  * successors() is const and must be safe to call from several threads at
//    once, each thread passing its own GraphContext (made by make_context()).
//    All mutable scratch (collision request objects, IK workspaces, buffers)
//    lives in that context, never in members of the graph. Graphs whose states
//    are discovered lazily (a StateRegistry filled during successor
//    generation) document their own locking for registration.
//  * StateIds are dense: every id handed out is < state_capacity().
//  * representation_of() names the representation a state belongs to (0 for
//    single-representation graphs); MR-MHA* inserts a successor only into the
//    queues of its own representation.
//  * A graph's own context type is recovered with context_cast<T>(ctx)
//    (checked in debug builds, free in release builds).

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "mrmha/engine/noncopyable.h"
#include "mrmha/engine/state_id.h"

namespace mrmha {

struct Edge {
  StateId to;
  double cost = 0.0;
};

/// Per-thread mutable scratch a graph needs for successor generation.
/// Graphs that need none use the base class as is.
class GraphContext : private NonCopyable<GraphContext> {
 public:
  virtual ~GraphContext() = default;
};

namespace detail {
[[noreturn]] inline void throw_bad_context(const std::type_info& have, const std::type_info& want) {
  throw std::logic_error(std::string("context_cast: the GraphContext is a ") + have.name() + ", not a " + want.name() +
                         " (a context made by another graph?)");
}
}  // namespace detail

/// `ctx` as the graph's own context type T, checked with dynamic_cast: throws
/// std::logic_error naming both types when `ctx` is not a T (a context made by
/// another graph).
template <class T>
[[nodiscard]] T& checked_context_cast(GraphContext& ctx) {
  static_assert(std::is_base_of_v<GraphContext, T>, "context_cast: T must derive from GraphContext");
  T* p = dynamic_cast<T*>(&ctx);
  if (p == nullptr) detail::throw_bad_context(typeid(ctx), typeid(T));
  return *p;
}
template <class T>
[[nodiscard]] const T& checked_context_cast(const GraphContext& ctx) {
  static_assert(std::is_base_of_v<GraphContext, T>, "context_cast: T must derive from GraphContext");
  const T* p = dynamic_cast<const T*>(&ctx);
  if (p == nullptr) detail::throw_bad_context(typeid(ctx), typeid(T));
  return *p;
}

/// The one cast from GraphContext& to a graph's own context type, for
/// successors() and evaluate_candidate(): static_cast in release builds
/// (NDEBUG: no cost per edge), checked_context_cast() otherwise and in every
/// sanitizer build (MRMHA_CHECKED_CASTS, set by cmake/MrmhaSanitizers.cmake).
template <class T>
[[nodiscard]] T& context_cast(GraphContext& ctx) {
#if defined(NDEBUG) && !defined(MRMHA_CHECKED_CASTS)
  static_assert(std::is_base_of_v<GraphContext, T>, "context_cast: T must derive from GraphContext");
  return static_cast<T&>(ctx);
#else
  return checked_context_cast<T>(ctx);
#endif
}
template <class T>
[[nodiscard]] const T& context_cast(const GraphContext& ctx) {
#if defined(NDEBUG) && !defined(MRMHA_CHECKED_CASTS)
  static_assert(std::is_base_of_v<GraphContext, T>, "context_cast: T must derive from GraphContext");
  return static_cast<const T&>(ctx);
#else
  return checked_context_cast<T>(ctx);
#endif
}

class Graph : private NonCopyable<Graph> {
 public:
  virtual ~Graph() = default;

  /// Appends the valid successors of `s` to `out` (which the caller cleared).
  virtual void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const = 0;

  /// A fresh per-thread context. One per worker thread; never shared.
  [[nodiscard]] virtual std::unique_ptr<GraphContext> make_context() const { return std::make_unique<GraphContext>(); }

  /// One more than the largest StateId handed out so far (side-table size).
  [[nodiscard]] virtual std::size_t state_capacity() const = 0;

  /// Whether `s` names a state of this graph that a robot may occupy
  /// (in bounds, not in collision). Planners report InvalidStart otherwise.
  [[nodiscard]] virtual bool is_valid_state(StateId s) const = 0;

  /// A positive lower bound on every edge cost.
  [[nodiscard]] virtual double min_edge_cost() const = 0;

  // Edge-level parallelism (optional). A graph whose validity checks are
  // costly (collision checks, IK) says so with costly_edges() and enumerates
  // the candidate edges of a state: candidate_count(s) candidates k = 0, 1, ...,
  // each checked on its own by evaluate_candidate(), which writes the edge and
  // returns true when candidate k is valid. successors(s) must yield exactly
  // the valid candidates in the order of k. The parallel planners then check
  // the candidates of one expansion concurrently, each thread with its own
  // context. Graphs with cheap edges keep the defaults.
  [[nodiscard]] virtual bool costly_edges() const { return false; }
  [[nodiscard]] virtual std::size_t candidate_count(StateId /*s*/) const { return 0; }
  [[nodiscard]] virtual bool evaluate_candidate(StateId /*s*/, std::size_t /*k*/, GraphContext& /*ctx*/,
                                                Edge& /*out*/) const {
    return false;
  }

  [[nodiscard]] virtual RepresentationId representation_of(StateId /*s*/) const { return 0; }
  [[nodiscard]] virtual std::size_t representation_count() const { return 1; }
  [[nodiscard]] virtual std::string representation_name(RepresentationId r) const { return "rep" + std::to_string(r); }

  /// Human-readable description of a state, for messages and debugging.
  [[nodiscard]] virtual std::string describe(StateId s) const { return "state " + std::to_string(s.value()); }
};

}  // namespace mrmha
