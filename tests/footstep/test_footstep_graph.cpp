// The footstep set format, the footstep graph's constraints Q, and the
// consistency of the bipedal anchor heuristic on sampled edges.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/engine/input_error.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/heuristics.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "footstep_test_support.h"
#include "humanoid_test_support.h"
#include "sanitizer_test_support.h"

namespace mrmha::footstep {
namespace {

using mrmha::test::atlas;
using mrmha::test::kRobots;
using mrmha::test::kScenes;

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_footstep_set(yaml, "f.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FootstepSet, DefaultSetIsDerivedFromTheLegAndRoundTrips) {
  const FootstepSet set = default_footstep_set(atlas());
  EXPECT_GE(set.steps.size(), 10U);
  EXPECT_GT(set.limits.max_length, 0.25);
  EXPECT_LT(set.limits.max_length, 0.6);
  EXPECT_GT(set.limits.max_step_up, 0.15);  // the default scenes' risers are 0.15-0.18 m
  EXPECT_GE(set.limits.min_width, 0.13);    // wider than the sole: the feet never overlap
  const FootstepSet back = parse_footstep_set(to_yaml(set), "x.yaml");
  ASSERT_EQ(back.steps.size(), set.steps.size());
  for (std::size_t i = 0; i < set.steps.size(); ++i) {
    EXPECT_EQ(back.steps[i].dx, set.steps[i].dx);
    EXPECT_EQ(back.steps[i].dy, set.steps[i].dy);
    EXPECT_EQ(back.steps[i].dtheta, set.steps[i].dtheta);
  }
  EXPECT_EQ(back.limits.max_width, set.limits.max_width);
  EXPECT_EQ(back.costs.step, set.costs.step);
}

TEST(FootstepSet, ShippedFileEqualsTheDerivedDefault) {
  const FootstepSet file = load_footstep_set(kRobots / "atlas_v3_footsteps.yaml");
  const FootstepSet derived = default_footstep_set(atlas());
  EXPECT_EQ(to_yaml(file), to_yaml(derived)) << "regenerate robots/atlas_v3_footsteps.yaml (docs/footsteps.md)";
}

TEST(FootstepSet, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\nlimit: {}\n"),
            "f.yaml:2: footstep set: unknown key 'limit' (allowed: name, steps, limits, costs, snap, swing)");
  EXPECT_EQ(error_of("steps:\n  - [0.1, 0.2, 0]\n  - [0.9, 0.2, 0]\n"),
            "f.yaml:3: steps[1] [0.9, 0.2, 0]: |dx| exceeds limits.max_length 0.4");
  EXPECT_EQ(error_of("steps:\n  - [0.1, x, 0]\n"), "f.yaml:2: step [dx, dy, dtheta] must be a number, not 'x'");
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\ncosts: {step: 0}\n"),
            "f.yaml:2: costs.step must be > 0 (the search needs a positive lower bound on step costs)");
  EXPECT_EQ(error_of("name: x\n"), "f.yaml:1: footstep set: 'steps' is missing");
  EXPECT_EQ(error_of(""), "f.yaml:0: empty footstep set file");
  try {
    (void)load_footstep_set("/nonexistent/steps.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/steps.yaml:0: footstep set not found");
  }
}

struct World {
  world::Scene scene;
  std::unique_ptr<FootstepPlanner> planner;
};

World make(const std::string& file) {
  World w;
  w.scene = world::load_scene(kScenes / file);
  w.planner = std::make_unique<FootstepPlanner>(w.scene, atlas(), default_footstep_set(atlas()));
  return w;
}

TEST(FootstepGraph, StartsAreClassified) {
  World w = make("stairs.yaml");
  FootstepGraph& g = w.planner->graph();
  const StartResult ok = g.add_start(1.0, 2.5, 0.0, 0.0);
  EXPECT_EQ(ok.status, StartStatus::Ok) << ok.message;
  EXPECT_NEAR(ok.state.left.y - ok.state.right.y, g.volumes().nominal_width, 0.02);
  const StartResult crate = g.add_start(2.0, 1.2, 0.0, 0.0);  // inside the crate
  EXPECT_EQ(crate.status, StartStatus::InCollision) << crate.message;
  const StartResult off = g.add_start(-3.0, 2.5, 0.0, 0.0);
  EXPECT_EQ(off.status, StartStatus::Unsupported) << off.message;
}

