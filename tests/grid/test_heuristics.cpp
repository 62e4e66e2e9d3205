// Heuristics over grids: distance heuristics (values, flags), the exact
// backward-Dijkstra field, consistency on every edge of the shipped maps, and
// the misleading heuristic.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"
#include "mrmha/heuristics/dijkstra.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/grid_dijkstra.h"
#include "mrmha/heuristics/misleading.h"

#include "support/test_constants.h"
#include "test_support.h"

namespace mrmha::grid {
namespace {

using heuristics::EuclideanDistance;
using heuristics::ExactGridDistance;
using heuristics::GridDistanceField;
using heuristics::ManhattanDistance;
using heuristics::MisleadingHeuristic;
using heuristics::MisleadingOptions;
using heuristics::OctileDistance;
using heuristics::WellPlacement;

constexpr double kInf = std::numeric_limits<double>::infinity();
using mrmha::test::kSqrt2;

/// A projection that is not a grid graph (no dense fast path): states are
/// cells of a grid of width w, but numbered from the bottom row up.
class FlippedProjection final : public heuristics::Projection2D {
 public:
  FlippedProjection(std::int32_t w, std::int32_t h) : w_(w), h_(h) {}
  [[nodiscard]] Cell2 project(StateId s) const override {
    const auto w = static_cast<std::uint32_t>(w_);
    return Cell2{static_cast<std::int32_t>(s.value() % w), h_ - 1 - static_cast<std::int32_t>(s.value() / w)};
  }

