// The independent validator of multi-representation plans (multirep/validator.h):
//  * a plan of MultiPlanner on scenes/ladder_only.yaml (walk to the ladder,
//    mount, climb, dismount onto the deck, walk to deck_goal) passes every
//    rule: segments by their representations' validators (every state lifted,
//    exact mode), the transitions from the scene's ladder, the costs from the
//    definitions, the start and the goal;
//  * planted faults on copies of that plan are each caught with their own
//    message, at the state they concern: a wrong edge cost, a transition
//    record removed, a transition kind swapped, the stance before the mount
//    moved 0.5 m sideways, the hands off the top rungs at the dismount, a
//    segment with a wrong representation, a wrong total cost, a start far
//    from the requested one;
//  * a plan on scenes/crawl_only.yaml (walk, kneel down, crawl through
//    crawl_gap, stand up, walk) passes too, with the kneel/stand rule's
//    distance and heading tolerances set to the graph's portal region
//    (TransitionParams::region_xy, region_yaw; the validator's defaults,
//    0.05 m and 0.1 rad, are tighter than the region MultiGraph accepts); a
//    crawl heading turned at the stand-up and a portal naming no passage end
//    are caught.
// Each plan is made once (small budget) and shared by the tests.
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/crawl/posture.h"
#include "mrmha/footstep/footstep_set.h"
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

const footstep::FootstepSet& steps() {
  static const footstep::FootstepSet kSet = footstep::default_footstep_set(atlas());
  return kSet;
}

const world::Scene& ladder_only() {
  static const world::Scene kScene = world::load_scene(kScenes / "ladder_only.yaml");
  return kScene;
}

MultiPlanRequest ladder_request() {
  MultiPlanRequest r;
  r.goal = "deck_goal";
  r.x = 1.5;
  r.y = 2.0;
  r.z = 0.0;
  r.yaw = 0.0;
  r.search.kind = PlannerKind::MrMha;
  r.search.w1 = 10.0;  // thesis Table 2.1
  r.search.w2 = 100.0;
  r.search.parallel.threads = 1;
  r.max_expansions = 20000;
  // Budgets in expansions only: no wall-clock deadline (sanitizer builds run several times slower).
  r.time_limit = std::numeric_limits<double>::infinity();
  return r;
}

const world::Scene& crawl_only() {
  static const world::Scene kScene = world::load_scene(kScenes / "crawl_only.yaml");
  return kScene;
}

struct Solved {
  MultiPlanRequest request;
  MultiPlanReport plan;
  MultiGraphParams params;
  std::optional<crawl::CrawlPosture> posture;  // the graph's (scenes with a low passage)
};

Solved solve(const world::Scene& scene, const MultiPlanRequest& request) {
  Solved s;
  MultiPlanner planner(scene, atlas(), steps());
  s.request = request;
  s.plan = planner.plan(s.request);
  s.params = planner.graph().params();
  if (!scene.low_passages.empty()) s.posture = planner.graph().crawl().posture();
  return s;
}

/// The plan of MultiPlanner on ladder_only.yaml, made once.
const Solved& ladder_plan() {
  static const Solved kSolved = solve(ladder_only(), ladder_request());
  return kSolved;
}

/// The plan of MultiPlanner on crawl_only.yaml, made once.
const Solved& crawl_plan() {
  static const Solved kSolved = [] {
    MultiPlanRequest r = ladder_request();
    r.goal = "east";
    r.x = 1.5;
    r.y = 2.0;
    return solve(crawl_only(), r);
  }();
  return kSolved;
}

const MultiPlanValidator& ladder_validator() {
  static const MultiPlanValidator kValidator = [] {
    MultiValidateOptions o;
    o.params = ladder_plan().params;
    return MultiPlanValidator(ladder_only(), atlas(), steps(), o);
  }();
  return kValidator;
}

const MultiPlanValidator& crawl_validator() {
  static const MultiPlanValidator kValidator = [] {
    MultiValidateOptions o;
    o.params = crawl_plan().params;
    o.posture = crawl_plan().posture;
    return MultiPlanValidator(crawl_only(), atlas(), steps(), o);
  }();
  return kValidator;
}

/// Index of the first transition record of a kind (fails the test when none).
std::size_t record_of(const MultiPlanReport& p, TransitionKind k) {
  for (std::size_t i = 0; i < p.transitions.size(); ++i)
    if (p.transitions[i].kind == k) return i;
  ADD_FAILURE() << "the plan has no " << to_string(k) << " transition";
  return 0;
}

