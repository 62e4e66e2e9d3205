// validate_path: accepts correct paths, catches every kind of bad one.

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/grid/grid_graph.h"
#include "mrmha/grid/path_validation.h"

#include "support/test_constants.h"

namespace mrmha::grid {
namespace {

using mrmha::test::kSqrt2;

// x: 01234
//    .....   y = 0
//    .@@..   y = 1
//    ...@.   y = 2
//    .....   y = 3
const std::vector<std::string> kRows = {".....", ".@@..", "...@.", "....."};

class ValidatePath : public ::testing::Test {
 protected:
  ValidatePath() : g8_(OccupancyGrid2D::from_rows(kRows)), g4_(OccupancyGrid2D::from_rows(kRows), Connectivity::Four) {}

  [[nodiscard]] StateId s(int x, int y) const { return g8_.state_of(x, y); }
  [[nodiscard]] std::vector<StateId> cells(std::initializer_list<std::pair<int, int>> xy) const {
    std::vector<StateId> r;
    for (auto [x, y] : xy) r.push_back(s(x, y));
    return r;
  }
  [[nodiscard]] std::optional<std::string> check(const GridGraph& g, StateId start, StateId goal,
                                                 const std::vector<StateId>& path, const std::vector<double>& costs,
                                                 double total) const {
    return validate_path(g, start, goal, path, costs, total);
  }

