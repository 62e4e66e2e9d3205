#pragma once
// Internal: building messages. cat(a, b, ...) appends strings, string views,
// characters and integers into one std::string. (Also sidesteps GCC 12's false
// -Wrestrict positive on `"literal" + std::string&&`, PR 105329.)

#include <concepts>
#include <string>
#include <string_view>

namespace mrmha::grid::detail {

inline void append_piece(std::string& out, std::string_view s) { out.append(s); }
inline void append_piece(std::string& out, char c) { out.push_back(c); }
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

}  // namespace mrmha::grid::detail
