#pragma once
// RobotError: every problem with a robot's input files (URDF, its meshes, the
// robot description YAML) is thrown as a RobotError whose what() reads
// "FILE:LINE: what is wrong". LINE counts from 1; LINE 0 stands for the file as
// a whole (it cannot be opened, it is not valid XML without a position, a mesh
// file has no triangles). Misuse of the API (an index out of range, a
// configuration of the wrong size) throws std::invalid_argument instead.

#include "mrmha/engine/input_error.h"

namespace mrmha::robot {

using RobotError = InputError;

}  // namespace mrmha::robot
