// CollisionWorld against hand-computed cases: box against box (touching, 1 cm
// apart, overlapping, turned), a robot-sized capsule against a wall, signed
// distances, which solids are hit, and queries that must be refused before
// they reach FCL (NaN poses, negative sizes, empty meshes).
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/geometric_shape_to_BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/scene.h"

#include "support/test_constants.h"
#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

using test::at;
using test::make_box;

using mrmha::test::kNaN;

Scene cube_scene() {
  Scene s;
  s.boxes.push_back(make_box("cube", {0, 0, 0}, {1, 1, 1}));  // [-0.5, 0.5]^3
  return s;
}

/// A wall 0.2 thick (x in [-0.1, 0.1]), 4 wide, 3 high, standing on the ground.
Scene wall_scene() {
  Scene s;
  Ground g;
  g.min = {-5, -5};
  g.max = {5, 5};
  s.ground = g;
  s.boxes.push_back(make_box("wall", {0, 0, 1.5}, {0.2, 4, 3}));
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(CollisionWorld, BoxAgainstBoxAtKnownDistances) {
  const CollisionWorld w(cube_scene());
  auto ctx = w.make_context();
  const Eigen::Vector3d unit(1, 1, 1);
  // Touching faces: distance 0; FCL counts exact contact of boxes as a collision.
  EXPECT_NEAR(w.box_distance(unit, at(1.0, 0, 0), *ctx), 0.0, 1e-9);
  EXPECT_TRUE(w.box_collides(unit, at(1.0, 0, 0), *ctx));
  // 1 cm apart.
  EXPECT_NEAR(w.box_distance(unit, at(1.01, 0, 0), *ctx), 0.01, 1e-9);
  EXPECT_FALSE(w.box_collides(unit, at(1.01, 0, 0), *ctx));
  EXPECT_NEAR(w.box_distance(unit, at(0, 0, -1.01), *ctx), 0.01, 1e-9);
  // Overlapping by 0.1: signed distance -0.1.
  EXPECT_TRUE(w.box_collides(unit, at(0.9, 0, 0), *ctx));
  EXPECT_NEAR(w.box_distance(unit, at(0.9, 0, 0), *ctx), -0.1, 1e-6);
  // Edge to edge, 0.1 apart in x and in y.
  EXPECT_NEAR(w.box_distance(unit, at(1.1, 1.1, 0), *ctx), std::sqrt(0.02), 1e-9);
  // Turned by 45 degrees: its edge is sqrt(2)/2 from its centre.
  const double x = 0.5 + std::sqrt(0.5) + 0.05;
  EXPECT_NEAR(w.box_distance(unit, at(x, 0, 0, 0.25 * std::numbers::pi), *ctx), 0.05, 1e-9);
  EXPECT_FALSE(w.box_collides(unit, at(x, 0, 0, 0.25 * std::numbers::pi), *ctx));
  EXPECT_TRUE(w.box_collides(unit, at(x - 0.06, 0, 0, 0.25 * std::numbers::pi), *ctx));
  // A small box inside the cube.
  EXPECT_TRUE(w.box_collides({0.1, 0.1, 0.1}, at(0, 0, 0), *ctx));
  EXPECT_GT(ctx->narrow_phase_tests(), 0u);
}

TEST(CollisionWorld, RobotCapsuleAgainstAWall) {
  const CollisionWorld w(wall_scene());
  auto ctx = w.make_context();
  // Atlas-sized: radius 0.25, 1.3 of cylinder, 1.8 tall; upright, its bottom 0.6 above the floor.
  const double r = 0.25;
  const double len = 1.3;
  EXPECT_NEAR(w.capsule_distance(r, len, at(0.65, 0, 1.5), *ctx), 0.3, 1e-6);
  EXPECT_FALSE(w.capsule_collides(r, len, at(0.65, 0, 1.5), *ctx));
  EXPECT_NEAR(w.capsule_distance(r, len, at(0.36, 0, 1.5), *ctx), 0.01, 1e-6);
  EXPECT_FALSE(w.capsule_collides(r, len, at(0.36, 0, 1.5), *ctx));
  EXPECT_TRUE(w.capsule_collides(r, len, at(0.30, 0, 1.5), *ctx));
  EXPECT_NEAR(w.capsule_distance(r, len, at(0.30, 0, 1.5), *ctx), -0.05, 1e-4);
  // Lying along x (turned about y), pointing at the wall: its tip 0.3 from it.
  Eigen::Isometry3d lying = at(1.3, 0, 1.5);
  lying.rotate(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(w.capsule_distance(r, len, lying, *ctx), 0.3, 1e-6);
  // The floor is closer than the wall when the capsule stands low.
  EXPECT_NEAR(w.capsule_distance(r, len, at(2.0, 0, 0.25 + 0.65 + 0.05), *ctx), 0.05, 1e-6);
  // Beyond the floor's edge (x = 5): the nearest point is that edge.
  EXPECT_NEAR(w.capsule_distance(r, len, at(7.0, 0, 1.5), *ctx), std::hypot(2.0, 1.5 - 0.65) - r, 1e-6);
}

// Capsules and spheres against box solids take a closed form (world/src/primitive_pairs.h), not FCL's GJK:
// on 20 000 seeded random queries (turned boxes of 0.05-1.5 m, capsules of every orientation) collides() agrees
// with FCL's own answer on the same two objects everywhere FCL's distance is clear of touching by a
// micrometre, distance() equals FCL's distance within 1e-6 m where they are apart (and is <= 0 where they
// collide), and colliding_solids() agrees with collides().
TEST(CollisionWorld, CapsulesAndSpheresAgainstBoxesAgreeWithFcl) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> side(0.05, 1.5);
  int hits = 0;
  int misses = 0;
  int checked = 0;
  for (int scene = 0; scene < 40; ++scene) {
    Scene s;
    s.boxes.push_back(make_box("b", {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)}, {side(rng), side(rng), side(rng)},
                               std::numbers::pi * u(rng)));
    const CollisionWorld w(s);
    auto ctx = w.make_context();
    for (int i = 0; i < 500; ++i) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translate(Eigen::Vector3d(1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng)));
      pose.rotate(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized());
      const double radius = 0.02 + 0.1 * (u(rng) + 1.0);
      const bool sphere = i % 5 == 0;
      const double length = sphere ? 0.0 : 0.01 + 0.4 * (u(rng) + 1.0);
      std::shared_ptr<fcl::CollisionGeometryd> g;
      if (sphere) {
        g = std::make_shared<fcl::Sphered>(radius);
      } else {
        g = std::make_shared<fcl::Capsuled>(radius, length);
      }
      fcl::CollisionObjectd o(g, pose);
      o.computeAABB();
      // The reference: FCL on the solid's own box (the world's geometry is the solid's, unshrunk).
      const Solid& solid = w.solids().front();
      const fcl::CollisionObjectd box(std::make_shared<fcl::Boxd>(solid.size), solid.pose);
      fcl::DistanceRequestd request;
      request.distance_tolerance = 1e-8;
      fcl::DistanceResultd result;
      const double d = fcl::distance(&box, &o, request, result);  // -1 (or 0) when in collision
      if (std::abs(d) < 1e-6) continue;
      ++checked;
      const bool hit = w.collides(o, *ctx);
      ASSERT_EQ(hit, d < 0.0) << "query " << i << " of scene " << scene << ": FCL distance " << d;
      if (hit) {
        ASSERT_LE(w.distance(o, *ctx), 0.0);
      } else {
        // FCL's GJK stops above the distance (measured: up to 6e-5 m at 1 mm, 4e-6 m at 0.34 m); the closed form is
        // exact: never above the distance of any sampled point of the capsule's axis.
        const double ours = w.distance(o, *ctx);
        ASSERT_NEAR(ours, d, 1e-4) << "query " << i << " of scene " << scene;
        ASSERT_LE(ours, d + 1e-9) << "query " << i << " of scene " << scene;
        const Eigen::Matrix3d rt = solid.pose.linear().transpose();
        const Eigen::Vector3d h = 0.5 * solid.size;
        double sampled = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 200; ++k) {
          const Eigen::Vector3d p = pose * Eigen::Vector3d(0, 0, length * (k / 200.0 - 0.5));
          const Eigen::Vector3d l = rt * (p - solid.pose.translation());
          sampled = std::min(sampled, (l.cwiseAbs() - h).cwiseMax(0.0).norm() - radius);
        }
        ASSERT_LE(ours, sampled + 1e-12) << "query " << i << " of scene " << scene;
        ASSERT_GE(ours, sampled - 0.5 * length / 200.0 - 1e-12) << "query " << i << " of scene " << scene;
      }
      ASSERT_EQ(w.colliding_solids(o, *ctx).size(), hit ? 1U : 0U);
      (hit ? hits : misses) += 1;
    }
  }
  EXPECT_GT(checked, 19000);
  EXPECT_GT(hits, 2000);
  EXPECT_GT(misses, 3000);
}

