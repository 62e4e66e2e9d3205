// Routes of the multi-representation planner (multirep/planner.h):
//  * on the single-route scenes (ladder_only, stairs, crawl_only) MR-MHA*
//    takes the one route there is, with the segments and transitions of that
//    route, and the report's cost, segments and transitions add up;
//  * on a small two-route scene (scenes/two_routes.yaml: a flight and a
//    ladder onto one platform) on a coarse lattice with a reduced footstep
//    set, the costs of MR-MHA* and weighted A* lie within their bounds of the
//    optimum of an exhaustive search (A* with the consistent joint anchor,
//    cross-checked by Dijkstra's algorithm);
//  * MR-MHA* puts a state only into the inadmissible queues of its own
//    representation (MrMhaStar's insert observer).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/planners/mr_mha_star.h"
#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/engine/problem.h"
#include "mrmha/engine/termination.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/heuristics.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/multirep/heuristics.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::multirep {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

void print(const char* what, const MultiPlanReport& r) {
  std::printf("%s: status %s cost %.3f bound %g expansions %llu plan %.3f s route '%s' %s\n", what,
              footstep::to_string(r.status), r.cost, r.bound, static_cast<unsigned long long>(r.search.expansions),
              r.plan_seconds, r.route.c_str(), r.message.c_str());
  for (const Segment& s : r.segments)
    std::printf("  segment %s '%s' [%zu, %zu] cost %.3f executable %d\n", to_string(s.rep), s.element.c_str(), s.first,
                s.last, s.cost, s.executable ? 1 : 0);
  for (const TransitionRecord& t : r.transitions)
    std::printf("  transition %s '%s' at %zu cost %.3f\n", to_string(t.kind), t.portal.c_str(), t.from, t.cost);
}