 private:
  std::int32_t w_;
  std::int32_t h_;
};

// ---------------------------------------------------------------------------
// Distance heuristics
// ---------------------------------------------------------------------------

TEST(DistanceHeuristics, ValuesAndFlags) {
  const GridGraph g(OccupancyGrid2D(10, 10));
  const Cell2 goal{7, 2};
  const StateId s = g.state_of(1, 6);  // dx = 6, dy = 4
  const OctileDistance oct(g, goal);
  const EuclideanDistance euc(g, goal);
  const ManhattanDistance man8(g, goal, Connectivity::Eight);
  const ManhattanDistance man4(g, goal, Connectivity::Four);
  EXPECT_DOUBLE_EQ(oct.evaluate(s), 6.0 + 4.0 * (kSqrt2 - 1.0));
  EXPECT_DOUBLE_EQ(euc.evaluate(s), std::sqrt(36.0 + 16.0));
  EXPECT_DOUBLE_EQ(man8.evaluate(s), 10.0);
  EXPECT_EQ(oct.evaluate(g.state_of(goal)), 0.0);
  EXPECT_EQ(euc.evaluate(g.state_of(goal)), 0.0);
  EXPECT_EQ(man4.evaluate(g.state_of(goal)), 0.0);

  EXPECT_TRUE(oct.admissible());
  EXPECT_TRUE(oct.consistent());
  EXPECT_TRUE(euc.admissible());
  EXPECT_TRUE(euc.consistent());
  EXPECT_FALSE(man8.admissible());
  EXPECT_FALSE(man8.consistent());
  EXPECT_TRUE(man4.admissible());
  EXPECT_TRUE(man4.consistent());
  EXPECT_EQ(oct.name(), "octile");
  EXPECT_EQ(euc.name(), "euclidean");
  EXPECT_EQ(man4.name(), "manhattan");

  const OctileDistance w2(g, goal, 2.0);
  const OctileDistance w_half(g, goal, 0.5);
  EXPECT_DOUBLE_EQ(w2.evaluate(s), 2.0 * oct.evaluate(s));
  EXPECT_FALSE(w2.admissible());
  EXPECT_FALSE(w2.consistent());
  EXPECT_TRUE(w_half.admissible());
  EXPECT_TRUE(w_half.consistent());
  EXPECT_EQ(w2.name(), "octile(w=2)");
  EXPECT_EQ(w2.weight(), 2.0);
  EXPECT_EQ(w2.goal(), goal);
  EXPECT_FALSE(ManhattanDistance(g, goal, Connectivity::Four, 1.5).admissible());
  EXPECT_THROW(OctileDistance(g, goal, -1.0), std::invalid_argument);
  EXPECT_THROW(EuclideanDistance(g, goal, kInf), std::invalid_argument);
  EXPECT_THROW(ManhattanDistance(g, goal, Connectivity::Four, std::nan("")), std::invalid_argument);

  // Through a projection without the dense fast path.
  const FlippedProjection flipped(10, 10);
  const OctileDistance oct_flipped(flipped, goal);
  // State 1 + 6*10 is (1, 6) in the graph and (1, 3) in the flipped projection.
  EXPECT_DOUBLE_EQ(oct_flipped.evaluate(StateId{61}), 6.0 + 1.0 * (kSqrt2 - 1.0));
}

TEST(DistanceHeuristics, OctileIsExactOnEmptyGrid) {
  const GridGraph g(OccupancyGrid2D(12, 9));
  for (const Cell2 goal : {Cell2{0, 0}, Cell2{11, 8}, Cell2{5, 4}}) {
    const GridDistanceField f = heuristics::grid_dijkstra(g.grid(), goal);
    const OctileDistance oct(g, goal);
    const GridDistanceField f4 = heuristics::grid_dijkstra(g.grid(), goal, Connectivity::Four);
    const ManhattanDistance man(g, goal, Connectivity::Four);
    for (std::uint32_t s = 0; s < g.state_capacity(); ++s) {
      EXPECT_NEAR(oct.evaluate(StateId{s}), f.at_index(s), 1e-12);
      EXPECT_EQ(man.evaluate(StateId{s}), f4.at_index(s));
    }
  }
}

// ---------------------------------------------------------------------------
// Exact grid distance
// ---------------------------------------------------------------------------

TEST(ExactGridDistance, HandComputedField) {
  // x: 012345
  //    ....@.   y = 0
  //    ..@.@.   y = 1
  //    ....@.   y = 2
  const OccupancyGrid2D grid = OccupancyGrid2D::from_rows({"....@.", "..@.@.", "....@."});
  const GridGraph g(grid);
  const double expected8[3][6] = {
      {0, 1, 2, 3, kInf, kInf},
      {1, kSqrt2, kInf, 4, kInf, kInf},                     // (3,1): diagonal from (2,0) would cut (2,1)
      {2, 1 + kSqrt2, 2 + kSqrt2, 3 + kSqrt2, kInf, kInf},  // (2,2): diagonal from (1,1) would cut (2,1)
  };
  const double expected4[3][6] = {
      {0, 1, 2, 3, kInf, kInf},
      {1, 2, kInf, 4, kInf, kInf},
      {2, 3, 4, 5, kInf, kInf},
  };
  const ExactGridDistance h8(g, grid, Cell2{0, 0});
  const ExactGridDistance h4(g, grid, Cell2{0, 0}, Connectivity::Four);
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 6; ++x) {
      SCOPED_TRACE(testing::Message() << "(" << x << ", " << y << ")");
      EXPECT_DOUBLE_EQ(h8.field().at(x, y), expected8[y][x]);
      EXPECT_DOUBLE_EQ(h8.evaluate(g.state_of(x, y)), expected8[y][x]);
      EXPECT_DOUBLE_EQ(h4.evaluate(g.state_of(x, y)), expected4[y][x]);
    }
  }
  EXPECT_TRUE(h8.admissible());
  EXPECT_TRUE(h8.consistent());
  EXPECT_EQ(h8.name(), "exact-grid");
  EXPECT_EQ(h8.field().at(-1, 0), kInf);
  EXPECT_EQ(h8.field().at(6, 0), kInf);
  EXPECT_FALSE(h8.field().reachable(Cell2{5, 0}));
  EXPECT_TRUE(h8.field().reachable(Cell2{3, 2}));
  EXPECT_EQ(h8.evaluate(StateId{18}), kInf);  // out of range
  EXPECT_EQ(h8.evaluate(StateId::invalid()), kInf);

