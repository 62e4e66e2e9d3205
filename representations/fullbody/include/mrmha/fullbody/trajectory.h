#pragma once
// FullBodyTrajectory: the output of the tracking phase, a sequence of
// whole-body configurations with time stamps and contact flags
// (docs/fullbody.md, "Output"). Consecutive waypoints are joined by the
// interpolation stated in `interpolation`: base translation and joints
// linear, base orientation by slerp, at most `max_translation` metres of base
// translation, `max_rotation` radians of base rotation and `max_joint`
// radians of any joint per interpolated sub-step (the same rule the tracking
// graph checks its edges with and the validator re-checks).
// A value type.

#include <cstddef>
#include <vector>

#include "mrmha/robot/configuration.h"

namespace mrmha::fullbody {

struct Interpolation {
  double max_translation = 0.01;  // metres of base translation per sub-step
  double max_rotation = 0.05;     // radians of base rotation per sub-step
  double max_joint = 0.05;        // radians of any joint per sub-step
};

/// The number of sub-steps between a and b (>= 1): ceil of the largest of
/// translation / max_translation, rotation angle / max_rotation and joint
/// change / max_joint, less 1e-9 (a joint primitive of exactly 2 x max_joint is
/// 2 sub-steps, not 3). As a double: +inf when a change is not finite. The one
/// definition the tracking search's edge checks and the validator share: they
/// check the same interpolated configurations.
[[nodiscard]] double substep_count(const robot::Configuration& a, const robot::Configuration& b,
                                   const Interpolation& in);
/// substep_count() as a count (std::invalid_argument when it is not finite).
[[nodiscard]] std::size_t substeps(const robot::Configuration& a, const robot::Configuration& b,
                                   const Interpolation& in);
/// The configuration at fraction t in [0, 1] from a to b (see above).
[[nodiscard]] robot::Configuration interpolate(const robot::Configuration& a, const robot::Configuration& b, double t);

struct Waypoint {
  double time = 0.0;  // seconds from the segment's start
  robot::Configuration q;
  bool left_contact = true;  // the foot touches its foothold
  bool right_contact = true;
  std::size_t stance = 0;  // the tunnel stance it is at (swinging: the stance it left)
};

struct FullBodyTrajectory {
  std::vector<Waypoint> waypoints;
  Interpolation interpolation;
};

}  // namespace mrmha::fullbody
