#pragma once
// FootstepSet: the motion primitives and controller limits of the bipedal
// representation (thesis 2.5.3: moves (dx, dy, dtheta) of the target foot
// relative to the stance foot), and the step costs.
//
// A primitive is written for the LEFT foot stepping relative to the stance
// (right) foot's sole frame: (dx forward, dy to the left, dtheta
// counter-clockwise). The right foot uses the mirror image (dx, -dy, -dtheta).
// The YAML file format, with every key and its meaning: docs/footsteps.md,
// "The footstep set file".
//
// Errors: mrmha::InputError "FILE:LINE: what is wrong", at the line of the value
// that is wrong (unknown keys, non-numbers, values out of range, steps outside
// the limits, no steps, more than kMaxFootstepSteps steps, a name that is not
// valid UTF-8 or holds control characters). Every length limit (limits.*,
// snap.window, swing.height) is at most kMaxStepLength metres, costs at most
// kMaxStepCost: the goal's fields are sized by them.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mrmha::robot {
class Robot;
}

namespace mrmha::footstep {

/// At most this many steps in a set (each is tried at every expansion).
inline constexpr std::size_t kMaxFootstepSteps = 256;
/// Every length of a set (limits, snap window, swing height) is at most this many metres.
inline constexpr double kMaxStepLength = 5.0;
/// Every cost of a set is at most this.
inline constexpr double kMaxStepCost = 1e6;
/// Footstep set files are at most 1 MiB.
inline constexpr std::uintmax_t kMaxFootstepFileBytes = std::uintmax_t{1} << 20;

struct StepPrimitive {
  double dx = 0.0;
  double dy = 0.0;
  double dtheta = 0.0;
};

struct StepLimits {
  double max_length = 0.40;  // sqrt(dx^2 + dz^2) (forward and up, in the stance foot's frame) at most this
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
/// The set as YAML text in the file format (parse_footstep_set reads it back exactly).
[[nodiscard]] std::string to_yaml(const FootstepSet& set);

/// The default set of a robot, derived from its leg geometry at the
/// description's nominal pose (docs/footsteps.md): the nominal stance width w
/// (lateral distance between the soles), the leg length l (hip joint to sole),
/// the sole length; max_toe_in = the sum of both hips' inward yaw ranges minus
/// 0.02 (Atlas: 0.32: no 22.5 deg toe-in step, so none is in the set); max_length = 0.45 l, widths [max(w - 0.08, sole
/// width + gap), w + 0.16], steps forward 0.1 .. max_length in 0.1 m, back 0.1, sideways at w +- 0.08, turns of +-22.5
/// deg; max step up/down 0.25 l.
[[nodiscard]] FootstepSet default_footstep_set(const robot::Robot& robot);

}  // namespace mrmha::footstep
