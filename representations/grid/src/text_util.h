#pragma once
// Internal: building messages with the engine's cat() (mrmha/engine/text.h).

#include "mrmha/engine/text.h"

namespace mrmha::grid::detail {

using mrmha::cat;

}  // namespace mrmha::grid::detail
