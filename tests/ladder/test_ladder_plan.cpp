// Climbing plans on the LadderGraph (ladder_graph.h, heuristics.h,
// validator.h):
//  * mrmha::WeightedAStar from the bottom state of ladder_a (industrial.yaml)
//    and of ladder_v (ladder_only.yaml) to "both hands on the top two rungs",
//    with the Dijkstra heuristic (w = 2) and the anchor (w = 1: optimal), and
//    a longer climb (the feet up to rung n - 4 too); every plan is validated
//    independently (limits from their definitions, every state lifted in
//    exact mode), its cost is the cost from the definition, every move is
//    executable by the ladder controller, and A* with the anchor is never
//    worse than weighted A*;
//  * the anchor is consistent on every edge of the states reachable from the
//    start (up to a few hundred), 0 on goal states, and never above the
//    optimal cost; the Dijkstra field is finite near the ladder, +inf far away;
//  * the validator rejects tampered plans, naming the constraint;
//  * the goal region of a ladder that cannot be satisfied is refused.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/planners/weighted_astar.h"
#include "mrmha/ladder/heuristics.h"
#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/ladder/validator.h"

#include "humanoid_test_support.h"
#include "ladder/ladder_test_support.h"

namespace mrmha::ladder {
namespace {

using mrmha::ladder::test::bottom;
using mrmha::ladder::test::industrial;
using mrmha::ladder::test::state;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;
const world::World& world_of(const std::string& file) {
  static const world::World industrial(world::load_scene(kScenes / "industrial.yaml"));
  static const world::World ladder_only(world::load_scene(kScenes / "ladder_only.yaml"));
  return file == "industrial.yaml" ? industrial : ladder_only;
}
const world::Scene& scene_of(const std::string& file) { return world_of(file).scene(); }

struct Case {
  const char* file;
  const char* ladder;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.file << " " << c.ladder; }

struct Plan {
  SearchResult result;
  std::vector<LadderState> states;
  double seconds = 0.0;
};

Plan plan(const LadderGraph& g, StateId start, const LadderGoal& goal, const Heuristic& h, double w) {
  LadderStateGoal sg(g, goal);
  PlannerConfig o = PlannerConfig::defaults(PlannerKind::WeightedAStar);
  o.w = w;
  WeightedAStar planner(g, h, o);
  const auto t0 = std::chrono::steady_clock::now();
  Plan p;
  p.result = planner.solve({start, &sg}, Termination().with_timeout(std::chrono::seconds(30)));
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const StateId id : p.result.path) p.states.push_back(g.state(id));
  return p;
}

void expect_valid(const LadderGraph& g, const Plan& p, const LadderGoal& goal, const std::string& what) {
  ASSERT_TRUE(p.result.solved()) << what << ": " << p.result.message;
  ASSERT_GE(p.states.size(), 2U);
  EXPECT_EQ(p.states.front(), bottom());
  EXPECT_TRUE(goal.contains(p.states.back()));
  LadderValidator v(g.space().scene(), g.space().ladder().name, atlas());
  const LadderValidationReport rep = v.validate(p.states);
  EXPECT_TRUE(rep.ok) << what << ":\n" << rep.summary();
  EXPECT_EQ(rep.lifted, p.states.size());
  EXPECT_EQ(rep.steps, p.states.size() - 1);
  EXPECT_NEAR(v.plan_cost(p.states), p.result.cost, 1e-9);
  double sum = 0.0;
  for (const double c : p.result.edge_costs) sum += c;
  EXPECT_NEAR(sum, p.result.cost, 1e-9);
  const std::vector<LadderMove> moves = g.moves(p.result.path);
  ASSERT_EQ(moves.size(), p.states.size() - 1);
  for (std::size_t i = 0; i < moves.size(); ++i) {
    EXPECT_TRUE(moves[i].executable);
    EXPECT_EQ(p.states[i][moves[i].limb], moves[i].from);
    EXPECT_EQ(p.states[i + 1][moves[i].limb], moves[i].to);
    EXPECT_NEAR(moves[i].cost, p.result.edge_costs[i], 1e-12);
  }
  std::printf("%s: %zu moves, cost %.3f, %llu expansions, %llu edges, %.3f s; lifted %zu states, min margin %.3f\n",
              what.c_str(), moves.size(), p.result.cost, static_cast<unsigned long long>(p.result.expansions),
              static_cast<unsigned long long>(p.result.generated), p.seconds, rep.lifted, rep.min_stability_margin);
  for (const LadderState& s : p.states) std::printf("    %s\n", to_string(s).c_str());
}

class LadderClimb : public ::testing::TestWithParam<Case> {};

TEST_P(LadderClimb, HandsOnTheTopTwoRungs) {
  const Case c = GetParam();
  LadderGraph g(world_of(c.file), c.ladder, atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok()) << start.message;
  const LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
  EXPECT_FALSE(goal.contains(bottom()));
  const LadderGoalFields f = make_ladder_goal_fields(g, goal);
  EXPECT_GT(f.goal_states, 0U);
  const LadderHeuristic dijkstra(g, f, LadderHeuristicKind::Dijkstra);
  const LadderHeuristic anchor(g, f, LadderHeuristicKind::Anchor);
  EXPECT_FALSE(dijkstra.consistent());
  EXPECT_TRUE(anchor.consistent());
  const Plan wa = plan(g, start.id, goal, dijkstra, 2.0);
  expect_valid(g, wa, goal, std::string(c.ladder) + " wA* (dijkstra, w 2)");
  const Plan a = plan(g, start.id, goal, anchor, 1.0);
  expect_valid(g, a, goal, std::string(c.ladder) + " A* (anchor)");
  EXPECT_LE(a.result.cost, wa.result.cost + 1e-9);
  EXPECT_LE(wa.result.cost, 2.0 * a.result.cost + 1e-9);
  EXPECT_LE(anchor.evaluate(start.id), a.result.cost + 1e-9);  // admissible at the start
}

TEST_P(LadderClimb, FeetUpTheLadderToo) {
  const Case c = GetParam();
  LadderGraph g(world_of(c.file), c.ladder, atlas());
  const LadderGraph::AddResult start = g.add_state(bottom());
  ASSERT_TRUE(start.ok()) << start.message;
  LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
  goal.min_rung[index(Limb::LeftLeg)] = goal.min_rung[index(Limb::RightLeg)] = g.space().rungs() - 4;
  const LadderGoalFields f = make_ladder_goal_fields(g, goal);
  const LadderHeuristic dijkstra(g, f, LadderHeuristicKind::Dijkstra);
  const Plan wa = plan(g, start.id, goal, dijkstra, 2.0);
  expect_valid(
      g, wa, goal,
      std::string(c.ladder) + " climb (feet to rung " + std::to_string(g.space().rungs() - 4) + ", wA* dijkstra w 2)");
  // Both feet moved up by at least two rungs.
  EXPECT_GE(wa.states.back()[Limb::LeftLeg].rung, g.space().rungs() - 4);
  EXPECT_GE(wa.states.back()[Limb::RightLeg].rung, g.space().rungs() - 4);
}

INSTANTIATE_TEST_SUITE_P(Ladders, LadderClimb,
                         ::testing::Values(Case{"industrial.yaml", "ladder_a"}, Case{"ladder_only.yaml", "ladder_v"}),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.ladder); });

