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
// BM_FootstepSuccessors_{Fcl,Field}: footstep successors (FootstepGraph::evaluate_candidate, every
// candidate of a state: support, step limits, the volumes' boxes) on the states of an industrial
// plan: MR-MHA* (w1 10, w2 100) from the middle of the start region to goal1, 3000 expansions, with
// FCL checks; up to 3000 of the states it generated, re-registered (add_stance) in one graph per
// mode over the same World (so the Field graph uses the World's one DistanceField), the states
// both graphs accept. items = candidates evaluated; `edges` = the share that gave an edge.
// BM_FootstepSupport: the sole support query alone (SupportSurfaces::support of a sole polygon)
// at the same states' candidate feet, for the share of it in a successor.
// ->Threads(1) and ->Threads(2): Google Benchmark threads, one RobotContext
// each (the Robot and the CollisionWorld are shared, const), wall-clock time.
// Counters: items_per_second = queries per second over all threads;
// per_thread = queries per second per thread (the "per core" rate when the
// threads have a core each); colliding = share of checks that found a collision.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "mrmha/cli/data_files.h"
#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/footstep/planner.h"
#include "mrmha/robot/inverse_kinematics.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/world.h"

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

// --- Footstep successors ---

struct FootstepBench {
  world::World world{world::load_scene(mrmha::cli::find_data_file("scenes/industrial.yaml"))};
  footstep::FootstepSet steps = footstep::default_footstep_set(robot());
  std::unique_ptr<footstep::FootstepGraph> fcl;
  std::unique_ptr<footstep::FootstepGraph> field;
  std::vector<StateId> fcl_states;  // the same stances in both graphs
  std::vector<StateId> field_states;

  FootstepBench() {
    footstep::FootstepParams fcl_params;
    fcl_params.volume_checks = footstep::VolumeChecks::Fcl;
    footstep::FootstepParams field_params;
    field_params.volume_checks = footstep::VolumeChecks::Field;
    std::vector<footstep::FootstepState> states;
    {
      footstep::FootstepPlanner planner(world, robot(), steps, fcl_params);
      const world::StartRegion& start = *world.scene().start;
      footstep::PlanRequest req;
      req.goal = "goal1";
      req.x = 0.5 * (start.min.x() + start.max.x());
      req.y = 0.5 * (start.min.y() + start.max.y());
      req.z = start.z;
      req.search = PlannerConfig::defaults(PlannerKind::MrMha);
      req.search.w1 = 10.0;
      req.search.w2 = 100.0;
      req.max_expansions = 3000;
      (void)planner.plan(req);
      const std::size_t n = planner.graph().state_count();
      const std::size_t stride = std::max<std::size_t>(1, n / 3000);
      for (std::size_t i = 0; i < n; i += stride)
        states.push_back(planner.graph().state(StateId(static_cast<StateId::value_type>(i))));
    }
    fcl = std::make_unique<footstep::FootstepGraph>(world, robot(), steps, fcl_params);
    field = std::make_unique<footstep::FootstepGraph>(world, robot(), steps, field_params);
    for (const footstep::FootstepState& st : states) {
      const footstep::StartResult a = fcl->add_stance(st.left, st.right, st.next);
      const footstep::StartResult c = field->add_stance(st.left, st.right, st.next);
      if (a.status != footstep::StartStatus::Ok || c.status != footstep::StartStatus::Ok) continue;
      fcl_states.push_back(a.id);
      field_states.push_back(c.id);
    }
    // The false rejections on these states: candidates that give an edge with FCL and none with the field
    // (and the other way round, which the field's conservativeness rules out).
    auto fctx = fcl->make_context();
    auto gctx = field->make_context();
    std::size_t candidates = 0;
    std::size_t fcl_edges = 0;
    std::size_t field_edges = 0;
    std::size_t fcl_only = 0;
    std::size_t field_only = 0;
    for (std::size_t i = 0; i < fcl_states.size(); ++i) {
      for (std::size_t k = 0; k < fcl->candidate_count(fcl_states[i]); ++k) {
        Edge e;
        const bool a = fcl->evaluate_candidate(fcl_states[i], k, *fctx, e);
        const bool c = field->evaluate_candidate(field_states[i], k, *gctx, e);
        ++candidates;
        fcl_edges += a ? 1 : 0;
        field_edges += c ? 1 : 0;
        fcl_only += a && !c ? 1 : 0;
        field_only += c && !a ? 1 : 0;
      }
    }
    std::fprintf(stderr,
                 "footstep states %zu, candidates %zu: FCL edges %zu, field edges %zu; FCL only %zu (%.2f%% of the FCL "
                 "edges: false rejections), field only %zu\n",
                 fcl_states.size(), candidates, fcl_edges, field_edges, fcl_only,
                 100.0 * static_cast<double>(fcl_only) / static_cast<double>(std::max<std::size_t>(1, fcl_edges)),
                 field_only);
  }
};

