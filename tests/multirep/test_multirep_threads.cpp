// The multi-representation graph from several threads: two threads generate
// the successors of the same states at once (their own contexts; the parts
// register new states under their locks; transitions lift the robot in each
// thread's robot context), and the results equal the serial ones; MR-MHA*
// (sharing always and on demand) with two threads solves the ladder-only and
// crawl-only scenes through their routes, and the independent validator
// accepts the plans.
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/humanoid/robot.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/multirep/validator.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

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
  q.threads = threads;
  q.max_expansions = 20000;
  return q;
}

using EdgeList = std::vector<std::pair<std::uint32_t, double>>;

EdgeList successors_of(const MultiGraph& g, StateId s, GraphContext& ctx) {
  std::vector<Edge> out;
  g.successors(s, ctx, out);
  EdgeList l;
  for (const Edge& e : out) l.emplace_back(e.to.value(), e.cost);
  return l;
}

TEST(MultiThreads, ConcurrentSuccessorsIncludingTransitionsMatchSerial) {
  for (const Case& c : {kLadder, kCrawl}) {
    const world::Scene scene = world::load_scene(kScenes / c.scene);
    MultiPlanner p(scene, atlas(), footstep::default_footstep_set(atlas()));
    const MultiPlanReport r = p.plan(request(c, 1));
    ASSERT_EQ(r.status, PlanStatus::Solved) << c.scene << ": " << r.message;
    ASSERT_FALSE(r.transitions.empty());
    const std::vector<StateId>& path = r.search.path;
    // Two threads expand every state of the plan (and each successor once), concurrently.
    std::vector<std::map<std::uint32_t, EdgeList>> seen(2);
    {
      std::vector<std::jthread> pool;
      for (std::size_t t = 0; t < seen.size(); ++t) {
        pool.emplace_back([&, t] {
          auto ctx = p.graph().make_context();
          for (std::size_t i = 0; i < path.size(); ++i) {
            const StateId s = path[t == 0 ? i : path.size() - 1 - i];
            seen[t][s.value()] = successors_of(p.graph(), s, *ctx);
            for (const auto& [to, cost] : seen[t][s.value()]) seen[t][to] = successors_of(p.graph(), StateId{to}, *ctx);
          }
        });
      }
    }
    auto ctx = p.graph().make_context();
    std::size_t transitions = 0;
    for (const auto& per_thread : seen) {
      for (const auto& [id, edges] : per_thread) {
        EXPECT_EQ(successors_of(p.graph(), StateId{id}, *ctx), edges) << p.graph().describe(StateId{id});
        for (const auto& e : edges)
          if (p.graph().rep(StateId{e.first}) != p.graph().rep(StateId{id})) ++transitions;
      }
    }
    EXPECT_GT(transitions, 0U) << c.scene << ": no transition edge was generated concurrently";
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
      q.sharing = m;
      const MultiPlanReport r = p.plan(q);
      ASSERT_EQ(r.status, PlanStatus::Solved) << c.scene << " " << to_string(m) << ": " << r.message;
      EXPECT_EQ(r.route, c.route);
      EXPECT_EQ(r.search.threads_used, 2U);
      const MultiValidationReport vr = v.validate(r, q);
      EXPECT_TRUE(vr.ok) << c.scene << " " << to_string(m) << ":\n" << vr.summary();
    }
  }
}

}  // namespace
}  // namespace mrmha::multirep