TEST(LadderHeuristics, AnchorConsistentOnSampledEdges) {
  for (const Case c : {Case{"industrial.yaml", "ladder_a"}, Case{"ladder_only.yaml", "ladder_v"}}) {
    LadderGraph g(world_of(c.file), c.ladder, atlas());
    const LadderGraph::AddResult start = g.add_state(bottom());
    ASSERT_TRUE(start.ok()) << start.message;
    const LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
    const LadderGoalFields f = make_ladder_goal_fields(g, goal);
    const LadderHeuristic anchor(g, f, LadderHeuristicKind::Anchor);
    const LadderHeuristic dijkstra(g, f, LadderHeuristicKind::Dijkstra);
    // Breadth-first over the reachable states from the bottom, up to 300 states.
    auto ctx = g.make_context();
    std::deque<StateId> todo{start.id};
    std::unordered_set<StateId> seen{start.id};
    std::size_t edges = 0;
    std::size_t goals = 0;
    while (!todo.empty() && seen.size() < 300) {
      const StateId s = todo.front();
      todo.pop_front();
      const double hs = anchor.evaluate(s);
      ASSERT_TRUE(std::isfinite(hs));
      EXPECT_GE(hs, 0.0);
      EXPECT_TRUE(std::isfinite(dijkstra.evaluate(s))) << g.describe(s);
      if (goal.contains(g.state(s))) {
        EXPECT_EQ(hs, 0.0) << g.describe(s);
        ++goals;
      }
      std::vector<Edge> succ;
      g.successors(s, *ctx, succ);
      for (const Edge& e : succ) {
        EXPECT_GE(e.cost, g.min_edge_cost());
        EXPECT_LE(hs, e.cost + anchor.evaluate(e.to) + 1e-9) << g.describe(s) << " -> " << g.describe(e.to);
        ++edges;
        if (seen.insert(e.to).second) todo.push_back(e.to);
      }
    }
    std::printf("%s: anchor consistent on %zu edges of %zu states (%zu goal states among them)\n", c.ladder, edges,
                seen.size(), goals);
    EXPECT_GE(edges, 500U);
    EXPECT_GE(goals, 1U);
    // The field is defined around the ladder only.
    EXPECT_TRUE(std::isinf(f.fields[0]->at(Eigen::Vector3d(-50.0, -50.0, 0.0))));
    EXPECT_GT(f.fields[0]->reachable_count(), 1000U);
  }
}

