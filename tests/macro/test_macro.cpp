// The macro-actions (mrmha::macro, docs/macro_actions.md): the bases' reconstruction error on held-out
// training steps, the generated motion against every constraint (checked with the robot's own forward
// kinematics and limits), infeasible requests, the analytic gradients against central differences, the
// files' errors, and the cutting of a trajectory into steps. Data: data/macro/steps_small.txt (44 steps of
// the tracking search on 11 flights, scripts/macro_dataset.sh).
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mrmha/footstep/footstep_set.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/macro/dataset.h"
#include "mrmha/macro/generate.h"
#include "mrmha/macro/leg_kinematics.h"
#include "mrmha/macro/model.h"
#include "mrmha/macro/pursuit.h"
#include "mrmha/macro/snap.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/world/scene.h"

#include "humanoid_test_support.h"

namespace {

using namespace mrmha;
using footstep::Foot;

const std::filesystem::path kData = std::filesystem::path(MRMHA_DATA_DIR) / "macro" / "steps_small.txt";

const macro::StepDataset& data() {
  static const macro::StepDataset d = macro::read_dataset(kData);
  return d;
}

const macro::LegKinematics& legs() {
  static const macro::LegKinematics l(test::atlas());
  return l;
}

/// Every 4th step of the foot held out, the rest for training.
void split(Foot f, std::vector<macro::StepSample>& train, std::vector<macro::StepSample>& held) {
  const std::vector<macro::StepSample> s = data().of_foot(f);
  for (std::size_t i = 0; i < s.size(); ++i) (i % 4 == 3 ? held : train).push_back(s[i]);
}

const macro::BilinearModel& model(Foot f) {
  static const macro::BilinearModel left = macro::learn_model(data().of_foot(Foot::Left), data().dofs, 6, 6);
  static const macro::BilinearModel right = macro::learn_model(data().of_foot(Foot::Right), data().dofs, 6, 6);
  return f == Foot::Left ? left : right;
}

TEST(MacroModel, DataSetIsTheShippedOne) {
  EXPECT_EQ(data().frames, macro::kFrames);
  ASSERT_EQ(data().dofs.size(), macro::kStepDofs);
  EXPECT_EQ(data().dofs, macro::step_dof_names(legs()));
  EXPECT_EQ(data().steps.size(), 44U);
  EXPECT_EQ(data().of_foot(Foot::Left).size(), 22U);
  for (const macro::StepSample& s : data().steps) {
    EXPECT_GE(s.end.z() - s.start.z(), 0.05) << s.source;  // climbing steps only
    // The recorded ends are the legs' forward kinematics of the first and last frames.
    const Eigen::VectorXd l0 = s.frames.row(0).head(macro::kLegJoints).transpose();
    EXPECT_LT((legs().swing_in_stance(s.foot, l0) - s.start).norm(), 1e-6) << s.source;
  }
}

TEST(MacroModel, BasesAreOrthonormalAndTheTransformsInvert) {
  const Eigen::MatrixXd t = macro::dct_basis(50, 50);
  EXPECT_LT((t.transpose() * t - Eigen::MatrixXd::Identity(50, 50)).norm(), 1e-10);
  const Eigen::MatrixXd r = macro::difference_transform(4);
  EXPECT_EQ(r.row(0).norm(), 0.0);
  EXPECT_EQ(r(2, 1), -1.0);
  EXPECT_EQ(r(2, 2), 1.0);
  const macro::BilinearModel& m = model(Foot::Left);
  EXPECT_LT((m.basis.transpose() * m.basis - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-10);
  // S = map(R T) and back is exact.
  const Eigen::MatrixXd& f = data().steps[3].frames;
  const Eigen::MatrixXd back = macro::from_action(macro::to_action(f, m.circular), f.row(0), m.circular);
  EXPECT_LT((back - f).cwiseAbs().maxCoeff(), 1e-12);
  // The action of a joint is 2 sin(delta / 2).
  const double delta = f(10, 3) - f(9, 3);
  EXPECT_NEAR(macro::to_action(f, m.circular)(10, 3), 2.0 * std::sin(delta / 2.0), 1e-15);
}

TEST(MacroModel, ReconstructionErrorOnHeldOutSteps) {
  for (Foot f : {Foot::Left, Foot::Right}) {
    std::vector<macro::StepSample> train;
    std::vector<macro::StepSample> held;
    split(f, train, held);
    ASSERT_GE(held.size(), 5U);
    const macro::ReconstructionError e66 =
        macro::reconstruction_error(macro::learn_model(train, data().dofs, 6, 6), held);
    const macro::ReconstructionError e11 =
        macro::reconstruction_error(macro::learn_model(train, data().dofs, 1, 1), held);
    const macro::ReconstructionError full =
        macro::reconstruction_error(macro::learn_model(train, data().dofs, 50, 15), held);
    // Measured on the shipped set (docs/macro_actions.md): 6 x 6 joint RMS 0.063 rad (left), COM RMS 0.044 m.
    EXPECT_LT(e66.joint_rms, 0.08);
    EXPECT_LT(e66.com_rms, 0.06);
    EXPECT_LT(e66.joint_rms, 0.5 * e11.joint_rms);
    EXPECT_LT(full.joint_max, 1e-9);  // every basis vector: exact
    EXPECT_LT(full.com_max, 1e-9);
  }
  std::vector<macro::StepSample> train;
  std::vector<macro::StepSample> held;
  split(Foot::Left, train, held);
  const macro::RankSelection sel = macro::choose_ranks(train, held, data().dofs, 8, 0.065, 0.05);
  EXPECT_EQ(sel.table.size(), 64U);
  ASSERT_TRUE(sel.within_tolerance);
  EXPECT_LE(sel.chosen.held_out.joint_rms, 0.065);
  EXPECT_LE(sel.chosen.held_out.com_rms, 0.05);
  // The smallest pair: no pair of a smaller sum is within the tolerances.
  for (const macro::RankChoice& c : sel.table) {
    if (c.kt + c.ks < sel.chosen.kt + sel.chosen.ks) {
      EXPECT_TRUE(c.held_out.joint_rms > 0.065 || c.held_out.com_rms > 0.05) << c.kt << " x " << c.ks;
    }
  }
}

TEST(MacroModel, ModelFileRoundTrip) {
  std::ostringstream out;
  macro::write_model(model(Foot::Right), out);
  const macro::BilinearModel m = macro::parse_model(out.str(), "right.model");
  EXPECT_EQ(m.foot, Foot::Right);
  EXPECT_EQ(m.kt(), 6U);
  EXPECT_LT((m.basis - model(Foot::Right).basis).cwiseAbs().maxCoeff(), 1e-15);
  ASSERT_EQ(m.coefficients.size(), model(Foot::Right).coefficients.size());
  EXPECT_LT((m.coefficients[5] - model(Foot::Right).coefficients[5]).cwiseAbs().maxCoeff(), 1e-15);
  std::string bad = out.str();
  bad.replace(bad.find("kt 6"), 4, "kt 0");
  try {
    (void)macro::parse_model(bad, "right.model");
    FAIL() << "kt 0 parsed";
  } catch (const macro::DatasetError& e) {
    EXPECT_STREQ(e.what(), "right.model:5: kt must be an integer in 1..50, not 0");
  }
}

TEST(MacroData, FileErrorsNameTheLine) {
  auto error = [](const std::string& text) {
    try {
      (void)macro::parse_dataset(text, "steps.txt");
    } catch (const macro::DatasetError& e) {
      return std::string(e.what());
    }
    return std::string("parsed");
  };
  const std::string head =
      "mrmha-macro-steps 1\nframes 2\ndofs a b c d e f g h i j k l cx cy cz\n"
      "step left s:0 0 0 0 0.3 0 0.2\n";
  const std::string row = "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
  EXPECT_EQ(error(head + row + row), "parsed");
  EXPECT_EQ(error("mrmha-macro-steps 2\n"), "steps.txt:1: version 2 is not supported (1 is)");
  EXPECT_EQ(error(head + row + "0 0 0\n"), "steps.txt:6: frame 1 of step 's:0' has 3 numbers, expected 15");
  EXPECT_EQ(error(head + row + "0 0 0 0 0 0 0 0 0 0 0 x 0 0 0\n"),
            "steps.txt:6: frame 1, l: 'x' is not a finite number");
  EXPECT_EQ(error(head + row), "steps.txt:5: ends inside step 's:0' (1 of 2 frames)");
  EXPECT_EQ(error("mrmha-macro-steps 1\nframes 2\ndofs a b\n"), "steps.txt:3: expected 15 DOF names, got 2");
  EXPECT_EQ(error(head + row + row + "step up s:1 0 0 0 0 0 0\n"),
            "steps.txt:7: the swing foot is 'left' or 'right', not 'up'");
}

TEST(MacroData, StepsAreCutAtTheContactChanges) {
  // A synthetic motion: double support, the left foot in the air, double support, the right in the air,
  // double support; every step rises (the base lifts), so min_climb -1 keeps both.
  fullbody::FullBodyTrajectory t;
  const robot::Configuration q = test::atlas().nominal_configuration();
  auto add = [&](double time, bool l, bool r) {
    fullbody::Waypoint w;
    w.time = time;
    w.q = q;
    w.left_contact = l;
    w.right_contact = r;
    t.waypoints.push_back(w);
  };
  add(0.0, true, true);
  add(0.5, true, true);
  add(1.0, false, true);
  add(1.5, false, true);
  add(2.0, true, true);
  add(2.5, true, false);
  add(3.0, true, true);
  macro::ExtractOptions o;
  o.frames = 10;
  o.min_climb = -1.0;
  const std::vector<macro::StepSample> s = macro::extract_steps(legs(), t, "synthetic", o);
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].foot, Foot::Left);
  EXPECT_EQ(s[0].source, "synthetic:0");
  EXPECT_EQ(s[1].foot, Foot::Right);
  EXPECT_EQ(s[0].frames.rows(), 10);
  // The nominal posture's feet side by side: the swing sole beside the stance sole (left of it: +y).
  EXPECT_NEAR(s[0].start.x(), 0.0, 1e-9);
  EXPECT_GT(s[0].start.y(), 0.1);
  EXPECT_LT(s[1].start.y(), -0.1);
  o.min_climb = 0.05;
  EXPECT_TRUE(macro::extract_steps(legs(), t, "synthetic", o).empty());  // neither rises
}

