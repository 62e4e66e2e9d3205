// DistanceField (world/distance_field.h): hand-computed distances to a cube and a cylinder, the
// grid's edges and beyond, bad options, and the conservative answer against FCL on
// scenes/industrial.yaml and scenes/stairs.yaml: 100 000 seeded balls per scene (10 000 under a
// sanitizer), never free where FCL finds a contact, and exact (no false rejection beyond the
// 1 mm margin) for balls up to `near`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <fcl/geometry/shape/sphere.h>
#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/distance_field_cache.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "sanitizer_test_support.h"
#include "support/test_constants.h"
#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::make_box;

/// The exact distance to the scene's solids (min of the signed distances).
double exact_distance(const std::vector<Solid>& solids, const Eigen::Vector3d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Solid& s : solids) d = std::min(d, s.signed_distance(p));
  return d;
}

TEST(DistanceField, CubeByHand) {
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));  // [-0.5, 0.5]^3
  const CollisionWorld w(s);
  const DistanceField f(w);
  EXPECT_EQ(f.solid_count(), 1U);
  // The grid: [-1, 1]^3 (padding 0.5) in 0.2 m cells.
  EXPECT_EQ(f.dims(), Eigen::Vector3i(10, 10, 10));
  // A ball 0.3 from the face at x = 0.5: free up to radius 0.3 - margin (1 mm), exactly.
  const Eigen::Vector3d p(0.8, 0.1, -0.2);
  EXPECT_TRUE(f.sphere_free(p, 0.2985));
  EXPECT_FALSE(f.sphere_free(p, 0.2995));
  EXPECT_NEAR(f.distance_lower_bound(p), 0.3, 1e-12);
  // Near a corner: distance sqrt(3) * 0.1.
  const Eigen::Vector3d corner(0.6, 0.6, 0.6);
  EXPECT_TRUE(f.sphere_free(corner, std::sqrt(3.0) * 0.1 - 0.0011));
  EXPECT_FALSE(f.sphere_free(corner, std::sqrt(3.0) * 0.1 - 0.0009));
  // Inside: never free, the lower bound is <= 0.
  EXPECT_FALSE(f.sphere_free(Eigen::Vector3d(0.1, 0, 0), 0.0));
  EXPECT_LE(f.distance_lower_bound(Eigen::Vector3d(0.1, 0, 0)), 0.0);
  // Far outside the grid: free by the bounds; a huge ball reaching the cube is not.
  EXPECT_TRUE(f.sphere_free(Eigen::Vector3d(5, 0, 0), 4.0));
  EXPECT_FALSE(f.sphere_free(Eigen::Vector3d(5, 0, 0), 4.6));
  // Just outside the grid with a ball larger than the padding: the exact fallback.
  EXPECT_TRUE(f.sphere_free(Eigen::Vector3d(1.2, 0, 0), 0.69));
  EXPECT_FALSE(f.sphere_free(Eigen::Vector3d(1.2, 0, 0), 0.7));
  // Non-finite centres are never free.
  EXPECT_FALSE(f.sphere_free(Eigen::Vector3d(mrmha::test::kNaN, 0, 0), 0.1));
  // A ball larger than `near` beside the cube is decided conservatively (free only when shown).
  EXPECT_TRUE(f.sphere_free(Eigen::Vector3d(0.95, 0.95, 0.95), 0.1));
}

TEST(DistanceField, CylinderByHand) {
  Scene s;
  Obstacle pipe;
  pipe.name = "pipe";
  pipe.shape = ObstacleShape::Cylinder;
  pipe.radius = 0.1;
  pipe.length = 2.0;
  pipe.pose.z = 1.0;
  pipe.pose.roll = mrmha::test::kPi / 2;  // axis along y
  s.obstacles.push_back(pipe);
  const CollisionWorld w(s);
  const DistanceField f(w);
  // 0.25 above the axis: 0.15 from the surface.
  EXPECT_NEAR(f.distance_lower_bound(Eigen::Vector3d(0, 0.3, 1.25)), 0.15, 1e-12);
  EXPECT_TRUE(f.sphere_free(Eigen::Vector3d(0, 0.3, 1.25), 0.148));
  EXPECT_FALSE(f.sphere_free(Eigen::Vector3d(0, 0.3, 1.25), 0.15));
  // Beyond the end cap (y = 1): 0.05 from it.
  EXPECT_NEAR(f.distance_lower_bound(Eigen::Vector3d(0, 1.05, 1.0)), 0.05, 1e-12);
}

