// Distance fields (AnchorField, WalkField) and inflation factors
// (StairInflation, LadderPlatformInflation) of the footstep heuristics.

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mrmha/heuristics/distance_field.h"
#include "mrmha/heuristics/inflation.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

#include "world/world_test_support.h"

namespace mrmha::heuristics {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 1.5707963267948966;

struct Industrial {
  world::Scene scene;
  world::SupportSurfaces surfaces;
  Vector3d goal1;
  Vector3d goal2;

  Industrial()
      : scene(world::load_scene(std::filesystem::path(MRMHA_SCENES_DIR) / "industrial.yaml")),
        surfaces(scene),
        goal1(scene.find_goal("goal1")->pose.position()),
        goal2(scene.find_goal("goal2")->pose.position()) {}
};

const Industrial& industrial() {
  static const Industrial kData;
  return kData;
}

const AnchorField& industrial_anchor() {
  static const AnchorField kField(industrial().scene, industrial().surfaces, industrial().goal1, {});
  return kField;
}

const WalkField& industrial_walk() {
  static const WalkField kField(industrial().scene, industrial().surfaces, industrial().goal1, {});
  return kField;
}

/// A point of surface s: local coordinates (a, b) in its rectangle.
Vector3d on_surface(const world::SupportSurface& s, double a, double b) {
  const Vector2d u(std::cos(s.yaw), std::sin(s.yaw));
  const Vector2d v(-u.y(), u.x());
  const Vector2d p = s.centre + a * u + b * v;
  return {p.x(), p.y(), s.height};
}

/// A uniformly random point of a uniformly random surface.
Vector3d random_surface_point(const world::SupportSurfaces& surfaces, std::mt19937& rng) {
  const std::vector<world::SupportSurface>& all = surfaces.surfaces();
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  const world::SupportSurface& s = all[pick(rng)];
  std::uniform_real_distribution<double> a(-s.half_size.x(), s.half_size.x());
  std::uniform_real_distribution<double> b(-s.half_size.y(), s.half_size.y());
  return on_surface(s, a(rng), b(rng));
}

world::Scene flat_scene(double sx, double sy) {
  world::Scene s;
  s.name = "flat";
  world::Ground g;
  g.min = Vector2d(0.0, 0.0);
  g.max = Vector2d(sx, sy);
  s.ground = g;
  return s;
}

/// Ground 10 x 10 with a floating 2 x 2 deck (top 1.0 m, x 4..6, y 4..6); with
/// `stairs`, a flight of 4 steps (rise 0.2, run 0.3) climbing +x onto its west edge.
world::Scene deck_scene(bool stairs) {
  world::Scene s = flat_scene(10.0, 10.0);
  world::Platform p;
  p.name = "deck";
  p.size = Vector2d(2.0, 2.0);
  p.thickness = 0.2;
  p.pose.x = 5.0;
  p.pose.y = 5.0;
  p.pose.z = 1.0;
  s.platforms.push_back(p);
  if (stairs) {
    world::Staircase st;
    st.name = "up";
    st.steps = 4;
    st.rise = 0.2;
    st.run = 0.3;
    st.width = 1.0;
    st.pose.x = 2.8;
    st.pose.y = 5.0;
    s.staircases.push_back(st);
  }
  return s;
}

/// Ground 10 x 6 with a 2 m wall at x = 5 over y 0..4.5 (a gap at y 4.5..6) or
/// over the whole width, and a 1 m crate at (2, 4.5).
world::Scene wall_scene(bool gap) {
  world::Scene s = flat_scene(10.0, 6.0);
  const double length = gap ? 4.5 : 6.0;
  s.boxes.push_back(world::test::make_box("wall", Vector3d(5.0, 0.5 * length, 1.0), Vector3d(0.2, length, 2.0)));
  s.boxes.push_back(world::test::make_box("crate", Vector3d(2.0, 4.5, 0.5), Vector3d(1.0, 1.0, 1.0)));
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

// ---------------------------------------------------------------------------
// AnchorField
// ---------------------------------------------------------------------------

TEST(AnchorField, ZeroAtTheGoal) {
  const AnchorField& f = industrial_anchor();
  EXPECT_EQ(f.at(industrial().goal1), 0.0);
  EXPECT_DOUBLE_EQ(f.quantization(), std::sqrt(3.0) * 0.1);
  EXPECT_GT(f.node_count(), 10000U);
  EXPECT_GT(f.reachable_count(), f.node_count() / 2);
  EXPECT_GE(f.build_seconds(), 0.0);
  // Off the surfaces: in the air, below the ground, outside the hall, non-finite.
  EXPECT_EQ(f.at(Vector3d(10.0, 7.0, 1.5)), kInf);
  EXPECT_EQ(f.at(Vector3d(10.0, 7.0, -0.5)), kInf);
  EXPECT_EQ(f.at(Vector3d(-5.0, 7.0, 0.0)), kInf);
  EXPECT_EQ(f.at(Vector3d(std::nan(""), 7.0, 0.0)), kInf);
}

struct PairStats {
  std::size_t checked = 0;
  std::size_t finite = 0;         // both ends reachable
  std::size_t across = 0;         // p and q on different surfaces, both reachable
  std::size_t level_changes = 0;  // |p.z - q.z| > 0.1, both reachable
};

/// The guarantee of AnchorField on `pairs` seeded random pairs: p uniform on a
/// random surface rectangle, q = p moved by a random planar vector of length <=
/// max_hop onto a random surface rectangle under it within max_rise of p
/// (covered parts too: the guarantee holds on all of them); pairs off every
/// surface or longer than max_hop in 3D are drawn again. Fails at the first violation.
PairStats check_guarantee(const AnchorField& f, const world::SupportSurfaces& surfaces, std::uint32_t seed,
                          std::size_t pairs) {
  const AnchorFieldOptions& o = f.options();
  const std::vector<world::SupportSurface>& all = surfaces.surfaces();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick_surface(0, all.size() - 1);
  PairStats stats;
  for (std::size_t attempt = 0; attempt < 50 * pairs && stats.checked < pairs; ++attempt) {
    const std::size_t sp = pick_surface(rng);
    const world::SupportSurface& s = all[sp];
    const Vector3d p =
        on_surface(s, s.half_size.x() * (2.0 * unit(rng) - 1.0), s.half_size.y() * (2.0 * unit(rng) - 1.0));
    const double length = o.max_hop * std::sqrt(unit(rng));
    const double angle = 2.0 * std::numbers::pi * unit(rng);
    const Vector2d qxy = p.head<2>() + length * Vector2d(std::cos(angle), std::sin(angle));
    std::vector<std::size_t> under;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (std::abs(all[k].height - p.z()) <= o.max_rise && all[k].contains(qxy, 0.0)) under.push_back(k);
    }
    if (under.empty()) continue;
    std::uniform_int_distribution<std::size_t> pick(0, under.size() - 1);
    const std::size_t sq = under[pick(rng)];
    const Vector3d q(qxy.x(), qxy.y(), all[sq].height);
    if ((p - q).norm() > o.max_hop) continue;
    ++stats.checked;
    const double fp = f.at(p);
    const double fq = f.at(q);
    const double slack = (p - q).norm() + f.quantization() + 1e-9;
    if (fp < kInf && fq < kInf) {
      ++stats.finite;
      if (sp != sq) ++stats.across;
      if (std::abs(p.z() - q.z()) > 0.1) ++stats.level_changes;
    }
    if (!(fp <= fq + slack) || !(fq <= fp + slack)) {
      ADD_FAILURE() << "at(p) = " << fp << ", at(q) = " << fq << ", |p - q| = " << (p - q).norm()
                    << "\n  p = " << p.transpose() << " on " << s.name << "\n  q = " << q.transpose() << " on "
                    << all[sq].name;
      return stats;
    }
  }
  return stats;
}

TEST(AnchorField, GuaranteeOnRandomPairsInTheIndustrialScene) {
  const PairStats stats = check_guarantee(industrial_anchor(), industrial().surfaces, 20240611U, 25000);
  EXPECT_EQ(stats.checked, 25000U);
  EXPECT_GE(stats.finite, stats.checked / 2);  // the check is not vacuous
  EXPECT_GE(stats.across, 2000U);              // covers pairs across surfaces
  EXPECT_GE(stats.level_changes, 1000U);       // and steps between levels (stairs)
}

/// 6 x 6 stepping stones (0.5 m square, 1.1 m apart: gaps of 0.6 m) of seeded
/// random heights 0.1 .. 0.6 m, some on multiples of the resolution, some not; no ground.
world::Scene stepping_stones() {
  world::Scene s;
  s.name = "stones";
  std::mt19937 rng(99U);
  std::uniform_int_distribution<int> level(0, 10);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double h = 0.1 + 0.05 * level(rng) + ((i + j) % 2 == 0 ? 0.0 : 0.017);
      s.boxes.push_back(world::test::make_box("stone_" + std::to_string(i) + "_" + std::to_string(j),
                                              Vector3d(1.1 * i, 1.1 * j, 0.5 * h), Vector3d(0.5, 0.5, h)));
    }
  }
  return s;
}

