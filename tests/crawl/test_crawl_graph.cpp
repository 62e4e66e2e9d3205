// The crawl graph's constraints (crawl_graph.h): starts, support of the
// contacts, body box, swept volume of a turn, limits, lattice moves and
// costs; the parameter checks; and the consistency of the crawl anchor
// heuristic on sampled edges of both scenes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/crawl/crawl_graph.h"
#include "mrmha/crawl/heuristics.h"
#include "mrmha/crawl/posture.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "crawl/crawl_test_support.h"
#include "humanoid_test_support.h"

namespace mrmha::crawl {
namespace {

using mrmha::crawl::test::kPi;
using mrmha::crawl::test::posture;
using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

CrawlPose pose(double x, double y, double z, double yaw) {
  CrawlPose p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.yaw = yaw;
  return p;
}

/// Ground 6 x 4 m; a thin pole at (2.703, 2.53) beside a robot crawling at
/// (2, 2) facing +x: outside the body box there and after turning 22.5 degrees
/// left, inside it halfway through the turn (the box's front-left corner is at
/// (0.804, 0.399) in the COM frame).
world::Scene pole_scene() {
  world::Scene s;
  world::Ground g;
  g.min = Eigen::Vector2d(0.0, 0.0);
  g.max = Eigen::Vector2d(6.0, 4.0);
  s.ground = g;
  world::Obstacle pole;
  pole.name = "pole";
  pole.size = Eigen::Vector3d(0.02, 0.02, 0.6);
  pole.pose.x = 2.703;
  pole.pose.y = 2.53;
  pole.pose.z = 0.3;
  s.obstacles.push_back(pole);
  return s;
}

TEST(CrawlGraph, StartsSupportAndBodyBox) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), posture());
  // In front of crawl_duct, facing it (-y): valid, snapped to the lattice.
  const CrawlStartResult ok = g.add_start(3.51, 5.49, 0.0, -kPi / 2.0 + 0.01);
  ASSERT_EQ(ok.status, CrawlStartStatus::Ok) << ok.message;
  EXPECT_NEAR(ok.state.pose.x, 3.5, 1e-12);
  EXPECT_NEAR(ok.state.pose.y, 5.5, 1e-12);
  EXPECT_NEAR(ok.state.pose.yaw, -kPi / 2.0, 1e-12);
  EXPECT_EQ(ok.state.pose.z, 0.0);
  EXPECT_EQ(g.surfaces().surfaces().at(ok.state.surface).name, "ground");
  EXPECT_EQ(g.state_count(), 1U);
  EXPECT_TRUE(g.is_valid_state(ok.id));
  EXPECT_EQ(g.describe(ok.id), "COM (3.500, 5.500, 0.000) yaw -1.571 on ground");
  EXPECT_EQ(g.representation_name(0), "crawl");
  EXPECT_TRUE(g.costly_edges());
  EXPECT_EQ(g.candidate_count(ok.id), 9U);
  EXPECT_EQ(g.min_edge_cost(), 0.1);
  // Inside the duct but across it: the body box hits its walls.
  const CrawlStartResult across = g.add_start(3.5, 4.5, 0.0, 0.0);
  EXPECT_EQ(across.status, CrawlStartStatus::InCollision) << across.message;
  // Inside crate_1 (the hands and knees are on the crate's footprint, the ground under it is not free).
  const CrawlStartResult crate = g.add_start(9.0, 2.0, 0.0, 0.3);
  EXPECT_NE(crate.status, CrawlStartStatus::Ok);
  // Hands over the edge of the floor (the ground ends at x = 0).
  const CrawlStartResult edge = g.add_start(0.1, 6.0, 0.0, kPi);
  EXPECT_EQ(edge.status, CrawlStartStatus::Unsupported) << edge.message;
  EXPECT_NE(edge.message.find("no support surface"), std::string::npos) << edge.message;
  EXPECT_EQ(g.state_count(), 1U);

  auto ctx = g.world().collision().make_context();
  EXPECT_EQ(g.check_pose(pose(3.5, 5.5, 0.0, -kPi / 2.0), *ctx), CrawlCheck::Ok);
  EXPECT_EQ(g.check_pose(pose(3.5, 4.5, 0.0, -kPi / 2.0), *ctx), CrawlCheck::Ok);  // in the duct, along it
  // Across it: the left knee and the right hand are on the duct's walls' footprint.
  EXPECT_EQ(g.check_pose(pose(3.5, 4.5, 0.0, 0.0), *ctx), CrawlCheck::Unsupported);
  EXPECT_EQ(g.check_pose(pose(3.5, 5.5, 0.05, -kPi / 2.0), *ctx), CrawlCheck::Unsupported);  // no surface at 5 cm
  // 0.12 m off the duct's axis the hands are still inside, the body box reaches a wall (0.5 - 0.12 < 0.399).
  EXPECT_EQ(g.check_pose(pose(3.62, 4.5, 0.0, -kPi / 2.0), *ctx), CrawlCheck::BodyCollision);
  EXPECT_EQ(g.check_pose(pose(3.72, 4.5, 0.0, -kPi / 2.0), *ctx), CrawlCheck::Unsupported);  // a hand on the wall
  EXPECT_EQ(g.check_pose(pose(3.55, 4.5, 0.0, -kPi / 2.0), *ctx), CrawlCheck::Ok);
  // The pallet's top (0.15 m) holds the contacts only when all four are on it.
  const auto mixed = g.support(pose(14.9, 5.5, 0.0, 0.0), -0.1, 0.3);
  CrawlCheck why = CrawlCheck::Ok;
  (void)g.support(pose(14.9, 5.5, 0.0, 0.0), -0.1, 0.3, &why);
  EXPECT_FALSE(mixed);
  EXPECT_EQ(why, CrawlCheck::MixedSupport);
}