TEST(DistanceField, EmptyAndBadOptions) {
  const DistanceField empty(std::vector<Solid>{});
  EXPECT_TRUE(empty.sphere_free(Eigen::Vector3d(0, 0, 0), 100.0));
  EXPECT_EQ(empty.cell_count(), 0U);
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));
  const CollisionWorld w(s);
  for (const auto& set : std::vector<void (*)(DistanceFieldOptions&)>{
           [](DistanceFieldOptions& o) { o.cell = 0.0; }, [](DistanceFieldOptions& o) { o.cell = mrmha::test::kNaN; },
           [](DistanceFieldOptions& o) { o.reach = 0.2; },  // < near + half diagonal
           [](DistanceFieldOptions& o) { o.margin = -1.0; }, [](DistanceFieldOptions& o) { o.max_cells = 10; }}) {
    DistanceFieldOptions o;
    set(o);
    EXPECT_THROW(DistanceField(w, o), std::invalid_argument);
  }
}

struct Counts {
  int free = 0;
  int blocked = 0;
  int false_rejections = 0;  // not free although FCL finds the ball clear by more than the margin
  int decided_exactly = 0;   // balls up to `near`
};

/// `n` seeded balls: centres in the grid (and a little beyond), half of them drawn near a
/// solid's surface; radii in [0, 0.35].
Counts against_fcl(const std::string& file, int n, std::uint64_t seed) {
  const Scene scene = load_scene(test::kScenes / file);
  const CollisionWorld w(scene);
  const DistanceField f(w);
  auto ctx = w.make_context();
  const std::vector<Solid>& solids = w.solids();
  const Eigen::AlignedBox3d g = f.grid_bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, solids.size() - 1);
  Counts c;
  const double margin = f.options().margin;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    if (i % 2 == 0) {
      for (int a = 0; a < 3; ++a) p[a] = g.min()[a] - 0.3 + u(rng) * (g.sizes()[a] + 0.6);
    } else {  // near a solid: a point of its bounds, pushed out a little
      const Eigen::AlignedBox3d b = solids[pick(rng)].aabb();
      for (int a = 0; a < 3; ++a) p[a] = b.min()[a] - 0.3 + u(rng) * (b.sizes()[a] + 0.6);
    }
    const double r = 0.35 * u(rng);
    const bool field_free = f.sphere_free(p, r);
    fcl::CollisionObjectd ball(std::make_shared<fcl::Sphered>(std::max(r, 1e-9)),
                               Eigen::Isometry3d(Eigen::Translation3d(p)));
    ball.computeAABB();
    const bool fcl_hit = w.collides(ball, *ctx);
    if (field_free) {
      ++c.free;
      EXPECT_FALSE(fcl_hit) << file << " ball " << i << " at " << p.transpose() << " r " << r;
    } else {
      ++c.blocked;
    }
    const double exact = exact_distance(solids, p);
    if (r + margin <= f.options().near) {
      ++c.decided_exactly;
      // Exact up to rounding: not free only when some solid is within r + margin.
      if (!field_free && exact > r + margin + 1e-9) ++c.false_rejections;
    } else if (!field_free && exact > r + margin + 1e-9) {
      ++c.false_rejections;
    }
  }
  return c;
}

TEST(DistanceField, NeverFreeWhereFclCollidesIndustrialAndStairs) {
  const int n = mrmha::test::kSanitized ? 10000 : 100000;
  for (const char* file : {"industrial.yaml", "stairs.yaml"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const Counts c = against_fcl(file, n, 17);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ field    ] %s: %d balls, %d free, %d not free, %d false rejections (%.2f%%), %.2f s\n", file, n,
                c.free, c.blocked, c.false_rejections, 100.0 * c.false_rejections / n, s);
    // Both answers happen (the test means something) ...
    EXPECT_GT(c.free, n / 10) << file;
    EXPECT_GT(c.blocked, n / 10) << file;
    // ... and the conservative side costs little: only balls larger than `near` near geometry.
    EXPECT_LT(c.false_rejections, n / 50) << file;
  }
}

