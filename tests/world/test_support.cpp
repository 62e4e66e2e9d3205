// Support surfaces: a foot on each tread at its height, a foot straddling two
// treads or hanging over a platform's edge is not supported, the ground under
// a staircase or a crate supports nothing, the highest surface in range wins,
// and staircases and ladders lead where they should.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/world/support.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::foot;
using test::kHalfPi;
using test::make_box;

// Ground x 0..10, y 0..4.
// Staircase s: 4 treads of rise 0.2, run 0.3, width 1 from (2, 2) climbing +x:
//   tread k spans x [2 + 0.3 (k-1), 2 + 0.3 k], y [1.5, 2.5], top 0.2 k.
// Platform p: x 3.2..5.2, y 1..3, top 1.0 (the landing of s).
// Staircase r: 3 treads of rise 0.18, run 0.28, width 0.9 from (7, 0.5) climbing +y, ends in the air.
// Crate: upright, x 8.2..8.8, y 2.7..3.3, top 0.5. Tilted: a rolled box at (1, 3.2).
// Ladder l: in front of p's south edge (y = 1), foot at (4.2, 0.85), top rung 0.9.
Scene support_scene() {
  Scene s;
  Ground g;
  g.min = {0, 0};
  g.max = {10, 4};
  s.ground = g;
  Staircase st;
  st.name = "s";
  st.steps = 4;
  st.rise = 0.2;
  st.run = 0.3;
  st.width = 1.0;
  st.pose.x = 2;
  st.pose.y = 2;
  s.staircases.push_back(st);
  st.name = "r";
  st.steps = 3;
  st.rise = 0.18;
  st.run = 0.28;
  st.width = 0.9;
  st.pose.x = 7;
  st.pose.y = 0.5;
  st.pose.yaw = kHalfPi;
  s.staircases.push_back(st);
  Platform p;
  p.name = "p";
  p.size = {2, 2};
  p.pose.x = 4.2;
  p.pose.y = 2;
  p.pose.z = 1.0;
  s.platforms.push_back(p);
  s.boxes.push_back(make_box("crate", {8.5, 3, 0.25}, {0.6, 0.6, 0.5}));
  Box tilted = make_box("tilted", {1, 3.2, 0.3}, {0.5, 0.5, 0.5});
  tilted.pose.roll = 0.2;
  s.boxes.push_back(tilted);
  Ladder l;
  l.name = "l";
  l.rungs = 3;
  l.spacing = 0.3;
  l.first_rung = 0.3;
  l.width = 0.5;
  l.pose.x = 4.2;
  l.pose.y = 0.85;
  l.pose.yaw = kHalfPi;
  s.ladders.push_back(l);
  return s;
}

class Support : public ::testing::Test {
 protected:
  Support() : scene_(support_scene()), s_(scene_) {}

  /// Name of the supporting surface, or "none".
  [[nodiscard]] std::string on(const std::vector<Eigen::Vector2d>& polygon, double z_min = -1.0,
                               double z_max = 5.0) const {
    const std::optional<SupportHit> h = s_.support(polygon, z_min, z_max);
    return h ? s_.surfaces()[h->surface].name : "none";
  }
  [[nodiscard]] double height(const std::vector<Eigen::Vector2d>& polygon) const {
    const std::optional<SupportHit> h = s_.support(polygon, -1.0, 5.0);
    return h ? h->height : std::numeric_limits<double>::quiet_NaN();
  }

  Scene scene_;
  SupportSurfaces s_;
};

TEST_F(Support, Surfaces) {
  // Ground, crate (the tilted box is no surface), platform, 4 + 3 treads.
  EXPECT_EQ(s_.surfaces().size(), 10u);
  EXPECT_EQ(s_.surfaces()[0].name, "ground");
}

