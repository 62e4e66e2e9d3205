#include "mrmha/footstep/footstep_set.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "mrmha/engine/input_error.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/input_text.h"
#include "mrmha/world/yaml_reader.h"

namespace mrmha::footstep {

namespace {

using Reader = world::YamlReader;

/// Shortest text that reads back as exactly v.
std::string num(double v) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

/// The first problem with the set, or "" when it is valid.
std::string problem(const FootstepSet& set) {
  const StepLimits& l = set.limits;
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(l.max_length)) return "limits.max_length must be > 0";
  if (!non_negative(l.min_width)) return "limits.min_width must be >= 0";
  if (!positive(l.max_width) || l.max_width < l.min_width) return "limits.max_width must be >= min_width and > 0";
  if (!non_negative(l.max_rotation) || l.max_rotation > std::numbers::pi)
    return "limits.max_rotation must be in [0, pi]";
  if (!non_negative(l.max_toe_in) || l.max_toe_in > l.max_rotation)
    return "limits.max_toe_in must be in [0, max_rotation]";
  if (!non_negative(l.max_step_up)) return "limits.max_step_up must be >= 0";
  if (!non_negative(l.max_step_down)) return "limits.max_step_down must be >= 0";
  if (!non_negative(l.foot_gap)) return "limits.foot_gap must be >= 0";
  if (!positive(set.costs.step))
    return "costs.step must be > 0 (the search needs a positive lower bound on step costs)";
  if (!non_negative(set.costs.up)) return "costs.up must be >= 0";
  if (!non_negative(set.costs.down)) return "costs.down must be >= 0";
  if (!non_negative(set.snap_window)) return "snap.window must be >= 0";
  if (!positive(set.swing_height)) return "swing.height must be > 0";
  for (const auto& [key, v] : {std::pair{"limits.max_length", l.max_length},
                               {"limits.min_width", l.min_width},
                               {"limits.max_width", l.max_width},
                               {"limits.max_step_up", l.max_step_up},
                               {"limits.max_step_down", l.max_step_down},
                               {"limits.foot_gap", l.foot_gap},
                               {"snap.window", set.snap_window},
                               {"swing.height", set.swing_height}}) {
    if (v > kMaxStepLength) return std::string(key) + " must be at most " + num(kMaxStepLength) + " m, got " + num(v);
  }
  for (const auto& [key, v] :
       {std::pair{"costs.step", set.costs.step}, {"costs.up", set.costs.up}, {"costs.down", set.costs.down}}) {
    if (v > kMaxStepCost) return std::string(key) + " must be at most " + num(kMaxStepCost) + ", got " + num(v);
  }
  if (set.steps.empty()) return "steps: at least one step is needed";
  for (std::size_t i = 0; i < set.steps.size(); ++i) {
    const StepPrimitive& p = set.steps[i];
    const std::string at =
        "steps[" + std::to_string(i) + "] [" + num(p.dx) + ", " + num(p.dy) + ", " + num(p.dtheta) + "]";
    if (!std::isfinite(p.dx) || !std::isfinite(p.dy) || !std::isfinite(p.dtheta)) return at + ": not finite";
    if (std::abs(p.dx) > l.max_length) return at + ": |dx| exceeds limits.max_length " + num(l.max_length);
    if (p.dy < l.min_width || p.dy > l.max_width)
      return at + ": dy outside [limits.min_width, limits.max_width] = [" + num(l.min_width) + ", " + num(l.max_width) +
             "]";
    if (std::abs(p.dtheta) > l.max_rotation)
      return at + ": |dtheta| exceeds limits.max_rotation " + num(l.max_rotation);
    if (-p.dtheta > l.max_toe_in) return at + ": toe-in -dtheta exceeds limits.max_toe_in " + num(l.max_toe_in);
  }
  return "";
}

/// The node a problem() message is about: the step "steps[i] ...", the key "limits.max_width ..."
/// (or the map it is missing from), else the file's root.
YAML::Node problem_node(const YAML::Node& root, const YAML::Node& steps, const std::string& p) {
  if (p.starts_with("steps[")) {
    std::size_t i = 0;
    const auto [end, ec] = std::from_chars(p.data() + 6, p.data() + p.size(), i);
    if (ec == std::errc{} && i < steps.size()) return steps[i];
    return steps;
  }
  if (p.starts_with("steps:")) return steps;
  const std::size_t dot = p.find('.');
  const std::size_t space = p.find(' ');
  if (dot == std::string::npos || space == std::string::npos || dot > space) return root;
  const std::string section = p.substr(0, dot);
  const std::string key = p.substr(dot + 1, space - dot - 1);
  const YAML::Node map = root[section];
  if (!map || !map.IsMap()) return root;
  const YAML::Node value = map[key];
  return value ? value : map;
}

}  // namespace

