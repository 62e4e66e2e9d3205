// Multi-representation plans (multirep/planner.h) on the default industrial
// scene, and the joint anchor's consistency across representations:
//  * goal1 from (10, 4) is reached through stairs_a or ladder_a, goal2 through
//    stairs_b; a start inside the pump room leaves it through crawl_duct;
//    every edge of a plan is in one representation or is a transition whose
//    kind matches the representations it joins, costs add up, and the
//    independent validator (validator.h) accepts every segment and transition;
//  * the route constants chain portals: the rest after each portal is the cheapest of walking to the goal
//    and walking to another portal (not the one just left) and on, the fixed point of the relaxation; on
//    industrial.yaml the hall's end of crawl_duct leads on, the pump room's does not (back through the duct);
//  * h(s) <= c(s, s') + h(s') for the joint anchor on every edge out of every
//    state of those plans (their transitions included: mount, dismount, kneel,
//    stand) and of states sampled by seeded random walks; h = 0 at the goal.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/multirep/heuristics.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/multirep/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

namespace mrmha::multirep {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

MultiPlanner& industrial() {
  static const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  static MultiPlanner planner(scene, atlas(), footstep::default_footstep_set(atlas()));
  return planner;
}

const MultiPlanValidator& validator() {
  static const MultiPlanValidator v = [] {
    MultiValidateOptions o;
    o.params = industrial().graph().params();
    o.posture = industrial().graph().posture();
    return MultiPlanValidator(industrial().graph().scene(), atlas(), industrial().graph().bipedal().footsteps(), o);
  }();
  return v;
}

MultiPlanRequest request(const std::string& goal, double x, double y, double yaw) {
  MultiPlanRequest q;
  q.goal = goal;
  q.x = x;
  q.y = y;
  q.yaw = yaw;
  q.search.w1 = 10.0;  // thesis Table 2.1
  q.search.w2 = 100.0;
  q.search.parallel.threads = 1;
  q.max_expansions = 20000;
  // Budgets in expansions only: no wall-clock deadline (sanitizer builds run several times slower).
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

/// Structure of a solved report: edges, segments and transitions agree; and
/// the independent validator accepts every segment and transition.
void check_structure(const MultiPlanReport& r, const MultiPlanRequest& q) {
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  const MultiValidationReport v = validator().validate(r, q);
  EXPECT_TRUE(v.ok) << v.summary();
  ASSERT_EQ(r.edge_costs.size() + 1, r.states.size());
  double sum = 0.0;
  for (const double c : r.edge_costs) sum += c;
  EXPECT_NEAR(sum, r.cost, 1e-6);
  std::vector<int> covered(r.edge_costs.size(), 0);
  for (const Segment& s : r.segments) {
    ASSERT_LT(s.first, s.last);
    for (std::size_t i = s.first; i < s.last; ++i) {
      ++covered[i];
      EXPECT_EQ(r.states[i].rep, s.rep);
      EXPECT_EQ(r.states[i + 1].rep, s.rep);
    }
  }
  for (const TransitionRecord& t : r.transitions) {
    ++covered[t.from];
    EXPECT_NE(r.states[t.from].rep, r.states[t.from + 1].rep);
  }
  for (std::size_t i = 0; i < covered.size(); ++i) EXPECT_EQ(covered[i], 1) << "edge " << i;
}

bool has_rep(const MultiPlanReport& r, Rep rep) {
  for (const Segment& s : r.segments)
    if (s.rep == rep) return true;
  return false;
}

TEST(MultiPlan, IndustrialGoal1ByStairsOrLadder) {
  const MultiPlanRequest q = request("goal1", 10.0, 4.0, 0.0);
  const MultiPlanReport r = industrial().plan(q);
  check_structure(r, q);
  std::printf("goal1: route %s, cost %.3f, %llu expansions\n", r.route.c_str(), r.cost,
              static_cast<unsigned long long>(r.search.expansions));
  EXPECT_TRUE(r.route == "ladder_a" || r.route == "stairs_a") << r.route;
  if (r.route == "ladder_a") {
    ASSERT_EQ(r.transitions.size(), 2U);
    EXPECT_EQ(r.transitions[0].kind, TransitionKind::MountLadder);
    EXPECT_EQ(r.transitions[1].kind, TransitionKind::DismountLadder);
    EXPECT_TRUE(has_rep(r, Rep::Ladder));
  }
  EXPECT_DOUBLE_EQ(r.bound, 1000.0);  // w1 x w2
  EXPECT_GE(r.cost, r.start_h);       // the anchor is admissible
}

TEST(MultiPlan, IndustrialGoal2ByStairsB) {
  const MultiPlanRequest q = request("goal2", 10.0, 4.0, 0.0);
  const MultiPlanReport r = industrial().plan(q);
  check_structure(r, q);
  EXPECT_EQ(r.route, "stairs_b");
  bool tracking = false;
  for (const Segment& s : r.segments) {
    EXPECT_EQ(s.rep, Rep::Bipedal);
    if (!s.executable) {
      tracking = true;
      EXPECT_EQ(s.element, "stairs_b");
    }
  }
  EXPECT_TRUE(tracking) << "the stairs segment needs tracking";
}

TEST(MultiPlan, PumpRoomStartCrawlsOut) {
  const MultiPlanRequest q = request("goal1", 3.5, 2.5, 1.5707963267948966);
  const MultiPlanReport r = industrial().plan(q);
  check_structure(r, q);
  EXPECT_EQ(r.route.rfind("crawl_duct", 0), 0U) << r.route;
  ASSERT_GE(r.transitions.size(), 2U);
  EXPECT_EQ(r.transitions[0].kind, TransitionKind::KneelDown);
  EXPECT_EQ(r.transitions[1].kind, TransitionKind::StandUp);
  EXPECT_TRUE(has_rep(r, Rep::Crawl));
}

TEST(MultiPlan, UnknownGoalAndBadListsAreErrors) {
  EXPECT_THROW((void)industrial().plan(request("goal9", 10.0, 4.0, 0.0)), std::invalid_argument);
  MultiPlanRequest q = request("goal1", 10.0, 4.0, 0.0);
  q.inadmissible = {{JointHeuristicKind::LadderDijkstra}, {}, {}};
  try {
    (void)industrial().plan(q);
    FAIL() << "a ladder heuristic in the bipedal list was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a heuristic of the bipedal representation"), std::string::npos)
        << e.what();
  }
}