/// Expects the report to be not ok, with a violation at `state` containing `text`.
void expect_caught(const MultiValidationReport& r, std::size_t state, const std::string& text) {
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.has(state, text)) << "no violation at state " << state << " containing '" << text << "'; violations:\n"
                                  << r.summary();
}

TEST(MultiPlanValidator, LadderOnlyPlanIsValid) {
  const Solved& s = ladder_plan();
  const MultiPlanReport& p = s.plan;
  ASSERT_EQ(p.status, PlanStatus::Solved) << p.message;
  ASSERT_GE(p.states.size(), 3U);
  // The route: walk, mount, climb, dismount, walk.
  ASSERT_EQ(p.transitions.size(), 2U);
  EXPECT_EQ(p.transitions[0].kind, TransitionKind::MountLadder);
  EXPECT_EQ(p.transitions[1].kind, TransitionKind::DismountLadder);
  EXPECT_EQ(p.transitions[0].portal, "ladder_v");

  const MultiValidationReport r = ladder_validator().validate(p, s.request);
  EXPECT_TRUE(r.ok) << r.violations.size() << " violations:\n" << r.summary();
  EXPECT_EQ(r.transitions, 2U);
  EXPECT_EQ(r.transition_lifts, 4U);  // both sides of both transitions
  EXPECT_GT(r.lifted[static_cast<std::size_t>(Rep::Bipedal)], 0U);
  EXPECT_GT(r.lifted[static_cast<std::size_t>(Rep::Ladder)], 0U);
  EXPECT_EQ(r.lifted[static_cast<std::size_t>(Rep::Crawl)], 0U);
  EXPECT_NEAR(r.cost, p.cost, 1e-6);
  ASSERT_EQ(r.edge_costs.size(), p.edge_costs.size());
  for (std::size_t i = 0; i < p.edge_costs.size(); ++i) EXPECT_NEAR(r.edge_costs[i], p.edge_costs[i], 1e-6) << i;
  // Every segment was checked by its representation's validator, and each is clean.
  std::size_t in_plan = 0;
  for (const SegmentCheck& c : r.segments) {
    EXPECT_TRUE(c.ok) << "states " << c.first << ".." << c.last;
    EXPECT_EQ(c.lifted, c.last - c.first + 1) << "states " << c.first << ".." << c.last;
    in_plan += c.in_plan ? 1U : 0U;
  }
  EXPECT_EQ(in_plan, p.segments.size());
  // The goal-only overload agrees.
  EXPECT_TRUE(ladder_validator().validate(p, s.request.goal).ok);
}

TEST(MultiPlanValidator, CatchesWrongEdgeCost) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  ASSERT_FALSE(p.edge_costs.empty());
  p.edge_costs[0] += 0.5;
  const MultiValidationReport r = ladder_validator().validate(p, "deck_goal");
  expect_caught(r, 0, "edge cost");
  expect_caught(r, 0, "from the definition (bipedal step)");
}

TEST(MultiPlanValidator, CatchesRemovedTransitionRecord) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t k = record_of(p, TransitionKind::MountLadder);
  const std::size_t at = p.transitions[k].from;
  p.transitions.erase(p.transitions.begin() + static_cast<std::ptrdiff_t>(k));
  expect_caught(ladder_validator().validate(p, "deck_goal"), at,
                "representation change bipedal -> ladder 'ladder_v' without a transition record (want mount_ladder)");
}

TEST(MultiPlanValidator, CatchesSwappedTransitionKind) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t k = record_of(p, TransitionKind::MountLadder);
  p.transitions[k].kind = TransitionKind::DismountLadder;
  expect_caught(ladder_validator().validate(p, "deck_goal"), p.transitions[k].from,
                "transition kind dismount_ladder, but bipedal -> ladder 'ladder_v' is mount_ladder");
}

TEST(MultiPlanValidator, CatchesStanceAwayFromMountPoint) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t at = p.transitions[record_of(p, TransitionKind::MountLadder)].from;
  ASSERT_EQ(p.states[at].rep, Rep::Bipedal);
  // 0.5 m to the ladder's left (ladder_v faces +x).
  p.states[at].bipedal.left.y += 0.5;
  p.states[at].bipedal.right.y += 0.5;
  const MultiValidationReport r = ladder_validator().validate(p, "deck_goal");
  expect_caught(r, at, "mount_ladder: stance midpoint");
  expect_caught(r, at, "m from the axis of ladder 'ladder_v', more than 0.200");
}

