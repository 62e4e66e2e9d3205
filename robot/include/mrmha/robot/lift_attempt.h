#pragma once
// Keeping the better of two failed lift attempts. The lifts of the
// representations (footstep::lift_stance, ladder::lift_ladder_state) try
// several placements and, when none passes, report the attempt that got
// furthest; each ranks its failures into stages (how far an attempt got) and
// this rule breaks the ties the same way for all of them.

namespace mrmha::robot {

/// How far a failed lift attempt got.
struct AttemptRank {
  int stage = 0;           // higher: further (the caller's order of its failures)
  bool ik_failed = false;  // failed in the IK: the smaller `ik_error` is better
  double ik_error = 0.0;   // metres
  bool unstable = false;   // failed the stability test: the larger `margin` is better
  double margin = 0.0;     // metres, positive inside the support polygon
};

/// Whether attempt `a` is better than `b`: a higher stage; at the same stage,
/// for IK failures the smaller error, for unstable ones the larger margin;
/// otherwise false (keep the earlier attempt).
[[nodiscard]] inline bool better_attempt(const AttemptRank& a, const AttemptRank& b) noexcept {
  if (a.stage != b.stage) return a.stage > b.stage;
  if (a.ik_failed) return a.ik_error < b.ik_error;
  if (a.unstable) return a.margin > b.margin;
  return false;
}

}  // namespace mrmha::robot