TEST_F(Support, EachTreadAtItsHeight) {
  for (int k = 1; k <= 4; ++k) {
    const auto f = foot(2.0 + 0.3 * (k - 0.5), 2.0);
    EXPECT_EQ(on(f), "staircase 's' step " + std::to_string(k));
    EXPECT_DOUBLE_EQ(height(f), 0.2 * k);
  }
  for (int k = 1; k <= 3; ++k) {  // the flight turned by 90 degrees, foot across it
    const auto f = foot(7.0, 0.5 + 0.28 * (k - 0.5), 0.0);
    EXPECT_EQ(on(f), "staircase 'r' step " + std::to_string(k));
    EXPECT_NEAR(height(f), 0.18 * k, 1e-12);
  }
}

TEST_F(Support, FootStraddlingTwoTreadsIsNotSupported) {
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(on(foot(2.0 + 0.3 * k, 2.0)), "none") << "between " << k << " and " << k + 1;
  EXPECT_EQ(on(foot(7.0, 0.78, kHalfPi)), "none");
  // The top tread and the platform (0.8 and 1.0).
  EXPECT_EQ(on(foot(3.2, 2.0)), "none");
}

TEST_F(Support, EdgesAreExact) {
  // Exactly from the front edge of tread 1 (x = 2.0), and exactly up to the riser of tread 2 (x = 2.3).
  EXPECT_EQ(on(foot(2.125, 2.0)), "staircase 's' step 1");
  EXPECT_EQ(on(foot(2.175, 2.0)), "staircase 's' step 1");
  // 1 mm past the riser: into tread 2's solid.
  EXPECT_EQ(on(foot(2.176, 2.0)), "none");
  // Hanging 1 mm over the side of the flight (y = 2.5): the ground below is covered by the steps.
  EXPECT_EQ(on(foot(2.15, 2.5 - 0.065 + 0.001)), "none");
  EXPECT_EQ(on(foot(2.15, 2.5 - 0.065)), "staircase 's' step 1");
}

TEST_F(Support, PlatformEdges) {
  EXPECT_EQ(on(foot(5.2 - 0.125, 2.0), 0.5, 1.5), "platform 'p'");
  EXPECT_DOUBLE_EQ(s_.support(foot(5.2 - 0.125, 2.0), 0.5, 1.5)->height, 1.0);
  EXPECT_EQ(on(foot(5.2 - 0.124, 2.0), 0.5, 1.5), "none");  // 1 mm over the east edge
  EXPECT_EQ(on(foot(4.5, 3.0 - 0.125, kHalfPi), 0.5, 1.5), "platform 'p'");
  EXPECT_EQ(on(foot(4.5, 3.0 - 0.1249, kHalfPi), 0.5, 1.5), "none");  // 0.1 mm over the north edge
  // A corner: one vertex exactly on the corner.
  EXPECT_EQ(on(foot(5.2 - 0.125, 3.0 - 0.065), 0.5, 1.5), "platform 'p'");
  // Hanging over the east edge, but with the ground in range: the ground (the slab is far above) supports it.
  EXPECT_EQ(on(foot(5.2 - 0.124, 2.0), -1.0, 1.5), "ground");
}

TEST_F(Support, CoveredGroundSupportsNothing) {
  EXPECT_EQ(on(foot(1.8, 2.0)), "ground");            // x 1.675..1.925, in front of tread 1
  EXPECT_EQ(on(foot(1.875, 2.0)), "ground");          // touching tread 1's front face
  EXPECT_EQ(on(foot(1.885, 2.0)), "none");            // 1 cm under tread 1
  EXPECT_EQ(on(foot(2.45, 2.0), -1.0, 0.1), "none");  // the ground under tread 2
  EXPECT_EQ(on(foot(8.5, 3.0)), "box 'crate'");       // on the crate, 0.5 up
  EXPECT_EQ(on(foot(8.5, 3.0), -1.0, 0.4), "none");   // the ground under it
  // The tilted box's lowest edge runs along x at y = 3.005, 5 mm above the ground.
  EXPECT_EQ(on(foot(1.0, 3.0)), "none");
  EXPECT_EQ(on(foot(4.2, 0.85)), "ground");  // between the ladder's rails, under its rungs
  EXPECT_EQ(on(foot(4.475, 0.85)), "none");  // on a rail's foot
}