// Beside a wall the weight shift onto the wall-side sole puts the body into the wall: such a stance has no step
// of its left foot (bench_industrial's seed-1 start 7 was one, a proven no_solution after one expansion, before
// the sway was checked on the body's parts); add_start_movable lets the right foot move first.
TEST(FootstepGraph, AStartBesideAWallMovesTheFootThatCanMove) {
  World w = make("industrial.yaml");
  FootstepGraph& g = w.planner->graph();
  // 0.47 m north of room_wall_north_1 (its face at y 4.65), facing east along it: the sway onto the right
  // (wall-side) sole puts the right arm into the wall, onto the left sole it does not.
  const StartResult left = g.add_start(1.4, 5.12, 0.0, 0.0, Foot::Left);
  ASSERT_EQ(left.status, StartStatus::Ok) << left.message;
  EXPECT_FALSE(g.has_step(left.id));
  const StartResult movable = g.add_start_movable(1.4, 5.12, 0.0, 0.0);
  ASSERT_EQ(movable.status, StartStatus::Ok) << movable.message;
  EXPECT_EQ(movable.state.next, Foot::Right);
  EXPECT_TRUE(g.has_step(movable.id));
  // In the open the left foot moves first, as add_start's default.
  const StartResult open = g.add_start_movable(10.0, 3.0, 0.0, 0.928634);
  ASSERT_EQ(open.status, StartStatus::Ok) << open.message;
  EXPECT_EQ(open.state.next, Foot::Left);
}