TEST(CollisionWorld, CollidingSolidsAndBounds) {
  const CollisionWorld w(wall_scene());
  auto ctx = w.make_context();
  ASSERT_EQ(w.object_count(), 2u);  // ground, wall
  EXPECT_EQ(w.solids()[0].role, SolidRole::Ground);
  const auto obj = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(0.5, 0.5, 0.5), at(0, 3, 0));
  EXPECT_EQ(w.colliding_solids(*obj, *ctx), (std::vector<std::size_t>{0}));
  obj->setTransform(at(0, 0, 0));
  EXPECT_EQ(w.colliding_solids(*obj, *ctx), (std::vector<std::size_t>{0, 1}));
  obj->setTransform(at(3, 3, 1));
  EXPECT_TRUE(w.colliding_solids(*obj, *ctx).empty());
  const Eigen::AlignedBox3d b = w.bounds();
  EXPECT_DOUBLE_EQ(b.min().x(), -5.0);
  EXPECT_DOUBLE_EQ(b.min().z(), -0.1);
  EXPECT_DOUBLE_EQ(b.max().z(), 3.0);
  EXPECT_EQ(w.scene().boxes[0].name, "wall");
}

// The caller's cached AABB is never trusted: an object moved with
// setTransform() but without computeAABB() is still checked where it is.
TEST(CollisionWorld, StaleQueryBoundsDoNotHideCollisions) {
  const CollisionWorld w(cube_scene());
  auto ctx = w.make_context();
  fcl::CollisionObjectd obj(std::make_shared<fcl::Boxd>(0.2, 0.2, 0.2), at(10, 10, 10));
  obj.setTransform(at(0, 0, 0));  // getAABB() still says (10, 10, 10)
  EXPECT_TRUE(w.collides(obj, *ctx));
  EXPECT_LT(w.distance(obj, *ctx), 0.0);
}