/// MR-MHA* with the defaults (w1 10, w2 100), one thread, a generous budget.
MultiPlanRequest mrmha_request(const std::string& goal, double x, double y, double yaw = 0.0) {
  MultiPlanRequest q;
  q.goal = goal;
  q.x = x;
  q.y = y;
  q.yaw = yaw;
  q.search.kind = PlannerKind::MrMha;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  q.search.parallel.threads = 1;
  q.max_expansions = 20000;
  // Budgets in expansions only: no wall-clock deadline (sanitizer builds run several times slower).
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

/// The report adds up: the cost is the sum of the edge costs, segments and
/// transitions cover every edge exactly once (each with its own cost), a
/// segment stays in one representation and a transition changes it, and the
/// last state is at the goal.
void expect_consistent_report(const MultiPlanner& planner, const MultiPlanReport& r, const std::string& goal) {
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  ASSERT_GE(r.states.size(), 2U);
  ASSERT_EQ(r.edge_costs.size(), r.states.size() - 1);
  const std::size_t edges = r.edge_costs.size();
  double sum = 0.0;
  for (const double c : r.edge_costs) {
    EXPECT_GT(c, 0.0);
    sum += c;
  }
  const double tol = 1e-9 * std::max(1.0, r.cost);
  EXPECT_NEAR(r.cost, sum, tol) << "cost vs the sum of edge_costs";
  EXPECT_NEAR(r.cost, r.search.cost, tol);

  std::vector<int> hits(edges, 0);
  double parts = 0.0;
  for (const Segment& s : r.segments) {
    ASSERT_LT(s.first, s.last);
    ASSERT_LE(s.last, edges);
    double c = 0.0;
    for (std::size_t i = s.first; i < s.last; ++i) {
      ++hits[i];
      c += r.edge_costs[i];
      EXPECT_EQ(r.states[i].rep, s.rep) << "segment '" << s.element << "' state " << i;
      EXPECT_EQ(r.states[i + 1].rep, s.rep) << "segment '" << s.element << "' state " << i + 1;
    }
    EXPECT_NEAR(s.cost, c, tol) << "segment '" << s.element << "'";
    parts += s.cost;
  }
  for (const TransitionRecord& t : r.transitions) {
    ASSERT_LT(t.from, edges);
    ++hits[t.from];
    EXPECT_NE(r.states[t.from].rep, r.states[t.from + 1].rep) << "transition at " << t.from;
    EXPECT_NEAR(t.cost, r.edge_costs[t.from], tol) << "transition at " << t.from;
    parts += t.cost;
  }
  for (std::size_t i = 0; i < edges; ++i) EXPECT_EQ(hits[i], 1) << "edge " << i << " covered " << hits[i] << " times";
  EXPECT_NEAR(parts, r.cost, tol) << "segments + transitions vs the cost";
  for (std::size_t i = 1; i < r.transitions.size(); ++i) EXPECT_LT(r.transitions[i - 1].from, r.transitions[i].from);

  const world::Goal& g = footstep::find_goal(planner.graph().scene(), goal);
  EXPECT_EQ(r.states.front().rep, Rep::Bipedal);
  EXPECT_TRUE(planner.at_goal(r.states.back(), g)) << "the last state is not at goal '" << goal << "'";
}

std::size_t count_segments(const MultiPlanReport& r, Rep rep) {
  return static_cast<std::size_t>(
      std::count_if(r.segments.begin(), r.segments.end(), [rep](const Segment& s) { return s.rep == rep; }));
}

// --- 1. Only routes -----------------------------------------------------------------------------

TEST(MultiRoutes, LadderOnlyClimbsTheLadder) {
  const world::Scene scene = world::load_scene(kScenes / "ladder_only.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  const MultiPlanReport r = planner.plan(mrmha_request("deck_goal", 1.5, 2.0));
  print("ladder_only", r);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_DOUBLE_EQ(r.bound, 1000.0);
  EXPECT_EQ(r.route, "ladder_v");
  expect_consistent_report(planner, r, "deck_goal");
  EXPECT_EQ(count_segments(r, Rep::Crawl), 0U);
  ASSERT_EQ(count_segments(r, Rep::Ladder), 1U);
  for (const Segment& s : r.segments) {
    if (s.rep == Rep::Ladder) {
      EXPECT_EQ(s.element, "ladder_v");
      EXPECT_TRUE(s.executable);
    }
  }
  ASSERT_EQ(r.transitions.size(), 2U);
  EXPECT_EQ(r.transitions[0].kind, TransitionKind::MountLadder);
  EXPECT_EQ(r.transitions[1].kind, TransitionKind::DismountLadder);
  EXPECT_EQ(r.transitions[0].portal, "ladder_v");
  EXPECT_EQ(r.transitions[1].portal, "ladder_v");
  // Bipedal on the ground, the ladder, bipedal on the deck.
  EXPECT_EQ(r.states.front().rep, Rep::Bipedal);
  EXPECT_NEAR(r.states.back().bipedal.left.z, 2.1, 1e-6);
}

// Two portals in sequence (issue 16, point 3): the only route crawls through the duct, walks to the ladder,
// climbs it and steps off; the route constants chain the portals, so the guiding heuristics lead the whole way
// (measured: 10 seeded random starts, 10 solved, median 162 expansions; wA* on the joint anchor: 0 of 10).
TEST(MultiRoutes, DuctThenLadderChainsTwoPortals) {
  if (test::kSanitized) GTEST_SKIP() << "Release only (CI time): a heuristic's guidance, not memory or threads";
  const world::Scene scene = world::load_scene(kScenes / "duct_then_ladder.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1.5, 2.5}, {0.8, 4.0}, {2.8, 0.8}}) {
    MultiPlanRequest q = mrmha_request("deck_goal", x, y);
    q.max_expansions = 5000;
    const MultiPlanReport r = planner.plan(q);
    ASSERT_EQ(r.status, PlanStatus::Solved) << "(" << x << ", " << y << "): " << r.message;
    EXPECT_EQ(r.route, "duct, ladder_east");
    expect_consistent_report(planner, r, "deck_goal");
    EXPECT_EQ(count_segments(r, Rep::Crawl), 1U);
    EXPECT_EQ(count_segments(r, Rep::Ladder), 1U);
    ASSERT_EQ(r.transitions.size(), 4U);
    EXPECT_EQ(r.transitions[0].kind, TransitionKind::KneelDown);
    EXPECT_EQ(r.transitions[1].kind, TransitionKind::StandUp);
    EXPECT_EQ(r.transitions[2].kind, TransitionKind::MountLadder);
    EXPECT_EQ(r.transitions[3].kind, TransitionKind::DismountLadder);
    EXPECT_LT(r.search.expansions, 5000U);
  }
}

// Overhead structure below head height (issue 16, point 1): the walk field's headroom comes from the robot's
// body (1.82 m for Atlas, was a fixed 1.0 m), so the guiding heuristics lead round the cable tray's open end
// instead of under it (measured: 10 seeded starts, 10 solved, median 603 expansions; with 1.0 m, 0 of 10).
TEST(MultiRoutes, CableTrayIsWalkedRound) {
  if (test::kSanitized) GTEST_SKIP() << "Release only (CI time): a heuristic's guidance, not memory or threads";
  const world::Scene scene = world::load_scene(kScenes / "cable_tray.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  const footstep::FootstepGraph& steps = planner.graph().bipedal();
  const heuristics::WalkFieldOptions wo = footstep::walk_field_options(steps);
  EXPECT_DOUBLE_EQ(wo.headroom, steps.volumes().body_max.z() - 2.0 * wo.resolution);
  EXPECT_GT(wo.headroom, 1.8);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1.5, 2.5}, {1.0, 1.0}, {1.8, 4.0}}) {
    MultiPlanRequest q = mrmha_request("east", x, y);
    q.max_expansions = 20000;
    const MultiPlanReport r = planner.plan(q);
    ASSERT_EQ(r.status, PlanStatus::Solved) << "(" << x << ", " << y << "): " << r.message;
    expect_consistent_report(planner, r, "east");
    // Round the tray's north end (y 5..6): some state passes x = 5 there.
    bool round = false;
    for (const JointState& s : r.states) {
      const Eigen::Vector3d p = planner.graph().anchor_point(s);
      round = round || (std::abs(p.x() - 5.0) < 0.3 && p.y() > 5.0);
    }
    EXPECT_TRUE(round) << "(" << x << ", " << y << ")";
  }
}