  // Weighted: scaled, infinity stays infinity, flags drop above 1.
  const ExactGridDistance w3(g, grid, Cell2{0, 0}, Connectivity::Eight, 3.0);
  EXPECT_DOUBLE_EQ(w3.evaluate(g.state_of(3, 2)), 3.0 * (3 + kSqrt2));
  EXPECT_EQ(w3.evaluate(g.state_of(5, 0)), kInf);
  EXPECT_FALSE(w3.admissible());
  EXPECT_FALSE(w3.consistent());
  EXPECT_EQ(w3.name(), "exact-grid(w=3)");
  const ExactGridDistance w0(g, grid, Cell2{0, 0}, Connectivity::Eight, 0.0);
  EXPECT_EQ(w0.evaluate(g.state_of(3, 2)), 0.0);
  EXPECT_EQ(w0.evaluate(g.state_of(5, 0)), kInf);  // not 0 * inf = NaN
  EXPECT_THROW(ExactGridDistance(g, grid, Cell2{0, 0}, Connectivity::Eight, -0.5), std::invalid_argument);

  // Through a projection without the fast path: state ids numbered bottom-up.
  const FlippedProjection flipped(6, 3);
  const ExactGridDistance hf(flipped, grid, Cell2{0, 0});
  EXPECT_DOUBLE_EQ(hf.evaluate(StateId{3}), 3 + kSqrt2);  // (3, 0) in ids = (3, 2) in the grid
  EXPECT_DOUBLE_EQ(hf.evaluate(StateId{13}), 1.0);        // (1, 2) in ids = (1, 0) in the grid
}

TEST(ExactGridDistance, BlockedOrOutsideGoalAndMultipleGoals) {
  const OccupancyGrid2D grid = OccupancyGrid2D::from_rows({".....", "..@..", "....."});
  for (const Cell2 goal : {Cell2{2, 1}, Cell2{-1, 0}, Cell2{5, 0}}) {
    const GridDistanceField f = heuristics::grid_dijkstra(grid, goal);
    for (double d : f.values()) EXPECT_EQ(d, kInf);
  }
  const Cell2 goals[] = {Cell2{0, 0}, Cell2{4, 2}};
  const GridDistanceField f = heuristics::grid_dijkstra(grid, goals);
  EXPECT_EQ(f.at(0, 0), 0.0);
  EXPECT_EQ(f.at(4, 2), 0.0);
  EXPECT_EQ(f.at(1, 0), 1.0);
  EXPECT_EQ(f.at(3, 2), 1.0);
  EXPECT_DOUBLE_EQ(f.at(4, 0), 2.0);
  EXPECT_EQ(f.at(2, 1), kInf);
  EXPECT_THROW(GridDistanceField(2, 2, std::vector<double>(3)), std::invalid_argument);
}

TEST(Dijkstra, GenericDenseDijkstra) {
  // A directed line 0 -> 1 -> 2 -> 3 with a shortcut 0 -> 3, run forward.
  auto edges = [](std::uint32_t u, auto&& relax) {
    if (u < 3) relax(u + 1, 1.0);
    if (u == 0) relax(3u, 2.5);
  };
  const heuristics::DijkstraSource src[] = {{0, 0.0}};
  const std::vector<double> d = heuristics::dense_dijkstra(5, src, edges);
  EXPECT_EQ(d, (std::vector<double>{0.0, 1.0, 2.0, 2.5, kInf}));
  // Two sources with initial costs.
  const heuristics::DijkstraSource two[] = {{0, 10.0}, {2, 0.5}};
  const std::vector<double> d2 = heuristics::dense_dijkstra(5, two, edges);
  EXPECT_EQ(d2, (std::vector<double>{10.0, 11.0, 0.5, 1.5, kInf}));
  const heuristics::DijkstraSource bad[] = {{7, 0.0}};
  EXPECT_THROW((void)heuristics::dense_dijkstra(5, bad, edges), std::out_of_range);
}