TEST(MultiPlanValidator, CatchesHandsOffTopRungsAtDismount) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t at = p.transitions[record_of(p, TransitionKind::DismountLadder)].from;
  ASSERT_EQ(p.states[at].rep, Rep::Ladder);
  const int rungs = ladder_only().ladders.at(p.states[at].ladder).rungs;
  p.states[at].climb[robot::Limb::LeftArm].rung = rungs - 2;
  const MultiValidationReport r = ladder_validator().validate(p, "deck_goal");
  expect_caught(r, at,
                "dismount_ladder: left_arm on rung " + std::to_string(rungs - 2) + ", not on the top two rungs (" +
                    std::to_string(rungs - 1) + ".." + std::to_string(rungs) + ") of ladder 'ladder_v'");
}

TEST(MultiPlanValidator, CatchesSegmentWithWrongRep) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  std::size_t k = p.segments.size();
  for (std::size_t i = 0; i < p.segments.size(); ++i)
    if (p.segments[i].rep == Rep::Ladder) k = i;
  ASSERT_LT(k, p.segments.size()) << "no ladder segment";
  p.segments[k].rep = Rep::Bipedal;
  const MultiValidationReport r = ladder_validator().validate(p, "deck_goal");
  expect_caught(r, p.segments[k].first, "segment " + std::to_string(k) + " (bipedal) holds a ladder 'ladder_v' state");
  // Its states are still checked, by the ladder validator, as states outside the segments.
  bool outside = false;
  for (const SegmentCheck& c : r.segments) outside = outside || (!c.in_plan && c.rep == Rep::Ladder && c.ok);
  EXPECT_TRUE(outside);
}

TEST(MultiPlanValidator, CatchesWrongTotalCostAndStart) {
  MultiPlanReport p = ladder_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  p.cost += 1.0;
  expect_caught(ladder_validator().validate(p, "deck_goal"), 0, "the report's cost is");
  MultiPlanRequest far = ladder_plan().request;
  far.x += 0.5;
  expect_caught(ladder_validator().validate(ladder_plan().plan, far), 0, "from the requested start");
}

TEST(MultiPlanValidator, CrawlOnlyPlanIsValid) {
  const Solved& s = crawl_plan();
  const MultiPlanReport& p = s.plan;
  ASSERT_EQ(p.status, PlanStatus::Solved) << p.message;
  ASSERT_EQ(p.transitions.size(), 2U);
  EXPECT_EQ(p.transitions[0].kind, TransitionKind::KneelDown);
  EXPECT_EQ(p.transitions[1].kind, TransitionKind::StandUp);
  const MultiValidationReport r = crawl_validator().validate(p, s.request);
  EXPECT_TRUE(r.ok) << r.violations.size() << " violations:\n" << r.summary();
  EXPECT_EQ(r.transitions, 2U);
  EXPECT_EQ(r.transition_lifts, 4U);
  EXPECT_GT(r.lifted[static_cast<std::size_t>(Rep::Crawl)], 0U);
  EXPECT_EQ(r.lifted[static_cast<std::size_t>(Rep::Ladder)], 0U);
  EXPECT_NEAR(r.cost, p.cost, 1e-6);
}

TEST(MultiPlanValidator, CatchesCrawlHeadingAtStandUp) {
  MultiPlanReport p = crawl_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t at = p.transitions[record_of(p, TransitionKind::StandUp)].from;
  ASSERT_EQ(p.states[at].rep, Rep::Crawl);
  p.states[at].crawl.pose.yaw += 0.5;
  expect_caught(crawl_validator().validate(p, "east"), at, "stand_up: stance heading");
}

TEST(MultiPlanValidator, CatchesPortalNamingNoPassageEnd) {
  MultiPlanReport p = crawl_plan().plan;
  ASSERT_EQ(p.status, PlanStatus::Solved);
  const std::size_t k = record_of(p, TransitionKind::KneelDown);
  p.transitions[k].portal = "crawl_gap end 2";
  expect_caught(crawl_validator().validate(p, "east"), p.transitions[k].from,
                "kneel_down: portal 'crawl_gap end 2' names no end of a low passage of the scene");
}

TEST(MultiPlanValidator, UnknownGoalThrows) {
  EXPECT_THROW((void)ladder_validator().validate(ladder_plan().plan, "nowhere"), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::multirep
