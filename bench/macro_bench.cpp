// bench_macro: generating a macro-action (thesis Eq. 3.1, mrmha::macro::generate_macro_action: SLSQP with
// analytic gradients) for the thesis's new step, length 0.3 m and height 0.25 m (not in the training data,
// Table 3.1: 8.4-17.3 s in MATLAB), and for a step like the training ones (0.28 m, 0.15 m); left and right
// foot; K_t = K_s = 6. Also learning the model (SVD of all steps, the coefficients). Counters: generated (1 or
// 0), evaluations (objective calls), end_error (metres), solves (2: the strided solve was done again).
// The models are learnt from the data set named by MRMHA_MACRO_STEPS (scripts/macro_dataset.sh writes the
// full one), else from the shipped data/macro/steps_small.txt. Run from the repository root of a Release
// build:
//   build/release/bench/bench_macro --benchmark_repetitions=5
#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>

#include "mrmha/cli/data_files.h"
#include "mrmha/macro/dataset.h"
#include "mrmha/macro/generate.h"
#include "mrmha/macro/leg_kinematics.h"
#include "mrmha/macro/model.h"
#include "mrmha/robot/robot.h"

namespace {

using namespace mrmha;

const robot::Robot& atlas() {
  static const robot::Robot r = robot::load_robot(cli::find_data_file("robots/atlas_v3.yaml"));
  return r;
}

const macro::LegKinematics& legs() {
  static const macro::LegKinematics l(atlas());
  return l;
}

const macro::StepDataset& steps() {
  static const macro::StepDataset d = [] {
    const char* env = std::getenv("MRMHA_MACRO_STEPS");
    return macro::read_dataset(env != nullptr && *env != '\0' ? std::string(env)
                                                              : cli::find_data_file("data/macro/steps_small.txt"));
  }();
  return d;
}

const macro::BilinearModel& model(footstep::Foot f) {
  static const macro::BilinearModel left =
      macro::learn_model(steps().of_foot(footstep::Foot::Left), steps().dofs, 6, 6);
  static const macro::BilinearModel right =
      macro::learn_model(steps().of_foot(footstep::Foot::Right), steps().dofs, 6, 6);
  return f == footstep::Foot::Left ? left : right;
}

void generate(benchmark::State& state, footstep::Foot f, double length, double height) {
  macro::MacroRequest q;
  q.length = length;
  q.height = height;
  const macro::BilinearModel& m = model(f);
  macro::MacroResult r;
  for (auto _ : state) {
    r = macro::generate_macro_action(m, legs(), q);
    benchmark::DoNotOptimize(r.frames.data());
  }
  state.counters["generated"] = r.status == macro::MacroStatus::Generated ? 1.0 : 0.0;
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["end_error"] = r.end_error;
  state.counters["solves"] = static_cast<double>(r.solves);
  state.counters["train_steps"] = static_cast<double>(m.coefficients.size());
  state.SetLabel(macro::to_string(r.status));
}

void BM_Generate_Thesis_Left(benchmark::State& s) { generate(s, footstep::Foot::Left, 0.3, 0.25); }
void BM_Generate_Thesis_Right(benchmark::State& s) { generate(s, footstep::Foot::Right, 0.3, 0.25); }
void BM_Generate_Trained_Left(benchmark::State& s) { generate(s, footstep::Foot::Left, 0.28, 0.15); }
void BM_Generate_Trained_Right(benchmark::State& s) { generate(s, footstep::Foot::Right, 0.28, 0.15); }

void BM_Learn_6x6(benchmark::State& state) {
  const std::vector<macro::StepSample> left = steps().of_foot(footstep::Foot::Left);
  for (auto _ : state) {
    const macro::BilinearModel m = macro::learn_model(left, steps().dofs, 6, 6);
    benchmark::DoNotOptimize(m.basis.data());
  }
  state.counters["steps"] = static_cast<double>(left.size());
}

BENCHMARK(BM_Generate_Thesis_Left)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generate_Thesis_Right)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generate_Trained_Left)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Generate_Trained_Right)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Learn_6x6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
