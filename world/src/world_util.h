#pragma once
// Internal helpers of world/: building messages.
// cat(a, b, ...) is the engine's (mrmha/engine/text.h).

#include <string>
#include <string_view>

#include "mrmha/engine/text.h"
#include "mrmha/world/text.h"

namespace mrmha::world::detail {

using mrmha::cat;

/// shortest_text() (engine/text.h).
inline std::string format_number(double v) { return shortest_text(v); }

/// "'name'" with quotes, for messages.
inline std::string in_quotes(std::string_view s) { return cat('\'', s, '\''); }

}  // namespace mrmha::world::detail
