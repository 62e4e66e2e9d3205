// The adaptive-dimensionality loop (adaptive.h) on stairs.yaml:
//  * a plan the tracking phase tracks ends in one iteration, with no region, and is the plain plan;
//  * eps_track: a tracked cost above eps_track x the planned cost adds a region at X_r and plans again;
//    at the iteration limit the answer is bound_exceeded, with its validated motion;
//  * a tracking failure marks its step infeasible and adds a region at X_end; the next plan avoids the step;
//  * inside a region a bipedal edge exists only where its full-body motion does (FullDimRegions::keep), checks
//    are cached, a forbidden step is refused, and every step of a plan made with regions that touches one has a
//    full-body motion;
//  * the bound's condition (thesis 2.3): every full-body edge costs at least its projection's cost, on edges
//    out of sampled states and along a tracked path, and a tracked segment's AD cost is at least its plan's.
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/adaptive/adaptive.h"
#include "mrmha/adaptive/crawl_motion.h"
#include "mrmha/adaptive/plan_tracking.h"
#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"

#include "fullbody/fullbody_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::adaptive {
namespace {

// Release only (CI time; 3-4 s each under ASan): the loop and the region checks stay under the sanitizer in the
// other cases of this file.
constexpr const char* kReleaseOnly =
    "Release only: the loop and region checks run under the sanitizer in the other cases";

multirep::MultiPlanner& stairs_planner() { return test::planner_of("stairs.yaml"); }

multirep::MultiPlanRequest plan_request(const std::string& goal) {
  multirep::MultiPlanRequest q;
  q.goal = goal;
  q.x = 1.5;
  q.y = 2.5;
  q.yaw = 0.0;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  q.max_expansions = 20000;
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

AdaptiveRequest request(const std::string& goal) {
  AdaptiveRequest a;
  a.plan = plan_request(goal);
  a.track = test::track_request(20000, 1);
  a.track_concurrency = 1;
  return a;
}

Eigen::Vector3d midpoint(const footstep::FootstepState& s) { return 0.5 * (s.left.position() + s.right.position()); }

bool same_step(const multirep::MultiPlanReport& p, std::size_t i, const footstep::FootstepState& a,
               const footstep::FootstepState& b) {
  const auto same = [](const footstep::FootstepState& x, const footstep::FootstepState& y) {
    return (x.left.position() - y.left.position()).norm() < 1e-9 &&
           (x.right.position() - y.right.position()).norm() < 1e-9 && std::abs(x.left.yaw - y.left.yaw) < 1e-9 &&
           std::abs(x.right.yaw - y.right.yaw) < 1e-9;
  };
  return p.states[i].rep == multirep::Rep::Bipedal && p.states[i + 1].rep == multirep::Rep::Bipedal &&
         same(p.states[i].bipedal, a) && same(p.states[i + 1].bipedal, b);
}

TEST(Adaptive, TrackedPlanEndsInOneIterationWithoutRegions) {
  multirep::MultiPlanner& planner = stairs_planner();
  const multirep::MultiPlanReport plain = planner.plan(plan_request("floor"));
  ASSERT_EQ(plain.status, footstep::PlanStatus::Solved) << plain.message;
  const AdaptiveResult r = adaptive_plan(planner, request("floor"));
  ASSERT_EQ(r.status, AdaptiveStatus::Solved) << r.message;
  ASSERT_EQ(r.iterations.size(), 1u);
  EXPECT_TRUE(r.regions.empty());
  const AdaptiveIteration& it = r.last();
  EXPECT_EQ(it.region_checks.checked, 0u);
  EXPECT_TRUE(it.region_change.empty());
  ASSERT_TRUE(it.tracking);
  EXPECT_EQ(it.tracking->status, "tracked");
  EXPECT_DOUBLE_EQ(it.plan.cost, plain.cost);  // G^ad without regions is the low-dimensional graph
  EXPECT_EQ(it.plan.states.size(), plain.states.size());
  EXPECT_NEAR(it.ad_cost, it.plan.cost + it.tracking->fullbody_cost(), 1e-9);
  EXPECT_GT(it.ad_cost, it.plan.cost);
  EXPECT_FALSE(planner.graph().bipedal_edge_check());  // none after the call
}

TEST(Adaptive, EpsTrackAddsARegionAtXrThenEndsBoundExceeded) {
  if (test::kSanitized) {
    GTEST_SKIP() << kReleaseOnly;
  }
  AdaptiveRequest q = request("floor");
  q.params.eps_track = 1.5;  // full-body costs are several times the footstep costs: never met
  q.params.max_iterations = 2;
  q.params.region_radius = 0.15;
  const AdaptiveResult r = adaptive_plan(stairs_planner(), q);
  EXPECT_EQ(r.status, AdaptiveStatus::BoundExceeded) << r.message;
  EXPECT_TRUE(has_motion(r.status));
  ASSERT_EQ(r.iterations.size(), 2u);
  const AdaptiveIteration& first = r.iterations[0];
  EXPECT_GT(first.ad_cost, 1.5 * first.plan.cost);
  EXPECT_EQ(first.region_change.rfind("added region 0 at X_r = plan state ", 0), 0u) << first.region_change;
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].iteration, 1u);
  EXPECT_DOUBLE_EQ(r.regions[0].radius, 0.15);
  // X_r is a stance of the first plan, and the second plan was made with its region.
  bool at_a_stance = false;
  for (const multirep::JointState& s : first.plan.states)
    at_a_stance = at_a_stance || (midpoint(s.bipedal) - r.regions[0].center).norm() < 1e-9;
  EXPECT_TRUE(at_a_stance);
  const AdaptiveIteration& second = r.iterations[1];
  EXPECT_GT(second.region_checks.checked + second.region_checks.cached, 0u);
  ASSERT_TRUE(second.tracking);
  EXPECT_EQ(second.tracking->status, "tracked");
  EXPECT_NE(r.message.find("> eps_track 1.5 x c(plan)"), std::string::npos) << r.message;
}

