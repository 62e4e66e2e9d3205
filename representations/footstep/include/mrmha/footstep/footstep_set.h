#pragma once
// FootstepSet: the motion primitives and controller limits of the bipedal
// representation (thesis 2.5.3: moves (dx, dy, dtheta) of the target foot
// relative to the stance foot), and the step costs.
//
// A primitive is written for the LEFT foot stepping relative to the stance
// (right) foot's sole frame: (dx forward, dy to the left, dtheta
// counter-clockwise). The right foot uses the mirror image (dx, -dy, -dtheta).
//
// File format (YAML; every key optional except steps; units metres, radians):
//
//   name: atlas_v3_default
//   steps:                       # [dx, dy, dtheta] of the left foot in the right foot's frame
//     - [0.20, 0.22, 0.0]
//   limits:                      # the controller constraints Q on every step (after snapping)
//     max_length: 0.40           # |dx| of the target foot in the stance frame
//     min_width: 0.14            # dy (towards the target foot's side), lower bound
//     max_width: 0.40            # dy upper bound
//     max_rotation: 0.45         # |dtheta|
//     max_toe_in: 0.32           # the moving foot turned towards the stance foot (dtheta < 0) by at most this
//     max_step_up: 0.22          # target surface at most this above the stance surface
//     max_step_down: 0.22        # ... and at most this below it
//     foot_gap: 0.01             # the two soles never come closer than this (no overlap)
//   costs:
//     step: 0.2                  # per step (must be >= the anchor field's quantisation)
//     up: 1.0                    # per metre climbed, on top of the 3D distance the foot moves
//     down: 0.5                  # per metre descended
//   snap:
//     window: 0.04               # a target off every surface is moved along the stance
//                                # heading by up to this (lattice steps) to find support
//   swing:
//     height: 0.15               # the swing foot clears the higher of the two surfaces by this
//
// Errors: mrmha::InputError "FILE:LINE: what is wrong" (unknown keys,
// non-numbers, values out of range, steps outside the limits, no steps).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace mrmha::humanoid {
class Robot;
}

namespace mrmha::footstep {

struct StepPrimitive {
  double dx = 0.0;
  double dy = 0.0;
  double dtheta = 0.0;
};

struct StepLimits {
  double max_length = 0.40;
  double min_width = 0.14;
  double max_width = 0.40;
  double max_rotation = 0.45;
  double max_toe_in = 0.45;  // toe-in (dtheta < 0 for the left foot) is limited by the hips' inward yaw range
  double max_step_up = 0.22;
  double max_step_down = 0.22;
  double foot_gap = 0.01;
};

struct StepCosts {
  double step = 0.2;
  double up = 1.0;
  double down = 0.5;
};

struct FootstepSet {
  std::string name;
  std::string file;  // "" when built in code
  std::vector<StepPrimitive> steps;
  StepLimits limits;
  StepCosts costs;
  double snap_window = 0.04;
  double swing_height = 0.15;

  /// The largest 3D distance the moving foot can travel in one step within
  /// the limits (from its old place beside the stance foot to its new one).
  [[nodiscard]] double max_foot_travel() const;
  /// Checks ranges and that every primitive lies within the limits; throws
  /// std::invalid_argument naming the problem.
  void validate() const;
};

/// Reads a footstep set file. Throws mrmha::InputError.
[[nodiscard]] FootstepSet load_footstep_set(const std::filesystem::path& file);
/// Parses YAML text; `file` names it in errors.
[[nodiscard]] FootstepSet parse_footstep_set(const std::string& yaml, const std::string& file);
/// The set as YAML text in the format above (parse_footstep_set reads it back exactly).
[[nodiscard]] std::string to_yaml(const FootstepSet& set);

/// The default set of a robot, derived from its leg geometry at the
/// description's nominal pose (docs/footsteps.md): the nominal stance width w
/// (lateral distance between the soles), the leg length l (hip joint to sole),
/// the sole length; max_toe_in = the sum of both hips' inward yaw ranges minus
/// 0.02 (Atlas: 0.32: no 22.5 deg toe-in step, so none is in the set); max_length = 0.45 l, widths [max(w - 0.08, sole
/// width + gap), w + 0.16], steps forward 0.1 .. max_length in 0.1 m, back 0.1, sideways at w +- 0.08, turns of +-22.5
/// deg; max step up/down 0.25 l.
[[nodiscard]] FootstepSet default_footstep_set(const humanoid::Robot& robot);

}  // namespace mrmha::footstep