TEST(DistanceField, ExactForSmallBallsIndustrial) {
  // Balls up to `near`: never a false rejection (the near lists are evaluated exactly).
  const Scene scene = load_scene(test::kScenes / "industrial.yaml");
  const CollisionWorld w(scene);
  const DistanceField f(w);
  std::mt19937_64 rng(5);
  const Eigen::AlignedBox3d g = f.grid_bounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = mrmha::test::kSanitized ? 5000 : 50000;
  int free = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = g.min()[a] + u(rng) * g.sizes()[a];
    const double r = (f.options().near - f.options().margin) * u(rng);
    const double exact = exact_distance(w.solids(), p);
    const bool field_free = f.sphere_free(p, r);
    free += field_free ? 1 : 0;
    ASSERT_EQ(field_free, exact > r + f.options().margin) << i << " at " << p.transpose() << " r " << r;
  }
  EXPECT_GT(free, n / 4);
}

TEST(DistanceField, IndustrialBuildTimeAndMemory) {
  const Scene scene = load_scene(test::kScenes / "industrial.yaml");
  const CollisionWorld w(scene);
  const auto t0 = std::chrono::steady_clock::now();
  const DistanceField f(w);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ field    ] industrial.yaml: %d x %d x %d cells of %.2f m, %zu near, %zu list entries, %.2f MB, %.3f s\n",
      f.dims().x(), f.dims().y(), f.dims().z(), f.options().cell, f.near_cell_count(), f.list_entries(),
      static_cast<double>(f.memory_bytes()) / 1e6, s);
  EXPECT_LT(f.memory_bytes(), std::size_t{16} << 20);
  EXPECT_GT(f.near_cell_count(), 0U);
}

// --- Boxes (DistanceField::box_free) ---

Eigen::Isometry3d box_pose(const Eigen::Vector3d& c, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(c);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

TEST(DistanceFieldBoxes, CubeAndPipeByHand) {
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));  // [-0.5, 0.5]^3
  Obstacle pipe;
  pipe.name = "pipe";
  pipe.shape = ObstacleShape::Cylinder;
  pipe.radius = 0.1;
  pipe.length = 2.0;
  pipe.pose.x = 3.0;
  pipe.pose.z = 1.0;
  pipe.pose.roll = mrmha::test::kPi / 2;  // axis along y
  s.obstacles.push_back(pipe);
  const CollisionWorld w(s);
  const DistanceField f(w);
  const Eigen::Vector3d h(0.1, 0.1, 0.1);
  // Face to face along x: the gap 0.6 + x - 0.1 - 0.5; free only beyond the 1 mm margin.
  EXPECT_TRUE(f.box_free(box_pose({0.8, 0, 0}), h));
  EXPECT_TRUE(f.box_free(box_pose({0.6011, 0, 0}), h));
  EXPECT_FALSE(f.box_free(box_pose({0.6009, 0, 0}), h));
  EXPECT_FALSE(f.box_free(box_pose({0.3, 0, 0}), h));  // overlapping
  EXPECT_FALSE(f.box_free(box_pose({0, 0, 0}), h));    // inside
  // Turned 45 degrees: the corner reaches 0.1 sqrt(2) towards the cube.
  EXPECT_TRUE(f.box_free(box_pose({0.5 + 0.1 * mrmha::test::kSqrt2 + 0.0011, 0, 0}, mrmha::test::kPi / 4), h));
  EXPECT_FALSE(f.box_free(box_pose({0.5 + 0.1 * mrmha::test::kSqrt2 + 0.0009, 0, 0}, mrmha::test::kPi / 4), h));
  // A pipe (axis y at x = 3, z = 1, radius 0.1): a box below it, 5 cm under its surface, and
  // one beside it at 45 degrees about y (the diagonal between the axis and the box's edge).
  EXPECT_TRUE(f.box_free(box_pose({3.0, 0.2, 1.0 - 0.1 - 0.05 - 0.1}), h));
  EXPECT_FALSE(f.box_free(box_pose({3.0, 0.2, 1.0 - 0.1 - 0.0009 - 0.1}), h));
  const double diag = (0.1 + 0.02) / mrmha::test::kSqrt2;  // the box's corner edge 2 cm from the surface
  EXPECT_TRUE(f.box_free(box_pose({3.0 + diag + 0.1, 0.0, 1.0 + diag + 0.1}), h));
  EXPECT_FALSE(f.box_free(box_pose({3.0 + 0.15, 0.0, 1.0 + 0.15}), h));  // the box's edge inside the pipe
  // Empty and non-finite boxes; far away; huge boxes around everything.
  EXPECT_TRUE(f.box_free(box_pose({0, 0, 0}), Eigen::Vector3d(0.1, 0.0, 0.1)));
  EXPECT_FALSE(f.box_free(box_pose({mrmha::test::kNaN, 0, 0}), h));
  EXPECT_TRUE(f.box_free(box_pose({50, 0, 0}), h));
  EXPECT_FALSE(f.box_free(box_pose({1.5, 0, 0}), Eigen::Vector3d(20, 20, 20)));
  const DistanceField empty(std::vector<Solid>{});
  EXPECT_TRUE(empty.box_free(box_pose({0, 0, 0}), h));
}

