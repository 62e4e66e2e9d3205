// bench_robot: what the robot layer costs per query, Atlas v3 (robots/atlas_v3.yaml).
//
// Full-body checks (BM_FullBody_*): forward kinematics + self-collision + the
// robot against scenes/industrial.yaml (CollisionWorld), feet exempt from the
// world check (they stand on the floor), stopping at the first collision, as a
// planner's edge check does. Two sets of 4096 seeded configurations:
//   Nominal  the nominal standing pose at random positions and headings drawn
//            from the scene's start region (most are free: the realistic case);
//   Random   random joint values within the limits at the same bases (many
//            collide, most of them with themselves, which ends a check early).
// Fast = capsules (search), Exact = meshes behind a capsule filter (validation).
// BM_SelfOnly_Fast_Random: self-collision alone, for reference.
// BM_ForwardKinematics: all 34 link poses. BM_Ik_*: one limb solve from the
// nominal joints to a random reachable target (default IkOptions).
//
// ->Threads(1) and ->Threads(2): Google Benchmark threads, one RobotContext
// each (the Robot and the CollisionWorld are shared, const), wall-clock time.
// Counters: items_per_second = queries per second over all threads;
// per_thread = queries per second per thread (the "per core" rate when the
// threads have a core each); colliding = share of checks that found a collision.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "mrmha/cli/data_files.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/scene.h"

namespace {

using namespace mrmha;
using robot::CollisionMode;
using robot::Configuration;
using robot::Limb;

constexpr std::size_t kConfigs = 4096;

const robot::Robot& robot() {
  static const robot::Robot r = robot::load_robot(MRMHA_ATLAS_URDF, mrmha::cli::find_data_file("robots/atlas_v3.yaml"));
  return r;
}

const world::CollisionWorld& industrial() {
  static const world::Scene scene = world::load_scene(mrmha::cli::find_data_file("scenes/industrial.yaml"));
  static const world::CollisionWorld w(scene);
  return w;
}

const world::DistanceField& industrial_field() {
  static const world::DistanceField f(industrial());
  return f;
}

/// Bases in the start region (the ground's extent when the scene has none).
std::vector<Eigen::Isometry3d> bases() {
  const world::Scene& s = industrial().scene();
  Eigen::Vector2d lo(-1, -1);
  Eigen::Vector2d hi(1, 1);
  double z = 0.0;
  if (s.start) {
    lo = s.start->min;
    hi = s.start->max;
    z = s.start->z;
  } else if (s.ground) {
    lo = s.ground->min;
    hi = s.ground->max;
    z = s.ground->z;
  }
  const Configuration nominal = robot().nominal_configuration();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x());
  std::uniform_real_distribution<double> uy(lo.y(), hi.y());
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < kConfigs; ++i) {
    Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
    b.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    b.translation() = Eigen::Vector3d(ux(rng), uy(rng), z + nominal.base.translation().z());
    out.push_back(b);
  }
  return out;
}

const std::vector<Configuration>& nominal_configs() {
  static const std::vector<Configuration> qs = [] {
    std::vector<Configuration> out;
    const Configuration nominal = robot().nominal_configuration();
    for (const Eigen::Isometry3d& b : bases()) out.push_back({b, nominal.joints});
    return out;
  }();
  return qs;
}

const std::vector<Configuration>& random_configs() {
  static const std::vector<Configuration> qs = [] {
    std::vector<Configuration> out;
    std::mt19937_64 rng(7);
    for (const Eigen::Isometry3d& b : bases()) out.push_back(robot().random_configuration(rng, b));
    return out;
  }();
  return qs;
}

robot::CollisionQuery standing_query(CollisionMode mode) {
  robot::CollisionQuery q;
  q.mode = mode;
  const auto& d = robot().description();
  q.world_exempt_links = {d.end_effector(Limb::LeftLeg).link, d.end_effector(Limb::RightLeg).link};
  return q;
}

void finish(benchmark::State& state, std::int64_t hits) {
  state.SetItemsProcessed(state.iterations());
  state.counters["per_thread"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kAvgThreads);
  state.counters["colliding"] = benchmark::Counter(static_cast<double>(hits) / static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kAvgThreads);
}