TEST(MacroKinematics, SwingInStanceMatchesTheRobotAndItsJacobian) {
  std::mt19937 rng(18);
  const robot::Robot& robot = test::atlas();
  auto ctx = robot.make_context();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd l(macro::kLegJoints);
    for (Eigen::Index i = 0; i < l.size(); ++i)
      l[i] = legs().lower()[i] + (0.2 + 0.6 * u(rng)) * (legs().upper()[i] - legs().lower()[i]);
    const robot::Configuration q = legs().configuration(Foot::Right, l, Eigen::Isometry3d::Identity());
    const std::size_t lf = robot.description().limb(robot::Limb::LeftLeg).end_effector;
    const std::size_t rf = robot.description().limb(robot::Limb::RightLeg).end_effector;
    const Eigen::Isometry3d ps = robot.end_effector_pose(q, rf, *ctx);
    const Eigen::Isometry3d pw = robot.end_effector_pose(q, lf, *ctx);
    EXPECT_LT((ps.translation()).norm(), 1e-9);  // the stance sole where it was put
    EXPECT_LT((ps.inverse() * pw.translation() - legs().swing_in_stance(Foot::Left, l)).norm(), 1e-9);
    Eigen::Matrix<double, 3, Eigen::Dynamic> j;
    (void)legs().swing_in_stance(Foot::Left, l, &j);
    for (Eigen::Index i = 0; i < l.size(); ++i) {
      Eigen::VectorXd a = l;
      Eigen::VectorXd b = l;
      a[i] += 1e-6;
      b[i] -= 1e-6;
      const Eigen::Vector3d fd = (legs().swing_in_stance(Foot::Left, a) - legs().swing_in_stance(Foot::Left, b)) / 2e-6;
      EXPECT_LT((fd - j.col(i)).norm(), 1e-7) << "joint " << i;
    }
  }
}