// world::box_collides (what the footstep and crawl graphs ask): the field clears what it can, FCL decides the
// rest, so a box inside the field's 1 mm margin but clear of the solid is free (FCL's answer), not refused.
TEST(DistanceFieldBoxes, BoxCollidesIsFclsAnswer) {
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));  // [-0.5, 0.5]^3
  const World w(s);
  const DistanceField& f = w.field();
  auto ctx = w.collision().make_context();
  const Eigen::Isometry3d frame(Eigen::Translation3d(0.6, 0.0, 0.0));  // the boxes' frame
  const Eigen::Vector3d lo(-0.1, -0.1, -0.1);
  // Gap 0.6 + x - 0.1 - 0.5 = x: 0.5 mm (inside the margin), 2 mm, overlapping by 1 cm; an empty box.
  for (const double x : {0.0005, 0.002, -0.01}) {
    const Eigen::Vector3d hi(0.1, 0.1, 0.1);
    const Eigen::Isometry3d at = frame * Eigen::Translation3d(x, 0.0, 0.0);
    const bool fcl = w.collision().box_collides(hi - lo, at, *ctx);
    EXPECT_EQ(box_collides(w.collision(), &f, at, lo, hi, *ctx), fcl) << x;
    EXPECT_EQ(box_collides(w.collision(), nullptr, at, lo, hi, *ctx), fcl) << x;
    EXPECT_EQ(fcl, x < 0.0) << x;
  }
  EXPECT_FALSE(f.box_free(frame * Eigen::Translation3d(0.0005, 0.0, 0.0), Eigen::Vector3d(0.1, 0.1, 0.1)));
  EXPECT_FALSE(box_collides(w.collision(), &f, frame, lo, Eigen::Vector3d(0.1, -0.1, 0.1), *ctx));
}

TEST(DistanceFieldBoxes, WorldsOfOneSceneShareTheirField) {
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));
  const World a(s);
  EXPECT_FALSE(a.has_field());
  const DistanceField& fa = a.field();
  EXPECT_TRUE(a.has_field());
  EXPECT_EQ(&a.field(), &fa);
  {
    const World b(s);  // the same solids: the same field
    EXPECT_EQ(&b.field(), &fa);
  }
  Scene t = s;
  t.boxes.front().pose.x = 0.5;  // another geometry: another field
  const World c(t);
  EXPECT_NE(&c.field(), &fa);
  EXPECT_TRUE(c.field().box_free(box_pose({-0.4, 0, 0}), Eigen::Vector3d(0.2, 0.2, 0.2)));
  EXPECT_FALSE(fa.box_free(box_pose({-0.4, 0, 0}), Eigen::Vector3d(0.2, 0.2, 0.2)));
}

struct BoxCounts {
  int n = 0;
  int free = 0;              // the field says free (FCL must agree)
  int fcl_free = 0;          // FCL finds no contact
  int false_rejections = 0;  // FCL finds no contact, the field does not show the box free
  double field_seconds = 0.0;
  double fcl_seconds = 0.0;
};