/// The exact field reproduces every optimal length of the shipped scenarios
/// (all of them on the small maps, a sample on the large ones, always
/// including the longest), within the README's tolerance.
TEST(ExactGridDistance, MatchesScenarioOptimalLengths) {
  struct Set {
    const char* map;
    const char* scen;
    std::size_t stride;
  };
  const Set sets[] = {
      {"arena.map", "arena.map.scen", 1},
      {"empty-8-8.map", "empty-8-8-random-1.scen", 1},
      {"maze-32-32-2.map", "maze-32-32-2-random-1.scen", 1},
      {"random-32-32-10.map", "random-32-32-10-random-1.scen", 1},
      {"room-32-32-4.map", "room-32-32-4-random-1.scen", 1},
      {"brc202d.map", "brc202d.map.scen", 53},
      {"maze512-1-0.map", "maze512-1-0.map.scen", 499},
  };
  for (const Set& set : sets) {
    SCOPED_TRACE(set.map);
    const MovingAiMap m = parse_map(test::movingai_dir() / set.map);
    const auto problems = parse_scenario(test::movingai_dir() / set.scen);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < problems.size(); ++i) {
      if (i % set.stride != 0 && i + 1 != problems.size()) continue;
      const ScenarioProblem& p = problems[i];
      const GridDistanceField f = heuristics::grid_dijkstra(m.grid, p.goal);
      const double d = f.at(p.start);
      ASSERT_TRUE(matches_optimal(p, d)) << "line " << p.line << ": dijkstra " << d << " vs " << p.optimal_text;
      // The field is symmetric: from the start back to the goal gives the same.
      const GridDistanceField back = heuristics::grid_dijkstra(m.grid, p.start);
      ASSERT_NEAR(back.at(p.goal), d, 1e-9);
      ++checked;
    }
    EXPECT_GT(checked, 10u);
  }
}

// ---------------------------------------------------------------------------
// Consistency on every edge
// ---------------------------------------------------------------------------

/// Largest violation of h(s) <= c(s, s') + h(s') over every edge of `g`,
/// relative to max(1, h(s)); +inf-valued states are skipped when both ends are
/// +inf. Also checks h(goal) == 0.
double worst_consistency_violation(const GridGraph& g, const Heuristic& h, StateId goal) {
  EXPECT_EQ(h.evaluate(goal), 0.0) << h.name();
  auto ctx = g.make_context();
  std::vector<Edge> out;
  double worst = -kInf;
  for (std::uint32_t i = 0; i < g.state_capacity(); ++i) {
    const StateId s{i};
    if (!g.is_valid_state(s)) continue;
    out.clear();
    g.successors(s, *ctx, out);
    const double hs = h.evaluate(s);
    for (const Edge& e : out) {
      const double ht = h.evaluate(e.to);
      if (std::isinf(hs) && std::isinf(ht)) continue;
      worst = std::max(worst, (hs - (e.cost + ht)) / std::max(1.0, std::abs(hs)));
    }
  }
  return worst;
}

