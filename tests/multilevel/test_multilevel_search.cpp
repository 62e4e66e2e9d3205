// Planners on multi-level scenes: the w1*w2 bound of MR-MHA* for every
// sharing policy and scheduler (and w for weighted A*) against A*, valid
// paths, at most one anchor and one inadmissible expansion per state, queue
// membership by representation, determinism, SMHA* equivalence with one
// representation, the random-start experiment API and the local-minimum
// showcase of Sharing-on-Demand.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/planner_config.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/heuristics/distance.h"
#include "mrmha/heuristics/misleading.h"
#include "mrmha/multilevel/experiment.h"
#include "mrmha/multilevel/heuristics.h"
#include "mrmha/multilevel/multilevel_graph.h"

#include "multilevel/multilevel_test_support.h"
#include "multilevel/path_checker.h"

namespace mrmha::multilevel {
namespace {

using test::kSceneFiles;
using test::kScenes;
using test::load;

struct PlannerSetup {
  SharingMode sharing;
  QueueScheduler scheduler;
};
const PlannerSetup kSetups[] = {
    {SharingMode::Always, QueueScheduler::RoundRobin},   {SharingMode::Never, QueueScheduler::RoundRobin},
    {SharingMode::OnDemand, QueueScheduler::RoundRobin}, {SharingMode::Always, QueueScheduler::Thompson},
    {SharingMode::Never, QueueScheduler::Thompson},      {SharingMode::OnDemand, QueueScheduler::Thompson},
};

PlannerConfig options(const PlannerSetup& p, double w1, double w2, std::uint64_t seed = 1) {
  PlannerConfig o;
  o.w1 = w1;
  o.w2 = w2;
  o.sharing = p.sharing;
  o.scheduler = p.scheduler;
  o.seed = seed;
  return o;
}

PlannerConfig wastar(double w) {
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
  o.w = w;
  return o;
}

/// Random start/goal pairs over the walk states of all levels (seeded),
/// reachable ones only, plus the scene's named start -> goal when it has both.
std::vector<std::pair<StateId, StateId>> random_pairs(const MultiLevelGraph& g, std::size_t n, std::uint64_t seed) {
  std::vector<std::pair<StateId, StateId>> pairs;
  if (g.scene().find_point("start") != nullptr) pairs.emplace_back(g.point_state("start"), g.point_state("goal"));
  SplitMix64 rng(seed);
  while (pairs.size() < n) {
    const StateId a = g.sample_walk_state(rng, rng.below(g.scene().levels.size()));
    const StateId b = g.sample_walk_state(rng, rng.below(g.scene().levels.size()));
    if (a.valid() && b.valid()) pairs.emplace_back(a, b);
  }
  return pairs;
}

void expect_expansions_at_most_once(const MultiLevelGraph& g, const MrMhaStar& p) {
  std::size_t bad = 0;
  for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
    if (p.anchor_expansions_of(StateId{v}) > 1 || p.inadmissible_expansions_of(StateId{v}) > 1) ++bad;
  }
  EXPECT_EQ(bad, 0u);
}

// (a), (e), (f): the bound for every sharing policy and scheduler, and w for
// weighted A*, against A* (w = 1 with the anchor), on 200 seeded pairs per
// scene; every path is checked independently; every state is expanded at
// most once by the anchor and once by the inadmissible queues.
TEST(MultiLevelSearch, BoundsHoldOnRandomPairsOfEveryScene) {
  struct Weights {
    double w1;
    double w2;
  };
  const Weights weights[] = {{1.0, 1.0}, {2.0, 2.0}, {5.0, 1.5}, {10.0, 100.0}};
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    const std::vector<std::pair<StateId, StateId>> pairs = random_pairs(g, 200, 2024);
    std::size_t solved = 0;
    std::size_t no_path = 0;
    for (const auto& [start, goal] : pairs) {
      SCOPED_TRACE(g.describe(start) + " -> " + g.describe(goal));
      const SceneHeuristics h = make_scene_heuristics(g, goal);
      const StateGoal sg(goal, true);
      const Problem problem{start, &sg};
      WeightedAStar astar(g, *h.anchor, wastar(1.0));
      const SearchResult opt = astar.solve(problem);
      const ExactDistance exact(g, goal);
      if (!opt.solved()) {
        ASSERT_EQ(opt.status, SearchStatus::NoSolution);
        EXPECT_TRUE(std::isinf(exact.evaluate(start)));
        ++no_path;
      } else {
        ++solved;
        ASSERT_FALSE(test::check_path(g, start, goal, opt).has_value()) << *test::check_path(g, start, goal, opt);
        EXPECT_NEAR(opt.cost, exact.evaluate(start), 1e-9 * std::max(1.0, opt.cost));
      }
      const double optimal = opt.cost;
      for (const Weights& w : weights) {
        for (const PlannerSetup& setup : kSetups) {
          MrMhaStar p(g, h.lists(), options(setup, w.w1, w.w2));
          const SearchResult r = p.solve(problem);
          SCOPED_TRACE(p.name());
          if (!opt.solved()) {
            EXPECT_EQ(r.status, SearchStatus::NoSolution);
            continue;
          }
          ASSERT_TRUE(r.solved()) << r.message;
          EXPECT_DOUBLE_EQ(r.bound, w.w1 * w.w2);
          EXPECT_LE(r.cost, w.w1 * w.w2 * optimal * (1.0 + 1e-12));
          EXPECT_GE(r.cost, optimal * (1.0 - 1e-12));
          const std::optional<std::string> bad = test::check_path(g, start, goal, r);
          EXPECT_FALSE(bad.has_value()) << *bad;
          expect_expansions_at_most_once(g, p);
        }
        WeightedAStar wa(g, *h.anchor, wastar(w.w1));
        const SearchResult r = wa.solve(problem);
        if (opt.solved()) {
          ASSERT_TRUE(r.solved());
          EXPECT_LE(r.cost, w.w1 * optimal * (1.0 + 1e-12));
          EXPECT_FALSE(test::check_path(g, start, goal, r).has_value());
        }
      }
    }
    EXPECT_GT(solved, 150u);  // most random pairs are connected in these scenes
    (void)no_path;
  }
}

