// MultiLevelGraph: states, lookups, edges (against the independent checker),
// thread safety; the heuristics: anchor consistency on every edge, exactness
// of ExactDistance, the flags.
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/multilevel/heuristics.h"
#include "mrmha/multilevel/multilevel_graph.h"

#include "multilevel/multilevel_test_support.h"
#include "multilevel/path_checker.h"

namespace mrmha::multilevel {
namespace {

using test::kSceneFiles;
using test::kScenes;
using test::load;

TEST(MultiLevelGraph, TwoLevelStatesAndNames) {
  const MultiLevelGraph g = load("two_level.txt");
  const Scene& s = g.scene();
  EXPECT_EQ(g.representation_count(), 3u);
  EXPECT_EQ(g.representation_name(kWalk), "walk");
  EXPECT_EQ(g.representation_name(kStairs), "stairs");
  EXPECT_EQ(g.representation_name(kLadder), "ladder");
  const std::size_t walk = s.levels[0].walkable.passable_count() + s.levels[1].walkable.passable_count();
  EXPECT_EQ(g.walk_state_count(), walk);
  EXPECT_EQ(g.state_capacity(), walk + s.stairs[0].steps.size() + static_cast<std::size_t>(s.ladders[0].rungs));
  EXPECT_EQ(g.top_level(), 1u);
  EXPECT_DOUBLE_EQ(g.min_edge_cost(), 1.0);

  const StateId start = g.point_state("start");
  EXPECT_EQ(g.describe(start), "walk ground (2, 6)");
  EXPECT_EQ(g.describe(g.point_state("goal")), "walk platform (19, 5)");
  EXPECT_EQ(g.describe(g.stair_state(0, 0)), "stairs north step 0/6 (8, 1) z=0.4286");
  EXPECT_EQ(g.describe(g.ladder_state(0, 7)), "ladder south rung 7/8 z=2.66667");
  EXPECT_EQ(g.describe(StateId::invalid()), "invalid multilevel state (none)");
  EXPECT_THROW((void)g.point_state("nowhere"), std::invalid_argument);

  EXPECT_FALSE(g.walk_state(0, Cell2{0, 0}).valid());   // a wall
  EXPECT_FALSE(g.walk_state(0, Cell2{-1, 3}).valid());  // out of bounds
  EXPECT_FALSE(g.walk_state(5, Cell2{1, 1}).valid());   // no such level
  EXPECT_FALSE(g.stair_state(0, 6).valid());
  EXPECT_FALSE(g.stair_state(1, 0).valid());
  EXPECT_FALSE(g.ladder_state(0, 8).valid());
  EXPECT_FALSE(g.is_valid_state(StateId{static_cast<std::uint32_t>(g.state_capacity())}));
  EXPECT_FALSE(g.is_valid_state(StateId::invalid()));
}

TEST(MultiLevelGraph, LookupsRoundTripAndPositions) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    const Scene& sc = g.scene();
    for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
      const StateId s{v};
      const StateInfo& i = g.info(s);
      EXPECT_EQ(g.representation_of(s), i.rep);
      const Vec3 p = g.position(s);
      EXPECT_EQ(p.x, static_cast<double>(i.cell.x));
      EXPECT_EQ(p.y, static_cast<double>(i.cell.y));
      EXPECT_EQ(p.z, i.z);
      switch (i.rep) {
        case kWalk:
          EXPECT_EQ(g.walk_state(i.owner, i.cell), s);
          EXPECT_EQ(i.z, sc.levels[i.owner].z);
          EXPECT_GE(v, g.level_begin(i.owner));
          EXPECT_LT(v, g.level_begin(i.owner + 1));
          break;
        case kStairs:
          EXPECT_EQ(g.stair_state(i.owner, i.index), s);
          EXPECT_EQ(i.z, sc.stairs[i.owner].steps[i.index].z);
          break;
        default:
          EXPECT_EQ(g.ladder_state(i.owner, i.index), s);
          EXPECT_GT(i.z, std::min(sc.levels[sc.ladders[i.owner].a.level].z, sc.levels[sc.ladders[i.owner].b.level].z));
          EXPECT_LT(i.z, std::max(sc.levels[sc.ladders[i.owner].a.level].z, sc.levels[sc.ladders[i.owner].b.level].z));
          break;
      }
    }
  }
}