  GridGraph g8_;
  GridGraph g4_;
};

TEST_F(ValidatePath, AcceptsValidPaths) {
  // (0,0) -> (4,3): along the top, then down the right side with a diagonal.
  const auto path = cells({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 1}, {4, 2}, {4, 3}});
  const std::vector<double> costs = {1, 1, 1, kSqrt2, 1, 1};
  EXPECT_EQ(check(g8_, s(0, 0), s(4, 3), path, costs, 5 + kSqrt2), std::nullopt);
  // Within the 1e-9 relative tolerance on the total.
  EXPECT_EQ(check(g8_, s(0, 0), s(4, 3), path, costs, (5 + kSqrt2) * (1 + 5e-10)), std::nullopt);
  // A single-state path when start == goal, cost 0.
  EXPECT_EQ(check(g8_, s(0, 0), s(0, 0), {s(0, 0)}, {}, 0.0), std::nullopt);
  // 4-connected.
  const auto p4 = cells({{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {2, 3}, {3, 3}});
  EXPECT_EQ(check(g4_, s(0, 0), s(3, 3), p4, {1, 1, 1, 1, 1, 1}, 6.0), std::nullopt);

  SearchResult r;
  r.status = SearchStatus::Solved;
  r.path = path;
  r.edge_costs = costs;
  r.cost = 5 + kSqrt2;
  EXPECT_EQ(validate_path(g8_, s(0, 0), s(4, 3), r), std::nullopt);
}

TEST_F(ValidatePath, CatchesEveryKindOfBadPath) {
  const StateId a = s(0, 0);
  const StateId b = s(4, 3);
  using Opt = std::optional<std::string>;

  EXPECT_EQ(check(g8_, a, b, {}, {}, 0.0), Opt("the path is empty"));
  EXPECT_EQ(check(g8_, a, s(1, 0), {a, s(1, 0)}, {}, 1.0), Opt("the path has 2 states but 0 edge costs (expected 1)"));
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{1, 0}, {2, 0}}), {1}, 1.0),
            Opt("the path starts at state 1 (1, 0), not at the start state 0 (0, 0)"));
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{0, 0}, {1, 0}}), {1}, 1.0),
            Opt("the path ends at state 1 (1, 0), not at the goal state 2 (2, 0)"));
  // A blocked cell on the way.
  EXPECT_EQ(check(g8_, a, s(1, 2), cells({{0, 0}, {0, 1}, {1, 1}, {1, 2}}), {1, 1, 1}, 3.0),
            Opt("path[2] state 6 (1, 1) is a blocked cell"));
  // Ids outside the grid, and the invalid id.
  EXPECT_EQ(check(g8_, a, StateId{20}, {a, StateId{20}}, {1}, 1.0), Opt("path[1] is state 20, outside the 5x4 grid"));
  EXPECT_EQ(check(g8_, a, StateId::invalid(), {a, StateId::invalid()}, {1}, 1.0),
            Opt("path[1] is the invalid StateId, outside the 5x4 grid"));
  // An edge that does not exist: a jump, a wrap-around to the next row, standing still.
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{0, 0}, {2, 0}}), {2}, 2.0),
            Opt("edge 0 from state 0 (0, 0) to state 2 (2, 0) is not between adjacent cells"));
  EXPECT_EQ(check(g8_, s(4, 0), s(0, 1), cells({{4, 0}, {0, 1}}), {1}, 1.0),
            Opt("edge 0 from state 4 (4, 0) to state 5 (0, 1) is not between adjacent cells"));
  EXPECT_EQ(check(g8_, a, a, {a, a}, {0}, 0.0), Opt("edge 0 from state 0 (0, 0) to state 0 (0, 0) does not move"));
  // Corner cutting: (1,0) -> (0,1) passes (1,1), which is blocked.
  EXPECT_EQ(check(g8_, s(1, 0), s(0, 1), cells({{1, 0}, {0, 1}}), {kSqrt2}, kSqrt2),
            Opt("edge 0 from state 1 (1, 0) to state 5 (0, 1) cuts a corner (a diagonal move needs both "
                "orthogonal neighbours free)"));
  // (2,3) -> (3,2)? (3,2) is blocked; (4,2) -> (3,3) passes (3,2).
  EXPECT_EQ(check(g8_, s(4, 2), s(3, 3), cells({{4, 2}, {3, 3}}), {kSqrt2}, kSqrt2),
            Opt("edge 0 from state 14 (4, 2) to state 18 (3, 3) cuts a corner (a diagonal move needs both "
                "orthogonal neighbours free)"));
  // A diagonal in a 4-connected grid.
  EXPECT_EQ(check(g4_, s(3, 0), s(4, 1), cells({{3, 0}, {4, 1}}), {kSqrt2}, kSqrt2),
            Opt("edge 0 from state 3 (3, 0) to state 9 (4, 1) is a diagonal move in a 4-connected grid"));
  // Edge cost mismatches.
  EXPECT_EQ(check(g8_, s(3, 0), s(4, 1), cells({{3, 0}, {4, 1}}), {1.0}, 1.0),
            Opt("edge 0 from state 3 (3, 0) to state 9 (4, 1) has cost 1, expected 1.4142135623730951"));
  EXPECT_EQ(check(g8_, a, s(1, 0), cells({{0, 0}, {1, 0}}), {1.001}, 1.001),
            Opt("edge 0 from state 0 (0, 0) to state 1 (1, 0) has cost 1.0009999999999999, expected 1"));
  EXPECT_EQ(check(g8_, a, s(1, 0), cells({{0, 0}, {1, 0}}), {std::nan("")}, 1.0),
            Opt("edge 0 from state 0 (0, 0) to state 1 (1, 0) has cost nan, expected 1"));
  // Costs that do not add up to the claim.
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{0, 0}, {1, 0}, {2, 0}}), {1, 1}, 2.5),
            Opt("the edge costs add up to 2, but the claimed cost is 2.5"));
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{0, 0}, {1, 0}, {2, 0}}), {1, 1}, 2.0 + 1e-8),
            Opt("the edge costs add up to 2, but the claimed cost is 2.0000000099999999"));
  EXPECT_EQ(check(g8_, a, s(2, 0), cells({{0, 0}, {1, 0}, {2, 0}}), {1, 1}, std::numeric_limits<double>::infinity()),
            Opt("the edge costs add up to 2, but the claimed cost is inf"));
  EXPECT_EQ(check(g8_, a, a, {a}, {}, 1.0), Opt("the edge costs add up to 0, but the claimed cost is 1"));

  SearchResult r;
  r.status = SearchStatus::NoSolution;
  EXPECT_EQ(validate_path(g8_, a, b, r), Opt("the result is NoSolution, not Solved"));
  r.status = SearchStatus::Solved;
  r.path = cells({{0, 0}, {1, 0}});
  r.edge_costs = {1};
  r.cost = 1;
  EXPECT_EQ(validate_path(g8_, a, b, r), Opt("the path ends at state 1 (1, 0), not at the goal state 19 (4, 3)"));
}

}  // namespace
}  // namespace mrmha::grid