TEST(MacroGenerate, AnalyticGradientsMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const macro::BilinearModel& m = model(Foot::Left);
  macro::MacroRequest q;
  const macro::MacroProblem p(m, legs(), q, 5);
  const std::size_t n = p.variables();
  const std::size_t mi = p.inequalities();
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(m.coefficients[static_cast<std::size_t>(3 * trial)].data(),
                                                          static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += noise(rng);
    std::vector<double> g(n);
    std::vector<double> gi(mi);
    std::vector<double> ji(mi * n);
    std::vector<double> he(3);
    std::vector<double> je(3 * n);
    (void)p.objective(x.data(), g.data());
    p.inequality(x.data(), gi.data(), ji.data());
    p.equality(x.data(), he.data(), je.data());
    const double h = 1e-6;
    double worst_f = 0.0;
    double worst_g = 0.0;
    double worst_h = 0.0;
    for (std::size_t v = 0; v < n; ++v) {
      Eigen::VectorXd a = x;
      Eigen::VectorXd b = x;
      a[static_cast<Eigen::Index>(v)] += h;
      b[static_cast<Eigen::Index>(v)] -= h;
      worst_f = std::max(worst_f,
                         std::abs((p.objective(a.data(), nullptr) - p.objective(b.data(), nullptr)) / (2 * h) - g[v]));
      std::vector<double> ga(mi);
      std::vector<double> gb(mi);
      p.inequality(a.data(), ga.data(), nullptr);
      p.inequality(b.data(), gb.data(), nullptr);
      for (std::size_t c = 0; c < mi; ++c)
        worst_g = std::max(worst_g, std::abs((ga[c] - gb[c]) / (2 * h) - ji[c * n + v]));
      std::vector<double> ha(3);
      std::vector<double> hb(3);
      p.equality(a.data(), ha.data(), nullptr);
      p.equality(b.data(), hb.data(), nullptr);
      for (std::size_t c = 0; c < 3; ++c)
        worst_h = std::max(worst_h, std::abs((ha[c] - hb[c]) / (2 * h) - je[c * n + v]));
    }
    EXPECT_LT(worst_f, 1e-6) << "objective, trial " << trial;
    EXPECT_LT(worst_g, 1e-6) << "joint limits, trial " << trial;
    EXPECT_LT(worst_h, 1e-6) << "step end, trial " << trial;
  }
}