TEST(MultiLevelSearch, BoundsHoldWithTheOtherAnchors) {
  const MultiLevelGraph g = load("three_level.txt");
  for (const AnchorKind anchor : {AnchorKind::Relaxed, AnchorKind::Exact}) {
    for (const auto& [start, goal] : random_pairs(g, 30, 77)) {
      const SceneHeuristics h = make_scene_heuristics(g, goal, anchor);
      const StateGoal sg(goal, true);
      const double optimal = ExactDistance(g, goal).evaluate(start);
      for (const PlannerSetup& setup : kSetups) {
        MrMhaStar p(g, h.lists(), options(setup, 2.0, 2.0));
        const SearchResult r = p.solve(Problem{start, &sg});
        if (std::isinf(optimal)) {
          EXPECT_EQ(r.status, SearchStatus::NoSolution);
          continue;
        }
        ASSERT_TRUE(r.solved());
        EXPECT_LE(r.cost, 4.0 * optimal * (1.0 + 1e-12));
        EXPECT_FALSE(test::check_path(g, start, goal, r).has_value());
      }
    }
  }
}

// (c): successors only ever enter the inadmissible queues of their own
// representation.
TEST(MultiLevelSearch, QueuesHoldOnlyStatesOfTheirRepresentation) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    std::size_t total_inserts = 0;
    std::vector<std::size_t> per_rep(3, 0);
    for (const auto& [start, goal] : random_pairs(g, 12, 31)) {
      const SceneHeuristics h = make_scene_heuristics(g, goal);
      const StateGoal sg(goal, true);
      for (const PlannerSetup& setup : kSetups) {
        MrMhaStar p(g, h.lists(), options(setup, 3.0, 2.0));
        std::size_t inserts = 0;
        std::size_t wrong = 0;
        CallbackObserver observer;
        p.set_observer(&observer);
        observer.insert = [&](const QueueInsertEvent& e) {
          if (e.queue == 0) return;
          ++inserts;
          const RepresentationId r = g.representation_of(e.state);
          if (r != p.queue_representation(e.queue) || e.queue_rep != r) ++wrong;
          ++per_rep[r];
        };
        const SearchResult res = p.solve(Problem{start, &sg});
        EXPECT_EQ(wrong, 0u);
        EXPECT_TRUE(res.solved() || res.status == SearchStatus::NoSolution);
        total_inserts += inserts;
        ASSERT_EQ(p.queue_count(), 1 + h.lists().inadmissible_count());
        for (std::size_t q = 1; q < p.queue_count(); ++q) {
          for (const IndexedHeap::Entry& e : p.queue(q).entries()) {
            EXPECT_EQ(g.representation_of(e.id), p.queue_representation(q));
          }
        }
      }
    }
    EXPECT_GT(total_inserts, 0u);
    EXPECT_GT(per_rep[kStairs], 0u);  // the stairs and ladder queues do get states
    EXPECT_GT(per_rep[kLadder], 0u);
  }
}