TEST(MultiHeuristics, WalkHeadingPricesTheTurn) {
  MultiPlanner& p = industrial();
  const JointGoalFields& f = p.fields("goal2");
  const JointHeuristic walk(p.graph(), p.routes(), f, JointHeuristicKind::Walk);
  const JointHeuristic heading(p.graph(), p.routes(), f, JointHeuristicKind::WalkHeading);
  // In the open hall at (10, 6) the way to goal2 (stairs_b's foot at x 10.55, y 10) leads north: facing
  // north costs (almost) no turn, facing south about pi x kTurnCostPerRadian more.
  const auto stance = [](double yaw) {
    JointState s;
    const double c = std::cos(yaw);
    const double n = std::sin(yaw);
    s.bipedal.left = {10.0 - 0.17 * n, 6.0 + 0.17 * c, 0.0, yaw};
    s.bipedal.right = {10.0 + 0.17 * n, 6.0 - 0.17 * c, 0.0, yaw};
    return s;
  };
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (int k = 0; k < 16; ++k) {
    const JointState s = stance(k * std::numbers::pi / 8.0);
    ASSERT_TRUE(std::isfinite(walk.evaluate(s)));
    const double extra = heading.evaluate(s) - walk.evaluate(s);
    EXPECT_GE(extra, 0.0);
    EXPECT_LE(extra, kTurnCostPerRadian * std::numbers::pi + 1e-9);
    lo = std::min(lo, extra);
    hi = std::max(hi, extra);
  }
  EXPECT_LE(lo, kTurnCostPerRadian * 0.4);
  EXPECT_GE(hi, kTurnCostPerRadian * (std::numbers::pi - 0.4));
  // Not a heuristic of the other representations.
  JointState crawl_state;
  crawl_state.rep = Rep::Crawl;
  EXPECT_EQ(heading.evaluate(crawl_state), std::numeric_limits<double>::infinity());
}

/// Checks the anchor on every edge out of `s`; counts edges per kind ("bipedal", "mount_ladder", ...).
void check_edges_of(const MultiGraph& g, const JointAnchor& h, StateId s, GraphContext& ctx,
                    std::map<std::string, int>& kinds, std::vector<Edge>* out = nullptr) {
  std::vector<Edge> edges;
  g.successors(s, ctx, edges);
  const double hs = h.evaluate(s);
  for (const Edge& e : edges) {
    const double he = h.evaluate(e.to);
    EXPECT_LE(hs, e.cost + he + 1e-9) << g.describe(s) << " -> " << g.describe(e.to);
    const Rep a = g.rep(s);
    const Rep b = g.rep(e.to);
    std::string k = to_string(a);
    if (a != b) {
      if (a == Rep::Bipedal)
        k = b == Rep::Ladder ? "mount_ladder" : "kneel_down";
      else
        k = a == Rep::Ladder ? "dismount_ladder" : "stand_up";
    }
    ++kinds[k];
  }
  if (out != nullptr) *out = std::move(edges);
}