TEST(AnchorField, GuaranteeOnRandomPairsAcrossGaps) {
  // Every pair here that is on two stones crosses a gap: only the long edges
  // (up to max_hop + sqrt(3) r, up to max_rise + r in height) join them.
  const world::Scene scene = stepping_stones();
  const world::SupportSurfaces surfaces(scene);
  for (const double resolution : {0.1, 0.07}) {
    AnchorFieldOptions o;
    o.resolution = resolution;
    const world::SupportSurface& first = surfaces.surfaces().front();
    const AnchorField f(scene, surfaces, Vector3d(first.centre.x(), first.centre.y(), first.height), o);
    const PairStats stats = check_guarantee(f, surfaces, 5U, 20000);
    EXPECT_EQ(stats.checked, 20000U);
    EXPECT_GE(stats.across, 2000U) << resolution;
    EXPECT_GE(stats.level_changes, 1000U) << resolution;
  }
}

TEST(AnchorField, JoinsStonesAlmostMaxHopApart) {
  // Two stones 0.9002 m apart (x 0 .. 0.4999 and 1.4001 .. 1.9001; cells of
  // 0.1 m from x = -0.1), max_hop 0.95: the facing edges lie just inside their
  // cells, whose centres are 1.0 m apart in x (1.005 m in 3D), so only the
  // sqrt(3) r of slack in the edge length joins the stones.
  world::Scene scene;
  scene.boxes.push_back(world::test::make_box("a", Vector3d(0.24995, 0.25, 0.15), Vector3d(0.4999, 0.5, 0.3)));
  scene.boxes.push_back(world::test::make_box("b", Vector3d(1.6501, 0.25, 0.2), Vector3d(0.5, 0.5, 0.4)));
  const world::SupportSurfaces surfaces(scene);
  AnchorFieldOptions o;
  o.max_hop = 0.95;
  const AnchorField f(scene, surfaces, Vector3d(0.25, 0.25, 0.3), o);
  for (int k = 0; k <= 10; ++k) {
    const Vector3d p(0.4999, 0.025 * k, 0.3);
    const Vector3d q(1.4001, 0.025 * k, 0.4);
    ASSERT_LE((p - q).norm(), o.max_hop);
    EXPECT_LT(f.at(q), kInf) << k;
    EXPECT_LE(f.at(q), f.at(p) + (p - q).norm() + f.quantization() + 1e-9) << k;
  }
}