double FootstepSet::max_foot_travel() const {
  const double reach = std::hypot(limits.max_length, limits.max_width);
  return std::hypot(2.0 * reach, limits.max_step_up + limits.max_step_down);
}

void FootstepSet::validate() const {
  const std::string p = problem(*this);
  if (!p.empty()) throw std::invalid_argument("footstep set '" + name + "': " + p);
}

FootstepSet parse_footstep_set(const std::string& yaml, const std::string& file) {
  const Reader r(file);
  const YAML::Node root = world::parse_yaml(yaml, file);
  if (!root || root.IsNull()) throw InputError(file, 0, "empty footstep set file");
  r.expect_map(root, "footstep set");
  r.only_keys(root, {"name", "steps", "limits", "costs", "snap", "swing"}, "footstep set");
  FootstepSet set;
  set.file = file;
  set.name = root["name"] ? r.scalar(root["name"], "name") : std::string("footsteps");
  if (const auto bad = world::name_problem(set.name)) {
    r.fail(root["name"], "name '" + world::printable(set.name) + "' " + *bad);
  }
  const YAML::Node steps = r.required(root, "steps", "footstep set");
  if (!steps.IsSequence()) r.fail(steps, "steps must be a list of [dx, dy, dtheta]");
  if (steps.size() > kMaxFootstepSteps) {
    r.fail(steps, "steps: " + std::to_string(steps.size()) + " steps, at most " + std::to_string(kMaxFootstepSteps) +
                      " (each is tried at every expansion)");
  }
  for (const YAML::Node& st : steps) {
    const Eigen::Vector3d v = r.vec3(st, "step [dx, dy, dtheta]");
    set.steps.push_back(StepPrimitive{v.x(), v.y(), v.z()});
  }
  if (const YAML::Node l = root["limits"]) {
    r.expect_map(l, "limits");
    r.only_keys(l,
                {"max_length", "min_width", "max_width", "max_rotation", "max_toe_in", "max_step_up", "max_step_down",
                 "foot_gap"},
                "limits");
    const auto get = [&](const char* key, double& out) {
      if (l[key]) out = r.number(l[key], std::string("limits.") + key);
    };
    get("max_length", set.limits.max_length);
    get("min_width", set.limits.min_width);
    get("max_width", set.limits.max_width);
    get("max_rotation", set.limits.max_rotation);
    get("max_toe_in", set.limits.max_toe_in);
    get("max_step_up", set.limits.max_step_up);
    get("max_step_down", set.limits.max_step_down);
    get("foot_gap", set.limits.foot_gap);
  }
  if (const YAML::Node c = root["costs"]) {
    r.expect_map(c, "costs");
    r.only_keys(c, {"step", "up", "down"}, "costs");
    if (c["step"]) set.costs.step = r.number(c["step"], "costs.step");
    if (c["up"]) set.costs.up = r.number(c["up"], "costs.up");
    if (c["down"]) set.costs.down = r.number(c["down"], "costs.down");
  }
  if (const YAML::Node s = root["snap"]) {
    r.expect_map(s, "snap");
    r.only_keys(s, {"window"}, "snap");
    if (s["window"]) set.snap_window = r.number(s["window"], "snap.window");
  }
  if (const YAML::Node s = root["swing"]) {
    r.expect_map(s, "swing");
    r.only_keys(s, {"height"}, "swing");
    if (s["height"]) set.swing_height = r.number(s["height"], "swing.height");
  }
  const std::string p = problem(set);
  if (!p.empty()) r.fail(problem_node(root, steps, p), p);
  return set;
}

FootstepSet load_footstep_set(const std::filesystem::path& file) {
  return parse_footstep_set(world::read_input_file(file, "footstep set", {}, kMaxFootstepFileBytes), file.string());
}