/// `n` seeded boxes of the footstep volumes' sizes (edges 0.02-1.4 m): centres in the grid, half
/// of them near a solid; two in three turned about z only (as the footstep boxes are), the rest
/// turned arbitrarily. Checked against CollisionWorld::box_collides.
BoxCounts boxes_against_fcl(const std::string& file, int n, std::uint64_t seed) {
  const Scene scene = load_scene(test::kScenes / file);
  const CollisionWorld w(scene);
  const DistanceField f(w);
  auto ctx = w.make_context();
  const std::vector<Solid>& solids = w.solids();
  const Eigen::AlignedBox3d g = f.grid_bounds();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, solids.size() - 1);
  BoxCounts c;
  c.n = n;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    if (i % 2 == 0) {
      for (int a = 0; a < 3; ++a) p[a] = g.min()[a] + u(rng) * g.sizes()[a];
    } else {
      const Eigen::AlignedBox3d b = solids[pick(rng)].aabb();
      for (int a = 0; a < 3; ++a) p[a] = b.min()[a] - 0.4 + u(rng) * (b.sizes()[a] + 0.8);
    }
    const Eigen::Vector3d half(0.01 + 0.69 * u(rng) * u(rng), 0.01 + 0.69 * u(rng) * u(rng),
                               0.01 + 0.69 * u(rng) * u(rng));
    Eigen::Isometry3d pose = box_pose(p, 2.0 * mrmha::test::kPi * u(rng));
    if (i % 3 == 2) {
      const Eigen::Quaterniond q(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      pose.linear() = q.normalized().toRotationMatrix();
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bool field_free = f.box_free(pose, half);
    const auto t1 = std::chrono::steady_clock::now();
    const bool fcl_hit = w.box_collides(2.0 * half, pose, *ctx);
    const auto t2 = std::chrono::steady_clock::now();
    c.field_seconds += std::chrono::duration<double>(t1 - t0).count();
    c.fcl_seconds += std::chrono::duration<double>(t2 - t1).count();
    if (field_free) {
      ++c.free;
      EXPECT_FALSE(fcl_hit) << file << " box " << i << " at " << p.transpose() << " half " << half.transpose();
    }
    if (!fcl_hit) {
      ++c.fcl_free;
      if (!field_free) ++c.false_rejections;
    }
  }
  return c;
}

void print_box_counts(const std::string& file, const BoxCounts& c) {
  std::printf(
      "[ field    ] %s: %d boxes, FCL free %d, field free %d, false rejections %d (%.2f%% of the FCL-free), "
      "field %.3f s, FCL %.3f s\n",
      file.c_str(), c.n, c.fcl_free, c.free, c.false_rejections, 100.0 * c.false_rejections / std::max(1, c.fcl_free),
      c.field_seconds, c.fcl_seconds);
}

TEST(DistanceFieldBoxes, NeverFreeWhereFclCollidesIndustrial) {
  const int n = mrmha::test::kSanitized ? 10000 : 100000;
  const BoxCounts c = boxes_against_fcl("industrial.yaml", n, 23);
  print_box_counts("industrial.yaml", c);
  EXPECT_GT(c.free, n / 10);
  EXPECT_GT(c.n - c.free, n / 10);
  EXPECT_LT(c.false_rejections, c.fcl_free / 20);
}

// Every other shipped scene, 100 000 boxes each: about 1 s a scene in Release, so only when
// MRMHA_FIELD_ALL_SCENES is set (docs/footsteps.md gives the command and the numbers).
TEST(DistanceFieldBoxes, NeverFreeWhereFclCollidesEveryScene) {
  if (std::getenv("MRMHA_FIELD_ALL_SCENES") == nullptr) GTEST_SKIP() << "set MRMHA_FIELD_ALL_SCENES=1 to run";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::kScenes))
    if (e.path().extension() == ".yaml" && e.path().filename() != "industrial.yaml")
      files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    const BoxCounts c = boxes_against_fcl(file, 100000, 29);
    print_box_counts(file, c);
    EXPECT_GT(c.free, 0) << file;
  }
}