TEST(AnchorField, NeverBelowTheStraightLineDistance) {
  const Industrial& w = industrial();
  const AnchorField& f = industrial_anchor();
  std::mt19937 rng(7U);
  std::size_t finite = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vector3d p = random_surface_point(w.surfaces, rng);
    const double d = f.at(p);
    if (!(d < kInf)) continue;
    ++finite;
    ASSERT_GE(d, (p - w.goal1).norm() - f.quantization() - 1e-9) << p.transpose();
  }
  EXPECT_GT(finite, 2500U);
  // On platform_a, with the goal: finite, at least the straight line.
  const Vector3d a(12.5, 9.0, 2.4);
  EXPECT_LT(f.at(a), kInf);
  EXPECT_GE(f.at(a), (a - w.goal1).norm() - f.quantization());
  // On the ground, the field has to come down stairs_a: more than the straight line (the
  // geodesic through the top of the flight is about 10.15 m, the straight line 9.64 m).
  const Vector3d ground(13.0, 2.0, 0.0);
  EXPECT_GT(f.at(ground), (ground - w.goal1).norm() + 0.3);
}

TEST(AnchorField, PlatformBOnlyThroughStairsB) {
  const Industrial& w = industrial();
  const Vector3d b(4.0, 11.0, 2.88);
  EXPECT_LT(industrial_anchor().at(b), kInf);
  EXPECT_GT(industrial_anchor().at(b), (b - w.goal1).norm());
  // Without stairs_b, platform_b cannot be reached.
  world::Scene scene = w.scene;
  std::erase_if(scene.staircases, [](const world::Staircase& s) { return s.name == "stairs_b"; });
  ASSERT_EQ(scene.staircases.size(), 1U);
  const world::SupportSurfaces surfaces(scene);
  const AnchorField f(scene, surfaces, w.goal1, {});
  EXPECT_EQ(f.at(b), kInf);
  EXPECT_LT(f.at(Vector3d(13.0, 2.0, 0.0)), kInf);
}

