#include "mrmha/engine/text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace mrmha {

std::string shortest_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc{}) return "?";
  return {buf.data(), end};
}

}  // namespace mrmha
