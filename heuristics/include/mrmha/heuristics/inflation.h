#pragma once
// Inflation factors of the footstep heuristics (thesis 2.5.3, heuristics 2
// and 3 of the bipedal list): a factor >= 1 by which an inadmissible heuristic
// multiplies its distance, so that the search prefers foot placements in the
// middle of a flight of stairs (StairInflation) and lined up in front of a
// ladder and on its top landing (LadderPlatformInflation). The factor is 1
// everywhere but in the elements' regions (regions()), where it is 1 + gain u^2
// with u the lateral offset from the element's centre line over a half width
// (clamped); the largest factor counts where regions overlap. The regions:
// docs/heuristics.md, "Inflation factors".
// Errors: the constructors validate the scene and throw std::invalid_argument
// for an invalid scene, a gain that is not finite and >= 0, or a depth that is
// not finite and > 0. factor() of a non-finite point is 1.0.
// Thread safety: immutable after construction; every const member may be
// called from any number of threads at once. Copyable and movable.

#include <vector>

#include <Eigen/Core>

#include "mrmha/world/scene.h"

namespace mrmha::heuristics {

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

}  // namespace mrmha::heuristics