TEST(Adaptive, ATrackingFailureMarksItsStepAndAddsARegionAtXEnd) {
  AdaptiveRequest q = request("upstairs");
  q.track.window_max_expansions = 1;  // every searched step (the flight's) fails at once
  q.params.max_iterations = 2;
  q.params.region_radius = 0.05;  // X_end's stance alone: few region checks
  q.params.step_expansions = 1;
  const AdaptiveResult r = adaptive_plan(stairs_planner(), q);
  EXPECT_EQ(r.status, AdaptiveStatus::NotTracked) << r.message;
  EXPECT_NE(r.message.find("iteration 2, tracking: "), std::string::npos) << r.message;
  ASSERT_EQ(r.iterations.size(), 2u);
  const AdaptiveIteration& first = r.iterations[0];
  ASSERT_TRUE(first.failure);
  ASSERT_TRUE(first.tracking);
  EXPECT_EQ(first.tracking->status, "not_tracked");
  // X_end: the flight's first stance (its first window failed); the step out of it is marked infeasible.
  const multirep::Segment& flight = first.plan.segments.at(first.failure->segment);
  EXPECT_FALSE(flight.executable);
  EXPECT_EQ(first.failure->from, flight.first);
  EXPECT_EQ(first.failure->to, flight.first + 1);
  ASSERT_FALSE(r.regions.empty());
  EXPECT_LT((r.regions[0].center - midpoint(first.plan.states[flight.first].bipedal)).norm(), 1e-9);
  EXPECT_NE(first.region_change.find("marked infeasible"), std::string::npos) << first.region_change;
  const AdaptiveIteration& second = r.iterations[1];
  ASSERT_EQ(second.plan.status, footstep::PlanStatus::Solved) << second.plan.message;
  const footstep::FootstepState& a = first.plan.states[first.failure->from].bipedal;
  const footstep::FootstepState& b = first.plan.states[first.failure->to].bipedal;
  for (std::size_t i = 0; i + 1 < second.plan.states.size(); ++i)
    EXPECT_FALSE(same_step(second.plan, i, a, b)) << "the second plan takes the step that was not tracked, at " << i;
  EXPECT_GT(second.region_checks.checked + second.region_checks.cached, 0u);
}

