// GridGraph: ids, validity, successors (no corner cutting, 4-connectivity),
// cross-checked against the reference move rule on the shipped maps.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/movingai.h"

#include "support/test_constants.h"
#include "test_support.h"

namespace mrmha::grid {
namespace {

using heuristics::kGridMoves;
using heuristics::move_allowed;

/// (x, y, cost) of the successors of (x, y), sorted.
std::vector<std::tuple<int, int, double>> succ(const GridGraph& g, int x, int y) {
  auto ctx = g.make_context();
  std::vector<Edge> out;
  g.successors(g.state_of(x, y), *ctx, out);
  std::vector<std::tuple<int, int, double>> r;
  for (const Edge& e : out) {
    const Cell2 c = g.cell_of(e.to);
    r.emplace_back(c.x, c.y, e.cost);
  }
  std::sort(r.begin(), r.end());
  return r;
}

using mrmha::test::kSqrt2;

TEST(GridGraph, IdsAndValidity) {
  const GridGraph g(OccupancyGrid2D::from_rows({"...", ".@.", "..."}));
  EXPECT_EQ(g.state_capacity(), 9u);
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 3);
  EXPECT_EQ(g.min_edge_cost(), 1.0);
  EXPECT_EQ(g.representation_count(), 1u);
  EXPECT_EQ(g.state_of(2, 1), StateId{5});
  EXPECT_EQ(g.cell_of(StateId{7}), (Cell2{1, 2}));
  EXPECT_EQ(g.project(StateId{7}), (Cell2{1, 2}));
  EXPECT_EQ(g.dense_grid_width(), 3);
  EXPECT_FALSE(g.state_of(3, 0).valid());
  EXPECT_FALSE(g.state_of(-1, 0).valid());
  EXPECT_FALSE(g.state_of(0, 3).valid());
  EXPECT_TRUE(g.is_valid_state(StateId{0}));
  EXPECT_FALSE(g.is_valid_state(StateId{4}));  // blocked
  EXPECT_FALSE(g.is_valid_state(StateId{9}));  // out of range
  EXPECT_FALSE(g.is_valid_state(StateId::invalid()));
  EXPECT_EQ(g.describe(StateId{5}), "(2, 1)");
  EXPECT_EQ(g.describe(StateId{0}), "(0, 0)");
  EXPECT_EQ(g.describe(StateId{9}), "invalid grid state 9");
  for (std::uint32_t i = 0; i < 9; ++i) EXPECT_EQ(g.state_of(g.cell_of(StateId{i})), StateId{i});
}

TEST(GridGraph, OpenGridEightAndFour) {
  const OccupancyGrid2D open(3, 3);
  const GridGraph g8(open);
  const GridGraph g4(open, Connectivity::Four);
  EXPECT_EQ(g8.connectivity(), Connectivity::Eight);
  using S = std::vector<std::tuple<int, int, double>>;
  EXPECT_EQ(
      succ(g8, 1, 1),
      (S{{0, 0, kSqrt2}, {0, 1, 1}, {0, 2, kSqrt2}, {1, 0, 1}, {1, 2, 1}, {2, 0, kSqrt2}, {2, 1, 1}, {2, 2, kSqrt2}}));
  EXPECT_EQ(succ(g4, 1, 1), (S{{0, 1, 1}, {1, 0, 1}, {1, 2, 1}, {2, 1, 1}}));
  // Borders: no wrap-around to the other side of the grid or the next row.
  EXPECT_EQ(succ(g8, 0, 0), (S{{0, 1, 1}, {1, 0, 1}, {1, 1, kSqrt2}}));
  EXPECT_EQ(succ(g8, 2, 0), (S{{1, 0, 1}, {1, 1, kSqrt2}, {2, 1, 1}}));
  EXPECT_EQ(succ(g8, 2, 2), (S{{1, 1, kSqrt2}, {1, 2, 1}, {2, 1, 1}}));
  EXPECT_EQ(succ(g4, 0, 2), (S{{0, 1, 1}, {1, 2, 1}}));
}

TEST(GridGraph, NoCornerCutting) {
  using S = std::vector<std::tuple<int, int, double>>;
  // Around a blocked centre no diagonal is possible: each would cut its corner.
  const GridGraph g(OccupancyGrid2D::from_rows({"...", ".@.", "..."}));
  EXPECT_EQ(succ(g, 0, 0), (S{{0, 1, 1}, {1, 0, 1}}));
  EXPECT_EQ(succ(g, 0, 1), (S{{0, 0, 1}, {0, 2, 1}}));
  EXPECT_EQ(succ(g, 1, 0), (S{{0, 0, 1}, {2, 0, 1}}));
  EXPECT_EQ(succ(g, 1, 1), S{});  // blocked cells have no successors

  // One orthogonal neighbour blocked is enough to forbid the diagonal.
  const GridGraph one(OccupancyGrid2D::from_rows({"..", "@."}));
  EXPECT_EQ(succ(one, 0, 0), (S{{1, 0, 1}}));
  EXPECT_EQ(succ(one, 1, 1), (S{{1, 0, 1}}));
  // No squeezing between two blocked cells either.
  const GridGraph squeeze(OccupancyGrid2D::from_rows({".@", "@."}));
  EXPECT_EQ(succ(squeeze, 0, 0), S{});
  EXPECT_EQ(succ(squeeze, 1, 1), S{});
  // Both orthogonal neighbours free: the diagonal is allowed.
  const GridGraph free2(OccupancyGrid2D::from_rows({"..", ".."}));
  EXPECT_EQ(succ(free2, 0, 0), (S{{0, 1, 1}, {1, 0, 1}, {1, 1, kSqrt2}}));
}

TEST(GridGraph, SuccessorsAppendAndForEachAgrees) {
  const GridGraph g(OccupancyGrid2D(4, 4));
  auto ctx = g.make_context();
  std::vector<Edge> out;
  g.successors(g.state_of(1, 1), *ctx, out);
  g.successors(g.state_of(0, 0), *ctx, out);  // appends
  EXPECT_EQ(out.size(), 8u + 3u);
  std::vector<Edge> via_callback;
  g.for_each_successor(g.state_of(1, 1), [&](StateId to, double c) { via_callback.push_back(Edge{to, c}); });
  ASSERT_EQ(via_callback.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(via_callback[i].to, out[i].to);
    EXPECT_EQ(via_callback[i].cost, out[i].cost);
  }
  out.clear();
  g.successors(StateId{16}, *ctx, out);
  g.successors(StateId::invalid(), *ctx, out);
  EXPECT_TRUE(out.empty());
}

TEST(GridGraph, MatchesReferenceMoveRuleOnShippedMaps) {
  for (const char* name : {"arena.map", "maze-32-32-2.map", "random-32-32-10.map", "room-32-32-4.map", "brc202d.map"}) {
    SCOPED_TRACE(name);
    const MovingAiMap m = parse_map(test::movingai_dir() / name);
    for (Connectivity conn : {Connectivity::Eight, Connectivity::Four}) {
      const GridGraph g(m.grid, conn);
      auto ctx = g.make_context();
      std::vector<Edge> out;
      std::size_t edges = 0;
      for (std::uint32_t s = 0; s < g.state_capacity(); ++s) {
        out.clear();
        g.successors(StateId{s}, *ctx, out);
        const Cell2 c = m.grid.cell(s);
        std::vector<Edge> expected;
        for (std::size_t k = 0; k < heuristics::move_count(conn); ++k) {
          if (move_allowed(m.grid, c, kGridMoves[k])) {
            expected.push_back(
                Edge{StateId{static_cast<std::uint32_t>(m.grid.index(c.x + kGridMoves[k].dx, c.y + kGridMoves[k].dy))},
                     kGridMoves[k].cost});
          }
        }
        ASSERT_EQ(out.size(), expected.size()) << "at " << g.describe(StateId{s});
        for (std::size_t i = 0; i < out.size(); ++i) {
          ASSERT_EQ(out[i].to, expected[i].to) << "at " << g.describe(StateId{s});
          ASSERT_EQ(out[i].cost, expected[i].cost);
          // Symmetry: the reverse move exists at the same cost.
          double back = 0.0;
          ASSERT_TRUE(heuristics::move_between(m.grid, m.grid.cell(out[i].to.value()), c, conn, &back));
          ASSERT_EQ(back, out[i].cost);
        }
        edges += out.size();
        if (!m.grid.passable_at(s)) {
          ASSERT_TRUE(out.empty());
        }
      }
      EXPECT_GT(edges, 0u);
    }
  }
}

TEST(OccupancyGrid, Basics) {
  OccupancyGrid2D g = OccupancyGrid2D::from_rows({".@G", "TOS"});
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.size(), 6u);
  EXPECT_EQ(g.index(2, 1), 5u);
  EXPECT_EQ(g.cell(4), (Cell2{1, 1}));
  EXPECT_TRUE(g.passable(0, 0));
  EXPECT_FALSE(g.passable(1, 0));
  EXPECT_TRUE(g.passable(2, 0));
  EXPECT_FALSE(g.passable(0, 1));
  EXPECT_FALSE(g.passable(-1, 0));
  EXPECT_FALSE(g.passable(3, 0));
  EXPECT_FALSE(g.in_bounds(0, 2));
  EXPECT_EQ(g.passable_count(), 2u);
  g.set_passable(0, 1, true);
  EXPECT_TRUE(g.passable(0, 1));
  EXPECT_EQ(g.passable_count(), 3u);
  EXPECT_THROW(OccupancyGrid2D(2, 2, std::vector<std::uint8_t>(3, 1)), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid2D(-1, 2), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid2D(70000, 70000), std::invalid_argument);
  EXPECT_THROW((void)OccupancyGrid2D::from_rows({"..", "."}), std::invalid_argument);
  EXPECT_EQ(OccupancyGrid2D(2, 2, std::vector<std::uint8_t>{0, 5, 1, 0}).cells(),
            (std::vector<std::uint8_t>{0, 1, 1, 0}));
  const OccupancyGrid2D empty;
  EXPECT_EQ(empty.size(), 0u);
  const GridGraph eg(empty);
  EXPECT_EQ(eg.state_capacity(), 0u);
  EXPECT_FALSE(eg.is_valid_state(StateId{0}));
}