/// Checks the anchor on every edge out of the states of a seeded random walk of `steps` steps from `s`.
void check_random_walk(const MultiGraph& g, const JointAnchor& h, StateId s, int steps, std::mt19937_64& rng,
                       GraphContext& ctx, std::map<std::string, int>& kinds) {
  for (int k = 0; k < steps; ++k) {
    std::vector<Edge> edges;
    check_edges_of(g, h, s, ctx, kinds, &edges);
    if (edges.empty()) return;
    s = edges[std::uniform_int_distribution<std::size_t>(0, edges.size() - 1)(rng)].to;
  }
}

TEST(MultiHeuristics, RouteConstantsChainPortals) {
  MultiPlanner& planner = industrial();
  const MultiGraph& g = planner.graph();
  const RouteFields& routes = planner.routes();
  const TransitionParams& tp = g.params().transitions;
  const auto feet = [](const heuristics::WalkField& w, const footstep::FootstepState& s) {
    return w.at(s.left.position()) + w.at(s.right.position());
  };
  const auto stance = [](const footstep::FootPose& l, const footstep::FootPose& r) {
    footstep::FootstepState s;
    s.left = l;
    s.right = r;
    return s;
  };
  for (const std::string goal : {"goal1", "goal2"}) {
    const JointGoalFields& f = planner.fields(goal);
    const footstep::FootHeuristic walk(g.bipedal(), f.bipedal, footstep::FootHeuristicKind::Walk);
    // The rest from an exit stance: walking, or on through another portal (not the ladder or passage just
    // left) at its constant.
    const auto onward = [&](const footstep::FootstepState& st, const LadderPortal* ladder,
                            const PassagePortal* passage) {
      double best = walk.evaluate(st);
      for (std::size_t j = 0; j < g.ladder_portals().size(); ++j)
        if (routes.approach[j] && (ladder == nullptr || g.ladder_portals()[j].ladder != ladder->ladder))
          best = std::min(best, feet(*routes.approach[j], st) + routes.ladder_climb[j] + f.after_ladder[j]);
      for (std::size_t e = 0; e < g.passage_portals().size(); ++e)
        if (routes.stand[e] && (passage == nullptr || g.passage_portals()[e].passage != passage->passage))
          best = std::min(best, feet(*routes.stand[e], st) + f.via_passage[e]);
      return best;
    };
    for (std::size_t i = 0; i < g.ladder_portals().size(); ++i) {
      const LadderPortal& p = g.ladder_portals()[i];
      ASSERT_TRUE(p.dismount);
      EXPECT_TRUE(std::isfinite(f.after_ladder[i])) << goal << " " << p.name;
      EXPECT_NEAR(f.after_ladder[i], tp.dismount_cost + onward(stance(p.top_left, p.top_right), &p, nullptr), 1e-9)
          << p.name;
    }
    std::size_t finite = 0;
    for (std::size_t o = 0; o < g.passage_portals().size(); ++o) {
      const PassagePortal& p = g.passage_portals()[o];
      const footstep::FootstepState out = stance(p.out_left, p.out_right);
      const double expected = tp.stand_cost + onward(out, nullptr, &p);
      if (std::isinf(expected)) {  // the pump room's side: the only way on is back through the duct
        EXPECT_TRUE(std::isinf(f.after_passage[o])) << goal << " " << p.name;
        continue;
      }
      ++finite;
      EXPECT_NEAR(f.after_passage[o], expected, 1e-9) << goal << " " << p.name;
      EXPECT_LE(f.after_passage[o], tp.stand_cost + walk.evaluate(out) + 1e-9);
    }
    EXPECT_EQ(finite, 1u) << goal << ": one end of crawl_duct opens onto the hall";
    std::size_t via = 0;
    for (std::size_t e = 0; e < g.passage_portals().size(); ++e) via += std::isfinite(f.via_passage[e]) ? 1U : 0U;
    EXPECT_EQ(via, 1u) << goal << ": only the pump room's end of crawl_duct leads on";
  }
}