const FootstepBench& footstep_bench() {
  static const FootstepBench b;
  return b;
}

void footstep_successors(benchmark::State& state, bool use_field) {
  const FootstepBench& b = footstep_bench();
  const footstep::FootstepGraph& g = use_field ? *b.field : *b.fcl;
  const std::vector<StateId>& ids = use_field ? b.field_states : b.fcl_states;
  auto ctx = g.make_context();
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997;
  const std::size_t k_count = g.candidate_count(ids.front());
  std::int64_t edges = 0;
  for (auto _ : state) {
    const std::size_t at = i % (ids.size() * k_count);
    Edge e;
    const bool ok = g.evaluate_candidate(ids[at / k_count], at % k_count, *ctx, e);
    benchmark::DoNotOptimize(e);
    edges += ok ? 1 : 0;
    ++i;
  }
  finish(state, edges);
  state.counters["edges"] = state.counters["colliding"];
  state.counters.erase("colliding");
  state.counters["states"] = static_cast<double>(ids.size());
}

void BM_FootstepSuccessors_Fcl(benchmark::State& s) { footstep_successors(s, false); }
void BM_FootstepSuccessors_Field(benchmark::State& s) { footstep_successors(s, true); }

void BM_FootstepSupport(benchmark::State& state) {
  const FootstepBench& b = footstep_bench();
  const footstep::FootstepGraph& g = *b.fcl;
  // The candidate soles: each state's moving foot at each primitive (unsnapped), the stance's rules.
  static const std::vector<std::vector<Eigen::Vector2d>> soles = [&g, &b] {
    std::vector<std::vector<Eigen::Vector2d>> out;
    for (const StateId id : b.fcl_states) {
      const footstep::FootstepState st = g.state(id);
      const footstep::FootPose& stance = st.foot(footstep::other(st.next));
      const double side = st.next == footstep::Foot::Left ? 1.0 : -1.0;
      for (const footstep::StepPrimitive& p : g.footsteps().steps) {
        footstep::FootPose to = stance;
        to.x += std::cos(stance.yaw) * p.dx - std::sin(stance.yaw) * side * p.dy;
        to.y += std::sin(stance.yaw) * p.dx + std::cos(stance.yaw) * side * p.dy;
        to.yaw = footstep::wrap_angle(stance.yaw + side * p.dtheta);
        out.push_back(footstep::sole_in_world(to, g.volumes().sole));
      }
    }
    return out;
  }();
  std::size_t i = static_cast<std::size_t>(state.thread_index()) * 997;
  std::int64_t hits = 0;
  for (auto _ : state) {
    const auto hit = g.surfaces().support(soles[i % soles.size()], -1.0, 10.0);
    benchmark::DoNotOptimize(hit);
    hits += hit ? 1 : 0;
    ++i;
  }
  finish(state, hits);
}

BENCHMARK(BM_FootstepSuccessors_Fcl)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FootstepSuccessors_Field)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(BM_FootstepSupport)->Threads(1)->UseRealTime();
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
