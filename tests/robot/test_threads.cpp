// One Robot, several threads, one RobotContext each (made concurrently): FK,
// COM, collision checks in the three modes against a world (one shared distance field), world distance and IK
// give exactly the serial answers. Short on purpose: it also runs under
// ThreadSanitizer (ctest -L threaded).
#include <atomic>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/scene.h"

#include "robot_test_support.h"

namespace mrmha::robot {
namespace {

struct Answer {
  Eigen::Vector3d com;
  Eigen::Vector3d hand;
  bool fast = false;
  bool exact = false;
  std::vector<CollisionPair> pairs;
  std::vector<CollisionPair> sphere_pairs;
  double distance = 0.0;
  Eigen::VectorXd ik;
  bool ik_ok = false;

  bool operator==(const Answer& o) const {
    return com == o.com && hand == o.hand && fast == o.fast && exact == o.exact && pairs == o.pairs &&
           sphere_pairs == o.sphere_pairs && distance == o.distance && ik == o.ik && ik_ok == o.ik_ok;
  }
};

world::Scene scene() {
  world::Scene s;
  world::Ground g;
  g.min = {-3, -3};
  g.max = {3, 3};
  s.ground = g;
  world::Box b;
  b.name = "crate";
  b.size = {0.6, 0.6, 1.0};
  b.pose.x = 0.55;
  b.pose.z = 0.5;
  s.boxes.push_back(b);
  return s;
}

Answer answer(const Robot& r, const Configuration& q, RobotContext& ctx, const Eigen::Isometry3d& target) {
  Answer a;
  a.com = r.center_of_mass(q, ctx);
  a.hand = r.end_effector_pose(q, r.description().limb(Limb::LeftArm).end_effector, ctx).translation();
  CollisionQuery cq;
  cq.world_exempt_links = {r.description().end_effector(Limb::LeftLeg).link,
                           r.description().end_effector(Limb::RightLeg).link};
  a.fast = r.in_collision(q, ctx, cq);
  cq.mode = CollisionMode::Exact;
  cq.all = true;
  a.pairs = r.check_collision(q, ctx, cq).pairs;
  a.exact = !a.pairs.empty();
  cq.mode = CollisionMode::Spheres;
  a.sphere_pairs = r.check_collision(q, ctx, cq).pairs;
  a.distance = r.world_distance(q, ctx, CollisionMode::Fast, cq.world_exempt_links);
  Configuration s = q;
  IkOptions o;
  o.max_restarts = 2;
  a.ik_ok = solve_limb_ik(r, Limb::RightLeg, target, s, ctx, o).success;
  a.ik = s.joints;
  return a;
}

TEST(Threads, ContextsPerThreadGiveTheSerialAnswers) {
  const Robot& r = testing::atlas();
  const world::CollisionWorld w(scene());
  const world::DistanceField field(w);
  const Configuration nominal = r.nominal_configuration();
  std::mt19937_64 rng(31);
  constexpr int kConfigs = 48;
  std::vector<Configuration> qs;
  std::vector<Eigen::Isometry3d> targets;
  {
    auto ctx = r.make_context(&w, &field);
    for (int i = 0; i < kConfigs; ++i) {
      Eigen::Isometry3d base = nominal.base;
      base.translation().x() = -0.2 + 0.01 * i;
      qs.push_back(r.random_configuration(rng, base));
      targets.push_back(r.end_effector_pose(r.random_configuration(rng, base),
                                            r.description().limb(Limb::RightLeg).end_effector, *ctx));
    }
  }
  std::vector<Answer> serial;
  {
    auto ctx = r.make_context(&w, &field);
    for (int i = 0; i < kConfigs; ++i)
      serial.push_back(answer(r, qs[static_cast<std::size_t>(i)], *ctx, targets[static_cast<std::size_t>(i)]));
  }
  constexpr int kThreads = 4;
  std::vector<std::vector<Answer>> got(kThreads);
  std::atomic<int> ready{0};
  std::atomic<int> running{0};
  std::atomic<int> max_running{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();  // start together
      auto ctx = r.make_context(&w, &field);                      // contexts made concurrently
      const int now = running.fetch_add(1) + 1;
      int seen = max_running.load();
      while (now > seen && !max_running.compare_exchange_weak(seen, now)) {
      }
      // Each thread walks the configurations from its own offset.
      for (int k = 0; k < kConfigs; ++k) {
        const auto i = static_cast<std::size_t>((k + t * 7) % kConfigs);
        got[static_cast<std::size_t>(t)].push_back(answer(r, qs[i], *ctx, targets[i]));
      }
      running.fetch_sub(1);
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_GT(max_running.load(), 1);  // the threads did overlap
  int collisions = 0;
  for (int t = 0; t < kThreads; ++t) {
    for (int k = 0; k < kConfigs; ++k) {
      const auto i = static_cast<std::size_t>((k + t * 7) % kConfigs);
      EXPECT_TRUE(got[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] == serial[i])
          << "thread " << t << " config " << i;
    }
  }
  for (const Answer& a : serial) collisions += a.exact ? 1 : 0;
  EXPECT_GT(collisions, 0);
  EXPECT_LT(collisions, kConfigs);
}

}  // namespace
}  // namespace mrmha::robot
