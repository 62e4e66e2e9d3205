#include "mrmha/fullbody/tunnel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "mrmha/footstep/planner.h"
#include "mrmha/footstep/types.h"
#include "mrmha/world/text.h"

namespace mrmha::fullbody {

namespace {

std::string mm(double v) { return world::fixed_text(v, 3); }

void require_param(bool ok, const char* field, double v, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("tunnel: ") + field + " must be " + rule + ", got " + mm(v));
}

}  // namespace

double swing_yaw_offset(const footstep::FootPose& a, const footstep::FootPose& b, double yaw) noexcept {
  const double arc = world::wrap_angle(b.yaw - a.yaw);  // signed, |arc| <= pi
  const double x = world::wrap_angle(yaw - a.yaw);
  if (arc >= 0.0 ? (x >= 0.0 && x <= arc) : (x <= 0.0 && x >= arc)) return 0.0;
  return std::min(std::abs(x), std::abs(world::wrap_angle(yaw - b.yaw)));
}

bool same_pose(const footstep::FootPose& a, const footstep::FootPose& b) noexcept {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(a.z - b.z) < 1e-9 &&
         std::abs(world::wrap_angle(a.yaw - b.yaw)) < 1e-9;
}

void TunnelParams::validate() const {
  require_param(std::isfinite(radius) && radius >= 0.0, "radius", radius, "a finite number >= 0");
  require_param(std::isfinite(heading) && heading >= 0.0, "heading", heading, "a finite number >= 0");
  require_param(std::isfinite(swing_height) && swing_height > 0.0, "swing_height", swing_height, "a finite number > 0");
  require_param(std::isfinite(base_radius) && base_radius >= 0.0, "base_radius", base_radius, "a finite number >= 0");
  require_param(std::isfinite(base_tilt) && base_tilt >= 0.0, "base_tilt", base_tilt, "a finite number >= 0");
  require_param(std::isfinite(base_height_min), "base_height_min", base_height_min, "finite");
  require_param(std::isfinite(base_height_max) && base_height_max > base_height_min, "base_height_max", base_height_max,
                "finite and > base_height_min");
}

Tunnel Tunnel::window(std::size_t first, std::size_t last) const {
  if (!(first < last && last <= steps()))
    throw std::out_of_range("tunnel: window " + std::to_string(first) + ".." + std::to_string(last) +
                            " is not inside stances 0.." + std::to_string(steps()));
  Tunnel t;
  t.stances.assign(stances.begin() + static_cast<std::ptrdiff_t>(first),
                   stances.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  t.moving.assign(moving.begin() + static_cast<std::ptrdiff_t>(first),
                  moving.begin() + static_cast<std::ptrdiff_t>(last));
  t.params = params;
  t.element = element;
  t.plan_first = plan_first + first;
  t.before_midpoint = first > 0 ? std::optional<Eigen::Vector3d>(stances[first - 1].midpoint()) : before_midpoint;
  t.after_midpoint = last < steps() ? std::optional<Eigen::Vector3d>(stances[last + 1].midpoint()) : after_midpoint;
  return t;
}

double Tunnel::base_path_distance(const Eigen::Vector2d& p, std::size_t i) const {
  std::array<Eigen::Vector2d, 3> pts;
  std::size_t n = 0;
  if (i > 0)
    pts[n++] = stances[i - 1].midpoint().head<2>();
  else if (before_midpoint)
    pts[n++] = before_midpoint->head<2>();
  pts[n++] = stances.at(i).midpoint().head<2>();
  if (i + 1 < stances.size())
    pts[n++] = stances[i + 1].midpoint().head<2>();
  else if (after_midpoint)
    pts[n++] = after_midpoint->head<2>();
  double best = (p - pts[0]).norm();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Eigen::Vector2d ab = pts[k + 1] - pts[k];
    const double l2 = ab.squaredNorm();
    const double t = l2 <= 0.0 ? 0.0 : std::clamp((p - pts[k]).dot(ab) / l2, 0.0, 1.0);
    best = std::min(best, (p - (pts[k] + t * ab)).norm());
  }
  return best;
}

Eigen::Vector3d TunnelStance::midpoint() const { return 0.5 * (left.position() + right.position()); }

Tunnel make_bipedal_tunnel(const world::World& world, const std::vector<footstep::FootstepState>& states,
                           const TunnelParams& params, std::size_t plan_first, std::string element) {
  params.validate();
  if (states.size() < 2)
    throw std::invalid_argument("tunnel: a segment needs at least 2 states, got " + std::to_string(states.size()));
  Tunnel t;
  t.params = params;
  t.element = std::move(element);
  t.plan_first = plan_first;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const footstep::FootstepState& s = states[i];
    TunnelStance st;
    st.left = s.left;
    st.right = s.right;
    for (const footstep::Foot f : {footstep::Foot::Left, footstep::Foot::Right}) {
      const footstep::FootPose& p = s.foot(f);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.yaw))
        throw std::invalid_argument("plan state " + std::to_string(plan_first + i) + ": the " + footstep::to_string(f) +
                                    " foot pose is not finite");
      // The surface under the sole frame's centre (the footstep lattice placed the whole sole on it).
      const auto hit = world.surfaces().support_at(p.planar(), p.z - footstep::kGoalHeightTolerance,
                                                   p.z + footstep::kGoalHeightTolerance);
      if (!hit)
        throw std::invalid_argument("plan state " + std::to_string(plan_first + i) + ": the " + footstep::to_string(f) +
                                    " sole at (" + mm(p.x) + ", " + mm(p.y) + ", " + mm(p.z) +
                                    ") stands on no surface of scene '" + world.scene().name +
                                    "' (a plan of another scene?)");
      (f == footstep::Foot::Left ? st.left_surface : st.right_surface) = hit->surface;
    }
    if (i > 0) {
      const TunnelStance& prev = t.stances.back();
      const bool left_moved = !same_pose(prev.left, st.left);
      const bool right_moved = !same_pose(prev.right, st.right);
      if (left_moved && right_moved)
        throw std::invalid_argument("plan states " + std::to_string(plan_first + i - 1) + " -> " +
                                    std::to_string(plan_first + i) +
                                    ": both feet move (a bipedal step moves exactly one foot)");
      if (!left_moved && !right_moved) {
        // A step in place (the footstep lattice allows one: it passes the turn to the other foot): the foot
        // whose turn it is lifts and lands where it was - the other one than the last step's, or the first
        // state's `next`.
        t.moving.push_back(t.moving.empty() ? states[0].next : footstep::other(t.moving.back()));
      } else {
        t.moving.push_back(left_moved ? footstep::Foot::Left : footstep::Foot::Right);
      }
    }
    t.stances.push_back(st);
  }
  return t;
}

}  // namespace mrmha::fullbody