// Heading in tight spaces (issue 16, point 5): the heading field (heuristics::HeadingField: a Dijkstra over x, y
// and heading with the body's footprint per heading) leads the walking queues into scenes/aisle_door.yaml's 1.3 m
// aisle backwards where the goal faces back along it (the body does not turn there), and round to the north
// leg's open end, where it turns, and backs in. Before it (walk_heading, walk_stairs) both goals failed from
// every seeded start at 200 000 expansions; with it each of these takes about 100 (docs/multirep.md).
TEST(MultiRoutes, AisleGoalsFacingBackAreReached) {
  if (test::kSanitized) GTEST_SKIP() << "Release only (CI time): a heuristic's guidance, not memory or threads";
  const world::Scene scene = world::load_scene(kScenes / "aisle_door.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  const std::vector<std::vector<JointHeuristicKind>> kinds = default_heuristic_kinds(planner.graph());
  const auto& bipedal = kinds[static_cast<std::size_t>(Rep::Bipedal)];
  EXPECT_NE(std::find(bipedal.begin(), bipedal.end(), JointHeuristicKind::HeadingField), bipedal.end());
  struct Case {
    const char* goal;
    double x, y, yaw;
  };
  for (const Case& c : {Case{"east_leg_back", 1.144, 3.509, -2.392}, Case{"north_leg", 1.770, 3.403, 0.353}}) {
    MultiPlanRequest q = mrmha_request(c.goal, c.x, c.y, c.yaw);
    q.max_expansions = 3000;
    const MultiPlanReport r = planner.plan(q);
    ASSERT_EQ(r.status, PlanStatus::Solved) << c.goal << ": " << r.message;
    EXPECT_LT(r.search.expansions, 3000U) << c.goal;
    expect_consistent_report(planner, r, c.goal);
    ASSERT_TRUE(planner.fields(c.goal).heading != nullptr);
  }
}

TEST(MultiRoutes, StairsOnlyTakesTheFlight) {
  const world::Scene scene = world::load_scene(kScenes / "stairs.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  // (1.5, 2.5): in the start region, north of the crate, as the CLI test cli.plan_stairs.
  const MultiPlanReport r = planner.plan(mrmha_request("upstairs", 1.5, 2.5));
  print("stairs", r);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.route, "flight");
  expect_consistent_report(planner, r, "upstairs");
  EXPECT_EQ(count_segments(r, Rep::Ladder), 0U);
  EXPECT_EQ(count_segments(r, Rep::Crawl), 0U);
  EXPECT_TRUE(r.transitions.empty());
  const auto on_stairs = std::find_if(r.segments.begin(), r.segments.end(),
                                      [](const Segment& s) { return s.rep == Rep::Bipedal && !s.executable; });
  ASSERT_NE(on_stairs, r.segments.end()) << "no non-executable (stairs) bipedal segment";
  EXPECT_EQ(on_stairs->element, "flight");
  for (const Segment& s : r.segments) EXPECT_EQ(s.rep, Rep::Bipedal);
  EXPECT_NEAR(r.states.back().bipedal.left.z, 1.35, 1e-6);
}

TEST(MultiRoutes, CrawlOnlyCrawlsThroughTheGap) {
  const world::Scene scene = world::load_scene(kScenes / "crawl_only.yaml");
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  const MultiPlanReport r = planner.plan(mrmha_request("east", 1.5, 2.5));
  print("crawl_only", r);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.route, "crawl_gap");
  expect_consistent_report(planner, r, "east");
  EXPECT_EQ(count_segments(r, Rep::Ladder), 0U);
  ASSERT_EQ(count_segments(r, Rep::Crawl), 1U);
  for (const Segment& s : r.segments) {
    if (s.rep == Rep::Crawl) {
      EXPECT_EQ(s.element, "crawl_gap");
    }
  }
  ASSERT_EQ(r.transitions.size(), 2U);
  EXPECT_EQ(r.transitions[0].kind, TransitionKind::KneelDown);
  EXPECT_EQ(r.transitions[1].kind, TransitionKind::StandUp);
  // West end in (the passage's -yaw end), east end out.
  EXPECT_EQ(r.transitions[0].portal, "crawl_gap end -1");
  EXPECT_EQ(r.transitions[1].portal, "crawl_gap end +1");
  EXPECT_GT(r.states.back().bipedal.left.x, 4.5);
}

