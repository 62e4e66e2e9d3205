#pragma once
// The graph conformance suite (after OMPL's StateSpaceTest.h: run it on every
// Graph of the project). check_graph_conformance() examines the states around
// some roots, first concurrently from several threads (each with its own
// context, registering states at once), then serially, and records a gtest
// failure for every breach of the Graph contract (engine/.../graph.h):
//  * concurrent successor generation equals serial generation (same ids, same
//    costs, same order), and generating twice gives the same result;
//  * with candidates (candidate_count(s) > 0), the valid candidates, in the
//    order of k, are exactly successors(s);
//  * every cost is finite and at least min_edge_cost() > 0;
//  * ids are dense: every id handed out is valid, < state_capacity() and
//    is_valid_state(); representation_of() < representation_count();
//    describe() is not empty; optionally, no two ids name one state.
// Threads: run from a test labelled "threaded" (CI runs those under TSan).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/graph.h"

namespace mrmha::test {

struct ConformanceOptions {
  std::vector<StateId> roots;     // states to examine (registered already); at least one
  unsigned threads = 2;           // concurrent walkers
  bool expand_successors = true;  // also examine every successor of every root
  int walk_steps = 20;            // random steps from every root, per thread
  std::uint64_t seed = 7;
  std::size_t min_checked = 10;  // fewer examined states is a failure (the walk got stuck)
  /// Also check that the valid ids below state_capacity() name distinct states (distinct
  /// describe()): for graphs whose registry must never hand out two ids for one state.
  bool distinct_states = false;
};

struct ConformanceReport {
  std::size_t states = 0;           // distinct states examined
  std::size_t edges = 0;            // successor edges compared
  std::size_t cross_rep_edges = 0;  // of those, between two representations (transitions)
};

namespace detail {

using EdgeList = std::vector<std::pair<std::uint32_t, double>>;

inline EdgeList successor_list(const Graph& g, StateId s, GraphContext& ctx) {
  std::vector<Edge> out;
  g.successors(s, ctx, out);
  EdgeList l;
  l.reserve(out.size());
  for (const Edge& e : out) l.emplace_back(e.to.value(), e.cost);
  return l;
}

/// What one walker saw: the successors of every state it examined.
inline std::map<std::uint32_t, EdgeList> walk(const Graph& g, const ConformanceOptions& o, unsigned t) {
  std::map<std::uint32_t, EdgeList> seen;
  auto ctx = g.make_context();
  std::mt19937_64 rng(o.seed + t);
  const auto examine = [&](StateId s) -> const EdgeList& {
    auto it = seen.find(s.value());
    if (it == seen.end()) it = seen.emplace(s.value(), successor_list(g, s, *ctx)).first;
    return it->second;
  };
  for (std::size_t i = 0; i < o.roots.size(); ++i) {
    const StateId root = o.roots[t % 2 == 0 ? i : o.roots.size() - 1 - i];  // odd walkers go the other way
    const EdgeList first = examine(root);
    if (o.expand_successors) {
      for (const auto& e : first) (void)examine(StateId{e.first});
    }
    StateId s = root;
    for (int k = 0; k < o.walk_steps; ++k) {
      const EdgeList& succ = examine(s);
      if (succ.empty()) break;
      s = StateId{succ[std::uniform_int_distribution<std::size_t>(0, succ.size() - 1)(rng)].first};
    }
  }
  return seen;
}

inline void check_state(const Graph& g, StateId s, const EdgeList& edges, GraphContext& ctx, ConformanceReport& r) {
  const std::string what = g.describe(s);
  EXPECT_FALSE(what.empty()) << "describe() of state " << s.value() << " is empty";
  EXPECT_LT(g.representation_of(s), g.representation_count()) << what;
  const double min_cost = g.min_edge_cost();
  EXPECT_GT(min_cost, 0.0);
  for (const auto& [to, cost] : edges) {
    const StateId t{to};
    EXPECT_TRUE(t.valid()) << what;
    EXPECT_LT(to, g.state_capacity()) << what << ": successor id beyond state_capacity()";
    EXPECT_TRUE(g.is_valid_state(t)) << what << " -> " << to;
    EXPECT_TRUE(std::isfinite(cost)) << what << " -> " << to;
    EXPECT_GE(cost, min_cost) << what << " -> " << g.describe(t) << ": cost below min_edge_cost()";
    if (g.representation_of(t) != g.representation_of(s)) ++r.cross_rep_edges;
    ++r.edges;
  }
  const std::size_t k = g.candidate_count(s);
  if (k == 0) return;
  EdgeList from_candidates;
  for (std::size_t i = 0; i < k; ++i) {
    Edge e;
    if (g.evaluate_candidate(s, i, ctx, e)) from_candidates.emplace_back(e.to.value(), e.cost);
  }
  EXPECT_EQ(from_candidates, edges) << what << ": the valid candidates are not successors() in order";
}

}  // namespace detail

/// Runs the suite; see the header comment. The returned counts let a test ask
/// for more (e.g. that transitions were among the edges compared).
inline ConformanceReport check_graph_conformance(const Graph& g, const ConformanceOptions& o) {
  ConformanceReport r;
  EXPECT_FALSE(o.roots.empty()) << "check_graph_conformance: no roots";
  for (const StateId s : o.roots) EXPECT_TRUE(s.valid() && g.is_valid_state(s)) << "root " << s.value();
  std::vector<std::map<std::uint32_t, detail::EdgeList>> seen(std::max(1U, o.threads));
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 0; t < seen.size(); ++t) pool.emplace_back([&, t] { seen[t] = detail::walk(g, o, t); });
  }
  auto ctx = g.make_context();
  std::map<std::uint32_t, detail::EdgeList> serial;
  for (const auto& per_thread : seen) {
    for (const auto& [id, edges] : per_thread) {
      auto it = serial.find(id);
      if (it == serial.end()) {
        it = serial.emplace(id, detail::successor_list(g, StateId{id}, *ctx)).first;
        EXPECT_EQ(detail::successor_list(g, StateId{id}, *ctx), it->second)
            << g.describe(StateId{id}) << ": two serial generations differ";
        detail::check_state(g, StateId{id}, it->second, *ctx, r);
      }
      EXPECT_EQ(it->second, edges) << g.describe(StateId{id}) << ": concurrent generation differs from serial";
    }
  }
  r.states = serial.size();
  EXPECT_GE(r.states, o.min_checked) << "the walks examined too few states";
  if (o.distinct_states) {
    std::map<std::string, std::uint32_t> names;
    for (std::uint32_t i = 0; i < g.state_capacity(); ++i) {
      if (!g.is_valid_state(StateId{i})) continue;
      const auto [it, fresh] = names.emplace(g.describe(StateId{i}), i);
      EXPECT_TRUE(fresh) << "ids " << it->second << " and " << i << " both name " << it->first;
    }
  }
  return r;
}

}  // namespace mrmha::test
