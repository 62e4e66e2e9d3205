// The footstep graph and planner from several threads: the graph conformance
// suite (support/graph_conformance.h), plans with threads = 2 (also run under
// ThreadSanitizer, label "threaded").
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

#include "humanoid_test_support.h"
#include "support/graph_conformance.h"

namespace mrmha::footstep {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

TEST(FootstepThreads, GraphConformance) {
  const world::Scene scene = world::load_scene(kScenes / "stairs.yaml");
  const world::World world(scene);
  FootstepGraph g(world, atlas(), default_footstep_set(atlas()));
  const StartResult start = g.add_start(3.2, 2.5, 0.0, 0.0);
  ASSERT_EQ(start.status, StartStatus::Ok) << start.message;
  test::ConformanceOptions o;
  o.roots = {start.id};
  o.walk_steps = 40;
  o.distinct_states = true;
  const test::ConformanceReport r = test::check_graph_conformance(g, o);
  EXPECT_GE(r.states, 20U);
}

TEST(FootstepThreads, TwoThreadPlansClimbTheStairs) {
  const world::Scene scene = world::load_scene(kScenes / "stairs.yaml");
  FootstepPlanner planner(scene, atlas(), default_footstep_set(atlas()));
  for (const SharingMode sharing : {SharingMode::Always, SharingMode::OnDemand}) {
    PlanRequest r;
    r.goal = "upstairs";
    r.x = 1.0;
    r.y = 2.5;
    r.yaw = 0.0;
    r.search.kind = PlannerKind::MrMha;
    r.search.sharing = sharing;
    r.search.w1 = 5.0;
    r.search.w2 = 2.0;
    r.search.parallel.threads = 2;
    r.max_expansions = 20000;
    r.record_expansions = true;
    const PlanReport rep = planner.plan(r);
    ASSERT_EQ(rep.status, PlanStatus::Solved) << rep.message;
    EXPECT_EQ(rep.bound, 10.0);
    EXPECT_EQ(rep.search.threads_used, 2U);
    EXPECT_EQ(rep.expanded_feet.size(), rep.search.expansions);
    // Each step satisfies Q (the graph's own check: the independent validator is tested serially).
    auto ctx = planner.graph().world().collision().make_context();
    ASSERT_EQ(rep.states.size(), rep.steps.size() + 1);
    double sum = 0.0;
    for (std::size_t i = 0; i < rep.steps.size(); ++i) {
      const FootstepState& a = rep.states[i];
      const PlannedStep& st = rep.steps[i];
      EXPECT_EQ(planner.graph().check_step(a.foot(other(st.foot)), st.foot, st.from, st.pose, *ctx), StepCheck::Ok);
      sum += st.cost;
    }
    EXPECT_NEAR(sum, rep.cost, 1e-9);
    EXPECT_NEAR(rep.states.back().left.z, 1.35, 1e-9);
  }
}

}  // namespace
}  // namespace mrmha::footstep
