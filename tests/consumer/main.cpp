// Consumer check: compiles and links against an installed mrmha only.
//
// Builds a 1D chain graph 0 - 1 - ... - (N-1) whose states are registered in a
// StateRegistry, plans from one end to the other and checks the path. It runs
// a small Dijkstra written here over IndexedHeap + PerState (exercising the
// header-only parts and to_string(SearchStatus) from the compiled library),
// and, when the installed headers have it, mrmha::WeightedAStar.
// Exit status 0 on success, 1 on any failed check.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "mrmha/engine/concurrent_state_registry.h"
#include "mrmha/engine/graph.h"
#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/open_lists/indexed_heap.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/search_result.h"
#include "mrmha/engine/state_registry.h"
#include "mrmha/engine/termination.h"

#if __has_include("mrmha/engine/planners/weighted_astar.h")
#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/planners/weighted_astar.h"
#define MRMHA_CONSUMER_HAS_WEIGHTED_ASTAR 1
#else
#define MRMHA_CONSUMER_HAS_WEIGHTED_ASTAR 0
#endif

namespace {

int g_passes = 0;
int g_failures = 0;

void check(bool ok, const char* what) {
  if (ok) {
    ++g_passes;
  } else {
    std::fprintf(stderr, "consumer: FAILED: %s\n", what);
    ++g_failures;
  }
}

/// States are the integer positions 0..n-1, registered in order; each edge to a
/// neighbouring position costs 1.
class ChainGraph final : public mrmha::Graph {
 public:
  explicit ChainGraph(int n) : n_(n) {
    for (int x = 0; x < n; ++x) registry_.insert(x);
  }

  void successors(mrmha::StateId s, mrmha::GraphContext& /*ctx*/, std::vector<mrmha::Edge>& out) const override {
    const int x = registry_.lookup(s);
    for (const int nx : {x - 1, x + 1}) {
      const mrmha::StateId t = registry_.find(nx);
      if (t.valid()) out.push_back(mrmha::Edge{t, 1.0});
    }
  }
  [[nodiscard]] std::size_t state_capacity() const override { return registry_.size(); }
  [[nodiscard]] bool is_valid_state(mrmha::StateId s) const override {
    return s.valid() && s.value() < registry_.size();
  }
  [[nodiscard]] double min_edge_cost() const override { return 1.0; }

  [[nodiscard]] mrmha::StateId id_of(int x) const { return registry_.find(x); }
  [[nodiscard]] int position_of(mrmha::StateId s) const { return registry_.lookup(s); }
  [[nodiscard]] int size() const { return n_; }

 private:
  int n_;
  mrmha::StateRegistry<int> registry_;
};

/// Dijkstra (A* with h = 0) over IndexedHeap and PerState side tables.
mrmha::SearchResult dijkstra(const ChainGraph& graph, const mrmha::Problem& problem, const mrmha::Heuristic& h) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  mrmha::SearchResult result;
  mrmha::PerState<double> g(kInf);
  mrmha::PerState<mrmha::StateId> parent(mrmha::StateId::invalid());
  mrmha::IndexedHeap open;
  const auto ctx = graph.make_context();
  std::vector<mrmha::Edge> succ;

  g[problem.start] = 0.0;
  open.push_or_update(problem.start, mrmha::SearchKey{h.evaluate(problem.start), 0.0});
  while (!open.empty()) {
    const mrmha::StateId s = open.pop().id;
    if (problem.goal->contains(s)) {
      for (mrmha::StateId p = s; p.valid(); p = parent.get(p)) result.path.insert(result.path.begin(), p);
      result.cost = g.get(s);
      result.bound = 1.0;
      result.status = mrmha::SearchStatus::Solved;
      return result;
    }
    ++result.expansions;
    succ.clear();
    graph.successors(s, *ctx, succ);
    result.generated += succ.size();
    for (const mrmha::Edge& e : succ) {
      const double gn = g.get(s) + e.cost;
      if (gn < g.get(e.to)) {
        g[e.to] = gn;
        parent[e.to] = s;
        open.push_or_update(e.to, mrmha::SearchKey{gn + h.evaluate(e.to), 0.0});
      }
    }
  }
  result.status = mrmha::SearchStatus::NoSolution;
  return result;
}

void check_chain_path(const ChainGraph& graph, const mrmha::SearchResult& r, const char* who) {
  std::printf("consumer: %s: %s, cost %g, %zu states, %llu expansions\n", who,
              std::string(mrmha::to_string(r.status)).c_str(), r.cost, r.path.size(),
              static_cast<unsigned long long>(r.expansions));
  check(r.solved(), "the chain is solved");
  check(r.cost == static_cast<double>(graph.size() - 1), "the cost is n - 1");
  check(r.path.size() == static_cast<std::size_t>(graph.size()), "the path visits every state once");
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    check(graph.position_of(r.path[i]) == static_cast<int>(i), "the path walks the chain in order");
  }
}

void run_checks() {
  constexpr int kN = 16;
  const ChainGraph graph(kN);
  const mrmha::ZeroHeuristic zero;
  const mrmha::StateGoal goal(graph.id_of(kN - 1), true);
  const mrmha::Problem problem{graph.id_of(0), &goal};

  // Registry round trip.
  check(graph.state_capacity() == static_cast<std::size_t>(kN), "the registry holds n states");
  check(graph.position_of(graph.id_of(7)) == 7, "registry lookup inverts find");
  check(!graph.id_of(kN).valid(), "an unregistered state has no id");

  check_chain_path(graph, dijkstra(graph, problem, zero), "Dijkstra over IndexedHeap");

  // The thread-safe registry (header-only, over TBB) from the installed tree.
  mrmha::ConcurrentStateRegistry<int> shared;
  check(shared.intern(41).value() == 0 && shared.intern(42).value() == 1 && shared.intern(41).value() == 0,
        "ConcurrentStateRegistry hands out dense ids");
  check(shared.get(mrmha::StateId{1}) == 42 && shared.size() == 2, "ConcurrentStateRegistry round trip");

#if MRMHA_CONSUMER_HAS_WEIGHTED_ASTAR
  mrmha::WeightedAStar planner(graph, zero, mrmha::PlannerConfig::defaults(mrmha::PlannerKind::AStar));
  const mrmha::SearchResult r = planner.solve(problem, mrmha::Termination{}.with_expansion_budget(1000));
  check_chain_path(graph, r, planner.name().c_str());
  check(r.bound == 1.0, "A* with h = 0 proves bound 1");
  mrmha::HeuristicLists lists;
  lists.anchor = &zero;
  lists.inadmissible.resize(1);
  const auto made = mrmha::make_planner(graph, lists, mrmha::PlannerConfig::defaults(mrmha::PlannerKind::AStar));
  check_chain_path(graph, made->solve(problem), "make_planner(astar)");
#else
  std::printf("consumer: mrmha/engine/planners/weighted_astar.h not installed; planner check skipped\n");
#endif
}

}  // namespace

int main() {
  try {
    run_checks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: FAILED: exception: %s\n", e.what());
    ++g_failures;
  }
  std::printf("consumer: %d passed, %d failed\n", g_passes, g_failures);
  return g_failures == 0 ? 0 : 1;
}
