// mrmha macro: the macro-actions of thesis chapter 3 (docs/macro_actions.md):
//   dataset   plan and track stair flights in full body, cut the tracked motions into steps (the data set)
//   learn     the bilinear model of one foot's steps, with K_t, K_s chosen by held-out reconstruction error
//   generate  a new macro-action for a step length and height (SLSQP)
//   show      a generated (or a data set's) step drawn as SVG
//   track     a scene's stairs tracked in full body without and with the macro-actions' pursuit heuristic
// Exit status: 0 done; 3 generate/show: the request is infeasible (no motion), track: the plan is not solved;
// 1 error (files name their line); 2 usage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrmha/cli/args.h"
#include "mrmha/cli/data_files.h"
#include "mrmha/cli/json_writer.h"
#include "mrmha/cli/starts.h"
#include "mrmha/cli/stats.h"
#include "mrmha/footstep/footstep_set.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/macro/dataset.h"
#include "mrmha/macro/generate.h"
#include "mrmha/macro/leg_kinematics.h"
#include "mrmha/macro/model.h"
#include "mrmha/macro/pursuit.h"
#include "mrmha/macro/snap.h"
#include "mrmha/multirep/planner.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/output_file.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/svg.h"

#include "commands.h"
#include "macro_actions.h"
#include "trajectory_output.h"