TEST(CrawlGraph, MovesLimitsSweepAndCosts) {
  const world::Scene scene = pole_scene();
  const world::World world(scene);
  CrawlGraph g(world, atlas(), posture());
  auto ctx = g.world().collision().make_context();
  const CrawlPose a = pose(2.0, 2.0, 0.0, 0.0);
  const CrawlPose turned = pose(2.0, 2.0, 0.0, kPi / 8.0);
  EXPECT_EQ(g.check_pose(a, *ctx), CrawlCheck::Ok);
  EXPECT_EQ(g.check_pose(turned, *ctx), CrawlCheck::Ok);
  // Both ends clear, the turn between them sweeps the pole.
  EXPECT_EQ(g.check_move(a, turned, *ctx), CrawlCheck::SweepCollision);
  EXPECT_EQ(g.check_move(a, pose(2.0, 2.0, 0.0, -kPi / 8.0), *ctx), CrawlCheck::Ok);  // turning right: away
  EXPECT_EQ(g.check_move(a, pose(2.2, 2.0, 0.0, 0.0), *ctx), CrawlCheck::Ok);
  EXPECT_EQ(g.check_move(a, pose(2.3, 2.0, 0.0, 0.0), *ctx), CrawlCheck::TooFar);
  EXPECT_EQ(g.check_move(a, pose(2.0, 2.0, 0.0, -kPi / 4.0), *ctx), CrawlCheck::TooMuchTurn);
  EXPECT_EQ(g.check_move(a, pose(2.0, 1.8, 0.0, 0.0), *ctx), CrawlCheck::Ok);
  EXPECT_EQ(g.check_move(a, pose(2.0, 1.9, 0.1, 0.0), *ctx), CrawlCheck::TooHigh);
  // A sideways move into the pole.
  EXPECT_EQ(g.check_move(a, pose(2.0, 2.2, 0.0, 0.0), *ctx), CrawlCheck::BodyCollision);
  // Costs: move + distance + turn * |dtheta|.
  EXPECT_NEAR(g.move_cost(a, pose(2.2, 2.0, 0.0, 0.0)), 0.1 + 0.2, 1e-12);
  EXPECT_NEAR(g.move_cost(a, turned), 0.1 + 0.3 * kPi / 8.0, 1e-12);

  // Successors from (2, 2) facing +x: the turn left is refused (sweep), the
  // other eight primitives are moves on the lattice, and candidate k == successor k.
  const CrawlStartResult s = g.add_start(2.0, 2.0, 0.0, 0.0);
  ASSERT_EQ(s.status, CrawlStartStatus::Ok);
  auto gctx = g.make_context();
  std::vector<Edge> succ;
  g.successors(s.id, *gctx, succ);
  std::vector<Edge> by_candidate;
  for (std::size_t k = 0; k < g.candidate_count(s.id); ++k) {
    Edge e;
    if (g.evaluate_candidate(s.id, k, *gctx, e)) by_candidate.push_back(e);
  }
  ASSERT_EQ(succ.size(), by_candidate.size());
  for (std::size_t i = 0; i < succ.size(); ++i) {
    EXPECT_EQ(succ[i].to, by_candidate[i].to);
    EXPECT_EQ(succ[i].cost, by_candidate[i].cost);
  }
  EXPECT_EQ(succ.size(), 7U);  // the pole blocks the left turns, in place and with the forward move
  std::set<std::string> seen;
  for (const Edge& e : succ) {
    const CrawlState t = g.state(e.to);
    EXPECT_EQ(g.check_move(a, t.pose, *ctx), CrawlCheck::Ok);
    EXPECT_NEAR(e.cost, g.move_cost(a, t.pose), 1e-12);
    EXPECT_GE(e.cost, g.min_edge_cost());
    EXPECT_NEAR(t.pose.x / 0.05, std::round(t.pose.x / 0.05), 1e-9);
    seen.insert(g.describe(e.to));
  }
  EXPECT_EQ(seen.size(), succ.size());
  EXPECT_TRUE(seen.count("COM (2.200, 2.000, 0.000) yaw 0.000 on ground"));
  EXPECT_TRUE(seen.count("COM (2.000, 2.000, 0.000) yaw -0.393 on ground"));
  EXPECT_FALSE(seen.count("COM (2.000, 2.000, 0.000) yaw 0.393 on ground"));
  // At a heading off the axes the forward move is snapped: 0.1 m at 22.5 degrees -> (0.1, 0.05).
  const CrawlStartResult d = g.add_start(2.0, 1.0, 0.0, kPi / 8.0);
  ASSERT_EQ(d.status, CrawlStartStatus::Ok);
  Edge e;
  ASSERT_TRUE(g.evaluate_candidate(d.id, 0, *gctx, e));
  EXPECT_EQ(g.describe(e.to), "COM (2.100, 1.050, 0.000) yaw 0.393 on ground");
  EXPECT_NEAR(e.cost, 0.1 + std::hypot(0.1, 0.05), 1e-12);
  // moves(): costs and the crawl controller's flag.
  const std::vector<CrawlMove> m = g.moves({d.id, e.to});
  ASSERT_EQ(m.size(), 1U);
  EXPECT_TRUE(m[0].controller_executable);
  EXPECT_EQ(m[0].cost, e.cost);
  g.clear_states();
  EXPECT_EQ(g.state_count(), 0U);
  EXPECT_FALSE(g.is_valid_state(d.id));
}

