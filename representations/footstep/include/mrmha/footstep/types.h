#pragma once
// Basic types of the bipedal footstep representation (thesis section 2.5.3):
// which foot, and where a foot is in the world.
//
// A FootPose names the sole frame of a foot: the end-effector frame of the
// robot description (robots/*.yaml, "left_foot" / "right_foot"), whose origin
// is the centre of the sole rectangle and whose x-y plane is the sole plane.
// z is the height of the surface the sole stands on; the sole is always flat
// (roll = pitch = 0), so a pose is (x, y, z, yaw).

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/surface_pose.h"

namespace mrmha::footstep {

enum class Foot : std::uint8_t { Left = 0, Right = 1 };

[[nodiscard]] constexpr Foot other(Foot f) noexcept { return f == Foot::Left ? Foot::Right : Foot::Left; }
[[nodiscard]] constexpr const char* to_string(Foot f) noexcept { return f == Foot::Left ? "left" : "right"; }

/// The sole frame of a foot (see above); a world::SurfacePose of its own type.
struct FootPose : world::SurfacePose {};

/// The sole polygon (local x-y, counter-clockwise) placed at `pose`, in world x-y.
[[nodiscard]] inline std::vector<Eigen::Vector2d> sole_in_world(const FootPose& pose,
                                                                std::span<const Eigen::Vector2d> sole_local) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(sole_local.size());
  for (const Eigen::Vector2d& p : sole_local)
    out.emplace_back(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
  return out;
}

using world::wrap_angle;

}  // namespace mrmha::footstep