TEST(Regions, EdgesInsideNeedAFullBodyMotionAndAreCached) {
  multirep::MultiPlanner& planner = stairs_planner();
  const multirep::MultiPlanReport p = planner.plan(plan_request("floor"));
  ASSERT_EQ(p.status, footstep::PlanStatus::Solved) << p.message;
  ASSERT_GE(p.states.size(), 8u);
  FullDimRegions regions(planner.world(), test::atlas(), planner.graph().bipedal(), test::track_request(10, 1));
  auto ctx = regions.make_context();
  const footstep::FootstepState& s0 = p.states[3].bipedal;
  const footstep::FootstepState& s1 = p.states[4].bipedal;
  EXPECT_TRUE(regions.keep(s0, s1, *ctx));  // no region: the low-dimensional edge
  EXPECT_EQ(regions.stats().checked, 0u);
  (void)regions.add_or_grow(midpoint(s0), 0.3, 0.2, 1, "test");
  EXPECT_TRUE(regions.keep(s0, s1, *ctx));  // flat: the controller model executes it
  EXPECT_EQ(regions.stats().checked, 1u);
  EXPECT_EQ(regions.stats().kept, 1u);
  EXPECT_TRUE(regions.keep(s0, s1, *ctx));
  EXPECT_EQ(regions.stats().checked, 1u);
  EXPECT_EQ(regions.stats().cached, 1u);
  regions.forbid(s0, s1);
  EXPECT_FALSE(regions.keep(s0, s1, *ctx));
  bool grown = false;
  EXPECT_EQ(regions.add_or_grow(midpoint(s1), 0.3, 0.2, 2, "again", &grown), 0u);
  EXPECT_TRUE(grown);
  EXPECT_DOUBLE_EQ(regions.regions()[0].radius, 0.5);
  EXPECT_EQ(regions.regions().size(), 1u);
}

TEST(Regions, TheNextPlanAvoidsAForbiddenStepAndHasAMotionForEveryStepInARegion) {
  if (test::kSanitized) {
    GTEST_SKIP() << kReleaseOnly;
  }
  multirep::MultiPlanner& planner = stairs_planner();
  const multirep::MultiPlanReport p1 = planner.plan(plan_request("floor"));
  ASSERT_EQ(p1.status, footstep::PlanStatus::Solved) << p1.message;
  const std::size_t k = p1.states.size() / 2;
  const footstep::FootstepState a = p1.states[k].bipedal;
  const footstep::FootstepState b = p1.states[k + 1].bipedal;
  auto regions = std::make_shared<FullDimRegions>(planner.world(), test::atlas(), planner.graph().bipedal(),
                                                  test::track_request(10, 1));
  (void)regions->add_or_grow(midpoint(a), 0.15, 0.15, 1, "test");
  regions->forbid(a, b);
  planner.graph().set_bipedal_edge_check(regions);
  const multirep::MultiPlanReport p2 = planner.plan(plan_request("floor"));
  planner.graph().set_bipedal_edge_check(nullptr);
  ASSERT_EQ(p2.status, footstep::PlanStatus::Solved) << p2.message;
  EXPECT_GT(regions->stats().checked, 0u);
  std::size_t in_region = 0;
  for (std::size_t i = 0; i + 1 < p2.states.size(); ++i) {
    EXPECT_FALSE(same_step(p2, i, a, b)) << "the forbidden step is taken at " << i;
    const footstep::FootstepState& x = p2.states[i].bipedal;
    const footstep::FootstepState& y = p2.states[i + 1].bipedal;
    if (!regions->region_of(midpoint(x)) && !regions->region_of(midpoint(y))) continue;
    ++in_region;
    const fullbody::Tunnel t = fullbody::make_bipedal_tunnel(planner.world(), {x, y}, {}, i, "check");
    const fullbody::TrackResult m =
        fullbody::execute_segment(planner.world(), test::atlas(), t, test::track_request(10, 1));
    EXPECT_EQ(m.status, fullbody::TrackStatus::Tracked) << "step " << i << ": " << m.message;
  }
  EXPECT_GT(in_region, 0u);
}