TEST(AnchorField, RaisedPlatformWithoutStairsIsUnreachable) {
  const Vector3d goal(1.0, 1.0, 0.0);
  const Vector3d deck(5.0, 5.0, 1.0);
  {
    const world::Scene scene = deck_scene(false);
    const world::SupportSurfaces surfaces(scene);
    const AnchorField f(scene, surfaces, goal, {});
    EXPECT_EQ(f.at(deck), kInf);
    EXPECT_LT(f.at(Vector3d(9.0, 9.0, 0.0)), kInf);
    EXPECT_LT(f.at(Vector3d(5.0, 5.0, 0.0)), kInf);  // the ground under the deck is a (covered) surface
  }
  {
    const world::Scene scene = deck_scene(true);
    const world::SupportSurfaces surfaces(scene);
    const AnchorField f(scene, surfaces, goal, {});
    EXPECT_LT(f.at(deck), kInf);
    EXPECT_GE(f.at(deck), (deck - goal).norm() - f.quantization());
  }
}

TEST(AnchorField, IgnoresObstaclesBetweenSurfaces) {
  const world::Scene scene = wall_scene(false);
  const world::SupportSurfaces surfaces(scene);
  const Vector3d goal(8.0, 1.0, 0.0);
  const AnchorField f(scene, surfaces, goal, {});
  const Vector3d behind(2.0, 1.0, 0.0);
  EXPECT_LT(f.at(behind), (behind - goal).norm() + 0.5);
  EXPECT_EQ(f.at(Vector3d(2.0, 4.5, 1.0)), kInf);  // the 1 m crate's top
}

TEST(AnchorField, RejectsBadOptionsAndGoals) {
  const Industrial& w = industrial();
  for (const double bad : {0.0, -0.1, std::nan(""), kInf}) {
    AnchorFieldOptions o;
    o.resolution = bad;
    EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, o); }).find("resolution must be finite"),
              std::string::npos);
    o = {};
    o.max_hop = bad;
    EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, o); }).find("max_hop"), std::string::npos);
    o = {};
    o.max_rise = bad;
    EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, o); }).find("max_rise"),
              std::string::npos);
  }
  AnchorFieldOptions fine;
  fine.resolution = 1e-4;
  EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, fine); }).find("too many cells"),
            std::string::npos);
  AnchorFieldOptions far;
  far.max_hop = 500.0;
  EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, far); }).find("neighbour offsets"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { (void)AnchorField(w.scene, w.surfaces, Vector3d(10.0, 7.0, 1.5), {}); }),
            "anchor field: goal (10, 7, 1.5) is not on a support surface of the field");
  EXPECT_NE(error_of([&] { (void)AnchorField(w.scene, w.surfaces, Vector3d(0.0, kInf, 0.0), {}); }).find("finite"),
            std::string::npos);
}

// Issue 15: a 400 m hall's fields ran for minutes past a 1 s --time-limit. Both fields stop at their deadline.
TEST(DistanceFields, StopAtTheirDeadline) {
  const Industrial& w = industrial();
  AnchorFieldOptions ao;
  ao.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  WalkFieldOptions wo;
  wo.deadline = ao.deadline;
  const auto timeout_of = [](const auto& build) {
    try {
      build();
    } catch (const FieldTimeout& e) {
      return std::string(e.what());
    }
    return std::string("<no FieldTimeout>");
  };
  EXPECT_EQ(timeout_of([&] { (void)AnchorField(w.scene, w.surfaces, w.goal1, ao); }),
            "anchor field: not built within the time limit");
  EXPECT_EQ(timeout_of([&] { (void)WalkField(w.scene, w.surfaces, w.goal1, wo); }),
            "walk field: not built within the time limit");
  ao.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);  // a deadline not reached
  // A long build shows its progress (here every check: progress_seconds 0).
  std::vector<std::string> reports;
  ao.progress = [&](const char* field, double seconds) {
    reports.push_back(field);
    EXPECT_GE(seconds, 0.0);
  };
  ao.progress_seconds = 0.0;
  EXPECT_EQ(AnchorField(w.scene, w.surfaces, w.goal1, ao).at(w.goal1), 0.0);
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front(), "anchor field");
}

// ---------------------------------------------------------------------------
// WalkField
// ---------------------------------------------------------------------------