TEST(Consistency, ConsistentHeuristicsOnEveryEdgeOfSeveralMaps) {
  const std::pair<const char*, const char*> sets[] = {
      {"arena.map", "arena.map.scen"},
      {"maze-32-32-2.map", "maze-32-32-2-random-1.scen"},
      {"random-32-32-10.map", "random-32-32-10-random-1.scen"},
      {"room-32-32-4.map", "room-32-32-4-random-1.scen"},
      {"brc202d.map", "brc202d.map.scen"},
  };
  for (const auto& [name, scen] : sets) {
    SCOPED_TRACE(name);
    const MovingAiMap m = parse_map(test::movingai_dir() / name);
    // Two goals: the first and the last problem's.
    const auto problems = parse_scenario(test::movingai_dir() / scen);
    for (const Cell2 goal : {problems.front().goal, problems.back().goal}) {
      for (Connectivity conn : {Connectivity::Eight, Connectivity::Four}) {
        SCOPED_TRACE(heuristics::to_string(conn));
        const GridGraph g(m.grid, conn);
        const StateId gs = g.state_of(goal);
        std::vector<std::unique_ptr<Heuristic>> hs;
        hs.push_back(std::make_unique<OctileDistance>(g, goal));
        hs.push_back(std::make_unique<EuclideanDistance>(g, goal));
        hs.push_back(std::make_unique<OctileDistance>(g, goal, 0.7));
        hs.push_back(std::make_unique<ExactGridDistance>(g, m.grid, goal, conn));
        hs.push_back(std::make_unique<ExactGridDistance>(g, m.grid, goal, conn, 0.5));
        if (conn == Connectivity::Four) hs.push_back(std::make_unique<ManhattanDistance>(g, goal, conn));
        const ExactGridDistance exact(g, m.grid, goal, conn);
        for (const auto& h : hs) {
          SCOPED_TRACE(h->name());
          ASSERT_TRUE(h->consistent());
          const double worst = worst_consistency_violation(g, *h, gs);
          // The exact field is consistent exactly in floating point; closed
          // forms to within rounding.
          if (dynamic_cast<const ExactGridDistance*>(h.get()) != nullptr) {
            EXPECT_LE(worst, 0.0);
          } else {
            EXPECT_LE(worst, 1e-12);
          }
          // Admissible: never above the exact cost-to-go.
          for (std::uint32_t i = 0; i < g.state_capacity(); ++i) {
            if (!g.is_valid_state(StateId{i})) continue;
            ASSERT_LE(h->evaluate(StateId{i}), exact.evaluate(StateId{i}) * (1 + 1e-12)) << g.describe(StateId{i});
          }
        }
      }
    }
  }
}

TEST(Consistency, FlagsThatSayInconsistentAreHonestlyInconsistentSomewhere) {
  const MovingAiMap m = parse_map(test::movingai_dir() / "empty-8-8.map");
  const GridGraph g(m.grid);
  const Cell2 goal{4, 4};
  const ManhattanDistance man8(g, goal, Connectivity::Eight);
  EXPECT_GT(worst_consistency_violation(g, man8, g.state_of(goal)), 0.1);
  const OctileDistance w2(g, goal, 2.0);
  EXPECT_GT(worst_consistency_violation(g, w2, g.state_of(goal)), 0.1);
}

// ---------------------------------------------------------------------------
// Misleading heuristic
// ---------------------------------------------------------------------------

/// Greedy best-first search on h alone; returns the number of expansions to
/// reach `goal` (or of the whole reachable space).
std::size_t greedy_expansions(const GridGraph& g, const Heuristic& h, StateId start, StateId goal) {
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<std::uint8_t> seen(g.state_capacity(), 0);
  open.emplace(h.evaluate(start), start.value());
  seen[start.value()] = 1;
  std::size_t expansions = 0;
  while (!open.empty()) {
    const StateId s{open.top().second};
    open.pop();
    ++expansions;
    if (s == goal) break;
    g.for_each_successor(s, [&](StateId t, double) {
      if (seen[t.value()] == 0) {
        seen[t.value()] = 1;
        open.emplace(h.evaluate(t), t.value());
      }
    });
  }
  return expansions;
}