std::string to_yaml(const FootstepSet& set) {
  std::ostringstream o;
  o << "name: " << set.name << "\n";
  o << "steps:                # [dx, dy, dtheta] of the left foot in the right (stance) foot's frame\n";
  for (const StepPrimitive& p : set.steps)
    o << "  - [" << num(p.dx) << ", " << num(p.dy) << ", " << num(p.dtheta) << "]\n";
  const StepLimits& l = set.limits;
  o << "limits:\n"
    << "  max_length: " << num(l.max_length) << "\n"
    << "  min_width: " << num(l.min_width) << "\n"
    << "  max_width: " << num(l.max_width) << "\n"
    << "  max_rotation: " << num(l.max_rotation) << "\n"
    << "  max_toe_in: " << num(l.max_toe_in) << "\n"
    << "  max_step_up: " << num(l.max_step_up) << "\n"
    << "  max_step_down: " << num(l.max_step_down) << "\n"
    << "  foot_gap: " << num(l.foot_gap) << "\n";
  o << "costs:\n"
    << "  step: " << num(set.costs.step) << "\n"
    << "  up: " << num(set.costs.up) << "\n"
    << "  down: " << num(set.costs.down) << "\n";
  o << "snap:\n  window: " << num(set.snap_window) << "\n";
  o << "swing:\n  height: " << num(set.swing_height) << "\n";
  return o.str();
}

FootstepSet default_footstep_set(const robot::Robot& robot) {
  using robot::Limb;
  const robot::RobotDescription& d = robot.description();
  auto ctx = robot.make_context();
  const robot::Configuration q = robot.nominal_configuration();
  const auto& poses = robot.forward_kinematics(q, *ctx);
  const Eigen::Isometry3d left = robot.end_effector_pose(poses, d.limb(Limb::LeftLeg).end_effector);
  const Eigen::Isometry3d right = robot.end_effector_pose(poses, d.limb(Limb::RightLeg).end_effector);
  // Leg length: from the first leg joint's parent link (the hip) to the sole.
  const Eigen::Vector3d hip = poses[d.limb(Limb::LeftLeg).root_link].translation();
  const double leg = std::max(0.2, hip.z() - left.translation().z());
  const double width = std::abs((right.inverse() * left).translation().y());
  double sole_width = 0.0;
  for (const Eigen::Vector2d& c : d.end_effector(Limb::LeftLeg).contact_polygon)
    sole_width = std::max(sole_width, 2.0 * std::abs(c.y()));

  const auto round_cm = [](double v) { return std::round(v * 100.0) / 100.0; };
  FootstepSet set;
  set.name = d.name + "_default";
  set.limits.foot_gap = 0.01;
  set.limits.max_length = round_cm(0.45 * leg);
  set.limits.min_width = round_cm(std::max(width - 0.08, sole_width + set.limits.foot_gap));
  set.limits.max_width = round_cm(width + 0.16);
  set.limits.max_rotation = 0.45;
  // Toe-in: the feet turn towards each other by at most both hips' inward yaw
  // (the first joint of each leg, about the vertical): Atlas 2 x 0.1745 rad.
  {
    const auto& model = robot.model();
    const std::size_t lhip = d.limb(Limb::LeftLeg).dofs.front();
    const std::size_t rhip = d.limb(Limb::RightLeg).dofs.front();
    const double inward = std::max(0.0, -model.lower_limits()[static_cast<Eigen::Index>(lhip)]) +
                          std::max(0.0, model.upper_limits()[static_cast<Eigen::Index>(rhip)]);
    set.limits.max_toe_in = std::clamp(std::floor((inward - 0.02) * 100.0) / 100.0, 0.0, set.limits.max_rotation);
  }
  set.limits.max_step_up = round_cm(0.25 * leg);
  set.limits.max_step_down = set.limits.max_step_up;
  const double w = round_cm(width);
  const double turn = std::numbers::pi / 8.0;
  for (double dx = 0.1; dx <= set.limits.max_length + 1e-9; dx += 0.1)
    set.steps.push_back(StepPrimitive{round_cm(dx), w, 0.0});
  set.steps.push_back(StepPrimitive{-0.1, w, 0.0});
  set.steps.push_back(StepPrimitive{0.0, w, 0.0});
  set.steps.push_back(StepPrimitive{0.0, round_cm(w + 0.08), 0.0});
  set.steps.push_back(StepPrimitive{0.1, round_cm(w + 0.08), 0.0});
  set.steps.push_back(StepPrimitive{0.0, std::max(set.limits.min_width, round_cm(w - 0.08)), 0.0});
  set.steps.push_back(StepPrimitive{0.1, w, turn});
  set.steps.push_back(StepPrimitive{0.1, w, -turn});
  set.steps.push_back(StepPrimitive{0.0, round_cm(w + 0.04), turn});
  set.steps.push_back(StepPrimitive{0.0, w, -turn});
  set.steps.push_back(StepPrimitive{0.2, w, turn});
  set.steps.push_back(StepPrimitive{0.2, w, -turn});
  std::erase_if(set.steps, [&](const StepPrimitive& p) { return -p.dtheta > set.limits.max_toe_in; });
  set.validate();
  return set;
}

}  // namespace mrmha::footstep