TEST(WalkField, SmallAtTheGoal) {
  const WalkField& f = industrial_walk();
  EXPECT_LT(f.at(industrial().goal1), 2.0 * f.options().resolution);
  EXPECT_GT(f.node_count(), 50000U);
  EXPECT_GT(f.reachable_count(), f.node_count() / 2);
  EXPECT_GE(f.build_seconds(), 0.0);
  EXPECT_EQ(f.at(Vector3d(10.0, 7.0, 1.5)), kInf);  // in the air
  EXPECT_EQ(f.at(Vector3d(std::nan(""), 7.0, 0.0)), kInf);
}

/// The climb of a flight: a point on the floor in front, the treads' centres, a point on the landing.
std::vector<Vector3d> climb_of(const world::Staircase& s) {
  const Vector2d u(std::cos(s.pose.yaw), std::sin(s.pose.yaw));
  const Vector2d o(s.pose.x, s.pose.y);
  std::vector<Vector3d> climb;
  auto add = [&](double along, double z) { climb.emplace_back((o + along * u).x(), (o + along * u).y(), z); };
  add(-0.5 * s.run, s.pose.z);
  for (int i = 1; i <= s.steps; ++i) add((i - 0.5) * s.run, s.pose.z + i * s.rise);
  add(s.length() + 0.5, s.pose.z + s.climb());
  return climb;
}

TEST(WalkField, FallsUpStairsAToTheGoalAndRisesUpStairsBAwayFromIt) {
  const Industrial& w = industrial();
  const WalkField& f = industrial_walk();
  ASSERT_EQ(w.scene.staircases.size(), 2U);
  for (const world::Staircase& s : w.scene.staircases) {
    // stairs_a (rise 0.16: tread tops inside voxels) leads to platform_a and goal1;
    // stairs_b (rise 0.18) leads to platform_b, away from it.
    const bool towards = s.name == "stairs_a";
    const std::vector<Vector3d> climb = climb_of(s);
    for (std::size_t i = 0; i < climb.size(); ++i) {
      const double d = f.at(climb[i]);
      ASSERT_LT(d, kInf) << s.name << ' ' << i;
      EXPECT_GE(d, (climb[i] - w.goal1).norm() - 4.0 * f.options().resolution) << s.name << ' ' << i;
      if (i == 0) continue;
      const double change = towards ? f.at(climb[i - 1]) - d : d - f.at(climb[i - 1]);
      EXPECT_GT(change, 0.0) << s.name << " step " << i;
      EXPECT_LT(change, 1.0) << s.name << " step " << i;
    }
  }
}

TEST(WalkField, PumpRoomNeedsCrawlingButPlatformBIsWalkable) {
  const WalkField& f = industrial_walk();
  EXPECT_EQ(f.at(Vector3d(3.5, 3.0, 0.0)), kInf);    // behind crawl_duct (0.8 m ceiling)
  EXPECT_EQ(f.at(Vector3d(11.0, 1.2, 1.4)), kInf);   // on top of the crate pile
  EXPECT_LT(f.at(Vector3d(4.0, 11.0, 2.88)), kInf);  // platform_b, by stairs_b
  EXPECT_EQ(f.at(Vector3d(9.5, 6.75, 0.0)), kInf);   // under the pipe on the floor
}

TEST(WalkField, GoesAroundAWall) {
  const Vector3d goal(8.0, 1.0, 0.0);
  const Vector3d behind(2.0, 1.0, 0.0);
  const double straight = (behind - goal).norm();
  {
    const world::Scene scene = wall_scene(true);
    const world::SupportSurfaces surfaces(scene);
    const WalkField f(scene, surfaces, goal, {});
    const double d = f.at(behind);
    ASSERT_LT(d, kInf);
    EXPECT_GT(d, 1.4 * straight);  // through the gap at y 4.5..6: about 2 * hypot(3, 3.7)
    EXPECT_LT(d, 2.0 * straight);
    // On the open side of the wall the field is close to the straight line.
    const Vector3d open(7.0, 5.0, 0.0);
    EXPECT_LT(f.at(open), 1.15 * (open - goal).norm());
  }
  {
    const world::Scene scene = wall_scene(false);
    const world::SupportSurfaces surfaces(scene);
    const WalkField f(scene, surfaces, goal, {});
    EXPECT_EQ(f.at(behind), kInf);
    EXPECT_LT(f.at(Vector3d(6.0, 5.0, 0.0)), kInf);
  }
}