TEST_F(Support, HighestSurfaceInRangeWins) {
  EXPECT_EQ(on(foot(4.2, 2.0), -1.0, 2.0), "platform 'p'");
  EXPECT_EQ(on(foot(4.2, 2.0), -1.0, 0.5), "ground");  // under the platform: 0.8 m of headroom
  EXPECT_EQ(on(foot(4.2, 2.0), 1.0, 1.0), "platform 'p'");
  EXPECT_EQ(on(foot(4.2, 2.0), 1.0001, 2.0), "none");
}

TEST_F(Support, WhereFlightsAndLaddersLead) {
  const auto name = [&](const std::optional<SupportHit>& h) {
    return h ? s_.surfaces()[h->surface].name : std::string("none");
  };
  EXPECT_EQ(name(s_.staircase_top(scene_.staircases[0])), "platform 'p'");
  EXPECT_EQ(name(s_.staircase_bottom(scene_.staircases[0])), "ground");
  EXPECT_EQ(name(s_.staircase_top(scene_.staircases[1])), "none");  // ends in the air
  EXPECT_EQ(name(s_.staircase_bottom(scene_.staircases[1])), "ground");
  EXPECT_EQ(name(s_.ladder_top(scene_.ladders[0])), "platform 'p'");
  EXPECT_EQ(name(s_.ladder_bottom(scene_.ladders[0])), "ground");
  EXPECT_EQ(name(s_.support_at({4.2, 2.0}, 0.9, 1.1)), "platform 'p'");
}

// A flight turned 0.35 rad onto a landing whose centre is written to 4 decimals (as a user writes a turned
// pose; up to 7e-5 m off where the flight ends) joins it; a landing 1 mm short of the flight's end does not.
TEST(SupportJoin, TurnedFlightJoinsALandingWrittenWithRoundedCoordinates) {
  const double yaw = 0.35;
  const auto scene_with_landing = [&](double gap) {
    Scene s;
    Ground g;
    g.min = {-5, -5};
    g.max = {10, 10};
    s.ground = g;
    Staircase st;
    st.name = "turned";
    st.steps = 6;
    st.rise = 0.16;
    st.run = 0.28;
    st.width = 1.4;
    st.pose.x = 1.0;
    st.pose.y = 0.6;
    st.pose.yaw = yaw;
    s.staircases.push_back(st);
    Platform p;
    p.name = "landing";
    p.size = {1.6, 1.5};
    const double along = 6 * 0.28 + gap + 0.8;  // the landing's centre along the flight
    p.pose.x = std::round((1.0 + along * std::cos(yaw)) * 1e4) / 1e4;
    p.pose.y = std::round((0.6 + along * std::sin(yaw)) * 1e4) / 1e4;
    p.pose.z = 7 * 0.16;
    p.pose.yaw = yaw;
    s.platforms.push_back(p);
    return s;
  };
  for (const double gap : {0.0, 0.001}) {
    const Scene scene = scene_with_landing(gap);
    const SupportSurfaces s(scene);
    const std::optional<SupportHit> top = s.staircase_top(scene.staircases[0]);
    EXPECT_EQ(top ? s.surfaces()[top->surface].name : std::string("none"), gap == 0.0 ? "platform 'landing'" : "none")
        << "gap " << gap;
  }
}

TEST_F(Support, RefusesBadQueries) {
  const std::vector<Eigen::Vector2d> none;
  EXPECT_THROW((void)s_.support(none, 0, 1), std::invalid_argument);
  EXPECT_THROW((void)s_.support(foot(std::nan(""), 0), 0, 1), std::invalid_argument);
  EXPECT_THROW((void)s_.support(foot(1, 1), 1, 0), std::invalid_argument);
  EXPECT_THROW((void)s_.support(foot(1, 1), 0, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace mrmha::world