TEST(Bound, EveryFullBodyEdgeCostsAtLeastItsProjection) {
  if (test::kSanitized) {
    GTEST_SKIP() << kReleaseOnly;
  }
  const test::StairsSegment& s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  fullbody::Tunnel t = s.tunnel;
  t.stances.resize(3);  // the flight's first two steps
  t.moving.resize(2);
  const world::World& world = stairs_planner().world();
  const fullbody::TrackResult r = fullbody::track_segment(world, test::atlas(), t, test::track_request(3000, 1));
  ASSERT_EQ(r.status, fullbody::TrackStatus::Tracked) << r.message;
  // The low-dimensional cost of step i of the tunnel: the plan's edge cost.
  const auto step_cost = [&](std::size_t i) { return s.plan.edge_costs.at(t.plan_first + i); };
  // Along the tracked path: lambda advances by one stance exactly on make edges, and every edge's AD cost is
  // at least the cost of its projection (the step, or no step: 0).
  double ad = 0.0;
  std::size_t makes = 0;
  ASSERT_EQ(r.edge_kinds.size() + 1, r.trajectory.waypoints.size());
  for (std::size_t k = 0; k < r.edge_kinds.size(); ++k) {
    const std::size_t from = r.trajectory.waypoints[k].stance;
    const std::size_t to = r.trajectory.waypoints[k + 1].stance;
    const bool make = r.edge_kinds[k] == fullbody::PrimitiveKind::Make;
    ASSERT_EQ(to, make ? from + 1 : from) << "edge " << k << " (" << fullbody::to_string(r.edge_kinds[k]) << ")";
    const double low = make ? step_cost(from) : 0.0;
    const double c = ad_edge_cost(r.edge_kinds[k], r.edge_costs[k], make ? step_cost(from) : 0.0);
    EXPECT_GE(c, low);
    EXPECT_GE(r.edge_costs[k], 0.0);
    ad += c;
    makes += make ? 1 : 0;
  }
  EXPECT_EQ(makes, t.steps());
  const double plan_cost = step_cost(0) + step_cost(1);
  EXPECT_NEAR(ad, plan_cost + r.cost, 1e-9);  // c_ad = c(plan) + full-body cost, as the loop computes it
  EXPECT_GE(ad, plan_cost);
  // Edges out of sampled states (breadth first from the start, three levels): none changes the projection but
  // a make edge, which advances it by one; every cost is >= 0.
  fullbody::FullBodyGraph g(world, test::atlas(), t);
  auto ctx = g.make_context();
  const fullbody::FullBodyStart st = g.add_start(r.trajectory.waypoints.front().q);
  ASSERT_TRUE(st.ok) << st.message;
  std::vector<StateId> frontier = {st.id};
  std::size_t edges = 0;
  for (std::size_t depth = 0; depth < 3 && !frontier.empty(); ++depth) {
    std::vector<StateId> next;
    for (const StateId id : frontier) {
      const fullbody::FullBodyState a = g.state(id);
      std::vector<Edge> out;
      g.successors(id, *ctx, out);
      for (const Edge& e : out) {
        const fullbody::FullBodyState b = g.state(e.to);
        const bool make = a.swinging && !b.swinging && b.stance == a.stance + 1;
        EXPECT_TRUE(b.stance == a.stance || make) << g.describe(id) << " -> " << g.describe(e.to);
        EXPECT_GE(e.cost + (make ? step_cost(a.stance) : 0.0), make ? step_cost(a.stance) : 0.0);
        EXPECT_GE(e.cost, 0.0);
        ++edges;
        if (next.size() < 8) next.push_back(e.to);
      }
    }
    frontier = next;
  }
  EXPECT_GT(edges, 50u);
}

/// A plan from (x, y) to `goal` on `scene` (MR-MHA*, one thread) and, when solved, its tracking phase with the
/// plan's graph: ladder segments get the ladder controller's model.
struct LadderRun {
  multirep::MultiPlanReport plan;
  PlanTracking tracking;
};
LadderRun run_ladder(const std::string& scene, const std::string& goal, double x, double y) {
  multirep::MultiPlanner& planner = test::planner_of(scene);
  multirep::MultiPlanRequest q = plan_request(goal);
  q.x = x;
  q.y = y;
  LadderRun r;
  r.plan = planner.plan(q);
  if (r.plan.status == footstep::PlanStatus::Solved)
    r.tracking = track_multiplan(planner.graph(), r.plan, test::track_request(20000, 1), 1);
  return r;
}