TEST(WalkField, CrateTopAndRaisedDeckAreUnreachableByWalking) {
  const Vector3d goal(8.0, 1.0, 0.0);
  {
    const world::Scene scene = wall_scene(true);
    const world::SupportSurfaces surfaces(scene);
    const WalkField f(scene, surfaces, goal, {});
    EXPECT_EQ(f.at(Vector3d(2.0, 4.5, 1.0)), kInf);  // top of the 1 m crate
    EXPECT_LT(f.at(Vector3d(2.0, 3.9, 0.0)), kInf);  // beside it, within the clearance: a nearby node
  }
  const Vector3d deck(5.0, 5.0, 1.0);
  for (const bool stairs : {false, true}) {
    const world::Scene scene = deck_scene(stairs);
    const world::SupportSurfaces surfaces(scene);
    const WalkField f(scene, surfaces, Vector3d(1.0, 1.0, 0.0), {});
    if (stairs) {
      EXPECT_LT(f.at(deck), kInf);
      // The tread tops (0.2, 0.4, ...) lie on voxel faces here; all are nodes and finite.
      for (int i = 1; i <= 4; ++i) EXPECT_LT(f.at(Vector3d(2.8 + (i - 0.5) * 0.3, 5.0, 0.2 * i)), kInf) << i;
    } else {
      EXPECT_EQ(f.at(deck), kInf);
    }
  }
}

// A wall across the hall with one slot; `shelf`: the slot's sides are 0.7 m apart up to 1 m and 0.42 m apart
// above (a shelf on each side), else 0.42 m apart from the floor up.
world::Scene slot_scene(bool shelf) {
  world::Scene s = flat_scene(10.0, 6.0);
  const double low = shelf ? 0.35 : 0.21;  // half the slot's width below 1 m
  s.boxes.push_back(
      world::test::make_box("wall_s", Vector3d(5.0, 0.5 * (3.0 - low), 1.0), Vector3d(0.2, 3.0 - low, 2.0)));
  s.boxes.push_back(
      world::test::make_box("wall_n", Vector3d(5.0, 6.0 - 0.5 * (3.0 - low), 1.0), Vector3d(0.2, 3.0 - low, 2.0)));
  if (shelf) {
    s.boxes.push_back(
        world::test::make_box("shelf_s", Vector3d(5.0, 3.0 - 0.35 + 0.07, 1.5), Vector3d(0.2, 0.14, 1.0)));
    s.boxes.push_back(
        world::test::make_box("shelf_n", Vector3d(5.0, 3.0 + 0.35 - 0.07, 1.5), Vector3d(0.2, 0.14, 1.0)));
  }
  return s;
}

// body_clearance: obstacles between knee_height and headroom within it of a node drop the node. A 0.42 m slot
// passes feet kept 0.15 m from its sides at knee height; a body that reaches 0.25 m beyond a foot does not pass
// it, nor a slot 0.7 m wide at the knees and 0.42 m wide higher up (which the knee band does not see).
TEST(WalkField, BodyClearanceDropsSlotsNarrowerThanTheBody) {
  const Vector3d goal(8.0, 3.0, 0.0);
  const Vector3d behind(2.0, 3.0, 0.0);
  for (const bool shelf : {false, true}) {
    const world::Scene scene = slot_scene(shelf);
    const world::SupportSurfaces surfaces(scene);
    WalkFieldOptions o;
    o.headroom = 1.8;
    EXPECT_LT(WalkField(scene, surfaces, goal, o).at(behind), 6.5) << "shelf " << shelf;  // through the slot
    o.body_clearance = 0.25;
    EXPECT_EQ(WalkField(scene, surfaces, goal, o).at(behind), kInf) << "shelf " << shelf;
    o.body_clearance = 0.05;  // a narrow body passes
    EXPECT_LT(WalkField(scene, surfaces, goal, o).at(behind), 6.5) << "shelf " << shelf;
  }
}