TEST(MultiAnchor, ConsistentOnPlanEdgesAndRandomWalks) {
  MultiPlanner& p = industrial();
  const MultiGraph& g = p.graph();
  std::map<std::string, int> kinds;
  auto ctx = g.make_context();
  for (const auto& [x, y, yaw] :
       std::vector<std::tuple<double, double, double>>{{16.0, 4.0, 0.0}, {3.5, 2.5, 1.5707963267948966}}) {
    const MultiPlanReport r = p.plan(request("goal1", x, y, yaw));
    ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
    const JointGoalFields& f = p.fields("goal1");
    ASSERT_TRUE(f.reach.has_value());  // the planner's anchor, with its reachability analysis
    EXPECT_EQ(f.reach->points, 4u);    // ladder_a's foot and top, crawl_duct's two ends
    EXPECT_EQ(f.reach->live_points, 4u);
    const JointAnchor h(g, f.point, f.radius, &*f.reach);
    EXPECT_EQ(h.evaluate(r.search.path.back()), 0.0);
    for (const StateId s : r.search.path) EXPECT_LT(h.evaluate(s), kInfinity) << g.describe(s);
    for (const StateId s : r.search.path) check_edges_of(g, h, s, *ctx, kinds);
    // Random walks from the plan's states (seeded): 40 steps from every 10th.
    std::mt19937_64 rng(7);
    for (std::size_t i = 0; i < r.search.path.size(); i += 10)
      check_random_walk(g, h, r.search.path[i], 40, rng, *ctx, kinds);
  }
  for (const auto& [k, n] : kinds) std::printf("edges checked: %-16s %d\n", k.c_str(), n);
  for (const char* k : {"bipedal", "ladder", "crawl", "mount_ladder", "dismount_ladder", "kneel_down", "stand_up"})
    EXPECT_GT(kinds[k], 0) << "no " << k << " edge was checked";
}

// Issue 16, point 4: a goal no representation reaches ends as no_solution before any expansion (the joint
// anchor is +inf on dead states); a goal reached through a passage keeps every state of its plan live, and
// the anchor with the analysis stays consistent on the edges around the plan (every kind of edge there).
TEST(MultiReach, AnIslandGoalIsNoSolutionBeforeAnyExpansion) {
  const world::Scene scene = world::load_scene(kScenes / "unreachable_island.yaml");
  MultiPlanner p(scene, atlas(), footstep::default_footstep_set(atlas()));
  const MultiPlanReport dead = p.plan(request("island_goal", 1.0, 2.5, 0.0));
  EXPECT_EQ(dead.status, PlanStatus::NoSolution);
  EXPECT_EQ(dead.search.expansions, 0u);
  EXPECT_EQ(dead.message,
            "goal 'island_goal' cannot be reached from the start: no sequence of steps, ladders and passages joins "
            "them (reachability analysis: 0 of 2 portal points reach the goal)");
  const JointGoalFields& island = p.fields("island_goal");
  ASSERT_TRUE(island.reach.has_value());
  EXPECT_FALSE(island.reach->crawl_live);

  const MultiPlanReport r = p.plan(request("east", 1.0, 2.5, 0.0));
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_EQ(r.route, "crawl_gap");
  const JointGoalFields& f = p.fields("east");
  ASSERT_TRUE(f.reach.has_value());
  EXPECT_EQ(f.reach->live_points, 2u);
  EXPECT_TRUE(f.reach->crawl_live);
  const MultiGraph& g = p.graph();
  const JointAnchor h(g, f.point, f.radius, &*f.reach);
  const JointAnchor none(g, island.point, island.radius, &*island.reach);
  std::map<std::string, int> kinds;
  auto ctx = g.make_context();
  std::mt19937_64 rng(11);
  for (std::size_t i = 0; i < r.search.path.size(); ++i) {
    EXPECT_LT(h.evaluate(r.search.path[i]), kInfinity) << g.describe(r.search.path[i]);
    EXPECT_EQ(none.evaluate(r.search.path[i]), kInfinity) << g.describe(r.search.path[i]);
    check_random_walk(g, h, r.search.path[i], 20, rng, *ctx, kinds);
  }
  for (const char* k : {"bipedal", "crawl", "kneel_down", "stand_up"})
    EXPECT_GT(kinds[k], 0) << "no " << k << " edge was checked";
}

}  // namespace
}  // namespace mrmha::multirep