TEST(LadderValidator, RejectsTamperedPlans) {
  const world::Scene& s = scene_of("industrial.yaml");
  LadderValidator v(s, "ladder_a", atlas());
  const auto violations = [&](const std::vector<LadderState>& states) {
    const LadderValidationReport r = v.validate(states);
    EXPECT_FALSE(r.ok);
    return r.summary();
  };
  LadderState up = bottom();
  up[Limb::LeftArm] = {6, 1};
  EXPECT_TRUE(v.validate({bottom(), up}).ok) << v.validate({bottom(), up}).summary();
  // Two limbs in one step.
  LadderState two = up;
  two[Limb::RightArm] = {6, -1};
  EXPECT_NE(violations({bottom(), two}).find("2 limbs moved in one step"), std::string::npos);
  // No limb moved.
  EXPECT_NE(violations({bottom(), bottom()}).find("0 limbs moved"), std::string::npos);
  // A hand too low above a foot.
  LadderState low = bottom();
  low[Limb::LeftArm] = {3, 1};
  EXPECT_NE(violations({low}).find("state 0: left_arm rung 3 is less than 2 rungs above left_leg rung 2"),
            std::string::npos)
      << v.validate({low}).summary();
  // A jump of three rungs.
  LadderState jump = bottom();
  jump[Limb::LeftArm] = {8, 1};
  EXPECT_NE(violations({bottom(), jump}).find("left_arm moved 3 rungs"), std::string::npos);
  // Crossed feet.
  LadderState crossed = bottom();
  crossed[Limb::LeftLeg] = {2, -1};
  crossed[Limb::RightLeg] = {1, 1};
  EXPECT_NE(violations({crossed}).find("left_leg slot -1 not left of right_leg slot 1"), std::string::npos);
  // A state the lift cannot hold: hands out of reach.
  LadderState far = state({1, 1}, {1, -1}, {8, 1}, {8, -1});
  EXPECT_NE(violations({far}).find("lift failed (unreachable)"), std::string::npos) << v.validate({far}).summary();
  // Out of range.
  LadderState out = bottom();
  out[Limb::RightArm] = {9, -1};
  EXPECT_NE(violations({out}).find("right_arm rung 9 outside 1..8"), std::string::npos);
  // The validator's contact poses are the space's.
  LadderSpace sp(world_of("industrial.yaml"), "ladder_a", atlas());
  for (const Limb l : kAllLimbs) {
    for (int k = 1; k <= 8; ++k) {
      EXPECT_LE((v.contact_pose(l, {k, 1}).position() - sp.contact_point(l, {k, 1})).norm(), 1e-12);
    }
  }
}

TEST(LadderHeuristics, StartChoicesAndUnsatisfiableGoals) {
  LadderGraph g(world_of("industrial.yaml"), "ladder_a", atlas());
  // Hands on rungs 4 and 5 over feet on 1 and 2: the right hand leaves its reach shell.
  const LadderGraph::AddResult r = g.add_state(state({2, 1}, {1, -1}, {5, 1}, {4, -1}));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.check, LadderCheck::HandOutOfReach) << r.message;
  EXPECT_NE(r.message.find("a hand out of reach"), std::string::npos);
  // A goal region without a valid state: both feet on the top rung.
  LadderGoal impossible;
  impossible.min_rung[index(Limb::LeftLeg)] = impossible.min_rung[index(Limb::RightLeg)] = 8;
  EXPECT_THROW((void)make_ladder_goal_fields(g, impossible), std::invalid_argument);
}

// The route fields of `mrmha plan` build these per ladder: they honour --time-limit (issue 15, point 3).
TEST(LadderHeuristics, FieldsStopAtTheirDeadline) {
  LadderGraph g(world_of("industrial.yaml"), "ladder_a", atlas());
  const LadderGoal goal = LadderGoal::hands_on_top(g.space().rungs());
  FreeSpaceFieldOptions past;
  past.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const auto timeout_of = [](const auto& build) {
    try {
      build();
    } catch (const heuristics::FieldTimeout& e) {
      return std::string(e.what());
    }
    return std::string("<no FieldTimeout>");
  };
  EXPECT_EQ(timeout_of([&] { (void)make_ladder_goal_fields(g, goal, past); }),
            "ladder goal states: not built within the time limit");
  const LadderGoalFields f = make_ladder_goal_fields(g, goal);  // no deadline
  const std::vector<Eigen::Vector3d>& seeds = f.points[index(Limb::LeftArm)];
  const Eigen::AlignedBox3d region(seeds.front() - Eigen::Vector3d::Constant(1.0),
                                   seeds.front() + Eigen::Vector3d::Constant(1.0));
  EXPECT_EQ(timeout_of([&] { (void)FreeSpaceField(g.space().scene(), region, seeds, past); }),
            "free space field: not built within the time limit");
  FreeSpaceFieldOptions later;
  later.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  std::vector<std::string> reports;
  later.progress = [&](const char* field, double /*seconds*/) { reports.emplace_back(field); };
  later.progress_seconds = 0.0;  // a report at every check
  const FreeSpaceField built(g.space().scene(), region, seeds, later);
  EXPECT_EQ(built.reachable_count(), FreeSpaceField(g.space().scene(), region, seeds).reachable_count());
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front(), "free space field");
}

}  // namespace
}  // namespace mrmha::ladder