TEST(WalkField, RejectsBadOptionsAndGoals) {
  const world::Scene scene = wall_scene(true);
  const world::SupportSurfaces surfaces(scene);
  const Vector3d goal(8.0, 1.0, 0.0);
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    WalkFieldOptions o;
    o.resolution = bad;
    EXPECT_NE(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }).find("resolution"), std::string::npos);
    o = {};
    o.headroom = bad;
    EXPECT_NE(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }).find("headroom"), std::string::npos);
    o = {};
    o.max_rise = bad;
    EXPECT_NE(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }).find("max_rise"), std::string::npos);
    o = {};
    o.knee_height = bad;
    EXPECT_NE(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }).find("knee_height"), std::string::npos);
  }
  WalkFieldOptions o;
  o.clearance = -0.1;
  EXPECT_NE(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }).find("clearance"), std::string::npos);
  o.clearance = 0.0;  // no clearance is fine
  EXPECT_EQ(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }), "<no error>");
  o.body_clearance = std::nan("");
  EXPECT_EQ(error_of([&] { (void)WalkField(scene, surfaces, goal, o); }),
            "walk field: body_clearance must be finite and >= 0, got nan");
  EXPECT_EQ(error_of([&] { (void)WalkField(scene, surfaces, Vector3d(8.0, 1.0, 1.5), {}); }),
            "walk field: goal (8, 1, 1.5) is not on a support surface of the field");
}

// ---------------------------------------------------------------------------
// Inflation
// ---------------------------------------------------------------------------

/// A point of stairs_a (yaw +y from (13, 4.58)): a along the flight, b to its left (-x).
Vector3d on_stairs_a(double a, double b, double z) { return {13.0 - b, 4.58 + a, z}; }

TEST(StairInflation, OneInTheMiddleAndAwayFromStairs) {
  const StairInflation f(industrial().scene);
  EXPECT_EQ(f.gain(), 4.0);
  ASSERT_EQ(f.regions().size(), 2U);
  for (int i = 1; i <= 14; ++i) EXPECT_EQ(f.factor(on_stairs_a((i - 0.5) * 0.28, 0.0, 0.16 * i)), 1.0) << i;
  EXPECT_EQ(f.factor(on_stairs_a(-0.14, 0.0, 0.0)), 1.0);  // approach strip, middle
  EXPECT_EQ(f.factor(Vector3d(2.0, 6.0, 0.0)), 1.0);       // the hall
  EXPECT_EQ(f.factor(industrial().goal1), 1.0);            // platform_a
  EXPECT_EQ(f.factor(on_stairs_a(1.0, 0.8, 0.0)), 1.0);    // beside the flight (1.4 m wide)
  EXPECT_EQ(f.factor(on_stairs_a(-0.5, 0.4, 0.0)), 1.0);   // before the approach strip
  EXPECT_EQ(f.factor(on_stairs_a(1.4, 0.4, 3.5)), 1.0);    // above the flight's heights
  EXPECT_EQ(f.factor(Vector3d(std::nan(""), 4.0, 0.0)), 1.0);
}

TEST(StairInflation, OnePlusGainAtTheSides) {
  const StairInflation f(industrial().scene);
  // Both flights are 1.4 m wide: u = |b| / 0.7.
  EXPECT_NEAR(f.factor(on_stairs_a(1.4, 0.7, 0.8)), 5.0, 1e-9);
  EXPECT_NEAR(f.factor(on_stairs_a(1.4, -0.7, 0.8)), 5.0, 1e-9);
  EXPECT_NEAR(f.factor(on_stairs_a(-0.1, 0.35, 0.0)), 2.0, 1e-9);             // approach strip, u = 0.5
  EXPECT_NEAR(f.factor(on_stairs_a(14 * 0.28 + 0.2, 0.35, 2.4)), 2.0, 1e-9);  // beyond the last tread
  const StairInflation g(industrial().scene, 2.0);
  EXPECT_NEAR(g.factor(on_stairs_a(1.4, 0.7, 0.8)), 3.0, 1e-9);
  const StairInflation none(industrial().scene, 0.0);
  EXPECT_EQ(none.factor(on_stairs_a(1.4, 0.7, 0.8)), 1.0);
  // stairs_b climbs -x from (10.55, 10): its left side is -y.
  EXPECT_EQ(f.factor(Vector3d(10.55 - 1.0, 10.0, 0.72)), 1.0);
  EXPECT_NEAR(f.factor(Vector3d(10.55 - 1.0, 10.0 - 0.7, 0.72)), 5.0, 1e-9);
}

TEST(StairInflation, MonotoneInTheLateralOffset) {
  const StairInflation f(industrial().scene);
  double previous = 1.0;
  for (int k = 0; k <= 70; ++k) {
    const double b = 0.01 * k;
    const double left = f.factor(on_stairs_a(2.0, b, 1.12));
    const double right = f.factor(on_stairs_a(2.0, -b, 1.12));
    EXPECT_NEAR(left, right, 1e-12) << b;
    EXPECT_NEAR(left, 1.0 + 4.0 * (b / 0.7) * (b / 0.7), 1e-9) << b;
    EXPECT_GE(left, previous) << b;
    if (k > 0) {
      EXPECT_GT(left, 1.0) << b;
    }
    previous = left;
  }
}