TEST(DistanceField, FromPartsRoundTripAndRefusals) {
  const Scene scene = load_scene(test::kScenes / "stairs.yaml");
  const CollisionWorld w(scene);
  const DistanceField f(w);
  auto parts = [&] {
    return std::make_tuple(std::vector<DistanceField::FieldSolid>(f.field_solids().begin(), f.field_solids().end()),
                           std::vector<DistanceField::Cell>(f.cells().begin(), f.cells().end()),
                           std::vector<std::uint32_t>(f.lists().begin(), f.lists().end()));
  };
  auto [solids, cells, lists] = parts();
  const DistanceField g = DistanceField::from_parts(f.options(), f.grid_bounds(), f.dims(), solids, cells, lists);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = f.grid_bounds().min()[a] + u(rng) * f.grid_bounds().sizes()[a];
    const double r = 0.4 * u(rng);
    ASSERT_EQ(f.sphere_free(p, r), g.sphere_free(p, r)) << i;
  }
  // Broken parts are refused, never trusted.
  {
    auto [s2, c2, l2] = parts();
    l2.push_back(static_cast<std::uint32_t>(s2.size()));  // names no solid
    EXPECT_THROW((void)DistanceField::from_parts(f.options(), f.grid_bounds(), f.dims(), s2, c2, l2),
                 std::invalid_argument);
  }
  {
    auto [s2, c2, l2] = parts();
    c2.pop_back();
    EXPECT_THROW((void)DistanceField::from_parts(f.options(), f.grid_bounds(), f.dims(), s2, c2, l2),
                 std::invalid_argument);
  }
  {
    auto [s2, c2, l2] = parts();
    c2[0].count = static_cast<std::uint32_t>(l2.size() + 1);
    EXPECT_THROW((void)DistanceField::from_parts(f.options(), f.grid_bounds(), f.dims(), s2, c2, l2),
                 std::invalid_argument);
  }
  {
    auto [s2, c2, l2] = parts();
    s2[0].half.x() = -1.0;
    EXPECT_THROW((void)DistanceField::from_parts(f.options(), f.grid_bounds(), f.dims(), s2, c2, l2),
                 std::invalid_argument);
  }
}

}  // namespace
}  // namespace mrmha::world

namespace mrmha::world {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(::testing::TempDir()) / ("mrmha_field_" + name);
  std::filesystem::remove_all(d);
  return d;
}

/// Whether two fields answer alike on seeded balls over f's grid.
bool same_answers(const DistanceField& f, const DistanceField& g) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = f.grid_bounds().min()[a] + u(rng) * f.grid_bounds().sizes()[a];
    const double r = 0.4 * u(rng);
    if (f.sphere_free(p, r) != g.sphere_free(p, r)) return false;
  }
  return true;
}

TEST(DistanceFieldCache, StoredLoadedAndRebuiltWhenBroken) {
  const Scene scene = load_scene(test::kScenes / "stairs.yaml");
  const CollisionWorld w(scene);
  const DistanceField built(w);
  const std::filesystem::path dir = fresh_dir("cache");
  const CachedField first = load_or_build_field(w, dir);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(first.written) << first.note;
  ASSERT_TRUE(std::filesystem::exists(first.file));
  const CachedField second = load_or_build_field(w, dir);
  EXPECT_TRUE(second.from_cache) << second.note;
  EXPECT_EQ(second.file, first.file);
  EXPECT_TRUE(same_answers(built, second.field));
  const auto size = std::filesystem::file_size(first.file);
  auto rewrite = [&](const std::string& bytes) {
    std::ofstream out(first.file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  };
  auto contents = [&] {
    std::ifstream in(first.file, std::ios::binary);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    return bytes;
  };
  const std::string good = contents();
  // One flipped bit in the cells, a partial file, an empty file, garbage: never trusted, rebuilt and rewritten.
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  for (const std::string& bad : {flipped, good.substr(0, good.size() / 3), std::string(), std::string(5000, 'x')}) {
    rewrite(bad);
    const CachedField again = load_or_build_field(w, dir);
    EXPECT_FALSE(again.from_cache);
    EXPECT_FALSE(again.note.empty());
    EXPECT_TRUE(again.written) << again.note;
    EXPECT_TRUE(same_answers(built, again.field));
    EXPECT_EQ(std::filesystem::file_size(first.file), size);
    EXPECT_TRUE(load_or_build_field(w, dir).from_cache);
  }
  // Another scene or other options: another file.
  const Scene other = load_scene(test::kScenes / "industrial.yaml");
  const CollisionWorld w2(other);
  EXPECT_NE(distance_field_key(w, {}), distance_field_key(w2, {}));
  DistanceFieldOptions finer;
  finer.cell = 0.1;
  EXPECT_NE(distance_field_key(w, {}), distance_field_key(w, finer));
  EXPECT_NE(load_or_build_field(w, dir, finer).file, first.file);
  // A cache directory that cannot be made: the field is built all the same.
  const CachedField nowhere = load_or_build_field(w, first.file / "sub");
  EXPECT_FALSE(nowhere.written);
  EXPECT_FALSE(nowhere.note.empty());
  EXPECT_TRUE(same_answers(built, nowhere.field));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrmha::world