void full_body(benchmark::State& state, CollisionMode mode, const std::vector<Configuration>& qs, bool world) {
  const robot::Robot& r = robot();
  auto ctx = world ? r.make_context(&industrial(), &industrial_field()) : r.make_context();
  robot::CollisionQuery q = standing_query(mode);
  q.world = world;
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997;
  std::int64_t hits = 0;
  for (auto _ : state) {
    const bool c = r.in_collision(qs[i % qs.size()], *ctx, q);
    benchmark::DoNotOptimize(c);
    hits += c ? 1 : 0;
    ++i;
  }
  finish(state, hits);
}

void BM_FullBody_Fast_Nominal(benchmark::State& s) { full_body(s, CollisionMode::Fast, nominal_configs(), true); }
void BM_FullBody_Fast_Random(benchmark::State& s) { full_body(s, CollisionMode::Fast, random_configs(), true); }
void BM_FullBody_Exact_Nominal(benchmark::State& s) { full_body(s, CollisionMode::Exact, nominal_configs(), true); }
void BM_FullBody_Exact_Random(benchmark::State& s) { full_body(s, CollisionMode::Exact, random_configs(), true); }
void BM_SelfOnly_Fast_Random(benchmark::State& s) { full_body(s, CollisionMode::Fast, random_configs(), false); }
void BM_FullBody_Spheres_Nominal(benchmark::State& s) { full_body(s, CollisionMode::Spheres, nominal_configs(), true); }
void BM_FullBody_Spheres_Random(benchmark::State& s) { full_body(s, CollisionMode::Spheres, random_configs(), true); }
void BM_SelfOnly_Spheres_Random(benchmark::State& s) { full_body(s, CollisionMode::Spheres, random_configs(), false); }

void BM_ForwardKinematics(benchmark::State& state) {
  const robot::Robot& r = robot();
  auto ctx = r.make_context();
  const auto& qs = random_configs();
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997;
  for (auto _ : state) {
    const auto& poses = r.forward_kinematics(qs[i % qs.size()], *ctx);
    benchmark::DoNotOptimize(poses.data());
    ++i;
  }
  finish(state, 0);
}

/// Seeds and targets of the IK benchmark: the limb at its nominal joints, the
/// rest of a random configuration; the target is that configuration's end effector.
struct IkCase {
  Configuration seed;
  Eigen::Isometry3d target;
};

const std::vector<IkCase>& ik_cases(Limb limb) {
  static const std::array<std::vector<IkCase>, robot::kLimbCount> all = [] {
    std::array<std::vector<IkCase>, robot::kLimbCount> out;
    const robot::Robot& r = robot();
    auto ctx = r.make_context();
    const Configuration nominal = r.nominal_configuration();
    for (const Limb l : robot::kAllLimbs) {
      const auto& chain = r.description().limb(l);
      for (const Configuration& goal : random_configs()) {
        IkCase c{goal, r.end_effector_pose(goal, chain.end_effector, *ctx)};
        for (const std::size_t d : chain.dofs) {
          c.seed.joints[static_cast<Eigen::Index>(d)] = nominal.joints[static_cast<Eigen::Index>(d)];
        }
        out[static_cast<std::size_t>(l)].push_back(c);
      }
    }
    return out;
  }();
  return all[static_cast<std::size_t>(limb)];
}

void ik(benchmark::State& state, Limb limb) {
  const robot::Robot& r = robot();
  auto ctx = r.make_context();
  const std::vector<IkCase>& cases = ik_cases(limb);
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997;
  std::int64_t failed = 0;
  Configuration q = cases.front().seed;
  for (auto _ : state) {
    const IkCase& c = cases[i % cases.size()];
    q.joints = c.seed.joints;  // no allocation: same size
    q.base = c.seed.base;
    const robot::IkResult res = robot::solve_limb_ik(r, limb, c.target, q, *ctx);
    benchmark::DoNotOptimize(res.position_error);
    failed += res.success ? 0 : 1;
    ++i;
  }
  finish(state, failed);  // "colliding" here: the share of failed solves
}

void BM_Ik_LeftLeg(benchmark::State& s) { ik(s, Limb::LeftLeg); }
void BM_Ik_LeftArm(benchmark::State& s) { ik(s, Limb::LeftArm); }

BENCHMARK(BM_FullBody_Fast_Nominal)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FullBody_Fast_Random)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FullBody_Spheres_Nominal)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FullBody_Spheres_Random)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FullBody_Exact_Nominal)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FullBody_Exact_Random)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SelfOnly_Fast_Random)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_SelfOnly_Spheres_Random)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_ForwardKinematics)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_Ik_LeftLeg)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_Ik_LeftArm)->Threads(1)->Threads(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