// Which queues serve which representation, in the order of the lists.
TEST(MultiLevelSearch, QueueLayoutFollowsTheHeuristicLists) {
  const MultiLevelGraph g = load("two_level.txt");
  const SceneHeuristics h = make_scene_heuristics(g, g.point_state("goal"));
  MrMhaStar p(g, h.lists(), options(kSetups[0], 2.0, 2.0));
  ASSERT_EQ(p.queue_count(), 5u);  // anchor, walk x2 (stairs, ladder), stairs, ladder
  EXPECT_EQ(p.queue_representation(1), kWalk);
  EXPECT_EQ(p.queue_representation(2), kWalk);
  EXPECT_EQ(p.queue_representation(3), kStairs);
  EXPECT_EQ(p.queue_representation(4), kLadder);
  const StateGoal sg(g.point_state("goal"), true);
  const SearchResult r = p.solve(Problem{g.point_state("start"), &sg});
  ASSERT_TRUE(r.solved());
  ASSERT_EQ(r.queues.size(), 5u);
  EXPECT_EQ(r.queues[0].name, "anchor:euclidean3d");
  EXPECT_EQ(r.queues[1].name, "walk/via_stairs:north");
  EXPECT_EQ(r.queues[2].name, "walk/via_ladder:south");
  EXPECT_EQ(r.queues[3].name, "stairs/stair_progress");
  EXPECT_EQ(r.queues[4].name, "ladder/ladder_progress");
  ASSERT_EQ(r.representations.size(), 3u);
  EXPECT_EQ(r.representations[1].name, "stairs");
}

// (d): the same inputs and seed give the same search, for both schedulers;
// re-solving with the same planner object too.
TEST(MultiLevelSearch, DeterministicForTheSameSeed) {
  for (const char* name : kSceneFiles) {
    SCOPED_TRACE(name);
    const MultiLevelGraph g = load(name);
    for (const auto& [start, goal] : random_pairs(g, 6, 8)) {
      const SceneHeuristics h = make_scene_heuristics(g, goal);
      const StateGoal sg(goal, true);
      for (const PlannerSetup& setup : kSetups) {
        MrMhaStar a(g, h.lists(), options(setup, 3.0, 3.0, 42));
        MrMhaStar b(g, h.lists(), options(setup, 3.0, 3.0, 42));
        const SearchResult ra = a.solve(Problem{start, &sg});
        const SearchResult rb = b.solve(Problem{start, &sg});
        const SearchResult ra2 = a.solve(Problem{start, &sg});
        for (const SearchResult* r : {&rb, &ra2}) {
          EXPECT_EQ(r->status, ra.status);
          EXPECT_EQ(r->expansions, ra.expansions);
          EXPECT_EQ(r->generated, ra.generated);
          EXPECT_EQ(r->path, ra.path);
          EXPECT_EQ(r->cost, ra.cost);
          ASSERT_EQ(r->queues.size(), ra.queues.size());
          for (std::size_t q = 0; q < ra.queues.size(); ++q) {
            EXPECT_EQ(r->queues[q].expansions, ra.queues[q].expansions);
            EXPECT_EQ(r->queues[q].insertions, ra.queues[q].insertions);
            EXPECT_EQ(r->queues[q].skipped_by_sharing, ra.queues[q].skipped_by_sharing);
          }
        }
      }
    }
  }
}

/// All states of a graph seen as one representation.
class SingleRepresentationView final : public Graph {
 public:
  explicit SingleRepresentationView(const Graph& g) : g_(g) {}
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override { g_.successors(s, ctx, out); }
  [[nodiscard]] std::size_t state_capacity() const override { return g_.state_capacity(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return g_.is_valid_state(s); }
  [[nodiscard]] double min_edge_cost() const override { return g_.min_edge_cost(); }

 private:
  const Graph& g_;
};

/// A walk state's planar cell, for the grid heuristics of mrmha::heuristics.
class CellProjection final : public heuristics::Projection2D {
 public:
  explicit CellProjection(const MultiLevelGraph& g) : g_(g) {}
  [[nodiscard]] Cell2 project(StateId s) const override { return g_.info(s).cell; }