// --- 2. Bounds against an exhaustive search on two routes -------------------------------------------

/// A reduced footstep set for the coarse lattice (0.05 m, 8 headings): the
/// default set's limits and costs, straight steps only (the start faces +x,
/// the goal, the flight and the ladder too): forward 0 .. 0.4, diagonal
/// forward-out and forward-in, sideways out and in. No snapping (the window
/// is below one lattice step anyway).
footstep::FootstepSet coarse_set() {
  footstep::FootstepSet s = footstep::default_footstep_set(atlas());
  s.name = "coarse_straight";
  const double w = 0.34;  // Atlas's nominal stance width
  s.steps = {{0.0, w, 0.0},       {0.1, w, 0.0},        {0.2, w, 0.0},       {0.3, w, 0.0},       {0.4, w, 0.0},
             {0.2, w + 0.1, 0.0}, {0.2, w - 0.05, 0.0}, {0.0, w + 0.1, 0.0}, {0.0, w - 0.05, 0.0}};
  s.snap_window = 0.0;
  s.validate();
  return s;
}

MultiGraphParams coarse_params() {
  MultiGraphParams p;
  p.footstep.resolution = 0.05;
  p.footstep.headings = 8;
  return p;
}

constexpr double kTwoRoutesX = 0.5;  // the start: west end of the start region, facing +x
constexpr double kTwoRoutesY = 1.6;

