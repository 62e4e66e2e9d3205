// The voxel grid against hand-computed occupancy of small scenes, a property
// check against point sampling for turned boxes and cylinders, index
// arithmetic, and the industrial scene.
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/world/geometry.h"
#include "mrmha/world/voxel_grid.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::make_box;

/// Ground x 0..2, y 0..1 (slab z -0.1..0) and a 0.5 cube on it at x, y 0.25..0.75.
Scene ground_and_cube() {
  Scene s;
  Ground g;
  g.min = {0, 0};
  g.max = {2, 1};
  s.ground = g;
  s.boxes.push_back(make_box("cube", {0.5, 0.5, 0.25}, {0.5, 0.5, 0.5}));
  return s;
}

TEST(VoxelGrid, HandComputedOccupancy) {
  const VoxelGrid g = make_voxel_grid(ground_and_cube(), 0.25);
  // x 0..2, y 0..1, z from floor(-0.1 / 0.25) = -1 to the cube's top 0.5 plus one free layer.
  EXPECT_EQ(g.dims(), (std::array<int, 3>{8, 4, 4}));
  EXPECT_TRUE(g.origin().isApprox(Eigen::Vector3d(0, 0, -0.25)));
  EXPECT_EQ(g.size(), 128u);
  for (int iz = 0; iz < 4; ++iz) {
    for (int iy = 0; iy < 4; ++iy) {
      for (int ix = 0; ix < 8; ++ix) {
        const bool cube = ix >= 1 && ix <= 2 && iy >= 1 && iy <= 2 && iz >= 1 && iz <= 2;
        EXPECT_EQ(g.occupied(ix, iy, iz), iz == 0 || cube) << ix << ' ' << iy << ' ' << iz;
        const bool on_floor = iz == 1 && !cube;
        const bool on_cube = iz == 3 && ix >= 1 && ix <= 2 && iy >= 1 && iy <= 2;
        EXPECT_EQ(g.standable(ix, iy, iz), on_floor || on_cube) << ix << ' ' << iy << ' ' << iz;
      }
    }
  }
  EXPECT_EQ(g.occupied_count(), 32u + 8u);
  EXPECT_EQ(g.standable_count(), 28u + 4u);
  // Outside the grid: occupied, never standable.
  EXPECT_TRUE(g.occupied(-1, 0, 1));
  EXPECT_TRUE(g.occupied(0, 0, 4));
  EXPECT_FALSE(g.standable(8, 0, 1));
  EXPECT_FALSE(g.standable(0, 0, 0));
}

TEST(VoxelGrid, ThinRungOccupiesTheVoxelsItCrosses) {
  Scene s;
  Obstacle rung;
  rung.name = "rung";
  rung.shape = ObstacleShape::Cylinder;
  rung.radius = 0.02;
  rung.length = 0.8;
  rung.pose.x = 1.0;
  rung.pose.y = 0.6;
  rung.pose.z = 0.6;
  rung.pose.pitch = 0.5 * std::numbers::pi;  // axis along x: x 0.6..1.4
  s.obstacles.push_back(rung);
  const VoxelGrid g = make_voxel_grid(s, 0.25, Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 1, 1)));
  EXPECT_EQ(g.dims(), (std::array<int, 3>{8, 4, 4}));
  EXPECT_EQ(g.occupied_count(), 4u);
  for (int ix = 2; ix <= 5; ++ix) EXPECT_TRUE(g.occupied(ix, 2, 2)) << ix;
}

TEST(VoxelGrid, FacesThatTouchDoNotOccupy) {
  // A box exactly filling voxels 1..2 in every axis.
  Scene s;
  s.boxes.push_back(make_box("b", {0.375, 0.375, 0.375}, {0.25, 0.25, 0.25}));
  const VoxelGrid g =
      make_voxel_grid(s, 0.125, Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)));
  EXPECT_EQ(g.occupied_count(), 8u);
  EXPECT_TRUE(g.occupied(2, 2, 2));
  EXPECT_TRUE(g.occupied(3, 3, 3));
  EXPECT_FALSE(g.occupied(1, 2, 2));
  EXPECT_FALSE(g.occupied(4, 3, 3));
}