// Issue 17: the body box and swept volumes on the World's distance field (the default: the field clears what it
// can, FCL decides the rest) give exactly the FCL boxes' answers, on seeded random poses and moves over
// industrial.yaml's ground (its duct and crates).
TEST(CrawlGraph, FieldChecksGiveFclsAnswers) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  CrawlParams fcl_params;
  fcl_params.volume_checks = world::VolumeChecks::Fcl;
  const CrawlGraph fcl(world, atlas(), posture(), fcl_params);
  const CrawlGraph field(world, atlas(), posture());
  EXPECT_EQ(field.params().volume_checks, world::VolumeChecks::Field);
  EXPECT_TRUE(world.has_field());
  auto ctx = world.collision().make_context();
  const Eigen::AlignedBox3d b = world.collision().bounds();
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  int fcl_ok = 0;
  int rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    CrawlPose a = pose(b.min().x() + u(rng) * b.sizes().x(), b.min().y() + u(rng) * b.sizes().y(), 0.0,
                       2.0 * kPi * (u(rng) - 0.5));
    const auto hit = fcl.support(a, -0.1, 0.1);
    if (!hit) continue;
    a.z = hit->height;
    CrawlPose c = pose(a.x + 0.3 * (u(rng) - 0.5), a.y + 0.3 * (u(rng) - 0.5), a.z, a.yaw + 0.8 * (u(rng) - 0.5));
    const auto chit = fcl.support(c, a.z - 0.02, a.z + 0.02);
    if (!chit) continue;
    c.z = chit->height;
    for (int k = 0; k < 2; ++k) {
      const CrawlCheck x = k == 0 ? fcl.check_pose(a, *ctx) : fcl.check_move(a, c, *ctx);
      const CrawlCheck y = k == 0 ? field.check_pose(a, *ctx) : field.check_move(a, c, *ctx);
      ++checked;
      EXPECT_EQ(x, y) << a.x << ", " << a.y << ", " << a.yaw << " -> " << c.x << ", " << c.y;
      if (x == CrawlCheck::Ok) {
        ++fcl_ok;
        if (y != CrawlCheck::Ok) ++rejected;
      }
    }
  }
  std::printf(
      "[ field    ] industrial.yaml crawl: %d poses and moves, %d accepted by FCL, %d of them rejected by the "
      "field (%.2f%%)\n",
      checked, fcl_ok, rejected, 100.0 * rejected / std::max(1, fcl_ok));
  EXPECT_GT(fcl_ok, checked / 10);
  EXPECT_GT(checked - fcl_ok, checked / 20);
  EXPECT_EQ(rejected, 0);
}