// Every edge is a move of the scene at the scene's cost, the reverse edge
// exists at the same cost, and every scene move between two states is an edge.
TEST(MultiLevelGraph, EdgesAreExactlyTheSceneMoves) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    GraphContext ctx;
    std::vector<Edge> out;
    std::vector<Edge> back;
    std::size_t edges = 0;
    double min_cost = 1e300;
    for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
      out.clear();
      g.successors(StateId{v}, ctx, out);
      edges += out.size();
      for (const Edge& e : out) {
        const std::optional<double> c = test::scene_move_cost(g, StateId{v}, e.to);
        ASSERT_TRUE(c.has_value()) << g.describe(StateId{v}) << " -> " << g.describe(e.to);
        EXPECT_NEAR(*c, e.cost, 1e-12);
        EXPECT_GT(e.cost, 0.0);
        min_cost = std::min(min_cost, e.cost);
        back.clear();
        g.successors(e.to, ctx, back);
        std::size_t found = 0;
        for (const Edge& b : back) found += (b.to == StateId{v} && b.cost == e.cost) ? 1u : 0u;
        EXPECT_EQ(found, 1u) << g.describe(e.to) << " -> " << g.describe(StateId{v});
      }
    }
    EXPECT_EQ(edges, g.edge_count());
    EXPECT_EQ(min_cost, g.min_edge_cost());
    // Completeness for walk moves: every legal 8-neighbour move is an edge.
    const Scene& sc = g.scene();
    std::size_t walk_moves = 0;
    std::size_t walk_edges = 0;
    for (std::size_t l = 0; l < sc.levels.size(); ++l) {
      for (std::int32_t y = 0; y < sc.height; ++y) {
        for (std::int32_t x = 0; x < sc.width; ++x) {
          const StateId s = g.walk_state(l, Cell2{x, y});
          if (!s.valid()) continue;
          for (std::int32_t dy = -1; dy <= 1; ++dy) {
            for (std::int32_t dx = -1; dx <= 1; ++dx) {
              const StateId t = g.walk_state(l, Cell2{x + dx, y + dy});
              if ((dx != 0 || dy != 0) && t.valid() && test::scene_move_cost(g, s, t)) ++walk_moves;
            }
          }
          g.for_each_successor(s, [&](StateId t, double) { walk_edges += g.representation_of(t) == kWalk ? 1u : 0u; });
        }
      }
    }
    EXPECT_EQ(walk_moves, walk_edges);
  }
}

TEST(MultiLevelGraph, SuccessorsDoNotAllocateAndAreThreadSafe) {
  const MultiLevelGraph g = load("local_minimum.txt");
  GraphContext ctx;
  std::vector<Edge> out;
  out.reserve(16);
  const Edge* data = out.data();
  for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
    out.clear();
    g.successors(StateId{v}, ctx, out);
    ASSERT_LE(out.size(), 16u);
  }
  EXPECT_EQ(out.data(), data);

  // Four threads enumerate all edges; every thread sees the same totals.
  std::vector<double> sums(4, 0.0);
  std::vector<std::thread> threads;
  threads.reserve(sums.size());
  for (double& sum : sums) {
    threads.emplace_back([&g, &sum] {
      const std::unique_ptr<GraphContext> c = g.make_context();
      std::vector<Edge> o;
      for (int rep = 0; rep < 3; ++rep) {
        for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
          o.clear();
          g.successors(StateId{v}, *c, o);
          for (const Edge& e : o) sum += e.cost + static_cast<double>(e.to.value());
        }
      }
    });
  }
  for (std::thread& th : threads) th.join();
  for (const double s : sums) EXPECT_EQ(s, sums[0]);
}

