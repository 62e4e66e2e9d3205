#pragma once
// LazyGraph<Packed, Hash>: the base of a graph whose states are discovered
// while it is searched (a lattice too large to enumerate) and whose edges are
// costly candidates (collision checks, IK): footstep, ladder, crawl.
//
// It holds the states in a ConcurrentStateRegistry and writes the parts of the
// Graph contract that follow from that once: state_capacity() and
// is_valid_state() from the registry (ids dense), costly_edges(), and
// successors() as the valid candidates in the order of k. A derived graph
// provides candidate_count(), evaluate_candidate() (registering the states it
// reaches with intern()), make_context(), min_edge_cost() and describe().
//
// Threads: intern(), packed(), state_count() and successors() may run on any
// number of threads at once (the registry's guarantees); clear_states() never
// during a search. Errors: packed() throws std::out_of_range for an unknown id,
// intern() std::length_error when the registry is full (nothing registered).

#include <cstddef>
#include <functional>
#include <vector>

#include "mrmha/engine/concurrent_state_registry.h"
#include "mrmha/engine/graph.h"

namespace mrmha {

template <class Packed, class Hash = std::hash<Packed>>
class LazyGraph : public Graph {
 public:
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override {
    Edge e;
    const std::size_t n = candidate_count(s);
    for (std::size_t k = 0; k < n; ++k) {
      if (evaluate_candidate(s, k, ctx, e)) out.push_back(e);
    }
  }
  [[nodiscard]] std::size_t state_capacity() const override { return registry_.size(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return s.valid() && s.value() < registry_.size(); }
  [[nodiscard]] bool costly_edges() const override { return true; }

  /// States registered so far.
  [[nodiscard]] std::size_t state_count() const { return registry_.size(); }
  /// Forgets every state (their ids become invalid), so a new plan starts from
  /// an empty registry and planners' side tables stay as small as that plan.
  /// Never during a search.
  void clear_states() { registry_.clear(); }

 protected:
  /// The id of a packed state, registered if new (thread-safe).
  [[nodiscard]] StateId intern(const Packed& p) const { return registry_.intern(p); }
  /// A copy of the packed state of `s`.
  [[nodiscard]] Packed packed(StateId s) const { return registry_.get(s); }

 private:
  ConcurrentStateRegistry<Packed, Hash> registry_;
};

}  // namespace mrmha