TEST(StairInflation, RejectsBadGains) {
  for (const double bad : {-1.0, std::nan(""), kInf}) {
    EXPECT_NE(error_of([&] { (void)StairInflation(industrial().scene, bad); }).find("gain"), std::string::npos);
  }
}

/// A point near ladder_a (foot (16.5, 7.94), facing +y): a along yaw, b to the left (-x).
Vector3d at_ladder_a(double a, double b, double z) { return {16.5 - b, 7.94 + a, z}; }

TEST(LadderPlatformInflation, LinesFeetUpInFrontOfTheLadder) {
  const LadderPlatformInflation f(industrial().scene);
  EXPECT_EQ(f.gain(), 4.0);
  EXPECT_EQ(f.depth(), 1.0);
  ASSERT_EQ(f.regions().size(), 2U);  // in front, and the top landing on platform_a
  EXPECT_EQ(f.factor(at_ladder_a(-0.5, 0.0, 0.0)), 1.0);
  EXPECT_NEAR(f.factor(at_ladder_a(-0.5, 0.3, 0.0)), 5.0, 1e-9);    // u = 1 at the rails
  EXPECT_NEAR(f.factor(at_ladder_a(-0.5, -0.6, 0.0)), 17.0, 1e-9);  // u = 2
  EXPECT_NEAR(f.factor(at_ladder_a(-0.5, 0.75, 0.0)), 17.0, 1e-9);  // clamped at u = 2
  EXPECT_EQ(f.factor(at_ladder_a(-0.5, 0.9, 0.0)), 1.0);            // beyond width + 1 m
  EXPECT_EQ(f.factor(at_ladder_a(-1.2, 0.3, 0.0)), 1.0);            // beyond the depth
  EXPECT_EQ(f.factor(at_ladder_a(-0.5, 0.3, 0.5)), 1.0);            // off the floor band
  double previous = 1.0;
  for (int k = 0; k <= 80; ++k) {
    const double v = f.factor(at_ladder_a(-0.3, 0.01 * k, 0.0));
    EXPECT_GE(v, previous) << k;
    EXPECT_NEAR(v, f.factor(at_ladder_a(-0.3, -0.01 * k, 0.0)), 1e-12) << k;
    previous = v;
  }
  const LadderPlatformInflation deep(industrial().scene, 1.0, 2.0);
  EXPECT_NEAR(deep.factor(at_ladder_a(-1.5, 0.3, 0.0)), 2.0, 1e-9);
}

TEST(LadderPlatformInflation, TopLanding) {
  const LadderPlatformInflation f(industrial().scene);
  // The top rung's axis is 2.4 tan(0.2) ahead of the foot; platform_a starts at y = 8.5.
  const double t = 2.4 * std::tan(0.2);
  EXPECT_EQ(f.factor(at_ladder_a(t + 0.6, 0.0, 2.4)), 1.0);
  EXPECT_NEAR(f.factor(at_ladder_a(t + 0.6, 0.3, 2.4)), 5.0, 1e-9);
  EXPECT_EQ(f.factor(at_ladder_a(t + 0.4 + 1.0 + 0.2, 0.3, 2.4)), 1.0);  // beyond the strip
  EXPECT_EQ(f.factor(industrial().goal1), 1.0);
  // A ladder leading nowhere has no top strip.
  world::Scene scene = flat_scene(10.0, 10.0);
  world::Ladder l;
  l.name = "free";
  l.rungs = 3;
  l.pose.x = 5.0;
  l.pose.y = 5.0;
  scene.ladders.push_back(l);
  const LadderPlatformInflation g(scene);
  EXPECT_EQ(g.regions().size(), 1U);
  EXPECT_NEAR(g.factor(Vector3d(4.5, 5.3, 0.0)), 5.0, 1e-9);  // in front (-x), u = 1
}

TEST(LadderPlatformInflation, RejectsBadArguments) {
  for (const double bad : {-1.0, std::nan(""), kInf}) {
    EXPECT_NE(error_of([&] { (void)LadderPlatformInflation(industrial().scene, bad); }).find("gain"),
              std::string::npos);
  }
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    EXPECT_NE(error_of([&] { (void)LadderPlatformInflation(industrial().scene, 4.0, bad); }).find("depth"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace mrmha::heuristics