TEST(MultiRoutes, TwoRoutesWithinBoundsOfTheOptimum) {
  const world::Scene scene = world::load_scene(kScenes / "two_routes.yaml");
  const auto tb = std::chrono::steady_clock::now();
  MultiPlanner planner(scene, atlas(), coarse_set(), coarse_params());
  std::printf("two_routes: graph and route fields %.2f s\n", seconds_since(tb));
  for (const std::string& l : planner.graph().portal_log()) std::printf("  portal: %s\n", l.c_str());
  ASSERT_EQ(planner.graph().ladder_portals().size(), 1U);
  ASSERT_TRUE(planner.graph().ladder_portals()[0].mount);
  ASSERT_TRUE(planner.graph().ladder_portals()[0].dismount);

  // Exhaustive: weighted A* with w = 1 and the consistent joint anchor.
  MultiPlanRequest ex = mrmha_request("platform", kTwoRoutesX, kTwoRoutesY);
  ex.search.kind = PlannerKind::WeightedAStar;
  ex.search.w = 1.0;
  ex.max_expansions = 300000;
  const MultiPlanReport opt = planner.plan(ex);
  print("two_routes optimal (A*, w 1)", opt);
  ASSERT_EQ(opt.status, PlanStatus::Solved) << opt.message;
  EXPECT_DOUBLE_EQ(opt.bound, 1.0);
  expect_consistent_report(planner, opt, "platform");
  EXPECT_TRUE(opt.route == "short_flight" || opt.route == "short_ladder") << opt.route;
  const double c_opt = opt.cost;
  std::printf("two_routes optimum: cost %.6f, %llu expansions, %.3f s, route '%s'\n", c_opt,
              static_cast<unsigned long long>(opt.search.expansions), opt.plan_seconds, opt.route.c_str());

  // Cross-check the optimum with Dijkstra's algorithm (h = 0) on the same graph:
  // the anchor's consistency is what makes A* with w = 1 exhaustive.
  {
    const world::Goal& goal = footstep::find_goal(scene, "platform");
    MultiGraph& g = planner.graph();
    g.clear_states();
    const footstep::StartResult start = g.add_start(kTwoRoutesX, kTwoRoutesY, 0.0, 0.0);
    ASSERT_EQ(start.status, footstep::StartStatus::Ok) << start.message;
    PredicateGoal pg([&](StateId s) { return planner.at_goal(g.state(s), goal); }, "platform");
    const ZeroHeuristic zero;
    WeightedAStar dijkstra(g, zero, PlannerConfig::defaults(PlannerKind::AStar));
    Termination term;
    term.with_expansion_budget(1000000);
    term.with_timeout(std::chrono::seconds(120));
    const SearchResult d = dijkstra.solve(Problem{start.id, &pg}, term);
    std::printf("two_routes Dijkstra: status %s cost %.6f, %llu expansions, %.3f s\n",
                std::string(to_string(d.status)).c_str(), d.cost, static_cast<unsigned long long>(d.expansions),
                d.seconds);
    ASSERT_EQ(d.status, SearchStatus::Solved) << d.message;
    EXPECT_NEAR(d.cost, c_opt, 1e-9 * c_opt);
  }

  struct Variant {
    const char* name;
    PlannerKind kind;
    double w, w1, w2;
  };
  const Variant variants[] = {
      {"mrmha w1 2 w2 2", PlannerKind::MrMha, 1.0, 2.0, 2.0},
      {"mrmha w1 10 w2 100", PlannerKind::MrMha, 1.0, 10.0, 100.0},
      {"wastar w 5", PlannerKind::WeightedAStar, 5.0, 1.0, 1.0},
  };
  for (const Variant& v : variants) {
    MultiPlanRequest q = mrmha_request("platform", kTwoRoutesX, kTwoRoutesY);
    q.search.kind = v.kind;
    q.search.w = v.w;
    q.search.w1 = v.w1;
    q.search.w2 = v.w2;
    q.max_expansions = 300000;
    const MultiPlanReport r = planner.plan(q);
    print(v.name, r);
    ASSERT_EQ(r.status, PlanStatus::Solved) << v.name << ": " << r.message;
    expect_consistent_report(planner, r, "platform");
    const double bound = v.kind == PlannerKind::MrMha ? v.w1 * v.w2 : v.w;
    EXPECT_DOUBLE_EQ(r.bound, bound) << v.name;
    EXPECT_LE(r.cost, r.bound * c_opt + 1e-9) << v.name;
    EXPECT_GE(r.cost, c_opt - 1e-9) << v.name;
    std::printf("%s: cost %.6f = %.4f x optimal (bound %g), %llu expansions, route '%s'\n", v.name, r.cost,
                r.cost / c_opt, r.bound, static_cast<unsigned long long>(r.search.expansions), r.route.c_str());
  }
}

