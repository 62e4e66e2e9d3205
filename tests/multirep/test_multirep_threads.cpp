// The multi-representation graph from several threads: the graph conformance
// suite (support/graph_conformance.h) along plans with transitions (each
// thread's robot context lifts the transitions); MR-MHA*
// (sharing always and on demand) with two threads solves the ladder-only and
// crawl-only scenes through their routes, and the independent validator
// accepts the plans.
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/multirep/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"
#include "support/graph_conformance.h"

namespace mrmha::multirep {
namespace {

using test::atlas;
using test::kRobots;
using test::kScenes;

struct Case {
  const char* scene;
  const char* goal;
  double x, y, yaw;
  const char* route;
};
const Case kLadder{"ladder_only.yaml", "deck_goal", 1.5, 2.0, 0.0, "ladder_v"};
const Case kCrawl{"crawl_only.yaml", "east", 1.5, 2.5, 0.0, "crawl_gap"};

MultiPlanRequest request(const Case& c, int threads) {
  MultiPlanRequest q;
  q.goal = c.goal;
  q.x = c.x;
  q.y = c.y;
  q.yaw = c.yaw;
  q.search.w1 = 10.0;  // thesis Table 2.1
  q.search.w2 = 100.0;
  q.search.parallel.threads = static_cast<unsigned>(threads);
  q.max_expansions = 20000;
  // Budgets in expansions only: no wall-clock deadline (sanitizer builds run several times slower).
  q.time_limit = std::numeric_limits<double>::infinity();
  return q;
}

TEST(MultiThreads, GraphConformanceAlongPlansWithTransitions) {
  for (const Case& c : {kLadder, kCrawl}) {
    const world::Scene scene = world::load_scene(kScenes / c.scene);
    MultiPlanner p(scene, atlas(), footstep::default_footstep_set(atlas()));
    const MultiPlanReport r = p.plan(request(c, 1));
    ASSERT_EQ(r.status, PlanStatus::Solved) << c.scene << ": " << r.message;
    ASSERT_FALSE(r.transitions.empty());
    // Every state of the plan and each of its successors, from two threads at once.
    test::ConformanceOptions o;
    o.roots = r.search.path;
    o.walk_steps = 0;
    const test::ConformanceReport cr = test::check_graph_conformance(p.graph(), o);
    EXPECT_GT(cr.cross_rep_edges, 0U) << c.scene << ": no transition edge was generated concurrently";
  }
}

TEST(MultiThreads, TwoThreadPlansTakeTheOnlyRouteAndValidate) {
  for (const Case& c : {kLadder, kCrawl}) {
    const world::Scene scene = world::load_scene(kScenes / c.scene);
    MultiPlanner p(scene, atlas(), footstep::default_footstep_set(atlas()));
    MultiValidateOptions o;
    o.params = p.graph().params();
    if (p.graph().has_crawl()) o.posture = p.graph().posture();
    const MultiPlanValidator v(scene, atlas(), p.graph().bipedal().footsteps(), o);
    for (const SharingMode m : {SharingMode::Always, SharingMode::OnDemand}) {
      MultiPlanRequest q = request(c, 2);
      q.search.sharing = m;
      const MultiPlanReport r = p.plan(q);
      ASSERT_EQ(r.status, PlanStatus::Solved) << c.scene << " " << to_string(m) << ": " << r.message;
      EXPECT_EQ(r.route, c.route);
      EXPECT_EQ(r.search.threads_used, 2U);
      const MultiValidationReport vr = v.validate(r, q);
      EXPECT_TRUE(vr.ok) << c.scene << " " << to_string(m) << ":\n" << vr.summary();
    }
  }
}

// The reproducible plan on two threads (`--reproducible`: expansions_in_flight 1, edge_parallel off): one
// expansion at a time in the serial search's order, its candidates checked in order; two runs give the serial
// plan state for state, on both routes (transitions included). With the candidates checked on both threads
// (edge_parallel) the state numbers, and so the open lists' tie-breaking, follow the interleaving: the path's
// state ids differed from the serial ones here.
TEST(MultiThreads, ReproduciblePlansOnTwoThreadsEqualTheSerialPlan) {
  for (const Case& c : {kLadder, kCrawl}) {
    const world::Scene scene = world::load_scene(kScenes / c.scene);
    MultiPlanner p(scene, atlas(), footstep::default_footstep_set(atlas()));
    const MultiPlanReport serial = p.plan(request(c, 1));
    ASSERT_EQ(serial.status, PlanStatus::Solved) << c.scene << ": " << serial.message;
    for (int run = 0; run < 2; ++run) {
      MultiPlanRequest q = request(c, 2);
      q.search.parallel.expansions_in_flight = 1;
      q.search.parallel.edge_parallel = false;
      const MultiPlanReport r = p.plan(q);
      ASSERT_EQ(r.status, PlanStatus::Solved) << c.scene << ": " << r.message;
      EXPECT_EQ(r.search.threads_used, 2U);
      EXPECT_EQ(r.search.expansions, serial.search.expansions) << c.scene << " run " << run;
      EXPECT_EQ(r.search.path, serial.search.path) << c.scene << " run " << run;
      EXPECT_EQ(r.search.cost, serial.search.cost) << c.scene << " run " << run;
    }
  }
}

}  // namespace
}  // namespace mrmha::multirep
