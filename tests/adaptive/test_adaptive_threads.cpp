// FullDimRegions::keep() on the planning search's threads: a plan with two workers and a small region (their
// checks share the cache and the counters) is solved, and every step of it in the region has a full-body
// motion; the loop with two planning threads and two tracking threads ends as the serial one does
// (bound_exceeded after the region at X_r). Regions of 0.1 m keep the checks few: each costs milliseconds,
// 10x more under a sanitizer, and the avoidance of a forbidden step is tested serially (test_adaptive.cpp).
// Run under ThreadSanitizer too (mrmha_threaded_tests).
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/adaptive/adaptive.h"
#include "mrmha/fullbody/tracker.h"

#include "fullbody/fullbody_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::adaptive {
namespace {

multirep::MultiPlanRequest floor_request(unsigned threads) {
  multirep::MultiPlanRequest q;
  q.goal = "floor";
  q.x = 1.5;
  q.y = 2.5;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  q.search.parallel.threads = threads;
  q.max_expansions = 5000;
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

Eigen::Vector3d midpoint(const footstep::FootstepState& s) { return 0.5 * (s.left.position() + s.right.position()); }

TEST(RegionsThreads, TwoWorkersShareTheChecks) {
  multirep::MultiPlanner& planner = test::planner_of("stairs.yaml");
  const multirep::MultiPlanReport p1 = planner.plan(floor_request(1));
  ASSERT_EQ(p1.status, footstep::PlanStatus::Solved) << p1.message;
  const footstep::FootstepState a = p1.states[p1.states.size() / 2].bipedal;
  auto regions = std::make_shared<FullDimRegions>(planner.world(), test::atlas(), planner.graph().bipedal(),
                                                  test::track_request(10, 1));
  (void)regions->add_or_grow(midpoint(a), 0.1, 0.1, 1, "test");
  // And one at the start, so that checks happen whatever route the two workers take (the first expansion's).
  (void)regions->add_or_grow(midpoint(p1.states.front().bipedal), 0.1, 0.1, 1, "start");
  planner.graph().set_bipedal_edge_check(regions);
  const multirep::MultiPlanReport p2 = planner.plan(floor_request(2));
  planner.graph().set_bipedal_edge_check(nullptr);
  ASSERT_EQ(p2.status, footstep::PlanStatus::Solved) << p2.message;
  EXPECT_GE(p2.search.threads_used, 1u);  // 2 where the machine gives the arena two cores
  const FullDimRegions::Stats st = regions->stats();
  EXPECT_GT(st.checked, 0u);
  EXPECT_LE(st.kept, st.checked);
  for (std::size_t i = 0; i + 1 < p2.states.size(); ++i) {
    const footstep::FootstepState& x = p2.states[i].bipedal;
    const footstep::FootstepState& y = p2.states[i + 1].bipedal;
    if (!regions->region_of(midpoint(x)) && !regions->region_of(midpoint(y))) continue;
    const fullbody::Tunnel t = fullbody::make_bipedal_tunnel(planner.world(), {x, y}, {}, i, "check");
    EXPECT_EQ(fullbody::execute_segment(planner.world(), test::atlas(), t, test::track_request(10, 1)).status,
              fullbody::TrackStatus::Tracked)
        << "step " << i;
  }
}

TEST(AdaptiveThreads, TwoPlanningAndTwoTrackingThreads) {
  if (test::kThreadSanitized)
    GTEST_SKIP() << "not under ThreadSanitizer (CI time): the tracking phase's threads run under it in "
                    "test_fullbody_threads (TrackPlan.*), the region checks' in RegionsThreads.*";
  AdaptiveRequest q;
  q.plan = floor_request(2);
  q.track = test::track_request(20000, 2);
  q.track_concurrency = 2;
  q.params.eps_track = 1.5;  // one region at X_r: the second plan checks edges on two threads
  q.params.max_iterations = 2;
  q.params.region_radius = 0.1;
  const AdaptiveResult r = adaptive_plan(test::planner_of("stairs.yaml"), q);
  EXPECT_EQ(r.status, AdaptiveStatus::BoundExceeded) << r.message;
  ASSERT_EQ(r.iterations.size(), 2u);
  ASSERT_EQ(r.regions.size(), 1u);
  // Two planning threads may find a second plan that passes the region by (it was seen under a loaded
  // sanitizer build): what must hold is that every step of it with an end in the region went through keep().
  const Region& region = r.regions.front();
  const auto in_region = [&](const footstep::FootstepState& s) {
    return (midpoint(s) - region.center).norm() <= region.radius;
  };
  const std::vector<multirep::JointState>& states = r.iterations[1].plan.states;
  bool touches = false;
  for (std::size_t i = 0; i + 1 < states.size(); ++i)
    if (states[i].rep == multirep::Rep::Bipedal && states[i + 1].rep == multirep::Rep::Bipedal)
      touches = touches || in_region(states[i].bipedal) || in_region(states[i + 1].bipedal);
  if (touches) {
    EXPECT_GT(r.iterations[1].region_checks.checked + r.iterations[1].region_checks.cached, 0u);
  }
  ASSERT_TRUE(r.last().tracking);
  EXPECT_EQ(r.last().tracking->status, "tracked");
}

}  // namespace
}  // namespace mrmha::adaptive