// The ladder controller's model (fullbody::contact_motion, adaptive::track_ladder_segment) on industrial.yaml's
// ladder_a: the mount, the twelve climbing moves and the dismount (ladder_dismount.h: the hands onto the rails,
// the feet up to the top rung, onto the top's edge, the hands off, the walk to the top stance) have a full-body
// motion the independent validator accepts, continuous with the bipedal chains on both sides: the phase is
// tracked. The validator catches a jump and an end that is not its last key.
TEST(LadderMotion, MountClimbAndDismountOfLadderAAreValid) {
  if (test::kSanitized)
    GTEST_SKIP() << "Release only (17 s under ASan): LadderMotion.VerticalLadder runs the model there";
  multirep::MultiPlanner& planner = test::planner_of("industrial.yaml");
  // From (16, 4), 4 m in front of ladder_a, the plan climbs it (from the main job's (10, 4) it takes stairs_a since
  // the portals' heading term, docs/multirep.md).
  const LadderRun run = run_ladder("industrial.yaml", "goal1", 16.0, 4.0);
  const multirep::MultiPlanReport& plan = run.plan;
  ASSERT_EQ(plan.status, footstep::PlanStatus::Solved) << plan.message;
  ASSERT_EQ(plan.route, "ladder_a");
  ASSERT_EQ(plan.segments.size(), 3u);
  const PlanTracking& t = run.tracking;
  EXPECT_EQ(t.status, "tracked") << t.message;
  ASSERT_EQ(t.ladders.size(), 1u);
  const LadderTracking& l = t.ladders.front();
  ASSERT_TRUE(l.tracked) << l.message;
  EXPECT_TRUE(l.dismount) << l.dismount_message;
  ASSERT_TRUE(l.report.has_value());
  EXPECT_TRUE(l.report->ok()) << l.report->summary();
  // The chain's last configuration, the 13 ladder states, the dismount's keys (hands to the rails 2, feet up
  // to the top rung 5 with the hands' slides before them, the feet onto the edge 2, the hands off 1) and after.
  EXPECT_GE(l.keys.size(), 1u + (85u - 73u + 1u) + 10u + 1u);
  ASSERT_FALSE(l.trajectory.waypoints.empty());
  EXPECT_GT(l.cost, 0.0);
  // It ends at the platform chain's first configuration.
  ASSERT_EQ(t.chains.size(), 2u);
  const robot::Configuration& next = t.chains.back().result.segments.front().result.trajectory.waypoints.front().q;
  EXPECT_TRUE(l.trajectory.waypoints.back().q.joints == next.joints);
  EXPECT_TRUE(l.trajectory.waypoints.back().q.base.isApprox(next.base, 1e-12));
  // Continuous with the chain before: its first waypoint within a sample of the chain's last configuration.
  ASSERT_FALSE(t.chains.empty());
  const robot::Configuration& before = t.chains.front().result.segments.back().result.trajectory.waypoints.back().q;
  EXPECT_TRUE(before.joints == l.keys.front().joints);
  EXPECT_LE((l.trajectory.waypoints.front().q.joints - before.joints).cwiseAbs().maxCoeff(), 0.2);
  // The validator, on tampered copies.
  fullbody::FullBodyTrajectory jump = l.trajectory;
  jump.waypoints[jump.waypoints.size() / 2].q.joints[0] += 0.5;
  EXPECT_TRUE(fullbody::validate_contact_trajectory(planner.world(), test::atlas(), l.keys, jump).has("a jump of"));
  fullbody::FullBodyTrajectory cut = l.trajectory;
  cut.waypoints.pop_back();
  EXPECT_TRUE(fullbody::validate_contact_trajectory(planner.world(), test::atlas(), l.keys, cut)
                  .has("the motion does not end at its last key configuration"));
}

// The same model on ladder_only.yaml's vertical ladder (cheap enough for the sanitizer builds): the mount and
// the first climbing moves pass, then a move fails; the segment has no motion, the phase is partial and says
// where, the bipedal segments keep theirs.
TEST(LadderMotion, VerticalLadderFailsAtAMoveAndSaysWhere) {
  const LadderRun run = run_ladder("ladder_only.yaml", "deck_goal", 1.5, 2.0);
  ASSERT_EQ(run.plan.status, footstep::PlanStatus::Solved) << run.plan.message;
  ASSERT_EQ(run.plan.segments.size(), 3u);
  const PlanTracking& t = run.tracking;
  EXPECT_EQ(t.status, "partial") << t.message;
  EXPECT_EQ(t.message.rfind("segment 1 (ladder 'ladder_v', plan states 4..14) has no full-body motion: the ladder "
                            "controller's model fails at the climb from plan state ",
                            0),
            0u)
      << t.message;
  ASSERT_EQ(t.ladders.size(), 1u);
  EXPECT_FALSE(t.ladders.front().tracked);
  EXPECT_FALSE(t.ladders.front().report.has_value());
  EXPECT_GT(t.ladders.front().samples, 50u);
  EXPECT_TRUE(t.chains.front().result.tracked);
  EXPECT_TRUE(t.chains.back().result.tracked);
}

