// The graph conformance suite (support/graph_conformance.h) on the graphs that
// need no robot: Moving AI grids (8- and 4-connected), the multi-level scenes
// and the engine's test lattices. The humanoid graphs run it in their own
// *_threads tests. Labelled "threaded" (two walkers at once): CI also runs it
// under ThreadSanitizer.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/multilevel/multilevel_graph.h"
#include "mrmha/multilevel/scene.h"

#include "support/explicit_graph.h"
#include "support/graph_conformance.h"

namespace mrmha {
namespace {

TEST(GraphConformance, MovingAiGrids) {
  // Paths joined by operator/ (std::string's operator+ here trips g++ 12's false -Warray-bounds with the
  // precompiled header, tests/CMakeLists.txt).
  const std::filesystem::path dir = std::filesystem::path(MRMHA_DATA_DIR) / "movingai";
  const grid::MovingAiMap map = grid::parse_map(dir / "arena.map");
  for (const auto c : {heuristics::Connectivity::Eight, heuristics::Connectivity::Four}) {
    const grid::GridGraph g(map.grid, c);
    const grid::ScenarioProblem p = grid::parse_scenario(dir / "arena.map.scen")[5];
    test::ConformanceOptions o;
    o.roots = {g.state_of(p.start), g.state_of(p.goal)};
    o.walk_steps = 200;
    o.distinct_states = true;
    EXPECT_GE(test::check_graph_conformance(g, o).states, 100U);
  }
}

TEST(GraphConformance, MultiLevelScenes) {
  for (const char* name : {"two_level.txt", "three_level.txt", "local_minimum.txt"}) {
    const multilevel::MultiLevelGraph g(multilevel::parse_scene(std::filesystem::path(MRMHA_SCENES_DIR) / name));
    test::ConformanceOptions o;
    o.roots = {g.point_state("start")};
    o.walk_steps = 300;
    o.distinct_states = true;
    const test::ConformanceReport r = test::check_graph_conformance(g, o);
    EXPECT_GE(r.states, 50U) << name;
  }
}

TEST(GraphConformance, TestLattices) {
  const test::LatticeGraph open(30, 20);
  test::ConformanceOptions o;
  o.roots = {open.at(0, 0), open.at(29, 19)};
  o.walk_steps = 100;
  (void)test::check_graph_conformance(open, o);
  const test::RandomLattice random(40, 40, 0.2, 3);
  std::mt19937_64 rng(5);
  o.roots = {random.random_free(rng), random.random_free(rng)};
  o.distinct_states = true;
  (void)test::check_graph_conformance(random, o);
}

/// A lattice that breaks the contract on purpose: one edge cheaper than
/// min_edge_cost(), or candidates that are not successors() in order.
class BrokenLattice final : public Graph {
 public:
  enum class Fault { CheapEdge, CandidateOrder, IdBeyondCapacity };
  explicit BrokenLattice(Fault f) : fault_(f) {}
  void successors(StateId s, GraphContext& /*ctx*/, std::vector<Edge>& out) const override {
    for (std::size_t k = 0; k < 2; ++k) {
      Edge e;
      if (candidate(s, k, e)) out.push_back(e);
    }
    if (fault_ == Fault::CandidateOrder && out.size() == 2) std::swap(out[0], out[1]);
  }
  [[nodiscard]] std::size_t candidate_count(StateId /*s*/) const override { return 2; }
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& /*ctx*/, Edge& out) const override {
    return candidate(s, k, out);
  }
  [[nodiscard]] std::size_t state_capacity() const override { return kN; }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return s.value() < kN; }
  [[nodiscard]] double min_edge_cost() const override { return 1.0; }

 private:
  static constexpr std::uint32_t kN = 50;
  bool candidate(StateId s, std::size_t k, Edge& out) const {  // a ring, both ways
    const std::uint32_t to = k == 0 ? (s.value() + 1) % kN : (s.value() + kN - 1) % kN;
    out.to = StateId{fault_ == Fault::IdBeyondCapacity && to == 7 ? kN + 3 : to};
    out.cost = fault_ == Fault::CheapEdge && to == 3 ? 0.5 : 1.0;
    return true;
  }
  Fault fault_;
};

/// The failure messages the suite records on a broken graph (intercepted, so they do not fail this test).
std::vector<std::string> failures_on(BrokenLattice::Fault f) {
  testing::TestPartResultArray results;
  {
    const testing::ScopedFakeTestPartResultReporter intercept(
        testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    const BrokenLattice g(f);
    test::ConformanceOptions o;
    o.roots = {StateId{0}, StateId{10}};
    o.walk_steps = 200;
    o.threads = 1;
    (void)test::check_graph_conformance(g, o);
  }
  std::vector<std::string> out;
  for (int i = 0; i < results.size(); ++i) out.emplace_back(results.GetTestPartResult(i).message());
  return out;
}

/// Every failure names `what` (and there is at least one).
void expect_only(const std::vector<std::string>& failures, const std::string& what) {
  EXPECT_FALSE(failures.empty()) << "the suite missed: " << what;
  for (const std::string& f : failures) EXPECT_NE(f.find(what), std::string::npos) << f;
}

TEST(GraphConformance, CatchesBrokenGraphs) {
  expect_only(failures_on(BrokenLattice::Fault::CheapEdge), "cost below min_edge_cost()");
  expect_only(failures_on(BrokenLattice::Fault::CandidateOrder), "the valid candidates are not successors() in order");
  const std::vector<std::string> beyond = failures_on(BrokenLattice::Fault::IdBeyondCapacity);
  EXPECT_FALSE(beyond.empty());
  EXPECT_NE(beyond.front().find("successor id beyond state_capacity()"), std::string::npos) << beyond.front();
}

}  // namespace
}  // namespace mrmha