 private:
  const MultiLevelGraph& g_;
};

// (b): on a scene with walk cells only, MR-MHA* with one representation's
// heuristics is SMHA* exactly: same expansions, same path.
TEST(MultiLevelSearch, SingleRepresentationReproducesSmhaStar) {
  const std::string text =
      "mrmha-scene 1\n"
      "size 24 12\n"
      "level floor 0\n"
      "########################\n"
      "#......................#\n"
      "#..#########...........#\n"
      "#..........#...#####...#\n"
      "#..........#.......#...#\n"
      "#####..#####.......#...#\n"
      "#..........#.......#...#\n"
      "#..........#...#####...#\n"
      "#..######..#...........#\n"
      "#.......#..######......#\n"
      "#.......#..............#\n"
      "########################\n";
  const MultiLevelGraph g(parse_scene_text(text, "flat.txt"));
  ASSERT_EQ(g.walk_state_count(), g.state_capacity());
  const SingleRepresentationView view(g);
  const CellProjection proj(g);
  for (const auto& [start, goal] : random_pairs(g, 40, 3)) {
    const Euclidean3D anchor(g, goal);
    const Cell2 gc = g.info(goal).cell;
    const heuristics::OctileDistance h1(proj, gc, 2.0);
    heuristics::MisleadingOptions mo;
    mo.seed = 9;
    mo.wells = 3;
    const heuristics::MisleadingHeuristic h2(proj, g.scene().levels[0].walkable, gc, mo);
    HeuristicLists lists;
    lists.anchor = &anchor;
    lists.inadmissible = {{&h1, &h2}, {}, {}};
    PlannerConfig o;
    o.w1 = 2.0;
    o.w2 = 1.5;
    MrMhaStar mr(g, lists, o);
    o.kind = PlannerKind::Smha;
    const std::unique_ptr<Planner> smha_planner = make_planner(view, HeuristicLists::single(anchor, {&h1, &h2}), o);
    const auto* smha = dynamic_cast<const MrMhaStar*>(smha_planner.get());
    ASSERT_NE(smha, nullptr);
    const StateGoal sg(goal, true);
    const SearchResult a = mr.solve(Problem{start, &sg});
    const SearchResult b = smha_planner->solve(Problem{start, &sg});
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.expansions, b.expansions);
    EXPECT_EQ(a.generated, b.generated);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.cost, b.cost);
    ASSERT_EQ(a.queues.size(), b.queues.size());
    for (std::size_t q = 0; q < a.queues.size(); ++q) EXPECT_EQ(a.queues[q].expansions, b.queues[q].expansions);
    for (std::uint32_t v = 0; v < g.state_capacity(); ++v) {
      ASSERT_EQ(mr.anchor_expansions_of(StateId{v}), smha->anchor_expansions_of(StateId{v}));
      ASSERT_EQ(mr.inadmissible_expansions_of(StateId{v}), smha->inadmissible_expansions_of(StateId{v}));
    }
  }
  // Without staircases and ladders the walk list falls back to the relaxed distance.
  SplitMix64 rng(1);
  const SceneHeuristics h = make_scene_heuristics(g, g.sample_walk_state(rng, 0));
  ASSERT_EQ(h.walk.size(), 1u);
  EXPECT_EQ(h.walk[0]->name(), "relaxed");
}

TEST(MultiLevelSearch, UpperPlatformOfThreeLevelIsReachedOnlyByStairs) {
  const MultiLevelGraph g = load("three_level.txt");
  const StateId goal = g.point_state("goal");
  const SceneHeuristics h = make_scene_heuristics(g, goal);
  const StateGoal sg(goal, true);
  SplitMix64 rng(4);
  for (int i = 0; i < 20; ++i) {
    const StateId start = g.sample_walk_state(rng, 0);
    MrMhaStar p(g, h.lists(), options(kSetups[2], 3.0, 2.0));
    const SearchResult r = p.solve(Problem{start, &sg});
    ASSERT_TRUE(r.solved());
    bool upper = false;
    for (const StateId s : r.path) upper |= g.info(s).rep == kStairs && g.info(s).owner == 1;
    EXPECT_TRUE(upper);
  }
}