// The sway onto a sole is checked on the body's parts (a box per capsule above the knees), not on the one body box
// that also holds the room between the forearms and the shoulders: 0.6 m from the cabinet's corner, facing it
// (start 212 of `bench_industrial --starts 220 --seed 1`), the box swayed onto either sole hits the cabinet and
// the start was a proven no_solution after 7 expansions; the parts leave it a step.
TEST(FootstepGraph, TheSwayIsCheckedOnTheBodysParts) {
  World w = make("industrial.yaml");
  FootstepGraph& g = w.planner->graph();
  const BodyVolumes& v = g.volumes();
  ASSERT_GE(v.body_parts.size(), 8U);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = -lo;
  for (const BodyVolumes::Part& p : v.body_parts) {
    EXPECT_TRUE((p.min.array() >= v.body_min.array() - 1e-12).all() &&
                (p.max.array() <= v.body_max.array() + 1e-12).all());
    EXPECT_TRUE((p.min.array() < p.max.array()).all());
    lo = lo.cwiseMin(p.min);
    hi = hi.cwiseMax(p.max);
  }
  // The box is the parts' bounds (so their union holds what the box holds of the body).
  EXPECT_LT((lo - v.body_min).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((hi - v.body_max).cwiseAbs().maxCoeff(), 1e-9);
  const StartResult r = g.add_start_movable(18.697134, 5.484149, 0.0, 0.946711);
  ASSERT_EQ(r.status, StartStatus::Ok) << r.message;
  EXPECT_TRUE(g.has_step(r.id));
}

// The foot box: a sole flush against the side of industrial.yaml's pallet (its face at x 16.1; the right sole
// 0.13 m wide, centred at 16.165) has its foot mesh in the pallet (the validator refused such a plan of a threads-2
// run: "foot link 'r_foot' intersects box 'pallet'"); the leg column, 5 mm narrower than the sole, missed it.
TEST(FootstepGraph, AFootFlushAgainstAStepsSideIsRefused) {
  World w = make("industrial.yaml");
  FootstepGraph& g = w.planner->graph();
  auto ctx = g.world().collision().make_context();
  const auto at = footstep::test::pose;
  const double up = 1.5707963267948966;
  EXPECT_GT(g.volumes().foot_top, 0.05);
  EXPECT_EQ(g.check_stance(at(15.745, 5.665, 0.15, up), at(16.165, 5.665, 0.0, up), *ctx), StepCheck::LegCollision);
  EXPECT_EQ(g.check_stance(at(15.745, 5.665, 0.15, up), at(16.175, 5.665, 0.0, up), *ctx), StepCheck::Ok);
}

TEST(FootstepGraph, StrideWithTheRiseAndSolesAcrossATreadAreRefused) {
  // scenes/stairs.yaml: the first riser at x = 4 (tread 1 x 4.0 .. 4.28, 0.15 high, climbing +x).
  World w = make("stairs.yaml");
  FootstepGraph& g = w.planner->graph();
  auto wctx = g.world().collision().make_context();
  const auto at = footstep::test::pose;
  const double h = 0.5 * g.volumes().nominal_width;
  const FootPose onto = at(4.14, 2.5 + h, 0.15, 0.0);
  // The right foot stands 0.40 behind: |dx| 0.40 < max_length 0.41, the stride sqrt(0.40^2 + 0.15^2) 0.427 is not.
  EXPECT_EQ(g.check_step(at(3.74, 2.5 - h, 0.0, 0.0), Foot::Left, at(3.74, 2.5 + h, 0.0, 0.0), onto, *wctx),
            StepCheck::TooLong);
  EXPECT_EQ(g.check_step(at(3.80, 2.5 - h, 0.0, 0.0), Foot::Left, at(3.80, 2.5 + h, 0.0, 0.0), onto, *wctx),
            StepCheck::Ok);
  // On flat ground 0.40 ahead is still a step.
  EXPECT_EQ(g.check_step(at(1.0, 2.5 - h, 0.0, 0.0), Foot::Left, at(1.0, 2.5 + h, 0.0, 0.0),
                         at(1.40, 2.5 + h, 0.0, 0.0), *wctx),
            StepCheck::Ok);
  // Headings on tread 1 (the flight climbs +x): up or down it within max_rotation 0.45, not across.
  const auto tread1 = g.surfaces().support_at(Eigen::Vector2d(4.14, 2.5), 0.1, 0.2);
  ASSERT_TRUE(tread1.has_value());
  for (const double yaw : {0.0, 0.4, -0.4, 3.14159, 3.14159 - 0.4, -3.14159 + 0.4})
    EXPECT_FALSE(g.askew_on_tread(at(4.14, 2.5, 0.15, yaw), tread1->surface)) << yaw;
  for (const double yaw : {0.5, -0.5, 1.2, -1.2, 1.5708, 3.14159 - 0.5})
    EXPECT_TRUE(g.askew_on_tread(at(4.14, 2.5, 0.15, yaw), tread1->surface)) << yaw;
  // The ground is no tread.
  const auto ground = g.surfaces().support_at(Eigen::Vector2d(1.0, 2.5), -0.05, 0.05);
  ASSERT_TRUE(ground.has_value());
  EXPECT_FALSE(g.askew_on_tread(at(1.0, 2.5, 0.0, 1.2), ground->surface));
  EXPECT_STREQ(to_string(StepCheck::Askew), "sole on a stair tread turned away from the flight");
}

/// States reached by seeded random walks from valid starts in the start region.
std::vector<StateId> sample_states(FootstepGraph& g, const world::Scene& scene, std::size_t starts, std::size_t walk,
                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(scene.start->min.x(), scene.start->max.x());
  std::uniform_real_distribution<double> uy(scene.start->min.y(), scene.start->max.y());
  std::uniform_real_distribution<double> uyaw(-3.14159, 3.14159);
  auto ctx = g.make_context();
  std::vector<StateId> out;
  std::vector<Edge> succ;
  for (std::size_t i = 0; i < starts; ++i) {
    const StartResult r = g.add_start(ux(rng), uy(rng), scene.start->z, uyaw(rng));
    if (r.status != StartStatus::Ok) continue;
    StateId s = r.id;
    for (std::size_t k = 0; k < walk; ++k) {
      out.push_back(s);
      succ.clear();
      g.successors(s, *ctx, succ);
      if (succ.empty()) break;
      s = succ[std::uniform_int_distribution<std::size_t>(0, succ.size() - 1)(rng)].to;
    }
  }
  return out;
}

void expect_anchor_consistent(const std::string& scene_file, const std::string& goal, std::size_t starts,
                              std::size_t walk) {
  World w = make(scene_file);
  FootstepGraph& g = w.planner->graph();
  const GoalFields& f = w.planner->fields(goal);
  const FootHeuristic h(g, f, FootHeuristicKind::Anchor);
  ASSERT_TRUE(h.consistent());
  const std::vector<StateId> states = sample_states(g, w.scene, starts, walk, 7);
  ASSERT_GT(states.size(), starts * walk / 4);
  auto ctx = g.make_context();
  std::vector<Edge> succ;
  std::size_t edges = 0;
  std::size_t finite = 0;
  for (const StateId s : states) {
    succ.clear();
    g.successors(s, *ctx, succ);
    const double hs = h.evaluate(s);
    if (std::isfinite(hs)) ++finite;
    for (const Edge& e : succ) {
      const double ht = h.evaluate(e.to);
      ASSERT_LE(hs, e.cost + ht + 1e-9) << g.describe(s) << " -> " << g.describe(e.to) << " cost " << e.cost;
      ASSERT_GE(e.cost, g.min_edge_cost());
      ++edges;
    }
  }
  EXPECT_GT(edges, states.size());
  EXPECT_EQ(finite, states.size()) << "every sampled ground state can reach the goal";
  // h(goal) = 0: at the goal pose itself.
  const world::Goal& gg = *w.scene.find_goal(goal);
  const StartResult at = g.add_start(gg.pose.x, gg.pose.y, gg.pose.z, gg.pose.yaw);
  ASSERT_EQ(at.status, StartStatus::Ok) << at.message;
  EXPECT_TRUE(w.planner->at_goal(at.state, gg));
  EXPECT_EQ(h.evaluate(at.id), 0.0);
}

// Issue 17: the volumes on the World's distance field (VolumeChecks::Field, the default: the field clears what
// it can, FCL decides the rest) give exactly the FCL boxes' answers (VolumeChecks::Fcl) on every candidate of
// states sampled by random walks on industrial.yaml: never accepted where FCL rejects, never rejected where
// FCL accepts (a field-only check rejected 0.35 % of the FCL edges and boxed some starts in).
TEST(FootstepGraph, FieldChecksGiveFclsAnswers) {
  const world::Scene scene = world::load_scene(kScenes / "industrial.yaml");
  const world::World world(scene);
  FootstepParams fcl_params;
  fcl_params.volume_checks = VolumeChecks::Fcl;
  FootstepGraph fcl(world, atlas(), footstep::test::steps(), fcl_params);
  EXPECT_FALSE(world.has_field());
  const FootstepGraph field(world, atlas(), footstep::test::steps());  // the default: Field
  EXPECT_EQ(field.params().volume_checks, VolumeChecks::Field);
  ASSERT_TRUE(world.has_field());
  const FootstepGraph again(world, atlas(), footstep::test::steps());
  EXPECT_EQ(&world.field(), &world.field());  // one field per World, shared by every graph
  // A third of the walks under a sanitizer (CI time).
  const std::vector<StateId> states = sample_states(fcl, scene, mrmha::test::kSanitized ? 7 : 20, 40, 11);
  ASSERT_GT(states.size(), mrmha::test::kSanitized ? 70U : 200U);
  auto ctx = world.collision().make_context();
  const double res = fcl.params().resolution;
  const double hstep = 2.0 * 3.141592653589793 / fcl.params().headings;
  std::size_t checked = 0;
  std::size_t fcl_ok = 0;
  std::size_t rejected = 0;
  for (const StateId id : states) {
    const FootstepState st = fcl.state(id);
    const Foot moving = st.next;
    const FootPose& stance = st.foot(other(moving));
    const double side = moving == Foot::Left ? 1.0 : -1.0;
    for (const StepPrimitive& p : fcl.footsteps().steps) {
      const double c = std::cos(stance.yaw);
      const double sn = std::sin(stance.yaw);
      FootPose to;
      to.x = res * std::round((stance.x + c * p.dx - sn * side * p.dy) / res);
      to.y = res * std::round((stance.y + sn * p.dx + c * side * p.dy) / res);
      to.yaw = wrap_angle(hstep * std::round(wrap_angle(stance.yaw + side * p.dtheta) / hstep));
      const auto hit = fcl.surfaces().support(sole_in_world(to, fcl.volumes().sole), stance.z - 0.25, stance.z + 0.25);
      if (!hit) continue;
      to.z = hit->height;
      const StepCheck a = fcl.check_step(stance, moving, st.foot(moving), to, *ctx);
      const StepCheck b = field.check_step(stance, moving, st.foot(moving), to, *ctx);
      ++checked;
      EXPECT_EQ(a, b) << fcl.describe(id) << " -> " << to.x << ", " << to.y;
      if (a == StepCheck::Ok) {
        ++fcl_ok;
        if (b != StepCheck::Ok) ++rejected;
      }
    }
  }
  std::printf(
      "[ field    ] industrial.yaml: %zu steps checked, %zu accepted by FCL, %zu of them rejected by the "
      "field (%.2f%%)\n",
      checked, fcl_ok, rejected, 100.0 * static_cast<double>(rejected) / static_cast<double>(fcl_ok));
  EXPECT_GT(fcl_ok, checked / 10);
  EXPECT_EQ(rejected, 0U);
}

TEST(FootstepGraph, VolumeChecksOptionIsChecked) {
  EXPECT_EQ(parse_volume_checks("field"), VolumeChecks::Field);
  EXPECT_EQ(parse_volume_checks("fcl"), VolumeChecks::Fcl);
  EXPECT_STREQ(to_string(VolumeChecks::Fcl), "fcl");
  try {
    (void)parse_volume_checks("spheres", "--footstep-checks");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--footstep-checks: 'spheres' is neither 'field' nor 'fcl'");
  }
  const world::World world(footstep::test::stairs());
  FootstepParams bad;
  bad.volume_checks = static_cast<VolumeChecks>(7);
  EXPECT_THROW(FootstepGraph(world, atlas(), footstep::test::steps(), bad), std::invalid_argument);
}

TEST(FootstepHeuristics, AnchorIsConsistentOnSampledEdgesOfTheStairsScene) {
  expect_anchor_consistent("stairs.yaml", "upstairs", 30, 60);
}

TEST(FootstepHeuristics, AnchorIsConsistentOnSampledEdgesOfTheIndustrialScene) {
  expect_anchor_consistent("industrial.yaml", "goal1", 20, 40);
}

}  // namespace
}  // namespace mrmha::footstep

