#include "mrmha/macro/dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "mrmha/robot/robot.h"

namespace mrmha::macro {

namespace dataset_detail {

const char* foot_name(footstep::Foot f) { return f == footstep::Foot::Left ? "left" : "right"; }

/// The whole-body configuration at time t of the waypoints first..last (times non-decreasing; where they do
/// not grow, by index).
robot::Configuration at_time(const std::vector<fullbody::Waypoint>& w, std::size_t first, std::size_t last, double u) {
  const double t0 = w[first].time;
  const double t1 = w[last].time;
  const bool timed = t1 > t0 + 1e-12 && std::isfinite(t0) && std::isfinite(t1);
  if (!timed) {
    const double x = u * static_cast<double>(last - first);
    const auto i = std::min(last - 1, first + static_cast<std::size_t>(std::floor(x)));
    return fullbody::interpolate(w[i].q, w[i + 1].q, std::clamp(x - static_cast<double>(i - first), 0.0, 1.0));
  }
  const double t = t0 + u * (t1 - t0);
  std::size_t i = first;
  while (i + 1 < last && w[i + 1].time <= t) ++i;
  const double dt = w[i + 1].time - w[i].time;
  const double f = dt > 1e-12 ? std::clamp((t - w[i].time) / dt, 0.0, 1.0) : 1.0;
  return fullbody::interpolate(w[i].q, w[i + 1].q, f);
}

bool in_contact(const fullbody::Waypoint& w, footstep::Foot f) {
  return f == footstep::Foot::Left ? w.left_contact : w.right_contact;
}

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw DatasetError(name + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> t;
  std::string s;
  while (in >> s) t.push_back(s);
  return t;
}

double number(const std::string& s, const std::string& name, std::size_t line, const std::string& what) {
  double v = 0.0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    fail(name, line, what + ": '" + s + "' is not a finite number");
  return v;
}

}  // namespace dataset_detail

std::vector<StepSample> StepDataset::of_foot(footstep::Foot f) const {
  std::vector<StepSample> r;
  for (const StepSample& s : steps)
    if (s.foot == f) r.push_back(s);
  return r;
}

std::vector<std::string> step_dof_names(const LegKinematics& legs) {
  std::vector<std::string> n = legs.names();
  n.insert(n.end(), {"com_x", "com_y", "com_z"});
  return n;
}

std::vector<StepSample> extract_steps(const LegKinematics& legs, const fullbody::FullBodyTrajectory& trajectory,
                                      const std::string& source, const ExtractOptions& options) {
  using dataset_detail::in_contact;
  if (options.frames < 2) throw std::invalid_argument("macro: a step needs at least 2 frames");
  const std::vector<fullbody::Waypoint>& w = trajectory.waypoints;
  const robot::Robot& robot = legs.robot();
  const std::unique_ptr<robot::RobotContext> ctx = robot.make_context();
  std::vector<StepSample> out;
  std::size_t from = 0;  // where the previous contact was made
  std::size_t index = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    for (footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
      if (!(in_contact(w[i - 1], f) && !in_contact(w[i], f))) continue;
      // The break of f at i: find the make.
      std::size_t make = i;
      while (make < w.size() && !in_contact(w[make], f)) ++make;
      if (make >= w.size()) return out;  // the trajectory ends in the air
      if (!in_contact(w[from], footstep::other(f))) {
        from = make;
        continue;
      }
      const footstep::Foot stance = footstep::other(f);
      StepSample s;
      s.foot = f;
      s.source = source + ":" + std::to_string(index++);
      s.frames.resize(static_cast<Eigen::Index>(options.frames), static_cast<Eigen::Index>(kStepDofs));
      Eigen::Isometry3d stance_world = Eigen::Isometry3d::Identity();
      for (std::size_t k = 0; k < options.frames; ++k) {
        const double u = static_cast<double>(k) / static_cast<double>(options.frames - 1);
        const robot::Configuration q = dataset_detail::at_time(w, from, make, u);
        const Eigen::VectorXd lj = legs.legs(q);
        if (k == 0) stance_world = q.base * legs.sole_in_root(stance, lj);
        const Eigen::Vector3d com = stance_world.inverse() * robot.center_of_mass(q, *ctx);
        const auto row = static_cast<Eigen::Index>(k);
        s.frames.row(row).head(static_cast<Eigen::Index>(kLegJoints)) = lj.transpose();
        s.frames.row(row).tail(3) = com.transpose();
        if (k == 0) s.start = legs.swing_in_stance(f, lj);
        if (k + 1 == options.frames) s.end = legs.swing_in_stance(f, lj);
      }
      from = make;
      if (s.end.z() - s.start.z() >= options.min_climb) out.push_back(std::move(s));
    }
  }
  return out;
}

