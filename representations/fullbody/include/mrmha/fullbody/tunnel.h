#pragma once
// Tunnel: the part of the full-body space the tracking phase may search
// (thesis Fig. 2.2, line 8: "construct a tunnel tau around pi_ad"), built
// from one segment of a low-dimensional plan. docs/fullbody.md, "The tunnel".
//
// A tunnel is a sequence of stances 0..n (the segment's states): each holds
// the end effectors in contact and where (for a bipedal segment both feet:
// their sole frames and support surfaces), and consecutive stances differ by
// one contact moving: the event of step i (stance i -> i+1) is "break the
// contact of `moving[i]` at stance i, make it at stance i+1". A full-body
// state knows the step it is tracking (its stance index and whether the
// moving foot is in the air), so it follows the segment's order of contacts.
//
// The projection of a full-body state (its feet poses and contacts) is
// inside the tunnel when (TunnelParams, stated in docs/fullbody.md):
//  * every foot in contact is at the stance's foothold (the contacts are the
//    segment's: a contact is made only at the next foothold);
//  * a swinging foot's sole frame lies within `radius` (x-y) of the straight
//    segment between its two footholds, its yaw within `heading` of the arc
//    of yaws between its two footholds' yaws (swing_yaw_offset: a step that
//    turns the foot in place, 0.39 rad, is inside), its height at most
//    `swing_height` above the higher foothold;
//  * the base (root link origin) lies within `base_radius` (x-y) of the
//    polyline through the midpoints of stances i - 1, i and i + 1 (those
//    that exist; i: the state's stance), its yaw within `heading` of the
//    mean foothold yaw of stance i,
//    |roll| and |pitch| at most `base_tilt`, its height within
//    [base_height_min, base_height_max] above the lower stance foothold.
// The goal of the tracking search is double support at the last stance.
//
// Design for ladder and crawl segments: the same contact sequence with hands
// and knees. Only bipedal segments are built (make_bipedal_tunnel); the
// ladder and crawl segments of this planner are executed by their
// controllers (docs/multirep.md), so nothing needs tracking there yet.
//
// Threads: a value type; const members are thread-safe.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/footstep/footstep_graph.h"
#include "mrmha/footstep/types.h"
#include "mrmha/world/world.h"

namespace mrmha::fullbody {

struct TunnelParams {
  double radius = 0.12;           // metres: swing foot x-y from the segment between its footholds
  double heading = 0.35;          // radians: swing foot and base yaw from the tunnel's
  double swing_height = 0.30;     // metres: swing sole at most this above the higher foothold
  double base_radius = 0.30;      // metres: base x-y from the segment between stance midpoints
  double base_tilt = 0.30;        // radians: |roll|, |pitch| of the base
  double base_height_min = 0.55;  // metres above the lower foothold of the stance
  double base_height_max = 1.10;
  /// Throws std::invalid_argument naming the first bad field (finite, > 0, min < max).
  void validate() const;
};

/// One stance: both feet in contact.
struct TunnelStance {
  footstep::FootPose left;
  footstep::FootPose right;
  std::size_t left_surface = 0;  // into world.surfaces().surfaces()
  std::size_t right_surface = 0;
  [[nodiscard]] const footstep::FootPose& foot(footstep::Foot f) const {
    return f == footstep::Foot::Left ? left : right;
  }
  [[nodiscard]] std::size_t surface(footstep::Foot f) const {
    return f == footstep::Foot::Left ? left_surface : right_surface;
  }
  /// Midpoint of the two sole frames (x, y, z).
  [[nodiscard]] Eigen::Vector3d midpoint() const;
};

struct Tunnel {
  std::vector<TunnelStance> stances;   // 0 .. n, n >= 1
  std::vector<footstep::Foot> moving;  // moving[i]: the foot of step i (size n)
  TunnelParams params;
  std::string element;         // what the segment crosses ("stairs_b"), for messages
  std::size_t plan_first = 0;  // index of stance 0 in the plan's states (messages, output)
  /// A window's context (window()): the midpoints of the segment's stances just before its first and just
  /// after its last, which the base polyline of its end stances runs through as the segment's does.
  std::optional<Eigen::Vector3d> before_midpoint;
  std::optional<Eigen::Vector3d> after_midpoint;

  [[nodiscard]] std::size_t steps() const noexcept { return moving.size(); }
  /// The stance foot of step i (the one that stays).
  [[nodiscard]] footstep::Foot stance_foot(std::size_t i) const { return footstep::other(moving.at(i)); }
  /// Stances first..last and their steps as a tunnel of its own (stance 0 of it is stance `first` here;
  /// plan_first moves along; the base polyline keeps the neighbouring stances as context), admitting at each
  /// of its stances exactly what this tunnel admits there. Throws std::out_of_range unless
  /// first < last <= steps().
  [[nodiscard]] Tunnel window(std::size_t first, std::size_t last) const;
  /// x-y distance from p to the base polyline of stance i: through the midpoints of stances i - 1, i, i + 1
  /// (those that exist, or the window's context).
  [[nodiscard]] double base_path_distance(const Eigen::Vector2d& p, std::size_t i) const;
  /// Contact events left from stance i (in double support: swinging = false): 2 (n - i) - swinging.
  [[nodiscard]] std::size_t remaining_events(std::size_t i, bool swinging) const noexcept {
    return 2 * (steps() - i) - (swinging ? 1 : 0);
  }
};

/// How far (radians, >= 0) `yaw` lies outside the shorter arc of yaws from a.yaw to b.yaw: 0 on the arc,
/// else the distance to its nearer end (the swing foot's heading rule above).
[[nodiscard]] double swing_yaw_offset(const footstep::FootPose& a, const footstep::FootPose& b, double yaw) noexcept;

/// Two foot poses equal within 1e-9 (metres; radians, the yaw difference wrapped).
[[nodiscard]] bool same_pose(const footstep::FootPose& a, const footstep::FootPose& b) noexcept;

/// The tunnel of a bipedal segment: `states` are its stances in order (the
/// plan's states first..last). Each foothold must stand on a support surface
/// of `world` (within footstep::kGoalHeightTolerance of its z), and at most
/// one foot may move between consecutive states (none: a step in place, which
/// the footstep lattice allows to pass the turn: the foot whose turn it is, the
/// other one than the last step's, or the first state's `next`, lifts and
/// lands where it was). Throws
/// std::invalid_argument naming the state (offset by `plan_first`), e.g.
/// "plan state 42: the left sole at (9.875, 9.815, 0.540) stands on no
/// surface of scene 'industrial' (a plan of another scene?)".
[[nodiscard]] Tunnel make_bipedal_tunnel(const world::World& world, const std::vector<footstep::FootstepState>& states,
                                         const TunnelParams& params = {}, std::size_t plan_first = 0,
                                         std::string element = {});

}  // namespace mrmha::fullbody