namespace mrmha::cli {

namespace macro_cmd {

using footstep::Foot;

constexpr const char* kUsage =
    "usage: mrmha macro dataset|learn|generate|show [options]   (mrmha macro SUBCOMMAND --help)\n"
    "  dataset   plan and track every stair flight scene of a directory, cut the motions into steps\n"
    "  learn     learn the bilinear bases of one foot's steps (K_t, K_s by held-out reconstruction error)\n"
    "  generate  generate a macro-action for a step length and height with SLSQP\n"
    "  show      draw a generated macro-action (or a data set's step) as SVG\n"
    "  track     plan a scene and track its stairs in full body without and with the macro-actions\n";

Foot parse_foot(const std::string& s) {
  if (s == "left") return Foot::Left;
  if (s == "right") return Foot::Right;
  throw UsageError("option --foot: 'left' or 'right', not '" + s + "'");
}
const char* foot_text(Foot f) { return f == Foot::Left ? "left" : "right"; }

void write_text(const std::optional<std::string>& path, const std::string& text) {
  if (!path || *path == "-") {
    std::cout << text;
    return;
  }
  world::write_output_file(*path, text);
}

void write_error(JsonWriter& w, const macro::ReconstructionError& e) {
  w.begin_object()
      .field("steps", static_cast<double>(e.steps))
      .field("joint_rms", e.joint_rms)
      .field("joint_max", e.joint_max)
      .field("com_rms", e.com_rms)
      .field("com_max", e.com_max)
      .end_object();
}

// ---------------------------------------------------------------------------------------------------------
// dataset

int dataset(int argc, char** argv) {
  Args args;
  args.option("scenes", "DIR", "a directory of stair flight scenes (*.yaml, docs/scenes.md; required)");
  args.option("goal", "NAME", "the goal of every scene", "upstairs");
  args.option("start", "X,Y,THETA", "the start of every plan", "2.0,2.5,0");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("threads", "T", "worker threads of each tracking search", "1");
  args.option("time-limit", "SEC", "time limit of each plan and of each segment's tracking search", "60");
  args.option("frames", "F", "frames a step is resampled to", std::to_string(macro::kFrames));
  args.option("min-climb", "M", "keep steps whose swing sole ends at least M higher than it started", "0.05");
  args.option("out", "FILE", "the data set (docs/macro_actions.md, \"Data set\"; required)");
  args.flag("help", "this help");
  if (args.parse_help(argc, argv, 3, "usage: mrmha macro dataset --scenes DIR --out FILE [options]",
                      "Plans each scene's goal (footsteps, all representations, MR-MHA* w1 10 w2 100), tracks its\n"
                      "segments that need tracking in full body (fullbody::track_segment) and cuts the tracked\n"
                      "motions into steps at the contact changes (macro::extract_steps). Scenes whose plan or\n"
                      "tracking fails are reported and skipped.\n"
                      "exit status: 0 written (at least one step), 1 error or no step, 2 usage"))
    return 0;
  if (!args.has("scenes")) throw UsageError("option --scenes is required");
  if (!args.has("out")) throw UsageError("option --out is required");
  const Start start = parse_start(args.str("start"));
  const auto threads = static_cast<unsigned>(args.integer("threads", 1, 64));
  const double time_limit = args.number("time-limit");
  if (!(time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  macro::ExtractOptions ex;
  ex.frames = static_cast<std::size_t>(args.integer("frames", 2, 10000));
  ex.min_climb = args.number("min-climb");
  const std::filesystem::path dir = args.str("scenes");
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a directory");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir.string() + ": no *.yaml scene");
  const robot::Robot robot = robot::load_robot(find_data_file(args.str("robot")));
  const macro::LegKinematics legs(robot);
  macro::StepDataset data;
  data.frames = ex.frames;
  data.dofs = macro::step_dof_names(legs);
  const std::string goal = args.str("goal");
  for (const std::filesystem::path& f : files) {
    const auto t0 = std::chrono::steady_clock::now();
    const world::Scene scene = world::load_scene(f);
    multirep::MultiPlanner planner(scene, robot, footstep::default_footstep_set(robot));
    multirep::MultiPlanRequest q;
    q.goal = goal;
    q.x = start.x;
    q.y = start.y;
    q.yaw = start.yaw;
    q.search.w1 = 10.0;
    q.search.w2 = 100.0;
    q.time_limit = time_limit;
    const multirep::MultiPlanReport r = planner.plan(q);
    const std::string name = f.stem().string();
    if (r.status != footstep::PlanStatus::Solved) {
      std::printf("%-28s plan not solved: %s\n", name.c_str(), r.message.c_str());
      continue;
    }
    std::size_t got = 0;
    std::string notes;
    for (const multirep::Segment& s : r.segments) {
      if (s.executable || s.rep != multirep::Rep::Bipedal) continue;
      std::vector<footstep::FootstepState> states;
      for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(r.states[i].bipedal);
      const fullbody::Tunnel tunnel = fullbody::make_bipedal_tunnel(planner.world(), states, {}, s.first, s.element);
      fullbody::TrackRequest tq;
      tq.search.parallel.threads = threads;
      tq.time_limit = time_limit;
      const fullbody::TrackResult tr = fullbody::track_segment(planner.world(), robot, tunnel, tq);
      if (tr.status != fullbody::TrackStatus::Tracked) {
        notes += " segment " + s.element + " " + fullbody::to_string(tr.status) + ";";
        continue;
      }
      std::vector<macro::StepSample> steps = macro::extract_steps(legs, tr.trajectory, name + ":" + s.element, ex);
      got += steps.size();
      for (macro::StepSample& st : steps) data.steps.push_back(std::move(st));
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-28s %3zu steps  %6.1f s%s\n", name.c_str(), got, secs, notes.c_str());
    std::fflush(stdout);
  }
  if (data.steps.empty()) throw std::runtime_error("no step was tracked in " + dir.string());
  std::ostringstream out;
  macro::write_dataset(data, out);
  world::write_output_file(args.str("out"), out.str());
  const std::size_t left = data.of_foot(Foot::Left).size();
  std::printf("steps        %zu (left %zu, right %zu) -> %s\n", data.steps.size(), left, data.steps.size() - left,
              args.str("out").c_str());
  return 0;
}

// ---------------------------------------------------------------------------------------------------------
// learn

int learn(int argc, char** argv) {
  Args args;
  args.option("data", "FILE", "the step data set (required)");
  args.option("foot", "left|right", "the swing foot of the behaviour (required)");
  args.option("kt", "K", "temporal basis vectors (default: chosen by held-out reconstruction error)");
  args.option("ks", "K", "spatial basis vectors (default: chosen with --kt)");
  args.option("hold-out", "N", "every N-th step is held out to measure the reconstruction error", "4");
  args.option("max-k", "K", "the largest K_t and K_s tried", "10");
  args.option("joint-tolerance", "RAD", "held-out joint RMS error the chosen K_t, K_s must reach", "0.065");
  args.option("com-tolerance", "M", "held-out COM RMS error the chosen K_t, K_s must reach", "0.05");
  args.option("out", "FILE", "the model file (required)");
  args.option("json", "FILE", "the errors and the rank table as JSON ('-': standard output, no text)");
  args.flag("help", "this help");
  if (args.parse_help(argc, argv, 3, "usage: mrmha macro learn --data FILE --foot left|right --out FILE [options]",
                      "Holds out every N-th step of the foot, measures the reconstruction error of every K_t, K_s\n"
                      "up to --max-k on them, picks the smallest pair within the tolerances (or takes --kt/--ks),\n"
                      "then learns the model from all the foot's steps.\n"
                      "exit status: 0 written, 1 error (the data set's file and line), 2 usage"))
    return 0;
  if (!args.has("data")) throw UsageError("option --data is required");
  if (!args.has("foot")) throw UsageError("option --foot is required");
  if (!args.has("out")) throw UsageError("option --out is required");
  if (args.has("kt") != args.has("ks")) throw UsageError("options --kt and --ks go together");
  const Foot foot = parse_foot(args.str("foot"));
  const auto hold = static_cast<std::size_t>(args.integer("hold-out", 2, 1000));
  const auto max_k = static_cast<std::size_t>(args.integer("max-k", 1, 50));
  const double jtol = args.number("joint-tolerance");
  const double ctol = args.number("com-tolerance");
  const std::optional<std::string> json = args.has("json") ? std::optional(args.str("json")) : std::nullopt;
  const macro::StepDataset data = macro::read_dataset(args.str("data"));
  const std::vector<macro::StepSample> steps = data.of_foot(foot);
  if (steps.size() < hold)
    throw std::runtime_error(args.str("data") + ": " + std::to_string(steps.size()) + " " + foot_text(foot) +
                             " steps, fewer than --hold-out " + std::to_string(hold) + " needs");
  std::vector<macro::StepSample> train;
  std::vector<macro::StepSample> held;
  for (std::size_t i = 0; i < steps.size(); ++i) (i % hold == hold - 1 ? held : train).push_back(steps[i]);
  macro::RankSelection sel;
  std::size_t kt = 0;
  std::size_t ks = 0;
  if (args.has("kt")) {
    kt = static_cast<std::size_t>(args.integer("kt", 1, data.frames));
    ks = static_cast<std::size_t>(args.integer("ks", 1, macro::kStepDofs));
    sel.chosen = {kt, ks, macro::reconstruction_error(macro::learn_model(train, data.dofs, kt, ks), held)};
    sel.within_tolerance = sel.chosen.held_out.joint_rms <= jtol && sel.chosen.held_out.com_rms <= ctol;
  } else {
    sel = macro::choose_ranks(train, held, data.dofs, max_k, jtol, ctol);
    kt = sel.chosen.kt;
    ks = sel.chosen.ks;
  }
  const macro::BilinearModel model = macro::learn_model(steps, data.dofs, kt, ks);
  const macro::ReconstructionError all = macro::reconstruction_error(model, steps);
  const macro::ReconstructionError ho6 =
      macro::reconstruction_error(macro::learn_model(train, data.dofs, std::min<std::size_t>(6, data.frames), 6), held);
  std::ostringstream mf;
  macro::write_model(model, mf);
  world::write_output_file(args.str("out"), mf.str());
  if (json) {
    std::ostringstream js;
    JsonWriter w(js);
    w.begin_object().field("data", args.str("data")).field("foot", std::string(foot_text(foot)));
    w.field("steps", static_cast<double>(steps.size())).field("train", static_cast<double>(train.size()));
    w.field("held_out", static_cast<double>(held.size())).field("kt", static_cast<double>(kt));
    w.field("ks", static_cast<double>(ks)).field("within_tolerance", sel.within_tolerance);
    w.key("held_out_error");
    write_error(w, sel.chosen.held_out);
    w.key("held_out_error_6_6");
    write_error(w, ho6);
    w.key("training_error");
    write_error(w, all);
    w.key("table").begin_array();
    for (const macro::RankChoice& c : sel.table) {
      w.begin_object().field("kt", static_cast<double>(c.kt)).field("ks", static_cast<double>(c.ks));
      w.field("joint_rms", c.held_out.joint_rms).field("com_rms", c.held_out.com_rms).end_object();
    }
    w.end_array().field("model", args.str("out")).end_object();
    js << '\n';
    write_text(json, js.str());
  }
  if (!json || *json != "-") {
    std::printf("steps        %zu %s (%zu train, %zu held out: every %zu-th)\n", steps.size(), foot_text(foot),
                train.size(), held.size(), hold);
    std::printf("bases        K_t %zu, K_s %zu (%s)\n", kt, ks,
                args.has("kt")         ? "given"
                : sel.within_tolerance ? "smallest within the tolerances"
                                       : "none within the tolerances: the lowest joint error");
    std::printf("held out     joint RMS %.5f rad (max %.4f), COM RMS %.5f m (max %.4f)\n",
                sel.chosen.held_out.joint_rms, sel.chosen.held_out.joint_max, sel.chosen.held_out.com_rms,
                sel.chosen.held_out.com_max);
    std::printf("held out 6x6 joint RMS %.5f rad (max %.4f), COM RMS %.5f m (max %.4f)  (the thesis's K_t = K_s = 6)\n",
                ho6.joint_rms, ho6.joint_max, ho6.com_rms, ho6.com_max);
    std::printf("training     joint RMS %.5f rad, COM RMS %.5f m (model of all %zu steps)\n", all.joint_rms,
                all.com_rms, steps.size());
    std::printf("model        %s\n", args.str("out").c_str());
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------------------
// generate

struct Generated {
  macro::BilinearModel model;
  macro::MacroResult result;
};

void declare_request(Args& args) {
  args.option("model", "FILE", "the model (`mrmha macro learn`; required)");
  args.option("length", "M", "the swing sole's end ahead of the stance sole (its frame's x)", "0.3");
  args.option("height", "M", "the swing sole's end above the stance sole (z)", "0.25");
  args.option("width", "M", "the swing sole's end beside the stance sole (y; default: the training mean)");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("max-evaluations", "N", "SLSQP's evaluation budget", "400");
}

macro::MacroRequest parse_request(const Args& args) {
  macro::MacroRequest q;
  q.length = args.number("length");
  q.height = args.number("height");
  if (args.has("width")) q.width = args.number("width");
  q.max_evaluations = static_cast<int>(args.integer("max-evaluations", 1, 1000000));
  return q;
}

void write_result_json(JsonWriter& w, const macro::BilinearModel& m, const macro::MacroResult& r,
                       const macro::MacroRequest& q) {
  w.begin_object().field("status", std::string(macro::to_string(r.status))).field("message", r.message);
  w.field("foot", std::string(foot_text(m.foot))).field("kt", static_cast<double>(m.kt()));
  w.field("ks", static_cast<double>(m.ks())).field("length", q.length).field("height", q.height);
  w.key("target").begin_array().value(r.target.x()).value(r.target.y()).value(r.target.z()).end_array();
  w.key("end").begin_array().value(r.end.x()).value(r.end.y()).value(r.end.z()).end_array();
  w.field("end_error", r.end_error).field("limit_violation", r.limit_violation).field("objective", r.objective);
  w.field("nlopt_result", r.nlopt_result).field("evaluations", static_cast<double>(r.evaluations));
  w.field("seconds", r.seconds);
  w.key("dofs").begin_array();
  for (const std::string& d : m.dofs) w.value(d);
  w.end_array().key("frames").begin_array();
  for (Eigen::Index k = 0; k < r.frames.rows(); ++k) {
    w.begin_array();
    for (Eigen::Index d = 0; d < r.frames.cols(); ++d) w.value(r.frames(k, d));
    w.end_array();
  }
  w.end_array().end_object();
}

int generate(int argc, char** argv) {
  Args args;
  declare_request(args);
  args.option("foot", "left|right", "check that the model is of this swing foot");
  args.option("json", "FILE", "the outcome and the frames as JSON ('-': standard output, no text)");
  args.flag("help", "this help");
  if (args.parse_help(argc, argv, 3, "usage: mrmha macro generate --model FILE [--length M --height M] [options]",
                      "Solves thesis Eq. 3.1 (sum of Frobenius distances to the training coefficients) under the\n"
                      "joint limits at every frame and the swing sole's end, with NLopt's SLSQP, from the model's\n"
                      "mean start. Only a motion that meets every constraint is output.\n"
                      "exit status: 0 generated, 3 infeasible (no motion; why in the output), 1 error, 2 usage"))
    return 0;
  if (!args.has("model")) throw UsageError("option --model is required");
  const macro::MacroRequest q = parse_request(args);
  const std::optional<std::string> json = args.has("json") ? std::optional(args.str("json")) : std::nullopt;
  const macro::BilinearModel m = macro::read_model(args.str("model"));
  if (args.has("foot") && parse_foot(args.str("foot")) != m.foot)
    throw std::runtime_error(args.str("model") + ": a model of " + foot_text(m.foot) + " steps, not " +
                             args.str("foot"));
  const robot::Robot robot = robot::load_robot(find_data_file(args.str("robot")));
  const macro::LegKinematics legs(robot);
  const macro::MacroResult r = macro::generate_macro_action(m, legs, q);
  if (r.status == macro::MacroStatus::InvalidRequest) throw UsageError(r.message);
  if (json) {
    std::ostringstream js;
    JsonWriter w(js);
    write_result_json(w, m, r, q);
    js << '\n';
    write_text(json, js.str());
  }
  if (!json || *json != "-") {
    std::printf("status       %s%s%s\n", macro::to_string(r.status), r.message.empty() ? "" : ": ", r.message.c_str());
    std::printf("request      %s foot, end (%.4f, %.4f, %.4f) in the stance sole frame\n", foot_text(m.foot),
                r.target.x(), r.target.y(), r.target.z());
    std::printf("reached      (%.4f, %.4f, %.4f), error %.2e m, joint limits exceeded by %.2e rad\n", r.end.x(),
                r.end.y(), r.end.z(), r.end_error, r.limit_violation);
    std::printf("SLSQP        %s, %d evaluations, %.2f ms, objective %.4f (K_t %zu, K_s %zu)\n", r.nlopt_result.c_str(),
                r.evaluations, r.seconds * 1e3, r.objective, m.kt(), m.ks());
  }
  return r.status == macro::MacroStatus::Generated ? 0 : 3;
}

// ---------------------------------------------------------------------------------------------------------
// show

/// A scene under the step: the ground at the lower foot, treads under the stance sole (at the origin) and
/// under the swing sole's start and end; the goal 'end' (the swing sole's); a free-standing rail beside the
/// stance foot as high as the robot's highest link origin at the start ('head'), which also keeps the whole
/// robot inside the drawing's bounds.
world::Scene step_scene(const Eigen::Vector3d& start, const Eigen::Vector3d& end, const Eigen::Vector3d& head) {
  const double ground = std::min({0.0, start.z(), end.z()});
  std::ostringstream y;
  y << "version: 1\nname: macro_action\n";
  y << "ground: {min: [-0.8, -0.6], max: [0.9, 0.6], z: " << ground << ", thickness: 0.1}\n";
  std::vector<std::pair<double, double>> treads;  // (x, top)
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), start, end})
    if (p.z() > ground + 1e-3) treads.emplace_back(p.x(), p.z());
  if (!treads.empty()) {
    y << "boxes:\n";
    for (const auto& [x, top] : treads)
      y << "  - {size: [0.3, 0.9, " << top - ground << "], pose: {x: " << x << ", y: 0, z: " << (top + ground) / 2
        << "}}\n";
  }
  y << "goals:\n  - {name: end, pose: {x: " << end.x() << ", y: " << end.y() << ", z: " << end.z() << ", yaw: 0}}\n";
  const double rail_y = end.y() > 0 ? -0.4 : 0.4;
  y << "handrails:\n  - {name: head, from: [-0.7, " << rail_y << ", " << ground << "], to: [0.8, " << rail_y << ", "
    << ground << "], height: " << std::max(0.1, head.z() - ground) << ", post_spacing: 1.5}\n";
  return world::parse_scene_text(y.str(), "macro_action");
}

int show(int argc, char** argv) {
  Args args;
  declare_request(args);
  args.option("data", "FILE", "draw step --step of this data set instead of generating one");
  args.option("step", "K", "the data set's step (with --data)", "0");
  args.option("frames", "N", "robots drawn along the step", "5");
  args.option("svg", "FILE", "the drawing (required)");
  args.option("ppm", "N", "SVG scale in pixels per metre", "250");
  args.flag("help", "this help");
  if (args.parse_help(argc, argv, 3, "usage: mrmha macro show (--model FILE | --data FILE --step K) --svg FILE",
                      "Draws the step from the side and the top: the stance sole at the origin, treads under the\n"
                      "feet, the robot at --frames frames, the soles' paths (left blue, right green), the COM by\n"
                      "forward kinematics (red) and the model's COM channel (orange).\n"
                      "exit status: 0 drawn, 3 the request is infeasible (nothing drawn), 1 error, 2 usage"))
    return 0;
  if (!args.has("svg")) throw UsageError("option --svg is required");
  if (args.has("model") == args.has("data")) throw UsageError("give one of --model and --data");
  const auto robots = static_cast<std::size_t>(args.integer("frames", 2, 50));
  const double ppm = args.number("ppm");
  if (!(ppm >= 1.0 && ppm <= 1000.0)) throw UsageError("option --ppm: must be in [1, 1000]");
  const robot::Robot robot = robot::load_robot(find_data_file(args.str("robot")));
  const macro::LegKinematics legs(robot);
  Eigen::MatrixXd frames;
  Foot foot = Foot::Left;
  std::string title;
  if (args.has("model")) {
    const macro::BilinearModel m = macro::read_model(args.str("model"));
    const macro::MacroRequest q = parse_request(args);
    const macro::MacroResult r = macro::generate_macro_action(m, legs, q);
    if (r.status == macro::MacroStatus::InvalidRequest) throw UsageError(r.message);
    if (r.status != macro::MacroStatus::Generated) {
      std::printf("status       %s: %s (nothing drawn)\n", macro::to_string(r.status), r.message.c_str());
      return 3;
    }
    frames = r.frames;
    foot = m.foot;
    char b[160];
    std::snprintf(b, sizeof b, "macro-action: %s step, length %.2f m, height %.2f m (SLSQP %.1f ms)", foot_text(foot),
                  q.length, q.height, r.seconds * 1e3);
    title = b;
  } else {
    const macro::StepDataset d = macro::read_dataset(args.str("data"));
    const auto k = static_cast<std::size_t>(args.integer("step"));
    if (k >= d.steps.size())
      throw UsageError("option --step: the data set has " + std::to_string(d.steps.size()) + " steps");
    frames = d.steps[k].frames;
    foot = d.steps[k].foot;
    title = "data set step " + std::to_string(k) + ": " + d.steps[k].source;
  }
  const Foot stance = footstep::other(foot);
  const auto n = static_cast<std::size_t>(frames.rows());
  std::vector<bool> drawn(n, false);
  for (std::size_t i = 0; i < robots; ++i)
    drawn[std::min(n - 1, (i * (n - 1) + (robots - 1) / 2) / (robots - 1))] = true;
  std::vector<fullbody::Waypoint> way;
  std::vector<Eigen::Vector3d> model_com;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::VectorXd lj = frames.row(static_cast<Eigen::Index>(k)).head(macro::kLegJoints).transpose();
    fullbody::Waypoint w;
    w.q = legs.configuration(stance, lj, Eigen::Isometry3d::Identity());
    // Contacts only steer which robots draw_motion draws: the chosen frames count as arrivals.
    w.left_contact = drawn[k] || stance == Foot::Left;
    w.right_contact = drawn[k] || stance == Foot::Right;
    way.push_back(std::move(w));
    model_com.emplace_back(frames.row(static_cast<Eigen::Index>(k)).tail(3).transpose());
  }
  const Eigen::VectorXd l0 = frames.row(0).head(macro::kLegJoints).transpose();
  const Eigen::VectorXd l1 = frames.row(frames.rows() - 1).head(macro::kLegJoints).transpose();
  world::SvgOverlay overlay;
  draw_motion(overlay, robot, way, robots);
  overlay.polylines.push_back(path_line(model_com, "#ff7f0e", 1.5, "model COM"));
  world::SvgOptions o;
  o.pixels_per_metre = ppm;
  o.title = title;
  Eigen::Vector3d head(0.0, 0.0, -1e9);
  {
    auto ctx = robot.make_context();
    for (const Eigen::Isometry3d& t : robot.forward_kinematics(way.front().q, *ctx))
      if (t.translation().z() > head.z()) head = t.translation();
  }
  world::write_svg(args.str("svg"), step_scene(legs.swing_in_stance(foot, l0), legs.swing_in_stance(foot, l1), head),
                   overlay, o);
  std::printf("drawn        %s (%zu frames, %zu robots)\n", args.str("svg").c_str(), n, robots);
  return 0;
}

// ---------------------------------------------------------------------------------------------------------
// track

struct TrackRun {
  fullbody::TrackResult result;
  double seconds = 0.0;
  std::string validator;
};

TrackRun run_track(const world::World& world, const robot::Robot& robot, const fullbody::Tunnel& tunnel,
                   const fullbody::TrackRequest& q) {
  TrackRun r;
  const auto t0 = std::chrono::steady_clock::now();
  r.result = fullbody::track_segment(world, robot, tunnel, q);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.result.status == fullbody::TrackStatus::Tracked) {
    const fullbody::TrajectoryReport v = fullbody::validate_trajectory(world, robot, tunnel, r.result.trajectory);
    r.validator = v.ok() ? "ok" : v.first_message();
  }
  return r;
}

int track(int argc, char** argv) {
  Args args;
  args.option("scene", "FILE", "the humanoid scene (required)");
  args.option("goal", "NAME", "its goal (required)");
  args.option("start", "X,Y,THETA", "the start of the plan", "2.0,2.5,0");
  args.option("models", "LEFT,RIGHT", "the left and right models (`mrmha macro learn`; required)");
  args.option("robot", "FILE", "robot description (YAML naming its URDF)", "robots/atlas_v3.yaml");
  args.option("footsteps", "FILE", "footstep set of the plan (YAML; default: derived from the robot's legs)");
  args.option("threads", "T", "worker threads of each tracking search", "1");
  args.option("max-expansions", "N", "expansion budget of each tracking search", "200000");
  args.option("time-limit", "SEC", "time limit of each tracking search", "60");
  args.option("window", "W", "steps per search (0: one search for the segment)", "1");
  args.option("json", "FILE", "the three runs of every segment as JSON ('-': standard output, no text)");
  args.flag("help", "this help");
  if (args.parse_help(
          argc, argv, 3, "usage: mrmha macro track --scene FILE --goal NAME --models LEFT,RIGHT [options]",
          "Plans the goal (all representations, MR-MHA* w1 10 w2 100), then tracks every segment that\n"
          "needs tracking three times with the same budget: with the six full-body heuristics ('without'),\n"
          "with them and the macro-actions' pure-pursuit heuristic ('pursuit'), and with the heuristic and\n"
          "the snap actions ('with'; docs/macro_actions.md). Anchor and bound are the same in all; each\n"
          "tracked motion is checked by the trajectory validator.\n"
          "exit status: 0 done (whatever the tracking outcomes), 3 the plan is not solved, 1 error, 2 usage"))
    return 0;
  for (const char* o : {"scene", "goal", "models"})
    if (!args.has(o)) throw UsageError(std::string("option --") + o + " is required");
  const std::string models = args.str("models");
  const std::size_t comma = models.find(',');
  if (comma == std::string::npos) throw UsageError("option --models: LEFT,RIGHT (two model files)");
  const Start start = parse_start(args.str("start"));
  fullbody::TrackRequest tq;
  tq.search.parallel.threads = static_cast<unsigned>(args.integer("threads", 1, 64));
  tq.max_expansions = args.integer("max-expansions", 1, 100000000);
  tq.time_limit = args.number("time-limit");
  if (!(tq.time_limit > 0.0)) throw UsageError("option --time-limit: must be > 0");
  tq.window = static_cast<std::size_t>(args.integer("window", 0, 1000));
  const std::optional<std::string> json = args.has("json") ? std::optional(args.str("json")) : std::nullopt;
  const robot::Robot robot = robot::load_robot(find_data_file(args.str("robot")));
  const macro::LegKinematics legs(robot);
  const auto set = std::make_shared<const macro::MacroActionSet>(macro::read_model(models.substr(0, comma)),
                                                                 macro::read_model(models.substr(comma + 1)), legs);
  const world::Scene scene = world::load_scene(args.str("scene"));
  multirep::MultiPlanner planner(scene, robot,
                                 args.has("footsteps")
                                     ? footstep::load_footstep_set(find_data_file(args.str("footsteps")))
                                     : footstep::default_footstep_set(robot));
  multirep::MultiPlanRequest q;
  q.goal = args.str("goal");
  q.x = start.x;
  q.y = start.y;
  q.yaw = start.yaw;
  q.search.w1 = 10.0;
  q.search.w2 = 100.0;
  const multirep::MultiPlanReport plan = planner.plan(q);
  if (plan.status != footstep::PlanStatus::Solved) {
    std::printf("plan         not solved: %s\n", plan.message.c_str());
    return 3;
  }
  std::ostringstream js;
  JsonWriter w(js);
  w.begin_object().field("scene", args.str("scene")).field("goal", q.goal);
  w.field("threads", static_cast<double>(tq.search.parallel.threads)).key("segments").begin_array();
  const bool text = !json || *json != "-";
  for (const multirep::Segment& s : plan.segments) {
    if (s.executable || s.rep != multirep::Rep::Bipedal) continue;
    std::vector<footstep::FootstepState> states;
    for (std::size_t i = s.first; i <= s.last; ++i) states.push_back(plan.states[i].bipedal);
    const fullbody::Tunnel tunnel = fullbody::make_bipedal_tunnel(planner.world(), states, {}, s.first, s.element);
    const TrackRun without = run_track(planner.world(), robot, tunnel, tq);
    fullbody::TrackRequest mq = tq;
    macro::add_macro_actions(mq, set);  // the pursuit heuristic and the snap actions
    const std::size_t generated_before = set->generated();
    const double gen_before = set->generation_seconds();
    const TrackRun with = run_track(planner.world(), robot, tunnel, mq);
    const std::size_t generated = set->generated() - generated_before;
    const double gen_seconds = set->generation_seconds() - gen_before;
    fullbody::TrackRequest pq = tq;  // the pursuit heuristic alone, for comparison
    pq.extra_heuristics.push_back(macro::pursuit_heuristic(set));
    const TrackRun pursuit = run_track(planner.world(), robot, tunnel, pq);
    const std::initializer_list<std::pair<const char*, const TrackRun*>> runs = {
        {"without", &without}, {"pursuit", &pursuit}, {"with", &with}};
    w.begin_object().field("element", s.element).field("steps", static_cast<double>(tunnel.steps()));
    w.field("macro_actions_generated", static_cast<double>(generated)).field("generation_seconds", gen_seconds);
    for (const auto& [name, r] : runs) {
      w.key(name).begin_object().field("status", std::string(fullbody::to_string(r->result.status)));
      w.field("expansions", static_cast<double>(r->result.search.expansions)).field("seconds", r->seconds);
      const bool ok = r->result.status == fullbody::TrackStatus::Tracked;
      w.field("cost", ok ? r->result.cost : std::nan("")).field("bound", ok ? r->result.bound : std::nan(""));
      w.field("snap_edges", static_cast<double>(macro_use(r->result).snap_edges));
      w.field("validator", r->validator).end_object();
    }
    w.end_object();
    if (text) {
      std::printf("segment      %s (%zu steps; %zu macro-actions generated in %.1f ms)\n", s.element.c_str(),
                  tunnel.steps(), generated, gen_seconds * 1e3);
      for (const auto& [name, r] : runs) {
        const bool ok = r->result.status == fullbody::TrackStatus::Tracked;
        std::printf("  %-8s   %-16s %7llu expansions %8.2f s  cost %s  bound %s  snap edges %zu  validator %s\n", name,
                    fullbody::to_string(r->result.status), static_cast<unsigned long long>(r->result.search.expansions),
                    r->seconds, ok ? number_text(r->result.cost).c_str() : "-",
                    ok ? number_text(r->result.bound).c_str() : "-", macro_use(r->result).snap_edges,
                    r->validator.empty() ? "-" : r->validator.c_str());
      }
      std::fflush(stdout);
    }
  }
  w.end_array().end_object();
  js << '\n';
  if (json) write_text(json, js.str());
  return 0;
}

}  // namespace macro_cmd

int macro_command(int argc, char** argv) {
  if (argc < 3 || std::string(argv[2]) == "--help") {
    std::fputs(macro_cmd::kUsage, argc < 3 ? stderr : stdout);
    return argc < 3 ? 2 : 0;
  }
  const std::string sub = argv[2];
  if (sub == "dataset") return macro_cmd::dataset(argc, argv);
  if (sub == "learn") return macro_cmd::learn(argc, argv);
  if (sub == "generate") return macro_cmd::generate(argc, argv);
  if (sub == "show") return macro_cmd::show(argc, argv);
  if (sub == "track") return macro_cmd::track(argc, argv);
  throw UsageError("unknown subcommand '" + sub + "' (dataset, learn, generate, show, track)");
}

}  // namespace mrmha::cli