namespace mrmha::footstep {
namespace {

// Issue 15: footstep set range errors at their own line, bounded sizes, names.
TEST(FootstepSetHostile, RangeErrorsAtTheirOwnLine) {
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\nlimits:\n  min_width: 0.1\n  max_width: 0.05\n"),
            "f.yaml:4: limits.max_width must be >= min_width and > 0");
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\nswing:\n  height: -1\n"), "f.yaml:3: swing.height must be > 0");
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\nlimits:\n  max_length: 1e300\n"),
            "f.yaml:3: limits.max_length must be at most 5 m, got 1e+300");
  EXPECT_EQ(error_of("steps: []\n"), "f.yaml:1: steps: at least one step is needed");
  std::string many = "steps:\n";
  for (int i = 0; i < 300; ++i) many += "  - [0.1, 0.2, 0]\n";
  EXPECT_EQ(error_of(many), "f.yaml:2: steps: 300 steps, at most 256 (each is tried at every expansion)");
  EXPECT_EQ(error_of("name: \"a\\tb\"\nsteps: [[0.1, 0.2, 0]]\n"),
            "f.yaml:1: name 'a\\x09b' holds the control character \\x09 at offset 1");
  EXPECT_EQ(error_of("steps: [[0.1, 0.2, 0]]\rname: x\r"),
            "f.yaml:1: a carriage return without a line feed (CR-only line endings are not supported; use LF or CR "
            "LF)");
}

}  // namespace
}  // namespace mrmha::footstep
