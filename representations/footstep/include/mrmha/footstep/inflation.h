#pragma once
// Inflation factors of the footstep heuristics (thesis 2.5.3, heuristics 2
// and 3 of the bipedal list): a factor >= 1 by which an inadmissible heuristic
// multiplies its distance, so that the search prefers foot placements in the
// middle of a flight of stairs and lined up in front of a ladder.
//
// A foot point is the sole centre of a foot on a support surface: (x, y, z)
// with z the surface height. Each factor is 1.0 everywhere except in the
// regions named below, where it is 1 + gain * u^2 with u the lateral offset
// from the element's centre line divided by a half width (clamped). Where
// regions of several elements overlap, the largest factor counts.
//
// StairInflation, per staircase (pose = middle of the front edge of tread 1 at
//   floor level, yaw = climbing direction; a = distance along yaw, b = to the
//   left): the footprint a in [-run, steps * run + run] (the treads plus an
//   approach strip one run deep in front of tread 1 and beyond the last
//   tread), |b| <= width / 2, at heights z in [pose.z - rise, pose.z +
//   climb() + rise]; u = |b| / (width / 2), clamped to [0, 1]. So the factor is
//   1.0 on the centre line and 1 + gain at the sides of the flight.
//
// LadderPlatformInflation, per ladder (pose = the foot, yaw = the direction
//   the climber faces; a, b as above), two strips as wide as the ladder plus
//   1 m (|b| <= (width + 1) / 2):
//   * in front of the ladder, where the climber stands: a in [-depth, 0], at
//     heights within 0.3 m of the foot (pose.z);
//   * the top landing: a in [t, t + SupportSurfaces::kLadderReach + depth]
//     with t = top_rung_height() * tan(incline) (the top rung's axis), at
//     heights within 0.3 m of the landing found by
//     SupportSurfaces::ladder_top() (no top strip when the ladder leads
//     nowhere);
//   u = |b| / (width / 2), clamped to [0, 2]: 1.0 on the ladder's centre
//   line, 1 + gain at its rails, 1 + 4 gain from a ladder width off the line.
//
// The constructors validate the scene and throw std::invalid_argument for an
// invalid scene, a gain that is not finite and >= 0, or a depth that is not
// finite and > 0. factor() of a non-finite point is 1.0.
//
// Thread safety: immutable after construction; every const member may be
// called from any number of threads at once. Copyable and movable.

#include <vector>

#include <Eigen/Core>

#include "mrmha/world/scene.h"

namespace mrmha::footstep {

/// One inflated region: a rectangle in a frame at (x, y) turned by yaw, a height band,
/// and the half width that normalises the lateral offset.
struct InflationRegion {
  Eigen::Vector2d origin{0.0, 0.0};
  double yaw = 0.0;
  double a_min = 0.0;  // along yaw
  double a_max = 0.0;
  double b_half = 0.0;  // |b| <= b_half (to the left of yaw)
  double z_min = 0.0;
  double z_max = 0.0;
  double u_half = 1.0;  // u = |b| / u_half
  double u_max = 1.0;   // u is clamped to [0, u_max]
};

class StairInflation {
 public:
  explicit StairInflation(const world::Scene& scene, double gain = 4.0);

  /// 1 + gain * u^2 on a staircase's footprint, 1.0 elsewhere (see the header comment).
  [[nodiscard]] double factor(const Eigen::Vector3d& foot_point) const noexcept;

  [[nodiscard]] double gain() const noexcept { return gain_; }
  /// One region per staircase, in the scene's order.
  [[nodiscard]] const std::vector<InflationRegion>& regions() const noexcept { return regions_; }

 private:
  double gain_;
  std::vector<InflationRegion> regions_;
};

class LadderPlatformInflation {
 public:
  explicit LadderPlatformInflation(const world::Scene& scene, double gain = 4.0, double depth = 1.0);

  /// 1 + gain * u^2 in front of a ladder and on its top landing, 1.0 elsewhere (see the header comment).
  [[nodiscard]] double factor(const Eigen::Vector3d& foot_point) const noexcept;

  [[nodiscard]] double gain() const noexcept { return gain_; }
  [[nodiscard]] double depth() const noexcept { return depth_; }
  /// The regions: for each ladder, the strip in front of it, then its top landing (if any).
  [[nodiscard]] const std::vector<InflationRegion>& regions() const noexcept { return regions_; }

 private:
  double gain_;
  double depth_;
  std::vector<InflationRegion> regions_;
};

}  // namespace mrmha::footstep