void write_dataset(const StepDataset& data, std::ostream& out) {
  out << "mrmha-macro-steps 1\n"
      << "# docs/macro_actions.md, \"Data set\": per step its swing foot, source, the swing sole in the stance\n"
      << "# sole frame at the first and last frame (dx dy dz), then one line per frame of the DOFs below.\n"
      << "frames " << data.frames << "\ndofs";
  for (const std::string& n : data.dofs) out << ' ' << n;
  out << '\n' << std::setprecision(9);
  for (const StepSample& s : data.steps) {
    out << "step " << dataset_detail::foot_name(s.foot) << ' ' << s.source;
    for (int i = 0; i < 3; ++i) out << ' ' << s.start[i];
    for (int i = 0; i < 3; ++i) out << ' ' << s.end[i];
    out << '\n';
    for (Eigen::Index r = 0; r < s.frames.rows(); ++r) {
      for (Eigen::Index c = 0; c < s.frames.cols(); ++c) out << (c == 0 ? "" : " ") << s.frames(r, c);
      out << '\n';
    }
  }
}

void write_dataset_file(const StepDataset& data, const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw DatasetError(path.string() + ": cannot open for writing");
  write_dataset(data, f);
  f.close();
  if (!f) throw DatasetError(path.string() + ": write failed");
}

StepDataset parse_dataset(const std::string& text, const std::string& name) {
  using dataset_detail::fail;
  using dataset_detail::number;
  StepDataset d;
  d.dofs.clear();
  std::istringstream in(text);
  std::string line;
  std::size_t ln = 0;
  enum class Want { Magic, Frames, Dofs, Step, Frame } want = Want::Magic;
  StepSample* cur = nullptr;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++ln;
    const std::vector<std::string> t = dataset_detail::tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    switch (want) {
      case Want::Magic:
        if (t.size() != 2 || t[0] != "mrmha-macro-steps")
          fail(name, ln, "not a step data set (expected 'mrmha-macro-steps 1')");
        if (t[1] != "1") fail(name, ln, "version " + t[1] + " is not supported (1 is)");
        want = Want::Frames;
        break;
      case Want::Frames: {
        if (t.size() != 2 || t[0] != "frames") fail(name, ln, "expected 'frames N'");
        const double f = number(t[1], name, ln, "frames");
        if (f < 2 || f > 10000 || f != std::floor(f)) fail(name, ln, "frames must be an integer in 2..10000");
        d.frames = static_cast<std::size_t>(f);
        want = Want::Dofs;
        break;
      }
      case Want::Dofs:
        if (t[0] != "dofs") fail(name, ln, "expected 'dofs NAME...'");
        if (t.size() != kStepDofs + 1)
          fail(name, ln, "expected " + std::to_string(kStepDofs) + " DOF names, got " + std::to_string(t.size() - 1));
        d.dofs.assign(t.begin() + 1, t.end());
        want = Want::Step;
        break;
      case Want::Step: {
        if (t[0] != "step") fail(name, ln, "expected 'step FOOT SOURCE dx dy dz dx dy dz'");
        if (t.size() != 9) fail(name, ln, "a step line has 9 fields, this one " + std::to_string(t.size()));
        StepSample s;
        if (t[1] == "left") {
          s.foot = footstep::Foot::Left;
        } else if (t[1] == "right") {
          s.foot = footstep::Foot::Right;
        } else {
          fail(name, ln, "the swing foot is 'left' or 'right', not '" + t[1] + "'");
        }
        s.source = t[2];
        for (int i = 0; i < 3; ++i) {
          s.start[i] = number(t[3 + static_cast<std::size_t>(i)], name, ln, "start");
          s.end[i] = number(t[6 + static_cast<std::size_t>(i)], name, ln, "end");
        }
        s.frames.resize(static_cast<Eigen::Index>(d.frames), static_cast<Eigen::Index>(kStepDofs));
        d.steps.push_back(std::move(s));
        cur = &d.steps.back();
        rows = 0;
        want = Want::Frame;
        break;
      }
      case Want::Frame:
        if (t.size() != kStepDofs)
          fail(name, ln,
               "frame " + std::to_string(rows) + " of step '" + cur->source + "' has " + std::to_string(t.size()) +
                   " numbers, expected " + std::to_string(kStepDofs) +
                   (t[0] == "step" ? " (the step before has too few frames)" : ""));
        for (std::size_t c = 0; c < kStepDofs; ++c)
          cur->frames(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(c)) =
              number(t[c], name, ln, "frame " + std::to_string(rows) + ", " + d.dofs[c]);
        if (++rows == d.frames) want = Want::Step;
        break;
    }
  }
  if (want == Want::Magic) fail(name, ln, "empty file (expected 'mrmha-macro-steps 1')");
  if (want == Want::Frames || want == Want::Dofs) fail(name, ln, "ends before its header is complete");
  if (want == Want::Frame)
    fail(name, ln,
         "ends inside step '" + cur->source + "' (" + std::to_string(rows) + " of " + std::to_string(d.frames) +
             " frames)");
  return d;
}

StepDataset read_dataset(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DatasetError(path.string() + ": cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return parse_dataset(s.str(), path.string());
}

}  // namespace mrmha::macro