/// The generated motion, checked with the robot's own kinematics and limits (not the problem's functions).
void expect_meets_every_constraint(const macro::MacroResult& r, Foot foot, const macro::MacroRequest& q) {
  const robot::Robot& robot = test::atlas();
  ASSERT_EQ(r.status, macro::MacroStatus::Generated) << r.message;
  ASSERT_EQ(r.frames.rows(), 50);
  auto ctx = robot.make_context();
  const Foot stance = footstep::other(foot);
  for (Eigen::Index k = 0; k < r.frames.rows(); ++k) {
    const Eigen::VectorXd l = r.frames.row(k).head(macro::kLegJoints).transpose();
    const robot::Configuration c = legs().configuration(stance, l, Eigen::Isometry3d::Identity());
    EXPECT_TRUE(robot.model().within_limits(c, q.limit_tolerance)) << "frame " << k;
  }
  const Eigen::VectorXd last = r.frames.row(49).head(macro::kLegJoints).transpose();
  const robot::Configuration c = legs().configuration(stance, last, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d end =
      robot
          .end_effector_pose(
              c,
              robot.description().limb(foot == Foot::Left ? robot::Limb::LeftLeg : robot::Limb::RightLeg).end_effector,
              *ctx)
          .translation();
  EXPECT_NEAR(end.x(), q.length, q.end_tolerance);
  EXPECT_NEAR(end.z(), q.height, q.end_tolerance);
  EXPECT_LE(r.end_error, q.end_tolerance);
  EXPECT_LE(r.limit_violation, q.limit_tolerance);
}

TEST(MacroGenerate, TheThesisStepMeetsEveryConstraint) {
  macro::MacroRequest q;  // length 0.3, height 0.25: beyond the training steps (0.28-0.30, 0.10-0.20)
  for (Foot f : {Foot::Left, Foot::Right}) {
    const macro::MacroResult r = macro::generate_macro_action(model(f), legs(), q);
    expect_meets_every_constraint(r, f, q);
    EXPECT_GT(r.evaluations, 0);
    // The COM channel climbs with the step.
    EXPECT_GT(r.frames(49, 14) - r.frames(0, 14), 0.1);
  }
  q.length = 0.28;
  q.height = 0.15;
  q.width = 0.30;
  const macro::MacroResult r = macro::generate_macro_action(model(Foot::Left), legs(), q);
  expect_meets_every_constraint(r, Foot::Left, q);
  EXPECT_NEAR(r.end.y(), 0.30, 1e-4);
}

TEST(MacroGenerate, InfeasibleRequestsEndWithTheirStatus) {
  macro::MacroRequest q;
  q.length = 2.0;  // beyond the legs' reach: refused before SLSQP
  macro::MacroResult r = macro::generate_macro_action(model(Foot::Left), legs(), q);
  EXPECT_EQ(r.status, macro::MacroStatus::Infeasible);
  EXPECT_EQ(r.frames.size(), 0);
  EXPECT_NE(r.message.find("beyond the legs' reach"), std::string::npos) << r.message;
  EXPECT_EQ(r.evaluations, 0);
  q.length = 0.3;
  q.height = -0.9;  // within reach, but not within the joint limits from this start: SLSQP ends off target
  r = macro::generate_macro_action(model(Foot::Left), legs(), q);
  EXPECT_EQ(r.status, macro::MacroStatus::Infeasible);
  EXPECT_EQ(r.frames.size(), 0);
  EXPECT_GT(r.end_error, q.end_tolerance);
  EXPECT_NE(r.message.find("from the step's end"), std::string::npos) << r.message;
  q.height = std::nan("");
  r = macro::generate_macro_action(model(Foot::Left), legs(), q);
  EXPECT_EQ(r.status, macro::MacroStatus::InvalidRequest);
  EXPECT_EQ(r.frames.size(), 0);
}

/// scenes/stairs.yaml's flight (the plan from (1.5, 2.5)), its first `steps` steps as a tunnel.
struct FlightCase {
  std::unique_ptr<multirep::MultiPlanner> planner;
  fullbody::Tunnel tunnel;
};
const FlightCase& flight() {
  static const FlightCase c = [] {
    FlightCase f;
    static const world::Scene scene = world::load_scene(test::kScenes / "stairs.yaml");
    f.planner =
        std::make_unique<multirep::MultiPlanner>(scene, test::atlas(), footstep::default_footstep_set(test::atlas()));
    multirep::MultiPlanRequest q;
    q.goal = "upstairs";
    q.x = 1.5;
    q.y = 2.5;
    q.search.w1 = 10.0;
    q.search.w2 = 100.0;
    const multirep::MultiPlanReport r = f.planner->plan(q);
    for (const multirep::Segment& s : r.segments) {
      if (s.executable) continue;
      std::vector<footstep::FootstepState> states;
      for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(r.states[i].bipedal);
      f.tunnel = fullbody::make_bipedal_tunnel(f.planner->world(), states, {}, s.first, s.element);
      break;
    }
    return f;
  }();
  return c;
}

TEST(MacroPursuit, GuidesFollowTheTunnelsSteps) {
  const fullbody::Tunnel& t = flight().tunnel;
  ASSERT_GE(t.steps(), 8U);
  const macro::MacroActionSet set(model(Foot::Left), model(Foot::Right), legs());
  for (std::size_t i = 1; i + 1 < t.steps(); ++i) {  // the climbing steps (the first starts level)
    const macro::StepGuide g = set.guide(t, i);
    ASSERT_TRUE(g.generated) << "step " << i << ": " << g.message;
    ASSERT_EQ(g.sole.size(), 50U);
    // The path runs from the moving foot's foothold to its next one (start corrected, end by the constraint).
    EXPECT_LT((g.sole.front() - t.stances[i].foot(t.moving[i]).position()).norm(), 1e-9) << i;
    EXPECT_LT((g.sole.back() - t.stances[i + 1].foot(t.moving[i]).position()).norm(), 2e-4) << i;
  }
  // The flight's climbing steps repeat: one macro-action per foot and step shape, from the cache.
  EXPECT_LE(set.generated(), 8U);
}

/// The macro-action set of the small models (shared by the searches below).
std::shared_ptr<const macro::MacroActionSet> macro_set() {
  static const auto set = std::make_shared<const macro::MacroActionSet>(model(Foot::Left), model(Foot::Right), legs());
  return set;
}

/// The tracking request of the tests below (a budget the two climbing steps never reach).
fullbody::TrackRequest two_step_request() {
  fullbody::TrackRequest q;
  q.max_expansions = 20000;
  q.time_limit = 120.0;
  return q;
}

/// Two climbing steps of the flight tracked without macro-actions (once for the tests below).
const fullbody::TrackResult& tracked_without() {
  static const fullbody::TrackResult r = fullbody::track_segment(flight().planner->world(), test::atlas(),
                                                                 flight().tunnel.window(2, 4), two_step_request());
  return r;
}

TEST(MacroPursuit, TrackingWithItKeepsTheAnchorAndTheBound) {
  const fullbody::Tunnel t = flight().tunnel.window(2, 4);  // two climbing steps
  const auto set = macro_set();
  fullbody::TrackRequest q = two_step_request();
  const fullbody::TrackResult& without = tracked_without();
  q.extra_heuristics.push_back(macro::pursuit_heuristic(set));
  const fullbody::TrackResult with = fullbody::track_segment(flight().planner->world(), test::atlas(), t, q);
  ASSERT_EQ(without.status, fullbody::TrackStatus::Tracked) << without.message;
  ASSERT_EQ(with.status, fullbody::TrackStatus::Tracked) << with.message;
  EXPECT_EQ(with.bound, without.bound);
  EXPECT_EQ(with.start_h, without.start_h);  // the same anchor at the same start
  ASSERT_EQ(with.search.queues.size(), without.search.queues.size() + 1);
  EXPECT_EQ(with.search.queues.front().name, without.search.queues.front().name);  // the anchor first
  EXPECT_NE(with.search.queues.back().name.find("macro_pursuit"), std::string::npos) << with.search.queues.back().name;
  EXPECT_GT(with.search.queues.back().expansions, 0U);
  // The motion found with it is checked like any other.
  const fullbody::TrajectoryReport v =
      fullbody::validate_trajectory(flight().planner->world(), test::atlas(), t, with.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
}

/// The same with the macro-actions: the pursuit heuristic and the snap actions.
const fullbody::TrackResult& tracked_with() {
  static const fullbody::TrackResult r = [] {
    fullbody::TrackRequest q = two_step_request();
    macro::add_macro_actions(q, macro_set());
    return fullbody::track_segment(flight().planner->world(), test::atlas(), flight().tunnel.window(2, 4), q);
  }();
  return r;
}

TEST(MacroSnap, SnapEdgesAreTakenValidAndKeepTheAnchorAndTheBound) {
  const fullbody::Tunnel t = flight().tunnel.window(2, 4);  // two climbing steps
  const fullbody::TrackResult& with = tracked_with();
  const fullbody::TrackResult& without = tracked_without();
  ASSERT_EQ(without.status, fullbody::TrackStatus::Tracked) << without.message;
  ASSERT_EQ(with.status, fullbody::TrackStatus::Tracked) << with.message;
  EXPECT_EQ(with.bound, without.bound);
  EXPECT_EQ(with.start_h, without.start_h);
  EXPECT_EQ(with.search.queues.front().name, without.search.queues.front().name);  // the anchor first
  ASSERT_EQ(with.search.queues.size(), without.search.queues.size() + 1);          // + macro_pursuit
  std::size_t snaps = 0;
  for (const fullbody::PrimitiveKind k : with.edge_kinds) snaps += k == fullbody::PrimitiveKind::Snap ? 1 : 0;
  EXPECT_GT(snaps, 0U) << "no snap edge in the tracked motion";
  // Every edge, the snap edges among them, passes the independent validator.
  const fullbody::TrajectoryReport v =
      fullbody::validate_trajectory(flight().planner->world(), test::atlas(), t, with.trajectory);
  EXPECT_TRUE(v.ok()) << v.summary();
}

/// The path of `r` (tracked over `g`'s tunnel from its start) replayed in g up to waypoint `upto`: from the first
/// waypoint (add_start), at each the candidate of the edge's kind that reaches the next one. The state of waypoint
/// `upto`, or an invalid id (why in *why) when an edge of the path is not an edge of g.
StateId replay(fullbody::FullBodyGraph& g, const fullbody::TrackResult& r, std::size_t upto, std::string* why) {
  const std::vector<fullbody::Waypoint>& way = r.trajectory.waypoints;
  const fullbody::FullBodyStart start = g.add_start(way.at(0).q);
  if (!start.ok) {
    *why = start.message;
    return {};
  }
  const auto ctx = g.make_context();
  StateId s = start.id;
  for (std::size_t i = 0; i < upto;) {
    const fullbody::PrimitiveKind kind = r.edge_kinds.at(i);
    // A snap edge's motion is several waypoints (edges of kind snap): its end is one of the next of them.
    std::size_t last = i + 1;
    while (kind == fullbody::PrimitiveKind::Snap && last < upto && r.edge_kinds.at(last) == kind) ++last;
    std::size_t reached = 0;
    Edge e;
    for (std::size_t k = 0; k < g.candidate_count(s) && reached == 0; ++k) {
      if (g.candidate_kind(g.swinging(s), k) != kind || !g.evaluate_candidate(s, k, *ctx, e)) continue;
      const fullbody::FullBodyState to = g.state(e.to);
      for (std::size_t n = i + 1; n <= last && reached == 0; ++n)
        if (to.stance == way.at(n).stance && to.q.joints == way.at(n).q.joints &&
            to.q.base.matrix() == way.at(n).q.base.matrix())
          reached = n;
    }
    if (reached == 0) {
      *why = "edge " + std::to_string(i) + " (" + fullbody::to_string(kind) + ") is not an edge";
      return {};
    }
    s = e.to;
    i = reached;
  }
  return s;
}

TEST(MacroSnap, ASnapCandidateThatCollidesIsRefused) {
  const fullbody::Tunnel t = flight().tunnel.window(2, 4);
  const fullbody::TrackResult& with = tracked_with();
  ASSERT_EQ(with.status, fullbody::TrackStatus::Tracked) << with.message;
  // The last snap edge of the tracked motion's first window (which starts at the first waypoint): its state
  // is furthest along the swing, away from the feet at the start.
  std::size_t j = with.edge_kinds.size();
  for (std::size_t i = 0; i + 1 < with.trajectory.waypoints.size() && with.trajectory.waypoints[i + 1].stance == 0; ++i)
    if (with.edge_kinds[i] == fullbody::PrimitiveKind::Snap &&
        (i == 0 || with.edge_kinds[i - 1] != fullbody::PrimitiveKind::Snap))
      j = i;
  ASSERT_LT(j, with.edge_kinds.size()) << "no snap edge in the first window";
  const auto snap = std::make_shared<const macro::SnapActions>(t, *macro_set());
  fullbody::FullBodyGraph g(flight().planner->world(), test::atlas(), t);
  g.add_extra_candidates(snap);
  std::string why;
  const StateId parent = replay(g, with, j, &why);
  ASSERT_TRUE(parent.valid()) << why;
  ASSERT_TRUE(g.swinging(parent));
  const std::size_t first = g.primitive_count(true);
  ASSERT_EQ(g.candidate_count(parent), first + macro::SnapParams{}.offsets.size());
  // The snap candidates of that state that are edges in the scene as it is (the search took one of them), and of
  // those the one whose swinging sole moves furthest.
  const fullbody::FullBodyState st = g.state(parent);
  const Foot mover = t.moving[0];
  auto rc = test::atlas().make_context();
  const Eigen::Vector3d from = test::atlas().end_effector_pose(st.q, g.foot_effector(mover), *rc).translation();
  std::size_t taken = 0;
  double moved = 0.0;
  robot::Configuration target;
  for (std::size_t k = 0; k < snap->count(true); ++k) {
    robot::Configuration q;
    if (!snap->target(st.stance, true, st.q, st.features, k, q) ||
        g.explain_candidate(parent, first + k).rfind("valid:", 0) != 0)
      continue;
    const double d = (test::atlas().end_effector_pose(q, g.foot_effector(mover), *rc).translation() - from).norm();
    if (d > moved) {
      moved = d;
      taken = first + k;
      target = q;
    }
  }
  ASSERT_NE(taken, 0U) << "no snap candidate of the state before that snap edge is an edge";
  EXPECT_EQ(g.candidate_kind(true, taken), fullbody::PrimitiveKind::Snap);
  // A crate where the target's swinging sole will be.
  const Eigen::Isometry3d sole = test::atlas().end_effector_pose(target, g.foot_effector(mover), *rc);
  world::Scene scene = world::load_scene(test::kScenes / "stairs.yaml");
  world::Obstacle crate;
  crate.name = "crate_in_the_way";
  crate.size = Eigen::Vector3d(0.06, 0.06, 0.02);  // a flat one, as high as the sole (the shin passes above)
  crate.pose.x = sole.translation().x();
  crate.pose.y = sole.translation().y();
  crate.pose.z = sole.translation().z();
  scene.obstacles.push_back(crate);
  const world::World blocked(scene);
  fullbody::FullBodyGraph gb(blocked, test::atlas(), t);
  gb.add_extra_candidates(snap);
  const StateId parent_b = replay(gb, with, j, &why);
  ASSERT_TRUE(parent_b.valid()) << "the path to the snap edge meets the crate: " << why;
  EXPECT_EQ(gb.state(parent_b).q.joints, st.q.joints);
  const std::string refused = gb.explain_candidate(parent_b, taken);
  EXPECT_EQ(refused.rfind("valid:", 0), std::string::npos) << refused;
  // By the crate (the only difference): the swing clearance (fast geometry) or a collision naming it.
  EXPECT_TRUE(refused.find("the swinging foot is") != std::string::npos ||
              refused.find("crate_in_the_way") != std::string::npos)
      << refused;
}

}  // namespace
