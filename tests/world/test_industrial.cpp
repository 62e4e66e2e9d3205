// scenes/industrial.yaml, the default scene (thesis Fig. 2.1, 2.9): it loads,
// goal1 is on platform_a which a staircase and a ladder reach, goal2 is on
// platform_b which only a staircase reaches, the sizes suit an Atlas-sized
// robot, and the pump room is entered only by crawling through the low passage.
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/support.h"
#include "mrmha/world/voxel_grid.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::foot;

class Industrial : public ::testing::Test {
 protected:
  Industrial() : scene_(load_scene(test::kScenes / "industrial.yaml")), surfaces_(scene_) {}

  /// The element whose surface a hit is on ("none" for no hit).
  [[nodiscard]] std::string element(const std::optional<SupportHit>& hit) const {
    return hit ? scene_.name_of(surfaces_.surfaces()[hit->surface].element) : "none";
  }

  Scene scene_;
  SupportSurfaces surfaces_;
};

TEST_F(Industrial, HasTheRequiredElements) {
  EXPECT_EQ(scene_.name, "industrial");
  ASSERT_TRUE(scene_.ground.has_value());
  const Eigen::Vector2d extent = scene_.ground->max - scene_.ground->min;
  EXPECT_GE(extent.minCoeff(), 10.0);
  EXPECT_LE(extent.maxCoeff(), 20.0);
  ASSERT_NE(scene_.find_goal("goal1"), nullptr);
  ASSERT_NE(scene_.find_goal("goal2"), nullptr);
  EXPECT_EQ(scene_.goals.size(), 2u);
  ASSERT_NE(scene_.find_platform("platform_a"), nullptr);
  ASSERT_NE(scene_.find_platform("platform_b"), nullptr);
  ASSERT_TRUE(scene_.start.has_value());
  EXPECT_GE((scene_.start->max - scene_.start->min).prod(), 50.0);
  EXPECT_DOUBLE_EQ(scene_.start->z, scene_.ground->z);
  EXPECT_FALSE(scene_.low_passages.empty());
  EXPECT_GE(scene_.boxes.size() + scene_.obstacles.size(), 5u);  // clutter
}

TEST_F(Industrial, GoalsAreOnTheirPlatforms) {
  for (const auto& [goal, platform] : {std::pair{"goal1", "platform_a"}, {"goal2", "platform_b"}}) {
    const Goal& g = *scene_.find_goal(goal);
    // Both feet, 0.25 apart across the heading.
    const Eigen::Vector2d side(-std::sin(g.pose.yaw), std::cos(g.pose.yaw));
    for (const double s : {-0.125, 0.125}) {
      const Eigen::Vector2d c = Eigen::Vector2d(g.pose.x, g.pose.y) + s * side;
      EXPECT_EQ(element(surfaces_.support(foot(c.x(), c.y(), g.pose.yaw), g.pose.z - 0.01, g.pose.z + 0.01)), platform)
          << goal;
    }
  }
}

TEST_F(Industrial, StairsAndLadderReachPlatformAOnlyStairsReachPlatformB) {
  int stairs_a = 0;
  int stairs_b = 0;
  for (const Staircase& s : scene_.staircases) {
    EXPECT_EQ(element(surfaces_.staircase_bottom(s)), "ground") << s.name;
    const std::string top = element(surfaces_.staircase_top(s));
    stairs_a += top == "platform_a" ? 1 : 0;
    stairs_b += top == "platform_b" ? 1 : 0;
  }
  int ladders_a = 0;
  int ladders_b = 0;
  for (const Ladder& l : scene_.ladders) {
    EXPECT_EQ(element(surfaces_.ladder_bottom(l)), "ground") << l.name;
    const std::string top = element(surfaces_.ladder_top(l));
    ladders_a += top == "platform_a" ? 1 : 0;
    ladders_b += top == "platform_b" ? 1 : 0;
  }
  EXPECT_GE(stairs_a, 1);
  EXPECT_GE(ladders_a, 1);
  EXPECT_GE(stairs_b, 1);
  EXPECT_EQ(ladders_b, 0);
  // The platforms are apart: platform_b cannot be reached from platform_a.
  const Platform& a = *scene_.find_platform("platform_a");
  const Platform& b = *scene_.find_platform("platform_b");
  const double gap_x = std::abs(a.pose.x - b.pose.x) - 0.5 * (a.size.x() + b.size.x());
  EXPECT_GE(gap_x, 2.0);
}