// --- 3. Queue membership ------------------------------------------------------------------------------

/// Runs MR-MHA* (w1 10, w2 100, one thread) directly on a MultiPlanner's graph
/// with the heuristic lists MultiPlanner::plan builds, and checks that every
/// insertion into an inadmissible queue is of a state of that queue's
/// representation, that states of each of `reps` entered inadmissible queues,
/// and that the planner agrees with MultiPlanner::plan (same expansions, cost).
void expect_queues_by_representation(const std::string& scene_file, const std::string& goal_name, double x, double y,
                                     const std::vector<Rep>& reps) {
  const world::Scene scene = world::load_scene(kScenes / scene_file);
  MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  MultiGraph& g = planner.graph();
  const world::Goal& goal = footstep::find_goal(scene, goal_name);
  const JointGoalFields& f = planner.fields(goal_name);
  const JointAnchor anchor(g, f.point, f.radius);
  const std::vector<std::vector<JointHeuristicKind>> kinds = default_heuristic_kinds(g);
  ASSERT_EQ(kinds.size(), kRepCount);
  std::vector<std::unique_ptr<JointHeuristic>> owned;
  HeuristicLists lists;
  lists.anchor = &anchor;
  lists.inadmissible.resize(kRepCount);
  std::vector<RepresentationId> queue_rep{0};  // [queue]: the anchor, then the lists in order
  std::vector<const Heuristic*> queue_h{&anchor};
  for (std::size_t r = 0; r < kRepCount; ++r)
    for (const JointHeuristicKind k : kinds[r]) {
      ASSERT_EQ(static_cast<std::size_t>(rep_of(k)), r) << to_string(k);
      owned.push_back(std::make_unique<JointHeuristic>(g, planner.routes(), f, k));
      lists.inadmissible[r].push_back(owned.back().get());
      queue_rep.push_back(static_cast<RepresentationId>(r));
      queue_h.push_back(owned.back().get());
    }
  for (const Rep r : reps) EXPECT_FALSE(kinds[static_cast<std::size_t>(r)].empty()) << to_string(r);

  PlannerConfig o = PlannerConfig::defaults(PlannerKind::MrMha);
  o.w1 = 10.0;
  o.w2 = 100.0;
  o.parallel.threads = 1;
  MrMhaStar mr(g, lists, o);
  ASSERT_EQ(mr.queue_count(), 1 + lists.inadmissible_count());
  ASSERT_EQ(mr.queue_count(), queue_rep.size());
  for (std::size_t i = 1; i < mr.queue_count(); ++i)
    EXPECT_EQ(mr.queue_representation(i), queue_rep[i]) << "queue " << i << " (" << queue_h[i]->name() << ")";

  std::vector<QueueInsertEvent> events;
  CallbackObserver observer;
  observer.insert = [&events](const QueueInsertEvent& e) { events.push_back(e); };
  mr.set_observer(&observer);
  g.clear_states();
  const footstep::StartResult start = g.add_start(x, y, 0.0, 0.0);
  ASSERT_EQ(start.status, footstep::StartStatus::Ok) << start.message;
  PredicateGoal pg([&](StateId s) { return planner.at_goal(g.state(s), goal); }, goal_name);
  Termination term;
  term.with_expansion_budget(20000);
  term.with_timeout(std::chrono::seconds(120));
  const SearchResult res = mr.solve(Problem{start.id, &pg}, term);
  ASSERT_EQ(res.status, SearchStatus::Solved) << res.message;
  ASSERT_FALSE(events.empty());

  std::vector<std::size_t> inadmissible_of_rep(kRepCount, 0);
  std::vector<std::size_t> per_queue(mr.queue_count(), 0);
  std::size_t wrong = 0;
  std::string first_wrong;
  for (const QueueInsertEvent& e : events) {
    ASSERT_LT(e.queue, mr.queue_count());
    const RepresentationId own = g.representation_of(e.state);
    ++per_queue[e.queue];
    bool ok = e.queue_rep == own;
    if (e.queue >= 1) {
      ok = ok && e.queue_rep == mr.queue_representation(e.queue) && std::isfinite(queue_h[e.queue]->evaluate(e.state));
      ++inadmissible_of_rep.at(own);
    }
    if (!ok && wrong++ == 0)
      first_wrong = "queue " + std::to_string(e.queue) + " (rep " + std::to_string(e.queue_rep) + ") got " +
                    g.describe(e.state) + " of rep " + std::to_string(own);
  }
  EXPECT_EQ(wrong, 0U) << first_wrong;
  for (const Rep r : reps)
    EXPECT_GT(inadmissible_of_rep[static_cast<std::size_t>(r)], 0U)
        << "no " << to_string(r) << " state entered an inadmissible queue";
  for (std::size_t i = 0; i < mr.queue_count(); ++i) {
    std::printf("  queue %zu %-16s rep %-7s insertions %zu\n", i, queue_h[i]->name().c_str(),
                i == 0 ? "all" : to_string(static_cast<Rep>(mr.queue_representation(i))), per_queue[i]);
    if (i == 0) continue;
    for (const IndexedHeap::Entry& en : mr.queue(i).entries())
      EXPECT_EQ(g.representation_of(en.id), mr.queue_representation(i)) << "left in queue " << i;
  }
  std::printf("%s: %zu insertions, %llu expansions, cost %.3f\n", scene_file.c_str(), events.size(),
              static_cast<unsigned long long>(res.expansions), res.cost);

  // The same search through MultiPlanner (deterministic with one thread).
  const MultiPlanReport r = planner.plan(mrmha_request(goal_name, x, y));
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.search.expansions, res.expansions);
  EXPECT_NEAR(r.cost, res.cost, 1e-9 * std::max(1.0, res.cost));
}

TEST(MultiRoutes, QueuesHoldOnlyTheirRepresentationLadder) {
  expect_queues_by_representation("ladder_only.yaml", "deck_goal", 1.5, 2.0, {Rep::Bipedal, Rep::Ladder});
}

TEST(MultiRoutes, QueuesHoldOnlyTheirRepresentationCrawl) {
  expect_queues_by_representation("crawl_only.yaml", "east", 1.5, 2.5, {Rep::Bipedal, Rep::Crawl});
}

}  // namespace
}  // namespace mrmha::multirep