TEST(CrawlGraph, ParametersAreChecked) {
  const world::Scene scene = pole_scene();
  const world::World world(scene);
  CrawlParams odd;
  odd.primitives.push_back({0.0, 0.0, 0.3});  // not a whole number of headings
  try {
    CrawlGraph g(world, atlas(), posture(), odd);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("primitive 9 (0, 0, 0.3): dtheta is not a whole number of headings"),
              std::string::npos)
        << e.what();
  }
  CrawlParams far;
  far.primitives.push_back({0.3, 0.0, 0.0});
  EXPECT_THROW(CrawlGraph(world, atlas(), posture(), far), std::invalid_argument);
  CrawlParams free;
  free.costs.move = 0.0;
  EXPECT_THROW(CrawlGraph(world, atlas(), posture(), free), std::invalid_argument);
  CrawlParams still;
  still.primitives = {{0.01, 0.0, 0.0}};
  EXPECT_THROW(CrawlGraph(world, atlas(), posture(), still), std::invalid_argument);
}

/// Random valid states of a scene, from random poses in the rectangle.
std::vector<StateId> sample_states(CrawlGraph& g, std::mt19937_64& rng, const Eigen::Vector2d& lo,
                                   const Eigen::Vector2d& hi, std::size_t count) {
  std::uniform_real_distribution<double> ux(lo.x(), hi.x());
  std::uniform_real_distribution<double> uy(lo.y(), hi.y());
  std::uniform_real_distribution<double> uyaw(-kPi, kPi);
  std::vector<StateId> out;
  for (int tries = 0; out.size() < count && tries < 100000; ++tries) {
    const CrawlStartResult r = g.add_start(ux(rng), uy(rng), 0.0, uyaw(rng));
    if (r.status == CrawlStartStatus::Ok) out.push_back(r.id);
  }
  return out;
}