TEST(MultiLevelGraph, SamplingIsSeededAndUniformOverTheLevel) {
  const MultiLevelGraph g = load("two_level.txt");
  SplitMix64 a(99);
  SplitMix64 b(99);
  std::vector<std::size_t> hits(g.walk_state_count(), 0);
  for (int i = 0; i < 20000; ++i) {
    const StateId s = g.sample_walk_state(a, 0);
    ASSERT_EQ(s, g.sample_walk_state(b, 0));
    ASSERT_EQ(g.info(s).rep, kWalk);
    ASSERT_EQ(g.info(s).owner, 0u);
    ++hits[s.value()];
  }
  const std::uint32_t n = g.level_begin(1) - g.level_begin(0);
  for (std::uint32_t v = g.level_begin(0); v < g.level_begin(1); ++v) {
    EXPECT_GT(hits[v], 20000u / n / 3) << v;  // every cell drawn, roughly uniformly
  }
  EXPECT_FALSE(g.sample_walk_state(a, 9).valid());
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(g.is_valid_state(g.sample_state(a)));
  SplitMix64 c(100);
  EXPECT_NE(SplitMix64(99).next(), c.next());
}

TEST(MultiLevelGraph, CostPerDistanceBoundsEveryEdge) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    const double k = g.cost_per_distance();
    EXPECT_GT(k, 0.0);
    double tightest = 1e300;
    for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
      g.for_each_successor(StateId{v}, [&](StateId t, double c) {
        const double d = distance(g.position(StateId{v}), g.position(t));
        EXPECT_LE(k * d, c * (1.0 + 1e-12));
        if (d > 0.0) tightest = std::min(tightest, c / d);
      });
    }
    EXPECT_NEAR(tightest, k, 1e-12);
  }
}

/// h(s) <= c(s, s') + h(s') on every edge (exactly, or within `tol`), h(goal) = 0.
void expect_consistent(const MultiLevelGraph& g, const Heuristic& h, StateId goal, double tol) {
  EXPECT_EQ(h.evaluate(goal), 0.0) << h.name();
  std::size_t violations = 0;
  for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
    const double hs = h.evaluate(StateId{v});
    g.for_each_successor(StateId{v}, [&](StateId t, double c) {
      const double ht = h.evaluate(t);
      if (std::isinf(hs) && std::isinf(ht)) return;
      if (!(hs <= c + ht + tol)) {
        if (++violations < 5)
          ADD_FAILURE() << h.name() << ": " << g.describe(StateId{v}) << " h=" << hs << " -> " << g.describe(t)
                        << " c=" << c << " h=" << ht;
      }
    });
  }
  EXPECT_EQ(violations, 0u) << h.name();
}

TEST(MultiLevelHeuristics, AnchorsAreConsistentOnEveryEdgeAndAdmissible) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    std::vector<StateId> goals{g.point_state("goal")};
    SplitMix64 rng(5);
    for (int i = 0; i < 4; ++i) goals.push_back(g.sample_walk_state(rng, rng.below(g.scene().levels.size())));
    for (const StateId goal : goals) {
      SCOPED_TRACE(g.describe(goal));
      const Euclidean3D e(g, goal);
      const RelaxedScene relaxed(g, goal);
      const RelaxedDistance r(relaxed);
      const ExactDistance x(g, goal);
      EXPECT_TRUE(e.consistent() && e.admissible());
      EXPECT_TRUE(r.consistent() && r.admissible());
      EXPECT_TRUE(x.consistent() && x.admissible());
      expect_consistent(g, e, goal, 0.0);  // exact in floating point (the 1e-9 slack)
      expect_consistent(g, r, goal, 1e-9);
      expect_consistent(g, x, goal, 0.0);  // a backward Dijkstra field is exactly consistent
      for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
        const double hx = x.evaluate(StateId{v});
        EXPECT_LE(e.evaluate(StateId{v}), hx);
        EXPECT_LE(r.evaluate(StateId{v}), hx + 1e-9);
      }
    }
  }
}