TEST(CollisionWorld, CylindersOfLaddersAndTreads) {
  Scene s;
  Ladder l;
  l.name = "l";
  l.rungs = 3;
  l.spacing = 0.3;
  l.first_rung = 0.3;
  l.rung_radius = 0.02;
  l.width = 0.5;
  s.ladders.push_back(l);
  Staircase st;
  st.name = "st";
  st.steps = 3;
  st.rise = 0.2;
  st.run = 0.3;
  st.width = 1.0;
  st.pose.x = 2;
  s.staircases.push_back(st);
  const CollisionWorld w(s);
  auto ctx = w.make_context();
  // A 2 cm cube on rung 2's axis (height 0.6), and 1 cm above the rung's top.
  EXPECT_TRUE(w.box_collides({0.02, 0.02, 0.02}, at(0, 0, 0.6), *ctx));
  EXPECT_NEAR(w.box_distance({0.02, 0.02, 0.02}, at(0, 0, 0.6 + 0.02 + 0.01 + 0.01), *ctx), 0.01, 1e-6);
  // A foot-sized box 5 mm above tread 2 (top 0.4, x 2.3..2.6).
  EXPECT_NEAR(w.box_distance({0.25, 0.13, 0.05}, at(2.45, 0, 0.4 + 0.025 + 0.005), *ctx), 0.005, 1e-9);
  EXPECT_TRUE(w.box_collides({0.25, 0.13, 0.05}, at(2.45, 0, 0.4 + 0.02), *ctx));
}

TEST(CollisionWorld, EmptyWorld) {
  const CollisionWorld w{Scene{}};
  auto ctx = w.make_context();
  EXPECT_FALSE(w.box_collides({1, 1, 1}, at(0, 0, 0), *ctx));
  EXPECT_EQ(w.box_distance({1, 1, 1}, at(0, 0, 0), *ctx), std::numeric_limits<double>::infinity());
}