TEST(OccupancyGrid, MoveBetween) {
  const OccupancyGrid2D g = OccupancyGrid2D::from_rows({"...", ".@.", "..."});
  double c = 0.0;
  EXPECT_TRUE(heuristics::move_between(g, {0, 0}, {1, 0}, Connectivity::Eight, &c));
  EXPECT_EQ(c, 1.0);
  EXPECT_FALSE(heuristics::move_between(g, {0, 1}, {1, 0}, Connectivity::Eight));  // corner
  EXPECT_FALSE(heuristics::move_between(g, {0, 0}, {0, 0}, Connectivity::Eight));  // no move
  EXPECT_FALSE(heuristics::move_between(g, {0, 0}, {2, 0}, Connectivity::Eight));  // not adjacent
  EXPECT_FALSE(heuristics::move_between(g, {0, 0}, {1, 1}, Connectivity::Eight));  // into a wall
  const OccupancyGrid2D open(2, 2);
  EXPECT_TRUE(heuristics::move_between(open, {0, 0}, {1, 1}, Connectivity::Eight, &c));
  EXPECT_EQ(c, kSqrt2);
  EXPECT_FALSE(heuristics::move_between(open, {0, 0}, {1, 1}, Connectivity::Four));
}

}  // namespace
}  // namespace mrmha::grid