TEST(MultiLevelHeuristics, ExactDistanceMatchesDijkstraByHandOnTwoLevel) {
  const MultiLevelGraph g = load("two_level.txt");
  const StateId goal = g.point_state("goal");
  const ExactDistance x(g, goal);
  // Every state of this scene reaches the goal.
  for (std::uint32_t v = 0; v < g.state_capacity(); ++v) EXPECT_TRUE(std::isfinite(x.evaluate(StateId{v})));
  // h*(top of the ladder's highest rung) = dismount + walking from (17, 9) to (19, 5) on the platform.
  const double walk = 2.0 + 2.0 * std::sqrt(2.0);  // (17,9) -> (19,7) diagonally, then 2 straight
  EXPECT_NEAR(x.evaluate(g.ladder_state(0, 7)), g.scene().costs.dismount + walk, 1e-12);
  // Multiple goals: the minimum of the single-goal fields.
  const StateId other = g.point_state("start");
  const std::vector<StateId> both{goal, other};
  const ExactDistance m(g, both);
  const ExactDistance y(g, other);
  for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
    EXPECT_EQ(m.evaluate(StateId{v}), std::min(x.evaluate(StateId{v}), y.evaluate(StateId{v})));
  }
}

TEST(MultiLevelHeuristics, InadmissibleListsPerRepresentation) {
  const MultiLevelGraph g = load("three_level.txt");
  const StateId goal = g.point_state("goal");
  const SceneHeuristics h = make_scene_heuristics(g, goal);
  const HeuristicLists l = h.lists();
  EXPECT_EQ(l.anchor->name(), "euclidean3d");
  ASSERT_EQ(l.inadmissible.size(), 3u);
  ASSERT_EQ(l.inadmissible[kWalk].size(), 3u);
  EXPECT_EQ(l.inadmissible[kWalk][0]->name(), "via_stairs:west");
  EXPECT_EQ(l.inadmissible[kWalk][1]->name(), "via_stairs:upper");
  EXPECT_EQ(l.inadmissible[kWalk][2]->name(), "via_ladder:south");
  ASSERT_EQ(l.inadmissible[kStairs].size(), 1u);
  EXPECT_EQ(l.inadmissible[kStairs][0]->name(), "stair_progress");
  ASSERT_EQ(l.inadmissible[kLadder].size(), 1u);
  EXPECT_EQ(l.inadmissible[kLadder][0]->name(), "ladder_progress");
  for (const auto* hh : {l.inadmissible[kWalk][0], l.inadmissible[kStairs][0], l.inadmissible[kLadder][0]}) {
    EXPECT_FALSE(hh->admissible());
    EXPECT_FALSE(hh->consistent());
    EXPECT_EQ(hh->evaluate(goal), 0.0);
  }
  EXPECT_EQ(make_scene_heuristics(g, goal, AnchorKind::Exact).anchor->name(), "exact");
  EXPECT_EQ(make_scene_heuristics(g, goal, AnchorKind::Relaxed).anchor->name(), "relaxed");
  EXPECT_THROW((void)make_scene_heuristics(g, g.stair_state(0, 0)), std::invalid_argument);
  EXPECT_EQ(parse_anchor_kind("relaxed"), AnchorKind::Relaxed);
  EXPECT_THROW((void)parse_anchor_kind("octile"), std::invalid_argument);

  // "Distance through the ladder" on the ground: octile to its foot + its
  // cost + the relaxed distance from its top (platform1) to the goal.
  const RelaxedScene& r = *h.relaxed;
  const std::size_t c = r.ladder_connector(0);
  ASSERT_FALSE(r.entered_at_b(c));  // entered at the foot
  const StateId s = g.point_state("start");
  const Cell2 foot = g.scene().ladders[0].a.cell;
  const double oct = std::max(std::abs(foot.x - 2), std::abs(foot.y - 12)) +
                     (std::sqrt(2.0) - 1.0) * std::min(std::abs(foot.x - 2), std::abs(foot.y - 12));
  EXPECT_NEAR(l.inadmissible[kWalk][2]->evaluate(s), oct + r.connectors()[c].cost + r.end_value(c, true), 1e-12);
  // Ladder cost: mount + 5 rungs + dismount.
  EXPECT_DOUBLE_EQ(r.connectors()[c].cost, 2.0 + 5.0 + 2.0);
  // Stair progress on the upper staircase points up: it decreases along it.
  double prev = 1e300;
  for (std::size_t i = 0; i < g.scene().stairs[1].steps.size(); ++i) {
    const double v = l.inadmissible[kStairs][0]->evaluate(g.stair_state(1, i));
    EXPECT_LT(v, prev);
    prev = v;
  }
}

}  // namespace
}  // namespace mrmha::multilevel
