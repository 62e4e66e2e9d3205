#include "mrmha/robot/pose_file.h"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "mrmha/robot/robot_error.h"
#include "mrmha/world/input_text.h"

namespace mrmha::robot {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

std::optional<double> number(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc{} || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string quoted(std::string_view s) { return "'" + world::printable(s) + "'"; }

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

class PoseParser {
 public:
  PoseParser(const std::string& file, const Robot& robot) : file_(file), robot_(robot) {}

  Configuration parse(std::string_view text) {
    q_ = robot_.nominal_configuration();
    nominal_ = q_.base;
    std::size_t n = 0;
    std::size_t b = 0;
    while (b < text.size()) {
      std::size_t e = text.find('\n', b);
      if (e == std::string_view::npos) e = text.size();
      std::string_view line = text.substr(b, e - b);
      b = e + 1;
      ++n;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (const std::size_t h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
      if (line.find('\r') != std::string_view::npos) {
        fail(n, "a carriage return inside the line (CR-only line endings are not supported; use LF or CR LF)");
      }
      const std::vector<std::string_view> tok = tokens(line);
      if (tok.empty()) continue;
      if (tok[0] == "base") {
        read_base(tok, n);
      } else if (tok[0] == "joint") {
        read_joint(tok, n);
      } else {
        fail(n, "unknown keyword " + quoted(tok[0]) + " (expected base or joint)");
      }
    }
    if (base_line_ == 0) fail(0, "no 'base X Y Z YAW' line");
    return q_;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& what) const { throw RobotError(file_, line, what); }

  void extra(const std::vector<std::string_view>& tok, std::size_t want, std::size_t n) const {
    if (tok.size() > want) fail(n, "unexpected " + quoted(tok[want]) + " at the end of the line");
  }

  void read_base(const std::vector<std::string_view>& tok, std::size_t n) {
    double v[4] = {};
    for (std::size_t i = 0; i < 4; ++i) {
      const std::optional<double> x = i + 1 < tok.size() ? number(tok[i + 1]) : std::nullopt;
      if (!x) fail(n, "expected 'base X Y Z YAW' with four finite numbers");
      v[i] = *x;
    }
    extra(tok, 5, n);
    if (base_line_ != 0) fail(n, "a second 'base' line (the first is line " + std::to_string(base_line_) + ")");
    static constexpr const char* kName[3] = {"X", "Y", "Z"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (std::abs(v[i]) > kMaxPoseCoordinate) {
        fail(n, std::string("base ") + kName[i] + " " + num(v[i]) + " is out of range (at most " +
                    num(kMaxPoseCoordinate) + " m in magnitude)");
      }
    }
    if (std::abs(v[3]) > kMaxPoseYaw) {
      fail(n, "base YAW " + num(v[3]) + " is out of range (at most 2 pi = " + num(kMaxPoseYaw) + " in magnitude)");
    }
    q_.base = Eigen::Isometry3d::Identity();
    q_.base.linear() = Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitZ()).toRotationMatrix() * nominal_.linear();
    q_.base.translation() = Eigen::Vector3d(v[0], v[1], nominal_.translation().z() + v[2]);
    base_line_ = n;
  }

  void read_joint(const std::vector<std::string_view>& tok, std::size_t n) {
    if (tok.size() < 3) fail(n, "expected 'joint NAME VALUE'");
    const std::string_view name = tok[1];
    if (const auto p = world::name_problem(name)) fail(n, "the joint name " + quoted(name) + " " + *p);
    const std::optional<double> v = number(tok[2]);
    if (!v) fail(n, "expected 'joint NAME VALUE' with a finite VALUE, got " + quoted(tok[2]));
    extra(tok, 3, n);
    const RobotModel& model = robot_.model();
    const std::optional<std::size_t> j = model.find_joint(name);
    if (!j) fail(n, "the robot has no joint " + quoted(name));
    const Joint& joint = model.joint(*j);
    if (!joint.active()) fail(n, "joint " + quoted(name) + " is fixed");
    if (const auto [it, fresh] = lines_.emplace(joint.name, n); !fresh) {
      fail(n, "joint " + quoted(name) + " is set twice (first at line " + std::to_string(it->second) + ")");
    }
    // Continuous joints have no limits in the URDF: one turn either way.
    const bool continuous = joint.type == JointType::Continuous;
    const double lower = continuous ? -kMaxPoseYaw : joint.lower;
    const double upper = continuous ? kMaxPoseYaw : joint.upper;
    if (*v < lower || *v > upper) {
      fail(n, "joint " + quoted(name) + " = " + num(*v) + " is outside its limits [" + num(lower) + ", " + num(upper) +
                  "]" + (continuous ? " (a continuous joint: one turn either way)" : ""));
    }
    q_.joints[static_cast<Eigen::Index>(joint.dof)] = *v;
  }

  const std::string& file_;
  const Robot& robot_;
  Configuration q_;
  Eigen::Isometry3d nominal_ = Eigen::Isometry3d::Identity();
  std::size_t base_line_ = 0;
  std::map<std::string, std::size_t> lines_;
};

}  // namespace

Configuration parse_pose_text(std::string_view text, const std::string& file, const Robot& robot) {
  return PoseParser(file, robot).parse(text);
}

Configuration load_pose_file(const std::filesystem::path& file, const Robot& robot) {
  return parse_pose_text(world::read_input_file(file, "pose file", "cannot open the pose file"), file.string(), robot);
}

}  // namespace mrmha::robot