TEST_F(Industrial, SizedForAnAtlasRobot) {
  for (const Staircase& s : scene_.staircases) {
    EXPECT_GE(s.rise, 0.15) << s.name;
    EXPECT_LE(s.rise, 0.20) << s.name;
    EXPECT_GE(s.run, 0.25) << s.name;
    EXPECT_LE(s.run, 0.30) << s.name;
    EXPECT_GE(s.width, 0.8) << s.name;  // two 0.13 m feet side by side with room to spare
  }
  for (const Platform& p : scene_.platforms) {
    EXPECT_GE(p.top(), 2.0) << p.name;
    EXPECT_LE(p.top(), 3.0) << p.name;
  }
  for (const Ladder& l : scene_.ladders) {
    EXPECT_NEAR(l.spacing, 0.3, 0.05) << l.name;
    EXPECT_GE(l.width, 0.5) << l.name;
  }
  for (const LowPassage& p : scene_.low_passages) {
    EXPECT_GE(p.clearance, 0.6) << p.name;  // a crawling Atlas fits
    EXPECT_LE(p.clearance, 0.9) << p.name;  // a walking one does not
  }
}

/// Whether ground-level cell `to` is reachable from `from` over columns free
/// up to `headroom` above the floor (4-connected, on the 0.1 m voxel grid).
bool reachable_at_floor(const VoxelGrid& g, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double headroom) {
  const int floor_z = g.index_of({from.x(), from.y(), 0.05})->z;
  const int cells = static_cast<int>(std::ceil(headroom / g.resolution() - 1e-9));
  auto free_column = [&](int ix, int iy) {
    if (!g.standable(ix, iy, floor_z)) return false;
    for (int k = 0; k < cells; ++k) {
      if (g.occupied(ix, iy, floor_z + k)) return false;
    }
    return true;
  };
  const VoxelIndex a = *g.index_of({from.x(), from.y(), 0.05});
  const VoxelIndex b = *g.index_of({to.x(), to.y(), 0.05});
  if (!free_column(a.x, a.y) || !free_column(b.x, b.y)) return false;
  std::vector<char> seen(static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny()), 0);
  std::deque<std::pair<int, int>> open{{a.x, a.y}};
  seen[g.linear(a.x, a.y, 0)] = 1;
  while (!open.empty()) {
    const auto [x, y] = open.front();
    open.pop_front();
    if (x == b.x && y == b.y) return true;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = x + dx;
      const int ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= g.nx() || ny >= g.ny()) continue;
      const std::size_t k = g.linear(nx, ny, 0);
      if (seen[k] != 0 || !free_column(nx, ny)) continue;
      seen[k] = 1;
      open.emplace_back(nx, ny);
    }
  }
  return false;
}

TEST_F(Industrial, OnlyCrawlingEntersThePumpRoom) {
  const VoxelGrid g = make_voxel_grid(scene_, 0.1);
  const Eigen::Vector2d room(3.5, 1.0);
  const Eigen::Vector2d hall(15.0, 3.0);
  EXPECT_FALSE(reachable_at_floor(g, room, hall, 1.8));  // standing
  EXPECT_FALSE(reachable_at_floor(g, room, hall, 0.9));
  EXPECT_TRUE(reachable_at_floor(g, room, hall, 0.6));                         // crawling
  EXPECT_TRUE(reachable_at_floor(g, hall, Eigen::Vector2d(10.0, 12.0), 1.8));  // the hall itself is open
}

TEST_F(Industrial, CollisionWorldBuilds) {
  const CollisionWorld w(scene_);
  auto ctx = w.make_context();
  EXPECT_GT(w.object_count(), 100u);
  // A standing robot (capsule) at the start region's centre is free; inside the tank it is not.
  const Eigen::Vector2d c = 0.5 * (scene_.start->min + scene_.start->max);
  EXPECT_FALSE(w.capsule_collides(0.25, 1.3, test::at(c.x(), c.y(), 0.05 + 0.25 + 0.65), *ctx));
  EXPECT_TRUE(w.capsule_collides(0.25, 1.3, test::at(15.0, 11.0, 0.95), *ctx));
}

}  // namespace
}  // namespace mrmha::world
