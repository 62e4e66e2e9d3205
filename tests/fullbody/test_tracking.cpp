// Tracking stairs segments in their tunnels (tracker.h), checked by the
// independent validator (validator.h):
//  * the first steps of the stairs.yaml flight are tracked (threads 1) and the
//    trajectory passes every rule of the validator, in windows of one step
//    joined by transfers and in one search; in Release builds the whole
//    flight (10 steps) from five starts and stairs_b of the main job's goal2
//    plan (17 steps) too;
//  * the full-body anchor is consistent, h(s) <= c(s, s') + h(s'), on every
//    edge out of every state of a tracked path, and 0 at its goal;
//  * a blocked tread (a crate on a foothold of the flight) ends as
//    tunnel_exhausted with X_end, the stance before it, not as a timeout;
//  * a tunnel too narrow for the base to move over the stance foot is
//    exhausted by the search (tunnel_exhausted, X_end = the start);
//  * the controller model executes the flat segments of the main job's goal2
//    plan (validated) and refuses its stairs;
//  * bad input: a tunnel with a foothold on no surface (a plan of another
//    scene), a step that moves both feet.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/fullbody/heuristics.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"

#include "fullbody_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::fullbody {
namespace {

const test::StairsSegment& flight() {
  static const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  return s;
}
const world::World& stairs_world() { return test::planner_of("stairs.yaml").world(); }

Tunnel first_steps(Tunnel t, std::size_t steps) {
  t.stances.resize(steps + 1);
  t.moving.resize(steps);
  return t;
}

TrackRequest serial(std::uint64_t budget) { return test::track_request(budget, 1); }

TEST(Tracking, FlightSegmentIsTheStairs) {
  EXPECT_EQ(flight().tunnel.element, "flight");
  EXPECT_EQ(flight().tunnel.steps(), 10u);
  EXPECT_EQ(flight().tunnel.stances.size(), 11u);
}

// A foothold is tight when the foot, moved by the slide tolerances, would touch the world: on the flight
// (treads 0.28 m deep from x = 4.0, soles 0.265 m long) the right sole at x 3.865 on the ground ends 2.5 mm
// before the first riser and the left at 4.145 on tread 1 2.5 mm before the second; the left foot at 3.5
// on the ground and the right on the landing (x 6.805, 0.5 m beyond the last riser) have nothing near.
TEST(Tracking, TightFootholdsAreTheOnesByARiser) {
  const FullBodyGraph g(stairs_world(), test::atlas(), flight().tunnel);
  const Tunnel& t = flight().tunnel;
  ASSERT_NEAR(t.stances[0].left.x, 3.5, 1e-9);
  ASSERT_NEAR(t.stances[0].right.x, 3.865, 1e-9);
  ASSERT_NEAR(t.stances[1].left.x, 4.145, 1e-9);
  ASSERT_NEAR(t.stances[10].right.x, 6.805, 1e-9);
  EXPECT_FALSE(g.tight_foothold(0, footstep::Foot::Left));
  EXPECT_TRUE(g.tight_foothold(0, footstep::Foot::Right));
  EXPECT_TRUE(g.tight_foothold(1, footstep::Foot::Left));
  EXPECT_FALSE(g.tight_foothold(10, footstep::Foot::Right));
  // A tight foothold's clearance (exact, raised by 2 mm): positive (the foothold itself is clear) and below
  // what the slide tolerances can move the foot (that is what makes it tight); 0 where it is not tight.
  const double c0 = g.tight_clearance(0, footstep::Foot::Right);
  const double c1 = g.tight_clearance(1, footstep::Foot::Left);
  EXPECT_GT(c0, 0.0);
  EXPECT_GT(c1, 0.0);
  const double slide = g.params().slide_tolerance + 0.002 + g.params().slide_angle * g.foot_reach(footstep::Foot::Left);
  EXPECT_LT(c0, slide);
  EXPECT_LT(c1, slide);
  EXPECT_EQ(g.tight_clearance(0, footstep::Foot::Left), 0.0);
  // The reach bounds the foot's geometry from its sole frame: more than half a sole's length.
  EXPECT_GT(g.foot_reach(footstep::Foot::Left), 0.13);
  EXPECT_LT(g.foot_reach(footstep::Foot::Left), 0.4);
  std::printf("tight clearances %.4f, %.4f m; foot reach %.3f m\n", c0, c1, g.foot_reach(footstep::Foot::Left));
}

TEST(Tracking, FirstThreeStepsTrackedAndValid) {
  const Tunnel t = first_steps(flight().tunnel, 3);
  const TrackResult r = track_segment(stairs_world(), test::atlas(), t, serial(5000));
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  ASSERT_GE(r.trajectory.waypoints.size(), 8u);
  EXPECT_EQ(r.edge_kinds.size() + 1, r.trajectory.waypoints.size());
  // The contact events: one break and one make per step.
  std::size_t breaks = 0, makes = 0;
  for (const PrimitiveKind k : r.edge_kinds) {
    breaks += k == PrimitiveKind::Break ? 1 : 0;
    makes += k == PrimitiveKind::Make ? 1 : 0;
  }
  EXPECT_EQ(breaks, 3u);
  EXPECT_EQ(makes, 3u);
  double sum = 0.0;
  for (const double c : r.edge_costs) {
    EXPECT_GT(c, 0.0);
    sum += c;
  }
  EXPECT_NEAR(sum, r.cost, 1e-9);
  EXPECT_GE(r.cost, r.start_h - 1e-9);  // the anchor is admissible
  EXPECT_EQ(r.trajectory.waypoints.back().stance, 3u);
  for (std::size_t i = 1; i < r.trajectory.waypoints.size(); ++i)
    EXPECT_GT(r.trajectory.waypoints[i].time, r.trajectory.waypoints[i - 1].time);
  const TrajectoryReport v = validate_trajectory(stairs_world(), test::atlas(), t, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
  EXPECT_GT(v.interpolated_checked, r.trajectory.waypoints.size());
  std::printf(
      "3 steps: %llu expansions, %.2f s, cost %.3f, %zu waypoints, %.2f s of motion; validator: %zu configurations\n",
      static_cast<unsigned long long>(r.search.expansions), r.search_seconds, r.cost, r.trajectory.waypoints.size(),
      r.trajectory.waypoints.back().time, v.configurations_checked);
}

TEST(Tracking, WholeFlightTrackedAndValid) {
  if (test::kSanitized) GTEST_SKIP() << "Release only: the 10-step flight takes minutes under a sanitizer";
  const TrackResult r = track_segment(stairs_world(), test::atlas(), flight().tunnel, serial(20000));
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  const TrajectoryReport v = validate_trajectory(stairs_world(), test::atlas(), flight().tunnel, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
  std::printf("10 steps: %llu expansions, %.2f s, cost %.3f, %zu waypoints\n",
              static_cast<unsigned long long>(r.search.expansions), r.search_seconds, r.cost,
              r.trajectory.waypoints.size());
}

// Windows (TrackRequest::window): one search per step, each after the first started from a fresh lift of its
// stance reached by a checked double-support transfer; window 0 is one search over the whole tunnel. Both
// pass the validator; the windows' statistics add up to the segment's.
TEST(Tracking, WindowsAreSearchesJoinedByTransfers) {
  const Tunnel t = first_steps(flight().tunnel, 3);
  const TrackResult r = track_segment(stairs_world(), test::atlas(), t, serial(5000));
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  ASSERT_EQ(r.windows.size(), 3u);
  std::uint64_t expansions = 0;
  for (std::size_t i = 0; i < r.windows.size(); ++i) {
    EXPECT_EQ(r.windows[i].first, i);
    EXPECT_EQ(r.windows[i].last, i + 1);
    EXPECT_EQ(r.windows[i].status, SearchStatus::Solved);
    expansions += r.windows[i].expansions;
  }
  EXPECT_EQ(expansions, r.search.expansions);
  EXPECT_EQ(r.windows[0].transfer_waypoints, 0u);  // the first window starts from the lifted stance 0
  std::size_t transfers = 0;
  for (const PrimitiveKind k : r.edge_kinds) transfers += k == PrimitiveKind::Transfer ? 1 : 0;
  std::size_t joined = 0;
  for (const TrackWindow& w : r.windows) joined += w.transfer_waypoints;
  EXPECT_EQ(transfers, joined);
  EXPECT_GT(transfers, 0u);
  // Every transfer waypoint stands in double support at its window's first stance.
  for (std::size_t i = 0; i < r.edge_kinds.size(); ++i) {
    if (r.edge_kinds[i] != PrimitiveKind::Transfer) continue;
    const Waypoint& w = r.trajectory.waypoints[i + 1];
    EXPECT_TRUE(w.left_contact && w.right_contact);
    EXPECT_GE(w.stance, 1u);
  }
  const TrajectoryReport v = validate_trajectory(stairs_world(), test::atlas(), t, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();

  if (test::kSanitized) return;  // the one-search comparison in Release only (CI time)
  TrackRequest one = serial(20000);
  one.window = 0;
  const TrackResult w0 = track_segment(stairs_world(), test::atlas(), t, one);
  ASSERT_EQ(w0.status, TrackStatus::Tracked) << w0.message;
  ASSERT_EQ(w0.windows.size(), 1u);
  EXPECT_EQ(w0.windows[0].last, 3u);
  for (const PrimitiveKind k : w0.edge_kinds) EXPECT_NE(k, PrimitiveKind::Transfer);
  const TrajectoryReport v0 = validate_trajectory(stairs_world(), test::atlas(), t, w0.trajectory);
  EXPECT_TRUE(v0.ok()) << v0.summary();
  std::printf("3 steps: windows of 1: %llu expansions, one search: %llu\n",
              static_cast<unsigned long long>(r.search.expansions),
              static_cast<unsigned long long>(w0.search.expansions));
}

// The stairs.yaml flight from four more starts (WholeFlightTrackedAndValid tracks the first of docs/fullbody.md's
// five), and stairs_b of the main job's goal2 plan (industrial.yaml from (10, 4), planned with one thread as
// bench_tracking does): every segment is tracked whole on a budget and passes the validator. One test per start
// (they balance across CTest's jobs). Release only (minutes under a sanitizer). (2.4, 3.8) was (2.5, 4.0) until the
// sway was checked on the body's parts (docs/footsteps.md): that start's plan changed, and its third step onto the
// flight is tracked only in the adaptive loop's second iteration (a region there), not on this test's budget.
struct SegmentStart {
  const char* name;
  const char* scene;
  const char* goal;
  double x, y, yaw;
  std::size_t steps;  // 0: not checked
};
class TrackedSegments : public ::testing::TestWithParam<SegmentStart> {};

TEST_P(TrackedSegments, TrackedWholeAndValid) {
  if (test::kSanitized) GTEST_SKIP() << "Release only: whole flights take minutes under a sanitizer";
  const SegmentStart& st = GetParam();
  const test::StairsSegment seg = test::stairs_segment(st.scene, st.goal, st.x, st.y, st.yaw);
  if (st.steps > 0) {
    EXPECT_EQ(seg.tunnel.element, "stairs_b");
    EXPECT_EQ(seg.tunnel.steps(), st.steps);
  }
  const world::World& w = test::planner_of(st.scene).world();
  const TrackResult r = track_segment(w, test::atlas(), seg.tunnel, serial(20000));
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  EXPECT_EQ(r.trajectory.waypoints.back().stance, seg.tunnel.steps());
  const TrajectoryReport v = validate_trajectory(w, test::atlas(), seg.tunnel, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
  std::printf("%s from (%.1f, %.1f): %s, %zu steps, %llu expansions, %.2f s, cost %.3f\n", st.scene, st.x, st.y,
              seg.tunnel.element.c_str(), seg.tunnel.steps(), static_cast<unsigned long long>(r.search.expansions),
              r.search_seconds, r.cost);
}

INSTANTIATE_TEST_SUITE_P(Starts, TrackedSegments,
                         ::testing::Values(SegmentStart{"flight_1_1", "stairs.yaml", "upstairs", 1.0, 1.0, 0.5, 0},
                                           SegmentStart{"flight_24_38", "stairs.yaml", "upstairs", 2.4, 3.8, -1.0, 0},
                                           SegmentStart{"flight_0_3", "stairs.yaml", "upstairs", 0.8, 3.5, 3.0, 0},
                                           SegmentStart{"flight_3_1", "stairs.yaml", "upstairs", 3.0, 1.2, 1.5, 0},
                                           SegmentStart{"stairs_b", "industrial.yaml", "goal2", 10.0, 4.0, 0.0, 17}),
                         [](const ::testing::TestParamInfo<SegmentStart>& i) { return std::string(i.param.name); });

TEST(Tracking, AnchorConsistentOnEveryEdgeOfATrackedPath) {
  const Tunnel t = first_steps(flight().tunnel, 2);
  const TrackResult r = track_segment(stairs_world(), test::atlas(), t, serial(3000));
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  // Rebuild the graph and re-register the path's configurations: every edge out of each is checked.
  FullBodyGraph g(stairs_world(), test::atlas(), t);
  const FullBodyAnchor anchor(g);
  auto ctx = g.make_context();
  std::size_t edges = 0;
  const FullBodyStart st = g.add_start(r.trajectory.waypoints.front().q);
  ASSERT_TRUE(st.ok) << st.message;
  std::vector<StateId> frontier = {st.id};
  // The path's states are reached by edges from the start; follow the successors that the path takes.
  for (std::size_t depth = 0; depth < 3 && !frontier.empty(); ++depth) {
    std::vector<StateId> next;
    for (const StateId s : frontier) {
      std::vector<Edge> out;
      g.successors(s, *ctx, out);
      const double hs = anchor.evaluate(s);
      for (const Edge& e : out) {
        EXPECT_LE(hs, e.cost + anchor.evaluate(e.to) + 1e-9) << g.describe(s) << " -> " << g.describe(e.to);
        ++edges;
        if (next.size() < 6) next.push_back(e.to);
      }
    }
    frontier = next;
  }
  // Along the whole path, with the edge costs the search used.
  for (std::size_t i = 0; i + 1 < r.trajectory.waypoints.size(); ++i) {
    const Waypoint& a = r.trajectory.waypoints[i];
    const Waypoint& b = r.trajectory.waypoints[i + 1];
    auto feats = [&](const Waypoint& w) {
      auto rc = test::atlas().make_context();
      StateFeatures f;
      f.com = test::atlas().center_of_mass(w.q, *rc);
      return f;
    };
    const bool sa = !(a.left_contact && a.right_contact), sb = !(b.left_contact && b.right_contact);
    EXPECT_LE(anchor.value(a.stance, sa, feats(a)), r.edge_costs[i] + anchor.value(b.stance, sb, feats(b)) + 1e-9);
    ++edges;
  }
  const Waypoint& last = r.trajectory.waypoints.back();
  auto rc = test::atlas().make_context();
  StateFeatures f;
  f.com = test::atlas().center_of_mass(last.q, *rc);
  EXPECT_EQ(anchor.value(last.stance, false, f), 0.0);
  EXPECT_GT(edges, 100u);
}

TEST(Tracking, BlockedTreadEndsAsTunnelExhaustedWithXEnd) {
  // A crate on the foothold of stance 3 (after the plan was made).
  world::Scene scene = world::load_scene(test::kScenes / "stairs.yaml");
  const footstep::FootPose hold = flight().tunnel.stances[3].foot(flight().tunnel.moving[2]);
  world::Box crate;
  crate.name = "dropped_crate";
  crate.size = Eigen::Vector3d(0.2, 0.2, 0.1);
  crate.pose.x = hold.x;
  crate.pose.y = hold.y;
  crate.pose.z = hold.z + 0.05;
  scene.boxes.push_back(crate);
  const world::World blocked(scene);
  const TrackResult r = track_segment(blocked, test::atlas(), flight().tunnel, serial(5000));
  ASSERT_EQ(r.status, TrackStatus::TunnelExhausted) << r.message;
  ASSERT_TRUE(r.blocked_stance.has_value());
  EXPECT_EQ(*r.blocked_stance, 3u);
  ASSERT_TRUE(r.furthest.has_value());
  EXPECT_EQ(r.furthest->stance, 2u);
  EXPECT_FALSE(r.furthest->swinging);
  EXPECT_EQ(r.furthest->events_left, 16u);  // 8 steps of the 10 untracked
  EXPECT_NE(r.message.find("the tunnel holds no solution: plan state " +
                           std::to_string(flight().tunnel.plan_first + 3) + " (stance 3): the "),
            std::string::npos)
      << r.message;
  // The crate stands on the tread, so the tread no longer supports the sole there.
  EXPECT_NE(r.message.find("foothold cannot hold the foot: no surface supports the whole sole"), std::string::npos)
      << r.message;
}

TEST(Tracking, TooNarrowTunnelIsExhaustedBySearch) {
  Tunnel t = first_steps(flight().tunnel, 1);
  // The base may not leave the midline: the COM never gets over one foot, so no foot can lift.
  t.params.base_radius = 0.03;
  t.params.base_tilt = 0.01;
  t.params.heading = 0.01;
  TrackRequest q = serial(200000);
  q.graph.arm_joint_deltas = false;
  q.graph.torso_joint_deltas = false;
  const TrackResult r = track_segment(stairs_world(), test::atlas(), t, q);
  ASSERT_EQ(r.status, TrackStatus::TunnelExhausted) << r.message;
  EXPECT_FALSE(r.blocked_stance.has_value());
  ASSERT_TRUE(r.furthest.has_value());
  EXPECT_EQ(r.furthest->stance, 0u);
  EXPECT_EQ(r.furthest->events_left, 2u);
  EXPECT_NE(r.message.find("every state of it was searched"), std::string::npos) << r.message;
  EXPECT_LT(r.search.expansions, 2000u);
}

TEST(Tracking, BadTunnels) {
  std::vector<footstep::FootstepState> states;
  for (std::size_t i = 5; i <= 7; ++i) {
    const TunnelStance& s = flight().tunnel.stances[i];
    footstep::FootstepState f;
    f.left = s.left;
    f.right = s.right;
    states.push_back(f);
  }
  // A plan of another scene: the footholds stand on nothing of the industrial hall.
  try {
    (void)make_bipedal_tunnel(test::planner_of("industrial.yaml").world(), states, {}, 40);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plan state 40:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stands on no surface of scene 'industrial' (a plan of another scene?)"),
              std::string::npos)
        << e.what();
  }
  // Both feet move in one step.
  states[1].left = states[2].left;
  states[1].right = states[0].right;
  states[1].right.x += 0.1;
  try {
    (void)make_bipedal_tunnel(stairs_world(), states, {}, 40);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("plan states 40 -> 41: both feet move (a bipedal step moves exactly one foot)"),
        std::string::npos)
        << e.what();
  }
  TunnelParams p;
  p.base_height_max = p.base_height_min;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

// A step in place (a state repeated: the footstep lattice's way to pass the turn) is a step of the foot whose
// turn it is; the controller model executes it (lift, land where it was) and the validator accepts it.
TEST(Tunnel, AStepInPlaceIsExecuted) {
  const test::StairsSegment s = test::stairs_segment("stairs.yaml", "upstairs", 1.5, 2.5, 0.0);
  const multirep::Segment& g = s.plan.segments[0];
  std::vector<footstep::FootstepState> states;
  for (std::size_t i = g.first; i <= g.first + 2; ++i) states.push_back(s.plan.states[i].bipedal);
  states.push_back(states.back());  // in place
  const world::World& w = test::planner_of("stairs.yaml").world();
  const Tunnel t = make_bipedal_tunnel(w, states, {}, g.first, g.element);
  ASSERT_EQ(t.steps(), 3u);
  EXPECT_EQ(t.moving[2], footstep::other(t.moving[1]));
  EXPECT_NE(t.moving[0], t.moving[1]);
  const TrackResult r = execute_segment(w, test::atlas(), t);
  ASSERT_EQ(r.status, TrackStatus::Tracked) << r.message;
  EXPECT_TRUE(r.controller_failures.empty());
  const TrajectoryReport v = validate_trajectory(w, test::atlas(), t, r.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
  EXPECT_EQ(r.trajectory.waypoints.back().stance, 3u);
}

}  // namespace
}  // namespace mrmha::fullbody