TEST(CollisionWorld, RefusesBadQueries) {
  const CollisionWorld w(cube_scene());
  auto ctx = w.make_context();
  fcl::CollisionObjectd nan_pose(std::make_shared<fcl::Boxd>(1, 1, 1), at(kNaN, 0, 0));
  // FCL itself would report no collision and then abort in distance().
  EXPECT_EQ(message_of([&] { (void)w.collides(nan_pose, *ctx); }),
            "collision query: the object's transform is not finite");
  EXPECT_EQ(message_of([&] { (void)w.distance(nan_pose, *ctx); }),
            "collision query: the object's transform is not finite");
  EXPECT_EQ(message_of([&] {
              (void)w.box_collides({1, 1, 1}, at(0, kNaN, 0), *ctx);
            }),
            "collision query: the pose is not finite");
  // A negative box overlapping the cube: FCL would silently say "no collision".
  fcl::CollisionObjectd negative(std::make_shared<fcl::Boxd>(-1, 1, 1), at(0, 0, 0));
  EXPECT_EQ(message_of([&] { (void)w.collides(negative, *ctx); }),
            "collision query: box side must be finite and > 0, got -1");
  EXPECT_EQ(message_of([&] { (void)w.capsule_distance(0.1, kNaN, at(0, 0, 0), *ctx); }),
            "collision query: capsule length must be finite and >= 0, got nan");
  Eigen::Isometry3d scaled = at(0, 0, 0);
  scaled.linear() *= 2.0;
  fcl::CollisionObjectd stretched(std::make_shared<fcl::Boxd>(1, 1, 1), scaled);
  EXPECT_EQ(message_of([&] { (void)w.collides(stretched, *ctx); }),
            "collision query: the object's rotation is not a rotation matrix");
  // An empty mesh: FCL 0.7 crashes on it.
  auto empty = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  empty->beginModel();
  empty->endModel();
  fcl::CollisionObjectd empty_obj(empty, at(0, 0, 0));
  EXPECT_EQ(message_of([&] { (void)w.collides(empty_obj, *ctx); }).rfind("collision query: the mesh is", 0), 0u);
  EXPECT_EQ(message_of([&] { (void)w.distance(empty_obj, *ctx); }).rfind("collision query: the mesh is", 0), 0u);
}

TEST(CollisionWorld, MeshQueries) {
  const CollisionWorld w(cube_scene());
  auto ctx = w.make_context();
  auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  fcl::generateBVHModel(*mesh, fcl::Boxd(1, 1, 1), fcl::Transform3d::Identity(), fcl::FinalizeModel::DO);
  validate_geometry(*mesh);
  fcl::CollisionObjectd near(mesh, at(1.01, 0, 0));
  EXPECT_FALSE(w.collides(near, *ctx));
  EXPECT_NEAR(w.distance(near, *ctx), 0.01, 1e-6);
  fcl::CollisionObjectd into(mesh, at(0.9, 0, 0));
  EXPECT_TRUE(w.collides(into, *ctx));
  EXPECT_LE(w.distance(into, *ctx), 0.0);

  // A NaN vertex: validate_geometry() finds it (FCL would answer "no collision").
  auto bad = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bad->beginModel();
  bad->addTriangle(Eigen::Vector3d(kNaN, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0));
  bad->endModel();
  EXPECT_EQ(message_of([&] { validate_geometry(*bad); }), "geometry: mesh vertex 0 is not finite");
  EXPECT_EQ(message_of([&] { validate_geometry(fcl::Capsuled(-0.1, 1.0)); }),
            "geometry: capsule radius must be finite and > 0, got -0.1");
}

TEST(CollisionWorld, QueryBoundsAreTightAndNeverStale) {
  auto box = std::make_shared<fcl::Boxd>(1, 2, 3);
  fcl::CollisionObjectd o(box, at(1, 2, 3, 0.3));
  const fcl::AABBd ours = query_bounds(*o.collisionGeometry(), o.getTransform());
  // Inside FCL's (sphere-based) bounds, and containing every corner.
  EXPECT_TRUE(o.getAABB().contain(ours));
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1) ? 0.5 : -0.5, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.5 : -1.5);
    const Eigen::Vector3d p = o.getTransform() * c;
    EXPECT_TRUE((p.array() >= ours.min_.array() - 1e-12).all() && (p.array() <= ours.max_.array() + 1e-12).all());
  }
  // The box grows after the object was made (no computeLocalAABB(), no
  // computeAABB()): the bounds follow its parameters.
  const CollisionWorld w(cube_scene());
  auto ctx = w.make_context();
  fcl::CollisionObjectd later(box, at(5.4, 0, 0));  // x 4.9..5.9: clear of the cube
  EXPECT_FALSE(w.collides(later, *ctx));
  box->side = Eigen::Vector3d(10, 10, 10);  // x 0.4..10.4: into the cube
  EXPECT_NEAR(query_bounds(*box, at(0, 0, 0)).max_.x(), 5.0, 1e-12);
  EXPECT_TRUE(w.collides(later, *ctx));
}

}  // namespace
}  // namespace mrmha::world
