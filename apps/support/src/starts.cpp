#include "mrmha/cli/starts.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "mrmha/cli/args.h"
#include "mrmha/robot/pose_file.h"

namespace mrmha::cli {

void require_goal(const world::Scene& scene, const std::string& name) {
  if (scene.find_goal(name) != nullptr) return;
  std::string names;
  for (const world::Goal& g : scene.goals) names += (names.empty() ? "" : ", ") + g.name;
  throw std::runtime_error(scene.file + ": scene '" + scene.name + "' has no goal '" + name +
                           "' (goals: " + (names.empty() ? "none" : names) + ")");
}

heuristics::FieldProgress field_progress_printer(const std::string& whose, double time_limit) {
  return [whose, time_limit](const char* field, double seconds) {
    std::fprintf(stderr, "%s: building the %s, %.1f s so far (time limit %g s)\n", whose.c_str(), field, seconds,
                 time_limit);
  };
}

Start parse_start(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(d)) {
      throw UsageError("option --start: '" + item + "' in '" + text + "' is not a finite number");
    }
    v.push_back(d);
  }
  if (v.size() != 3 && v.size() != 4) {
    throw UsageError("option --start: expected X,Y,THETA or X,Y,THETA,Z (metres, radians), got '" + text + "'");
  }
  // Beyond these a start has no meaningful value left (a yaw of 1e17 rad was reported start_unsupported, "step
  // narrower than min_width"): the limits of the pose files and of the scenes' coordinates.
  static constexpr const char* kNames[4] = {"X", "Y", "THETA", "Z"};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double limit = i == 2 ? robot::kMaxPoseYaw : world::kMaxCoordinate;
    if (std::abs(v[i]) > limit) {
      std::array<char, 32> value{}, bound{};
      std::snprintf(value.data(), value.size(), "%.6g", v[i]);
      std::snprintf(bound.data(), bound.size(), "%.6g", limit);
      throw UsageError("option --start: " + std::string(kNames[i]) + " " + value.data() + " is out of range (at most " +
                       (i == 2 ? "2 pi = " : "") + bound.data() + (i == 2 ? " rad" : " m") + " in magnitude)");
    }
  }
  Start s;
  s.x = v[0];
  s.y = v[1];
  s.yaw = v[2];
  s.z = v.size() == 4 ? v[3] : std::nan("");
  return s;
}

Starts make_starts(const world::Scene& scene, const std::optional<Start>& given, std::uint64_t n, std::uint64_t seed,
                   const std::function<bool(const Start&)>& valid) {
  Starts out;
  if (given) {
    out.starts.push_back(*given);
    if (std::isnan(out.starts.back().z)) out.starts.back().z = scene.start ? scene.start->z : 0.0;
    return out;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(scene.start->min.x(), scene.start->max.x());
  std::uniform_real_distribution<double> uy(scene.start->min.y(), scene.start->max.y());
  std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi);
  for (std::uint64_t i = 0; i < n; ++i) {
    Start s;
    for (int attempt = 0;; ++attempt) {
      s.x = ux(rng);
      s.y = uy(rng);
      s.yaw = uyaw(rng);
      s.z = scene.start->z;
      if (valid(s)) break;
      if (attempt == kMaxRedraws) {
        ++out.never_valid;
        break;
      }
      ++s.redrawn;
    }
    out.redrawn += s.redrawn;
    out.starts.push_back(s);
  }
  return out;
}

}  // namespace mrmha::cli
