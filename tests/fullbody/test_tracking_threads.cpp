// The tracking search on two and four workers (also run under ThreadSanitizer):
// the candidates of one expansion (IK, collision checks) are checked
// concurrently. The first two steps of the stairs.yaml flight are tracked, every
// expansion is counted by some worker, the trajectory passes the independent
// validator and equals the serial search's (threads = 1) bit for bit.
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"

#include "fullbody_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::fullbody {
namespace {

class TrackingThreads : public ::testing::TestWithParam<unsigned> {};

TEST_P(TrackingThreads, TwoStepsAreValid) {
  const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  Tunnel t = s.tunnel;
  t.stances.resize(3);
  t.moving.resize(2);
  const TrackRequest q = test::track_request(5000, GetParam());
  const world::World& w = test::planner_of("stairs.yaml").world();
  const TrackResult r = track_segment(w, test::atlas(), t, q);
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  EXPECT_EQ(r.trajectory.waypoints.back().stance, 2u);
  std::uint64_t by_threads = 0;
  for (const ThreadStats& ts : r.search.thread_stats) by_threads += ts.expansions;
  EXPECT_EQ(by_threads, r.search.expansions);
  const TrajectoryReport v = validate_trajectory(w, test::atlas(), t, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
  // One expansion in flight, its candidates in their order: the serial search's trajectory, bit for bit
  // (Release only: CI time).
  if (test::kSanitized) return;  // the serial comparison in Release only (CI time)
  TrackRequest serial = q;
  serial.search.parallel.threads = 1;
  const TrackResult r1 = track_segment(w, test::atlas(), t, serial);
  ASSERT_EQ(r1.status, TrackStatus::Tracked) << r1.message;
  EXPECT_EQ(r1.cost, r.cost);
  EXPECT_EQ(r1.search.expansions, r.search.expansions);
  ASSERT_EQ(r1.trajectory.waypoints.size(), r.trajectory.waypoints.size());
  for (std::size_t i = 0; i < r.trajectory.waypoints.size(); ++i) {
    EXPECT_EQ(r1.trajectory.waypoints[i].q.joints, r.trajectory.waypoints[i].q.joints) << "waypoint " << i;
    EXPECT_TRUE(r1.trajectory.waypoints[i].q.base.matrix() == r.trajectory.waypoints[i].q.base.matrix())
        << "waypoint " << i;
  }
}

// The whole flight (10 steps, 10 windows) on 2 and 4 workers equals the serial search's result. Release only
// (the flight takes minutes under ThreadSanitizer; the two steps above run there).
TEST_P(TrackingThreads, WholeFlightEqualsTheSerialSearch) {
  if (test::kSanitized) GTEST_SKIP() << "Release only: the whole flight takes minutes under a sanitizer";
  const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  const world::World& w = test::planner_of("stairs.yaml").world();
  TrackRequest q = test::track_request(20000, 1);
  const TrackResult r1 = track_segment(w, test::atlas(), s.tunnel, q);
  q.search.parallel.threads = GetParam();
  const TrackResult r = track_segment(w, test::atlas(), s.tunnel, q);
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  ASSERT_EQ(r1.status, TrackStatus::Tracked) << r1.message;
  EXPECT_EQ(r.cost, r1.cost);
  EXPECT_EQ(r.search.expansions, r1.search.expansions);
  EXPECT_EQ(r.trajectory.waypoints.size(), r1.trajectory.waypoints.size());
  EXPECT_EQ(r.windows.size(), 10u);
  const TrajectoryReport v = validate_trajectory(w, test::atlas(), s.tunnel, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
}

// Several segments at once (track_segments): two windows of the flight tracked concurrently equal their serial
// results; a segment that cannot start stops the one beside it (cancelled), and in order (concurrency 1) the
// segments after it are not run.
TEST(TrackSegments, ConcurrentEqualsSerialAndAFailureStopsTheOthers) {
  const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  const world::World& w = test::planner_of("stairs.yaml").world();
  const TrackRequest q = test::track_request(5000, 2);
  const std::vector<Tunnel> two = {s.tunnel.window(0, 2), s.tunnel.window(2, 4)};
  const std::vector<TrackResult> both = track_segments(w, test::atlas(), two, q, 2);
  ASSERT_EQ(both.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(both[i].status, TrackStatus::Tracked) << both[i].message;
    if (test::kSanitized) break;  // the serial comparisons in Release only (CI time)
    const TrackResult alone = track_segment(w, test::atlas(), two[i], q);
    EXPECT_EQ(both[i].cost, alone.cost);
    EXPECT_EQ(both[i].search.expansions, alone.search.expansions);
    EXPECT_EQ(both[i].trajectory.waypoints.size(), alone.trajectory.waypoints.size());
  }
  // Stance 0 with the feet a metre apart (both on the ground, so the tunnel is well formed) does not lift.
  Tunnel bad = s.tunnel.window(0, 1);
  bad.stances[0].left.y += 1.0;
  const std::vector<TrackResult> stopped = track_segments(w, test::atlas(), {bad, s.tunnel}, q, 2);
  EXPECT_EQ(stopped[0].status, TrackStatus::InvalidStart) << stopped[0].message;
  EXPECT_EQ(stopped[1].status, TrackStatus::Cancelled) << stopped[1].message;
  const std::vector<TrackResult> in_order = track_segments(w, test::atlas(), {bad, two[0]}, q, 1);
  EXPECT_EQ(in_order[0].status, TrackStatus::InvalidStart);
  EXPECT_EQ(in_order[1].status, TrackStatus::Cancelled);
  EXPECT_EQ(in_order[1].message, "not run: segment 0 was not tracked");
  EXPECT_THROW((void)track_segments(w, test::atlas(), two, q, 0), std::invalid_argument);
}

// The tracking phase of a plan (track_plan): the ground segment by the controller model, the first two steps
// of the flight by the tracking search, joined by a checked transfer; concurrency 2 equals concurrency 1
// segment by segment; every segment's trajectory (its join included) passes the validator and the whole one
// is their concatenation. Release adds an "executable" stairs step, which the controller model refuses: that
// step is searched (execute_segment's per-step fallback).
TEST(TrackPlan, ControllerAndSearchJoinedAndEqualAtAnyConcurrency) {
  const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  const world::World& w = test::planner_of("stairs.yaml").world();
  ASSERT_EQ(s.segment, 1u);
  const multirep::Segment& g = s.plan.segments[0];
  std::vector<footstep::FootstepState> ground;
  for (std::size_t i = g.first; i <= g.last; ++i) ground.push_back(s.plan.states[i].bipedal);
  std::vector<PlanSegment> segs = {{make_bipedal_tunnel(w, ground, {}, g.first, g.element), true},
                                   {s.tunnel.window(0, 2), false}};
  if (!test::kSanitized) segs.push_back({s.tunnel.window(2, 3), true});
  const TrackRequest q = test::track_request(5000, 2);
  const PlanTrackResult two = track_plan(w, test::atlas(), segs, q, 2);
  ASSERT_TRUE(two.tracked) << two.message;
  ASSERT_EQ(two.segments.size(), segs.size());
  EXPECT_EQ(two.segments[0].motion, SegmentMotion::Controller);
  EXPECT_EQ(two.segments[0].result.search.expansions, 0u);
  EXPECT_EQ(two.segments[1].motion, SegmentMotion::Tracked);
  EXPECT_GT(two.segments[1].result.search.expansions, 0u);
  if (segs.size() == 3) {  // the controller model refuses the stairs step: searched, still a controller segment
    EXPECT_EQ(two.segments[2].motion, SegmentMotion::Controller);
    EXPECT_EQ(two.segments[2].result.controller_failures.size(), 1u);
    EXPECT_EQ(two.segments[2].result.windows.size(), 1u);
  }
  std::size_t total = 0;
  double cost = 0.0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const SegmentTrack& st = two.segments[k];
    const FullBodyTrajectory& t = st.result.trajectory;
    const TrajectoryReport v = validate_trajectory(w, test::atlas(), segs[k].tunnel, t);
    EXPECT_TRUE(v.ok()) << "segment " << k << ": " << v.summary();
    ASSERT_EQ(st.result.edge_kinds.size() + 1, t.waypoints.size());
    // Its waypoints are the whole trajectory's from first_waypoint on, times shifted.
    const std::size_t f = two.first_waypoint[k];
    ASSERT_LE(f + t.waypoints.size(), two.trajectory.waypoints.size());
    for (std::size_t i = 0; i < t.waypoints.size(); ++i) {
      const Waypoint& a = t.waypoints[i];
      const Waypoint& b = two.trajectory.waypoints[f + i];
      ASSERT_EQ(a.q.joints, b.q.joints) << "segment " << k << " waypoint " << i;
      ASSERT_NEAR(b.time - two.trajectory.waypoints[f].time, a.time, 1e-9);
    }
    if (k > 0) {
      EXPECT_GT(st.join_waypoints, 0u) << "segment " << k << ": joined by a transfer";
    }
    total += t.waypoints.size() - (k == 0 ? 0 : 1);
    cost += st.result.cost;
  }
  EXPECT_EQ(two.trajectory.waypoints.size(), total);
  EXPECT_EQ(two.edge_kinds.size() + 1, total);
  EXPECT_NEAR(two.cost, cost, 1e-9);
  for (std::size_t i = 1; i < two.trajectory.waypoints.size(); ++i)
    ASSERT_GT(two.trajectory.waypoints[i].time, two.trajectory.waypoints[i - 1].time) << "waypoint " << i;

  const PlanTrackResult one = track_plan(w, test::atlas(), segs, q, 1);
  ASSERT_TRUE(one.tracked) << one.message;
  EXPECT_EQ(one.cost, two.cost);
  EXPECT_EQ(one.trajectory.waypoints.size(), two.trajectory.waypoints.size());
  for (std::size_t k = 0; k < segs.size(); ++k)
    EXPECT_EQ(one.segments[k].result.search.expansions, two.segments[k].result.search.expansions) << k;

  // Segments that do not follow each other are refused.
  EXPECT_THROW((void)track_plan(w, test::atlas(), {segs[1], segs[0]}, q, 2), std::invalid_argument);
  EXPECT_THROW((void)track_plan(w, test::atlas(), segs, q, 0), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Workers, TrackingThreads, ::testing::Values(2U, 4U),
                         [](const ::testing::TestParamInfo<unsigned>& i) {
                           return std::to_string(i.param) + "_threads";
                         });

}  // namespace
}  // namespace mrmha::fullbody
