#pragma once
// Pieces `mrmha plan` shares between its bipedal mode (plan_command.cpp) and
// its multi-representation mode (plan_multi.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mrmha/world/scene.h"

namespace mrmha::cli {

/// Invalid random starts are redrawn up to this many times each.
constexpr int kMaxRedraws = 100;
/// At most this many expanded states are drawn in the SVG (evenly thinned beyond).
constexpr std::size_t kMaxDrawnExpansions = 20000;

struct Start {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  int redrawn = 0;  // invalid draws thrown away before this one
};

/// The median and mean of a sample; NaN when it is empty (nothing to summarise).
inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// `v` with `digits` decimals, "n/a" when it is NaN (no runs to summarise).
inline std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

inline std::string number_text(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", d);
  return buf;
}

/// The starts of a plan command: the one given (its z defaulting to the start
/// region's, or 0), or n valid ones drawn uniformly (seeded) from the scene's
/// start region, each invalid draw redrawn up to kMaxRedraws times (then kept:
/// it is planned and reported invalid, and counted in never_valid).
inline std::vector<Start> make_starts(const world::Scene& scene, const std::optional<Start>& given, std::uint64_t n,
                                      std::uint64_t seed, const std::function<bool(const Start&)>& valid,
                                      int& redrawn_total, std::size_t& never_valid) {
  std::vector<Start> starts;
  redrawn_total = 0;
  never_valid = 0;
  if (given) {
    starts.push_back(*given);
    if (std::isnan(starts.back().z)) starts.back().z = scene.start ? scene.start->z : 0.0;
    return starts;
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
        ++never_valid;
        break;
      }
      ++s.redrawn;
    }
    redrawn_total += s.redrawn;
    starts.push_back(s);
  }
  return starts;
}

}  // namespace mrmha::cli