TEST(MultiLevelExperiment, RunRandomStartsRecordsAndPairs) {
  const MultiLevelGraph g = load("two_level.txt");
  MultiRunConfig c;
  c.starts = 25;
  c.seed = 11;
  const std::vector<std::pair<StateId, StateId>> pairs = sample_start_goal_pairs(g, c);
  ASSERT_EQ(pairs.size(), 25u);
  for (const auto& [s, t] : pairs) {
    EXPECT_EQ(g.info(s).owner, 0u);  // starts on the first level
    EXPECT_EQ(t, g.point_state("goal"));
  }
  // wastar (w 2), SMHA* over the three representations (mrmha, sharing always) and mrmha on demand.
  for (const char* planner : {"wastar", "smha", "mrmha"}) {
    const std::string name = planner;
    c.search = PlannerConfig::defaults(name == "wastar" ? PlannerKind::WeightedAStar : PlannerKind::MrMha);
    c.search.sharing = name == "mrmha" ? SharingMode::OnDemand : SharingMode::Always;
    const std::vector<RunRecord> r = run_random_starts(g, c);
    const std::vector<RunRecord> again = run_random_starts(g, c);
    ASSERT_EQ(r.size(), 25u);
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_EQ(r[i].start, pairs[i].first);
      EXPECT_EQ(r[i].status, SearchStatus::Solved);
      EXPECT_LE(r[i].cost, r[i].bound * r[i].optimal * (1.0 + 1e-12));
      EXPECT_GE(r[i].suboptimality(), 1.0 - 1e-12);
      EXPECT_EQ(r[i].expansions, again[i].expansions);
      EXPECT_GT(r[i].path_states, 1u);
    }
    EXPECT_DOUBLE_EQ(r[0].bound, std::string(planner) == "wastar" ? 2.0 : 4.0);
    const RunSummary s = summarize(r);
    EXPECT_EQ(s.runs, 25u);
    EXPECT_EQ(s.solved, 25u);
    EXPECT_GE(s.mean_suboptimality, 1.0 - 1e-12);
    EXPECT_GE(s.max_suboptimality, s.mean_suboptimality);
  }
  // Random goals on the top level, pairs depend only on the seed.
  c.random_goals = true;
  const std::vector<std::pair<StateId, StateId>> rp = sample_start_goal_pairs(g, c);
  EXPECT_EQ(rp, sample_start_goal_pairs(g, c));
  for (const auto& [s, t] : rp) EXPECT_EQ(g.info(t).owner, 1u);
  c.search.kind = PlannerKind::Smha;  // needs a single-representation graph
  EXPECT_THROW((void)run_random_starts(g, c), std::invalid_argument);
  c.search.kind = PlannerKind::MrMha;
  c.goal_level = "roof";
  EXPECT_THROW((void)run_random_starts(g, c), std::invalid_argument);
  c.random_goals = false;
  c.goal_level.clear();
  c.goal_point = "nowhere";
  EXPECT_THROW((void)run_random_starts(g, c), std::invalid_argument);
  c.goal_point = "goal";
  c.expansion_budget = 3;
  c.starts = 3;
  for (const RunRecord& r : run_random_starts(g, c)) EXPECT_EQ(r.status, SearchStatus::ExpansionLimit);
}

// The showcase of scenes/local_minimum.txt (thesis Fig. 2.6): with sharing
// "always" both walk queues are dragged into the walled pocket behind the
// ladder; Sharing-on-Demand keeps the stairs search on its own route. Median
// expansions over 50 seeded starts, round robin, w1 = 10, w2 = 100 (the
// thesis' weights).
TEST(MultiLevelExperiment, LocalMinimumSceneShowsSharingOnDemand) {
  const MultiLevelGraph g = load("local_minimum.txt");
  MultiRunConfig c;
  c.starts = 50;
  c.seed = 7;
  c.search.w1 = 10.0;
  c.search.w2 = 100.0;
  c.search.sharing = SharingMode::Always;  // SMHA*
  const std::vector<RunRecord> always = run_random_starts(g, c);
  c.search.sharing = SharingMode::OnDemand;
  const std::vector<RunRecord> on_demand = run_random_starts(g, c);
  std::size_t better = 0;
  for (std::size_t i = 0; i < always.size(); ++i) better += on_demand[i].expansions < always[i].expansions ? 1u : 0u;
  const RunSummary sa = summarize(always);
  const RunSummary so = summarize(on_demand);
  EXPECT_EQ(sa.solved, 50u);
  EXPECT_EQ(so.solved, 50u);
  EXPECT_LT(so.median_expansions * 2.0, sa.median_expansions);
  EXPECT_GE(better, 35u);
}

}  // namespace
}  // namespace mrmha::multilevel