// Turned boxes (separating axes) and leaning cylinders (FCL on the boundary):
// a voxel containing a point well inside a solid is occupied; an occupied
// voxel is within half a diagonal of the solid.
TEST(VoxelGrid, TurnedShapesAgreeWithSampling) {
  Scene s;
  Box b = make_box("turned", {1.0, 1.0, 0.6}, {1.2, 0.3, 0.4}, 0.7);
  b.pose.roll = 0.3;
  b.pose.pitch = -0.2;
  s.boxes.push_back(b);
  Obstacle c;
  c.name = "pipe";
  c.shape = ObstacleShape::Cylinder;
  c.radius = 0.15;
  c.length = 1.0;
  c.pose.x = 2.2;
  c.pose.y = 1.0;
  c.pose.z = 0.6;
  c.pose.roll = 0.9;
  c.pose.yaw = 0.4;
  s.obstacles.push_back(c);
  const double res = 0.1;
  const VoxelGrid g = make_voxel_grid(s, res);
  const std::vector<Solid> solids = scene_solids(s);
  const double half_diagonal = 0.5 * std::sqrt(3.0) * res;
  std::size_t checked_inside = 0;
  for (int iz = 0; iz < g.nz(); ++iz) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const VoxelIndex v{ix, iy, iz};
        const Eigen::AlignedBox3d box = g.voxel_box(v);
        bool sampled_inside = false;
        for (int k = 0; k < 64 && !sampled_inside; ++k) {
          const int ix4 = k % 4;
          const int iy4 = (k / 4) % 4;
          const int iz4 = k / 16;
          const Eigen::Vector3d t((ix4 + 0.5) / 4.0, (iy4 + 0.5) / 4.0, (iz4 + 0.5) / 4.0);
          const Eigen::Vector3d p = box.min() + t.cwiseProduct(box.sizes());
          for (const Solid& sol : solids) sampled_inside = sampled_inside || sol.signed_distance(p) < -1e-6;
        }
        if (sampled_inside) {
          ++checked_inside;
          EXPECT_TRUE(g.occupied(v)) << ix << ' ' << iy << ' ' << iz;
        }
        if (g.occupied(v)) {
          double d = std::numeric_limits<double>::infinity();
          for (const Solid& sol : solids) d = std::min(d, sol.signed_distance(g.centre(v)));
          EXPECT_LE(d, half_diagonal + 1e-9) << ix << ' ' << iy << ' ' << iz;
        }
      }
    }
  }
  EXPECT_GT(checked_inside, 50u);
}

TEST(VoxelGrid, IndexArithmetic) {
  const VoxelGrid g(Eigen::Vector3d(-1, -2, 0), 0.5, {4, 6, 2});
  EXPECT_EQ(g.size(), 48u);
  EXPECT_EQ(g.linear(1, 2, 1), 1u + 4u * (2u + 6u * 1u));
  EXPECT_EQ(g.index_of({-1, -2, 0}), (VoxelIndex{0, 0, 0}));
  EXPECT_EQ(g.index_of({-0.5, -2, 0}), (VoxelIndex{1, 0, 0}));  // a shared face: the higher index
  EXPECT_EQ(g.index_of({0.99, 0.99, 0.99}), (VoxelIndex{3, 5, 1}));
  EXPECT_FALSE(g.index_of({1.0, 0, 0}).has_value());
  EXPECT_FALSE(g.index_of({0, 0, -0.01}).has_value());
  EXPECT_FALSE(g.index_of({std::nan(""), 0, 0}).has_value());
  EXPECT_TRUE(g.centre({1, 2, 1}).isApprox(Eigen::Vector3d(-0.25, -0.75, 0.75)));
  EXPECT_EQ(g.index_of(g.centre({3, 4, 1})), (VoxelIndex{3, 4, 1}));
  EXPECT_TRUE(g.bounds().max().isApprox(Eigen::Vector3d(1, 1, 1)));
  VoxelGrid h = g;
  h.set_occupied(0, 0, 0, true);
  EXPECT_TRUE(h.standable(0, 0, 1));
  EXPECT_FALSE(g.occupied(0, 0, 0));  // a copy is a copy
}

TEST(VoxelGrid, RefusesBadArguments) {
  const Scene s = ground_and_cube();
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(message([&] { (void)make_voxel_grid(s, 0.0); }),
            "voxel grid: the resolution must be finite and > 0, got 0");
  EXPECT_EQ(message([&] { (void)make_voxel_grid(s, std::nan("")); }),
            "voxel grid: the resolution must be finite and > 0, got nan");
  EXPECT_EQ(message([&] { (void)make_voxel_grid(s, 1e-4); }).rfind("voxel grid: 20000 x 10000 x ", 0), 0u);
  EXPECT_EQ(message([&] { (void)make_voxel_grid(Scene{}, 0.1); }),
            "voxel grid: the region must be finite and not empty");
  EXPECT_EQ(message([&] {
              const VoxelGrid g(Eigen::Vector3d::Zero(), 0.1, {0, 1, 1});
            }),
            "voxel grid: dimensions must be > 0, got 0");
}

TEST(VoxelGrid, IndustrialScene) {
  const Scene s = load_scene(test::kScenes / "industrial.yaml");
  for (const double res : {0.1, 0.05}) {
    const VoxelGrid g = make_voxel_grid(s, res);
    EXPECT_NEAR(g.origin().z(), -0.1, 1e-9);
    for (const Goal& goal : s.goals) {
      const auto v = g.index_of(goal.pose.position() + Eigen::Vector3d(0, 0, 0.5 * res));
      ASSERT_TRUE(v.has_value()) << goal.name;
      EXPECT_TRUE(g.standable(*v)) << goal.name << " at " << res;
    }
    // Inside the crawl duct (floor centre (3.5, 4.5), clearance 0.8): free at 0.4, the ceiling at 0.9.
    EXPECT_FALSE(g.occupied(*g.index_of({3.5, 4.5, 0.4})));
    EXPECT_TRUE(g.occupied(*g.index_of({3.5, 4.5, 0.9})));
    // ladder_a's top rung (2 cm radius): its voxel is occupied.
    const Ladder& l = s.ladders[0];
    const double h = l.top_rung_height();
    const Eigen::Vector3d rung = l.pose.position() + Eigen::Vector3d(0, h * std::tan(l.incline), h);
    EXPECT_TRUE(g.occupied(*g.index_of(rung)));
  }
}

}  // namespace
}  // namespace mrmha::world