TEST(Misleading, FlagsDeterminismAndShape) {
  const MovingAiMap m = parse_map(test::movingai_dir() / "room-32-32-4.map");
  const GridGraph g(m.grid);
  const Cell2 goal{9, 0};
  const MisleadingHeuristic a(g, m.grid, goal, MisleadingOptions{.seed = 7});
  const MisleadingHeuristic b(g, m.grid, goal, MisleadingOptions{.seed = 7});
  const MisleadingHeuristic c(g, m.grid, goal, MisleadingOptions{.seed = 8});
  EXPECT_FALSE(a.admissible());
  EXPECT_FALSE(a.consistent());
  EXPECT_EQ(a.name(), "misleading(wells=8,seed=7)");
  ASSERT_EQ(a.wells().size(), 8u);
  EXPECT_EQ(a.wells(), b.wells());
  EXPECT_NE(a.wells(), c.wells());
  EXPECT_DOUBLE_EQ(a.radius(), 4.0);  // max(4, 32 / 8)
  double max_dist = 0.0;
  for (std::size_t i = 0; i < m.grid.size(); ++i) {
    if (m.grid.passable_at(i)) max_dist = std::max(max_dist, heuristics::octile_distance(m.grid.cell(i), goal));
  }
  for (const Cell2& w : a.wells()) {
    EXPECT_TRUE(m.grid.passable(w));
    EXPECT_GE(heuristics::octile_distance(w, goal), 0.5 * max_dist);  // FarFromGoal
    EXPECT_EQ(a.value_at(w), 0.0);  // depth_fraction 1: the centre looks like the goal
  }
  for (std::uint32_t s = 0; s < g.state_capacity(); ++s) {
    ASSERT_EQ(a.evaluate(StateId{s}), b.evaluate(StateId{s}));
    ASSERT_GE(a.evaluate(StateId{s}), 0.0);
    ASSERT_LE(a.evaluate(StateId{s}), heuristics::octile_distance(g.cell_of(StateId{s}), goal) + 1e-12);
  }
  EXPECT_EQ(a.evaluate(g.state_of(goal)), 0.0);
  // Outside the grid (through a projection): plain scaled octile.
  EXPECT_DOUBLE_EQ(a.value_at(Cell2{-3, 0}), 12.0);

  const MisleadingHeuristic scaled(g, m.grid, goal, MisleadingOptions{.seed = 7, .scale = 2.5});
  EXPECT_EQ(scaled.name(), "misleading(wells=8,seed=7,scale=2.5)");
  const MisleadingHeuristic none(g, m.grid, goal, MisleadingOptions{.wells = 0});
  EXPECT_TRUE(none.wells().empty());
  const MisleadingHeuristic random(g, m.grid, goal,
                                   MisleadingOptions{.seed = 3, .wells = 50, .placement = WellPlacement::Random});
  EXPECT_EQ(random.wells().size(), 50u);
  EXPECT_THROW(MisleadingHeuristic(g, m.grid, goal, MisleadingOptions{.wells = -1}), std::invalid_argument);
  EXPECT_THROW(MisleadingHeuristic(g, m.grid, goal, MisleadingOptions{.scale = -1.0}), std::invalid_argument);
}

TEST(Misleading, IsReallyInconsistentAndTrapsGreedySearch) {
  for (const char* name : {"arena.map", "room-32-32-4.map", "brc202d.map", "maze-32-32-2.map"}) {
    SCOPED_TRACE(name);
    const MovingAiMap m = parse_map(test::movingai_dir() / name);
    const GridGraph g(m.grid);
    // A goal at the first passable cell of the middle row.
    Cell2 goal{0, m.grid.height() / 2};
    while (!m.grid.passable(goal)) ++goal.x;
    const MisleadingHeuristic mis(g, m.grid, goal, MisleadingOptions{.seed = 42});
    EXPECT_GT(worst_consistency_violation(g, mis, g.state_of(goal)), 0.1);
  }

  // Greedy best-first search from the far side of a map gets drawn into the
  // wells: many more expansions than with plain octile distance.
  const MovingAiMap m = parse_map(test::movingai_dir() / "arena.map");
  const GridGraph g(m.grid);
  const auto problems = parse_scenario(test::movingai_dir() / "arena.map.scen");
  std::size_t with_octile = 0;
  std::size_t with_misleading = 0;
  for (std::size_t i = problems.size() - 20; i < problems.size(); ++i) {
    const ScenarioProblem& p = problems[i];
    const OctileDistance oct(g, p.goal);
    const MisleadingHeuristic mis(g, m.grid, p.goal, MisleadingOptions{.seed = i});
    with_octile += greedy_expansions(g, oct, g.state_of(p.start), g.state_of(p.goal));
    with_misleading += greedy_expansions(g, mis, g.state_of(p.start), g.state_of(p.goal));
  }
  EXPECT_GT(with_misleading, 2 * with_octile) << with_misleading << " vs " << with_octile;
}

}  // namespace
}  // namespace mrmha::grid
