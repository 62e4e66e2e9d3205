#pragma once
// Internal helpers of representations/world: building messages.
// cat(a, b, ...) appends strings, characters, integers and doubles (shortest
// round-trip form, "nan", "inf") into one std::string.

#include <charconv>
#include <cmath>
#include <concepts>
#include <string>
#include <string_view>
#include <system_error>

namespace mrmha::world::detail {

inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc{}) return "?";
  return std::string(buf, end);
}

inline void append_piece(std::string& out, std::string_view s) { out.append(s); }
inline void append_piece(std::string& out, char c) { out.push_back(c); }
inline void append_piece(std::string& out, double v) { out.append(format_number(v)); }
template <std::integral T>
requires(!std::same_as<T, char> && !std::same_as<T, bool>) void append_piece(std::string& out, T v) {
  out.append(std::to_string(v));
}

template <class... A>
[[nodiscard]] std::string cat(const A&... pieces) {
  std::string out;
  (append_piece(out, pieces), ...);
  return out;
}

/// "'name'" with quotes, for messages.
inline std::string in_quotes(std::string_view s) { return cat('\'', s, '\''); }

}  // namespace mrmha::world::detail
