// The footstep graph and planner from several threads: lazily registered
// states, per-thread world contexts, plans with threads = 2 (also run under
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
#include "mrmha/humanoid/robot.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

namespace mrmha::footstep {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

TEST(FootstepThreads, ConcurrentSuccessorGenerationMatchesSerial) {
  const world::Scene scene = world::load_scene(kScenes / "stairs.yaml");
  FootstepGraph g(scene, atlas(), default_footstep_set(atlas()));
  const StartResult start = g.add_start(3.2, 2.5, 0.0, 0.0);
  ASSERT_EQ(start.status, StartStatus::Ok) << start.message;
  // Two threads walk the graph at random from the same start, registering states concurrently.
  constexpr int kThreads = 2;
  constexpr int kSteps = 40;
  std::vector<std::vector<std::pair<StateId, std::vector<Edge>>>> seen(kThreads);
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) {
    pool.emplace_back([&, t] {
      std::mt19937_64 rng(static_cast<std::uint64_t>(t) + 11);
      auto ctx = g.make_context();
      StateId s = start.id;
      for (int k = 0; k < kSteps; ++k) {
        std::vector<Edge> succ;
        g.successors(s, *ctx, succ);
        seen[static_cast<std::size_t>(t)].emplace_back(s, succ);
        if (succ.empty()) break;
        s = succ[std::uniform_int_distribution<std::size_t>(0, succ.size() - 1)(rng)].to;
      }
    });
  }
  for (std::thread& th : pool) th.join();
  // Afterwards, on one thread: the same successors (same ids, same costs).
  auto ctx = g.make_context();
  std::size_t checked = 0;
  for (const auto& per_thread : seen) {
    for (const auto& [s, succ] : per_thread) {
      std::vector<Edge> again;
      g.successors(s, *ctx, again);
      ASSERT_EQ(again.size(), succ.size()) << g.describe(s);
      for (std::size_t i = 0; i < succ.size(); ++i) {
        EXPECT_EQ(again[i].to, succ[i].to);
        EXPECT_EQ(again[i].cost, succ[i].cost);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, static_cast<std::size_t>(kThreads * 10));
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
    r.planner = PlannerKind::MrMha;
    r.sharing = sharing;
    r.w1 = 5.0;
    r.w2 = 2.0;
    r.threads = 2;
    r.max_expansions = 20000;
    r.record_expansions = true;
    const PlanReport rep = planner.plan(r);
    ASSERT_EQ(rep.status, PlanStatus::Solved) << rep.message;
    EXPECT_EQ(rep.bound, 10.0);
    EXPECT_EQ(rep.search.threads_used, 2U);
    EXPECT_EQ(rep.expanded_feet.size(), rep.search.expansions);
    // Each step satisfies Q (the graph's own check: the independent validator is tested serially).
    auto ctx = planner.graph().world().make_context();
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
