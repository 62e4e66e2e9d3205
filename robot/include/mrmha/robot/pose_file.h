#pragma once
// Robot pose files (`mrmha scene --pose FILE`): one whole-body configuration as text.
//
//   # comment (from '#' to the end of the line)
//   base X Y Z YAW          required, once: metres and radians; Z is added to the
//                           height at which the nominal pose stands on z = 0
//   joint NAME VALUE        any number, each joint at most once: radians (metres
//                           for prismatic joints), over the nominal joint values
//
// Refused with "FILE:LINE: what is wrong" (docs/robot.md, "Pose files"): unknown
// keywords, missing or extra fields, numbers that are not finite, |X|, |Y|, |Z| over
// kMaxPoseCoordinate, |YAW| over kMaxPoseYaw, a second base line, a joint set twice,
// a joint the robot does not have or that is fixed, a value outside the joint's
// limits, names that are not valid UTF-8 or hold control characters, and files
// that are not regular files or are larger than world::kMaxInputFileBytes.

#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>

#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot.h"

namespace mrmha::robot {

/// |X|, |Y| and |Z| of a pose file's base line are at most this (1 km, the scenes' coordinate limit).
inline constexpr double kMaxPoseCoordinate = 1000.0;
/// |YAW| of a pose file's base line is at most this (one full turn either way).
inline constexpr double kMaxPoseYaw = 2.0 * std::numbers::pi;

/// Parses pose-file text for `robot`; `file` names it in errors.
[[nodiscard]] Configuration parse_pose_text(std::string_view text, const std::string& file, const Robot& robot);
/// Reads and parses a pose file.
[[nodiscard]] Configuration load_pose_file(const std::filesystem::path& file, const Robot& robot);

}  // namespace mrmha::robot
