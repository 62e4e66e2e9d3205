#pragma once
// Text for messages, in one spelling for every layer:
//   shortest_text(v)  the shortest text that reads back as v ("0.1", "2",
//                     "1e-09"); "nan", "inf", "-inf";
//   cat(a, b, ...)    strings, string views, characters, integers and doubles
//                     (shortest_text) appended into one std::string (also
//                     sidesteps GCC 12's false -Wrestrict positive on
//                     `"literal" + std::string&&`, PR 105329).
// Pure functions; safe from any thread.

#include <concepts>
#include <string>
#include <string_view>

namespace mrmha {

[[nodiscard]] std::string shortest_text(double v);

namespace detail {
inline void append_piece(std::string& out, std::string_view s) { out.append(s); }
inline void append_piece(std::string& out, char c) { out.push_back(c); }
inline void append_piece(std::string& out, double v) { out.append(shortest_text(v)); }
template <std::integral T>
requires(!std::same_as<T, char> && !std::same_as<T, bool>) void append_piece(std::string& out, T v) {
  out.append(std::to_string(v));
}
}  // namespace detail

template <class... A>
[[nodiscard]] std::string cat(const A&... pieces) {
  std::string out;
  (detail::append_piece(out, pieces), ...);
  return out;
}

}  // namespace mrmha
