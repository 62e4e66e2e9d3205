// Concurrent queries on one CollisionWorld and one SupportSurfaces from 2-4
// raw threads, each with its own WorldQueryContext, released together by a
// spin barrier: every answer equals the serial one. Built and run under
// ThreadSanitizer (label "threaded"); Debian's FCL is not instrumented, so
// what TSan checks is our side: the shared world is only read, all scratch
// is per context.
#include <atomic>
#include <cstdint>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <gtest/gtest.h>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/support.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

struct Query {
  bool capsule = false;
  Eigen::Vector3d size{0, 0, 0};  // box extents, or (radius, length, -)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct Answer {
  bool collides = false;
  double distance = 0.0;
  std::vector<std::size_t> solids;
};

std::vector<Query> make_queries(const Eigen::AlignedBox3d& bounds, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Query> out(n);
  for (Query& q : out) {
    q.capsule = unit(rng) < 0.5;
    q.size = q.capsule ? Eigen::Vector3d(0.05 + 0.25 * unit(rng), 1.5 * unit(rng), 0)
                       : Eigen::Vector3d(0.05 + 0.5 * unit(rng), 0.05 + 0.5 * unit(rng), 0.05 + 0.5 * unit(rng));
    const Eigen::Vector3d p =
        bounds.min() + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct(bounds.sizes());
    q.pose = Eigen::Isometry3d::Identity();
    q.pose.translate(p);
    q.pose.rotate(Eigen::AngleAxisd(6.3 * unit(rng), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(3.2 * unit(rng), Eigen::Vector3d::UnitY()));
  }
  return out;
}

std::unique_ptr<fcl::CollisionObjectd> make_object(const Query& q) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  if (q.capsule) {
    g = std::make_shared<fcl::Capsuled>(q.size.x(), q.size.y());
  } else {
    g = std::make_shared<fcl::Boxd>(q.size);
  }
  return std::make_unique<fcl::CollisionObjectd>(g, q.pose);
}

Answer ask(const CollisionWorld& w, const fcl::CollisionObjectd& o, WorldQueryContext& ctx) {
  return Answer{w.collides(o, ctx), w.distance(o, ctx), w.colliding_solids(o, ctx)};
}

/// Releases all threads at once (oneTBB test style) and proves they all ran.
class SpinBarrier {
 public:
  explicit SpinBarrier(int n) : n_(n) {}
  void arrive_and_wait() {
    arrived_.fetch_add(1);
    while (arrived_.load() < n_) std::this_thread::yield();
  }

 private:
  const int n_;
  std::atomic<int> arrived_{0};
};

/// The shared world, the queries and their serial answers, made once (on the
/// main thread, before any test starts threads).
struct Fixture {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::vector<Query> queries;
  std::vector<Answer> expected;
};

const Fixture& fixture() {
  static const Fixture kFixture = [] {
    Fixture x;
    x.scene = load_scene(test::kScenes / "industrial.yaml");
    x.world = std::make_unique<CollisionWorld>(x.scene);
    x.queries = make_queries(x.world->bounds(), 1500, 42);
    auto ctx = x.world->make_context();
    x.expected.reserve(x.queries.size());
    for (const Query& q : x.queries) x.expected.push_back(ask(*x.world, *make_object(q), *ctx));
    return x;
  }();
  return kFixture;
}

class WorldThreads : public ::testing::TestWithParam<int> {
 protected:
  WorldThreads()
      : scene_(fixture().scene), world_(*fixture().world), queries_(fixture().queries), expected_(fixture().expected) {}

  const Scene& scene_;
  const CollisionWorld& world_;
  const std::vector<Query>& queries_;
  const std::vector<Answer>& expected_;
};

TEST_P(WorldThreads, OwnObjectsAndContextsMatchSerial) {
  const int threads = GetParam();
  std::size_t hits = 0;
  for (const Answer& a : expected_) hits += a.collides ? 1 : 0;
  ASSERT_GT(hits, 50u);  // the queries do hit things
  ASSERT_LT(hits, expected_.size() - 50);
  SpinBarrier barrier(threads);
  std::vector<std::size_t> mismatches(static_cast<std::size_t>(threads), 0);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      auto ctx = world_.make_context();  // each thread its own
      std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
      objects.reserve(queries_.size());
      for (const Query& q : queries_) objects.push_back(make_object(q));
      barrier.arrive_and_wait();
      const std::size_t n = queries_.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t) * n / static_cast<std::size_t>(threads)) % n;
        const Answer a = ask(world_, *objects[i], *ctx);
        const Answer& e = expected_[i];
        if (a.collides != e.collides || a.distance != e.distance || a.solids != e.solids) {
          ++mismatches[static_cast<std::size_t>(t)];
        }
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(mismatches[static_cast<std::size_t>(t)], 0u) << "thread " << t;
}

TEST_P(WorldThreads, SharedConstObjectsMatchSerial) {
  const int threads = GetParam();
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  objects.reserve(queries_.size());
  for (const Query& q : queries_) objects.push_back(make_object(q));
  SpinBarrier barrier(threads);
  std::vector<std::size_t> mismatches(static_cast<std::size_t>(threads), 0);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      auto ctx = world_.make_context();
      barrier.arrive_and_wait();
      for (std::size_t i = static_cast<std::size_t>(t) % 2; i < objects.size(); i += 2) {
        const fcl::CollisionObjectd& o = *objects[i];
        if (world_.collides(o, *ctx) != expected_[i].collides || world_.distance(o, *ctx) != expected_[i].distance) {
          ++mismatches[static_cast<std::size_t>(t)];
        }
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(mismatches[static_cast<std::size_t>(t)], 0u) << "thread " << t;
}

TEST_P(WorldThreads, SupportQueriesMatchSerial) {
  const int threads = GetParam();
  const SupportSurfaces surfaces(scene_);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(0.0, 20.0);
  std::uniform_real_distribution<double> y(0.0, 14.0);
  std::uniform_real_distribution<double> yaw(0.0, 6.3);
  constexpr int kFeet = 3000;
  std::vector<std::vector<Eigen::Vector2d>> feet;
  std::vector<double> expected;
  feet.reserve(kFeet);
  expected.reserve(kFeet);
  for (int i = 0; i < kFeet; ++i) {
    feet.push_back(test::foot(x(rng), y(rng), yaw(rng)));
    const auto h = surfaces.support(feet.back(), -0.5, 3.5);
    expected.push_back(h ? h->height + 10.0 * static_cast<double>(h->surface) : -1.0);
  }
  SpinBarrier barrier(threads);
  std::vector<std::size_t> mismatches(static_cast<std::size_t>(threads), 0);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      barrier.arrive_and_wait();
      for (auto i = static_cast<std::size_t>(t); i < feet.size(); ++i) {
        const auto h = surfaces.support(feet[i], -0.5, 3.5);
        const double v = h ? h->height + 10.0 * static_cast<double>(h->surface) : -1.0;
        if (v != expected[i]) ++mismatches[static_cast<std::size_t>(t)];
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(mismatches[static_cast<std::size_t>(t)], 0u) << "thread " << t;
}

INSTANTIATE_TEST_SUITE_P(Threads, WorldThreads, ::testing::Values(2, 3, 4),
                         [](const ::testing::TestParamInfo<int>& i) { return "t" + std::to_string(i.param); });

}  // namespace
}  // namespace mrmha::world
