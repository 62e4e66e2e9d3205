#include "mrmha/heuristics/inflation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "mrmha/world/support.h"
#include "mrmha/world/text.h"

namespace mrmha::heuristics {

namespace {

/// Points exactly on a region's border belong to it.
constexpr double kBorder = 1e-9;
/// Height band of a ladder's strips around the floor or landing height.
constexpr double kLadderBand = 0.3;

std::string shortest(double v) { return world::shortest_text(v); }

double checked_gain(const char* who, double gain) {
  if (!std::isfinite(gain) || gain < 0.0) {
    throw std::invalid_argument(std::string(who) + ": the gain must be finite and >= 0, got " + shortest(gain));
  }
  return gain;
}

double region_factor(const std::vector<InflationRegion>& regions, double gain, const Eigen::Vector3d& p) noexcept {
  if (!p.allFinite()) return 1.0;
  double best = 1.0;
  for (const InflationRegion& g : regions) {
    if (p.z() < g.z_min - kBorder || p.z() > g.z_max + kBorder) continue;
    const double dx = p.x() - g.origin.x();
    const double dy = p.y() - g.origin.y();
    const double c = std::cos(g.yaw);
    const double s = std::sin(g.yaw);
    const double a = c * dx + s * dy;
    const double b = -s * dx + c * dy;
    if (a < g.a_min - kBorder || a > g.a_max + kBorder || std::abs(b) > g.b_half + kBorder) continue;
    const double u = std::clamp(std::abs(b) / g.u_half, 0.0, g.u_max);
    best = std::max(best, 1.0 + gain * u * u);
  }
  return best;
}

}  // namespace

StairInflation::StairInflation(const world::Scene& scene, double gain) : gain_(checked_gain("stair inflation", gain)) {
  world::validate_scene(scene);
  for (const world::Staircase& s : scene.staircases) {
    InflationRegion g;
    g.origin = Eigen::Vector2d(s.pose.x, s.pose.y);
    g.yaw = s.pose.yaw;
    g.a_min = -s.run;
    g.a_max = s.length() + s.run;
    g.b_half = 0.5 * s.width;
    g.z_min = s.pose.z - s.rise;
    g.z_max = s.pose.z + s.climb() + s.rise;
    g.u_half = 0.5 * s.width;
    g.u_max = 1.0;
    regions_.push_back(g);
  }
}

double StairInflation::factor(const Eigen::Vector3d& foot_point) const noexcept {
  return region_factor(regions_, gain_, foot_point);
}

LadderPlatformInflation::LadderPlatformInflation(const world::Scene& scene, double gain, double depth)
    : gain_(checked_gain("ladder platform inflation", gain)), depth_(depth) {
  if (!std::isfinite(depth) || !(depth > 0.0)) {
    throw std::invalid_argument("ladder platform inflation: the depth must be finite and > 0, got " + shortest(depth));
  }
  const world::SupportSurfaces surfaces(scene);  // validates the scene
  for (const world::Ladder& l : scene.ladders) {
    InflationRegion g;
    g.origin = Eigen::Vector2d(l.pose.x, l.pose.y);
    g.yaw = l.pose.yaw;
    g.b_half = 0.5 * (l.width + 1.0);
    g.u_half = 0.5 * l.width;
    g.u_max = 2.0;
    // In front of the ladder, on the floor at its foot.
    g.a_min = -depth;
    g.a_max = 0.0;
    g.z_min = l.pose.z - kLadderBand;
    g.z_max = l.pose.z + kLadderBand;
    regions_.push_back(g);
    // The top landing, beyond the top rung.
    const std::optional<world::SupportHit> top = surfaces.ladder_top(l);
    if (!top) continue;
    const double t = l.top_rung_height() * std::tan(l.incline);
    g.a_min = t;
    g.a_max = t + world::SupportSurfaces::kLadderReach + depth;
    g.z_min = top->height - kLadderBand;
    g.z_max = top->height + kLadderBand;
    regions_.push_back(g);
  }
}

double LadderPlatformInflation::factor(const Eigen::Vector3d& foot_point) const noexcept {
  return region_factor(regions_, gain_, foot_point);
}

}  // namespace mrmha::heuristics
