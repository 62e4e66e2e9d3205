#include "mrmha/fullbody/tunnel.h"

#include <cmath>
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

bool same_pose(const footstep::FootPose& a, const footstep::FootPose& b) {
  return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(a.z - b.z) < 1e-9 &&
         std::abs(world::wrap_angle(a.yaw - b.yaw)) < 1e-9;
}

}  // namespace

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
      if (left_moved == right_moved)
        throw std::invalid_argument(
            "plan states " + std::to_string(plan_first + i - 1) + " -> " + std::to_string(plan_first + i) + ": " +
            (left_moved ? "both feet move" : "no foot moves") + " (a bipedal step moves exactly one foot)");
      t.moving.push_back(left_moved ? footstep::Foot::Left : footstep::Foot::Right);
    }
    t.stances.push_back(st);
  }
  return t;
}

}  // namespace mrmha::fullbody
