// bench_tracking: the tracking phase (mrmha::fullbody::track_segment) on the
// stairs segments of two plans, threads 1 and 2 in one run:
//   Flight:  scenes/stairs.yaml, goal 'upstairs' from (1.5, 2.5): its 10-step flight;
//   StairsB: scenes/industrial.yaml, goal2 from (10, 4) (the main job's goal2 plan): stairs_b, 17 steps.
// Each iteration is one whole tracking search (footholds, start lift, fields, search), at most
// max_expansions (60 000) expansions and no time limit. Counters: expansions, tracked (1 or 0),
// stance (the furthest stance reached), cost. The plans are made once (multirep planner, threads 1).
// Run from the repository root of a Release build:
//   build/release/bench/bench_tracking --benchmark_repetitions=3
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "mrmha/cli/data_files.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/scene.h"

namespace {

using namespace mrmha;

const robot::Robot& atlas() {
  static const robot::Robot r = robot::load_robot(cli::find_data_file("robots/atlas_v3.yaml"));
  return r;
}

struct Case {
  std::unique_ptr<multirep::MultiPlanner> planner;
  fullbody::Tunnel tunnel;
};

/// The plan of `goal` from (x, y) and the tunnel of its first segment to track.
const Case& plan_case(const std::string& scene_file, const std::string& goal, double x, double y) {
  static std::map<std::string, Case> cases;
  Case& c = cases[scene_file + goal];
  if (c.planner) return c;
  const world::Scene scene = world::load_scene(cli::find_data_file(scene_file));
  c.planner = std::make_unique<multirep::MultiPlanner>(scene, atlas(), footstep::default_footstep_set(atlas()));
  multirep::MultiPlanRequest q;
  q.goal = goal;
  q.x = x;
  q.y = y;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  const multirep::MultiPlanReport r = c.planner->plan(q);
  if (r.status != footstep::PlanStatus::Solved) throw std::runtime_error("bench_tracking: the plan failed");
  for (const multirep::Segment& s : r.segments) {
    if (s.executable) continue;
    std::vector<footstep::FootstepState> states;
    for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(r.states[i].bipedal);
    c.tunnel = fullbody::make_bipedal_tunnel(c.planner->world(), states, {}, s.first, s.element);
    return c;
  }
  throw std::runtime_error("bench_tracking: the plan has no segment to track");
}

void track(benchmark::State& state, const Case& c) {
  fullbody::TrackRequest q;
  q.search.parallel.threads = static_cast<unsigned>(state.range(0));
  q.max_expansions = 60000;
  q.time_limit = std::numeric_limits<double>::infinity();
  fullbody::TrackResult r;
  for (auto _ : state) {
    // No DoNotOptimize(r.cost): Debian's Google Benchmark 1.7.1 clobbers a double held in a register there
    // (its "+m,r" constraint; measured: the cost read back as 0). The search has side effects enough.
    r = fullbody::track_segment(c.planner->world(), atlas(), c.tunnel, q);
  }
  state.counters["expansions"] = static_cast<double>(r.search.expansions);
  state.counters["tracked"] = r.status == fullbody::TrackStatus::Tracked ? 1.0 : 0.0;
  state.counters["stance"] = r.furthest ? static_cast<double>(r.furthest->stance) : 0.0;
  state.counters["steps"] = static_cast<double>(c.tunnel.steps());
  state.counters["cost"] = r.cost;
  state.SetLabel(fullbody::to_string(r.status));
}

void BM_Track_Flight(benchmark::State& state) { track(state, plan_case("scenes/stairs.yaml", "upstairs", 1.5, 2.5)); }
void BM_Track_StairsB(benchmark::State& state) {
  track(state, plan_case("scenes/industrial.yaml", "goal2", 10.0, 4.0));
}

BENCHMARK(BM_Track_Flight)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_Track_StairsB)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