// The crawl controller's model (crawl_motion.h, adaptive::track_crawl_segment) on crawl_only.yaml's crawl_gap:
// every crawl state lifted and the gait between them (each limb lifted, moved and put down while the others hold
// their contacts) have a full-body motion the validator accepts with the knees as resting contacts; the bipedal
// chains on both sides are tracked. The validator refuses the motion with the body 3 cm in the floor at one
// waypoint (a forearm, no contact link, in the ground), and the motion itself without the knees as contacts.
TEST(CrawlMotion, CrawlOfCrawlGapIsValid) {
  if (test::kSanitized)
    GTEST_SKIP() << "Release only (CI time: 1.3-1.7 s in Release, 19 s of CPU under ASan+UBSan, measured)";
  multirep::MultiPlanner& planner = test::planner_of("crawl_only.yaml");
  const LadderRun run = run_ladder("crawl_only.yaml", "east", 1.5, 2.5);
  const multirep::MultiPlanReport& plan = run.plan;
  ASSERT_EQ(plan.status, footstep::PlanStatus::Solved) << plan.message;
  ASSERT_EQ(plan.route, "crawl_gap");
  ASSERT_EQ(plan.segments.size(), 3u);
  ASSERT_EQ(plan.segments[1].rep, multirep::Rep::Crawl);
  const PlanTracking& t = run.tracking;
  ASSERT_EQ(t.crawls.size(), 1u) << t.message;
  const CrawlTracking& c = t.crawls.front();
  ASSERT_TRUE(c.tracked) << c.message;
  ASSERT_TRUE(c.report.has_value());
  EXPECT_TRUE(c.report->ok()) << c.report->summary();
  // Every state lifted, and the intermediate poses of the gait cycles (at most 3 cm of a contact's travel each).
  EXPECT_GT(c.keys.size(), plan.segments[1].last - plan.segments[1].first + 1);
  EXPECT_GT(c.cost, 0.0);
  EXPECT_TRUE(t.chains.front().result.tracked);
  EXPECT_TRUE(t.chains.back().result.tracked);
  // Ends at the last crawl state's lift.
  EXPECT_TRUE(c.trajectory.waypoints.back().q.joints == c.keys.back().joints);
  // The validator, on a tampered copy, and without the knees as resting contacts.
  const robot::Robot& robot = test::atlas();
  fullbody::ContactTrajectoryOptions vo;
  vo.resting = c.resting;
  fullbody::FullBodyTrajectory sunk = c.trajectory;
  robot::Configuration& q = sunk.waypoints[sunk.waypoints.size() / 2].q;
  q.base.translation().z() -= 0.03;  // the whole body 3 cm into the floor (the lowest other link: 2.7 cm above it)
  const fullbody::TrajectoryReport bad =
      fullbody::validate_contact_trajectory(planner.world(), robot, c.keys, sunk, vo);
  ASSERT_EQ(bad.violations.size(), 1u) << bad.summary();
  EXPECT_TRUE(bad.has("collides with ground")) << bad.summary();  // a forearm: no contact link
  const fullbody::TrajectoryReport no_knees =
      fullbody::validate_contact_trajectory(planner.world(), robot, c.keys, c.trajectory, {});
  EXPECT_TRUE(no_knees.has("_uleg' collides with ground")) << no_knees.summary();
  std::printf("crawl: %zu keys, %zu waypoints, %.2f s of motion, %zu samples, %.3f s\n", c.keys.size(),
              c.trajectory.waypoints.size(), c.trajectory.waypoints.back().time, c.samples, c.seconds);
}

}  // namespace
}  // namespace mrmha::adaptive
