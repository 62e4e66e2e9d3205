#pragma once
// Numbers and poses as text, for the messages of the model layer and the
// representations built on it (one spelling of each format):
//   shortest_text(v)      the engine's (mrmha/engine/text.h): the shortest
//                         text that reads back as v; "nan", "inf", "-inf";
//   fixed_text(v, n)      n decimals, as printf's "%.nf" ("0.412", "-0.000");
//   trimmed_text(v, n)    n decimals with trailing zeros dropped ("0.081",
//                         "0.14", "2"; never "-0");
//   pose_text(p)          "(x, y, z, yaw Y)" of a SurfacePose, numbers trimmed.
// Pure functions; safe from any thread.

#include <string>

#include "mrmha/engine/text.h"
#include "mrmha/world/surface_pose.h"

namespace mrmha::world {

using mrmha::shortest_text;
[[nodiscard]] std::string fixed_text(double v, int decimals = 3);
[[nodiscard]] std::string trimmed_text(double v, int decimals = 6);
[[nodiscard]] std::string pose_text(const SurfacePose& p);

}  // namespace mrmha::world