TEST(CrawlHeuristics, AnchorIsConsistentOnSampledEdgesAndZeroAtTheGoal) {
  for (const char* file : {"industrial.yaml", "crawl_only.yaml"}) {
    const world::Scene scene = world::load_scene(kScenes / file);
    const world::World world(scene);
    CrawlGraph g(world, atlas(), posture());
    CrawlGoal goal;
    goal.point =
        std::string(file) == "industrial.yaml" ? Eigen::Vector3d(3.5, 3.0, 0.0) : Eigen::Vector3d(6.5, 2.5, 0.0);
    const CrawlGoalFields fields = make_crawl_goal_fields(g, goal);
    const CrawlHeuristic anchor(g, fields, CrawlHeuristicKind::Anchor);
    const CrawlHeuristic dijkstra(g, fields, CrawlHeuristicKind::Dijkstra);
    EXPECT_TRUE(anchor.consistent());
    EXPECT_TRUE(anchor.admissible());
    EXPECT_FALSE(dijkstra.admissible());
    EXPECT_EQ(anchor.name(), "crawl_anchor");
    EXPECT_EQ(dijkstra.name(), "crawl_dijkstra");
    std::mt19937_64 rng(42);
    const Eigen::Vector2d lo = scene.ground->min + Eigen::Vector2d(0.5, 0.5);
    const Eigen::Vector2d hi = scene.ground->max - Eigen::Vector2d(0.5, 0.5);
    const std::vector<StateId> states = sample_states(g, rng, lo, hi, 400);
    ASSERT_GE(states.size(), 300U) << file;
    auto ctx = g.make_context();
    std::size_t edges = 0;
    std::size_t finite = 0;
    for (const StateId s : states) {
      std::vector<Edge> succ;
      g.successors(s, *ctx, succ);
      const double hs = anchor.evaluate(s);
      if (std::isfinite(dijkstra.evaluate(s))) ++finite;
      const CrawlPose ps = g.state(s).pose;
      for (const Edge& e : succ) {
        const double ht = anchor.evaluate(e.to);
        EXPECT_LE(hs, e.cost + ht + 1e-12) << g.describe(s) << " -> " << g.describe(e.to);
        // The proof's stronger step: h changes by at most the distance travelled (1-Lipschitz).
        const double travelled = (g.state(e.to).pose.position() - ps.position()).norm();
        EXPECT_LE(std::abs(hs - ht), travelled + 1e-12) << g.describe(s) << " -> " << g.describe(e.to);
        ++edges;
      }
    }
    EXPECT_GE(edges, 2000U) << file;
    EXPECT_GE(finite, states.size() / 2) << file;
    // Zero at every pose within the goal's tolerances, positive outside.
    EXPECT_EQ(anchor.evaluate(pose(goal.point.x() + 0.25, goal.point.y(), 0.0, 0.0)), 0.0);
    EXPECT_EQ(anchor.evaluate(pose(goal.point.x() + 0.1, goal.point.y() - 0.2, 0.0, 1.0)), 0.0);
    EXPECT_GT(anchor.evaluate(pose(goal.point.x() + 0.5, goal.point.y(), 0.0, 0.0)), 0.2);
    EXPECT_LT(dijkstra.evaluate(pose(goal.point.x(), goal.point.y(), 0.0, 0.0)), 0.1);
  }
}

// The route fields of `mrmha plan` build one per passage portal: it honours --time-limit (issue 15, point 3).
TEST(CrawlHeuristics, GoalFieldsStopAtTheirDeadline) {
  const world::Scene scene = world::load_scene(kScenes / "crawl_only.yaml");
  const world::World world(scene);
  CrawlGraph g(world, atlas(), posture());
  CrawlGoal goal;
  goal.point = Eigen::Vector3d(6.5, 2.5, 0.0);
  CrawlFieldOptions o;
  o.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  try {
    (void)make_crawl_goal_fields(g, goal, o);
    ADD_FAILURE() << "no FieldTimeout";
  } catch (const heuristics::FieldTimeout& e) {
    EXPECT_STREQ(e.what(), "walk field: not built within the time limit");
  }
  o.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  EXPECT_EQ(make_crawl_goal_fields(g, goal, o).walk->reachable_count(),
            make_crawl_goal_fields(g, goal).walk->reachable_count());
}

}  // namespace
}  // namespace mrmha::crawl
