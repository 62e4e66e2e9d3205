#pragma once
// Helpers every input-file parser of the project shares (scenes, Moving AI
// maps and scenarios, multi-level scenes, robot descriptions, URDF, meshes,
// footstep sets, pose files), so that they refuse the same things the same way:
//
//  * read_input_file(): only regular files (not /dev/zero, a directory, a FIFO)
//    of at most kMaxInputFileBytes are read; anything else is an InputError at
//    line 0 before a byte is read.
//  * name_problem(): a name (of an element, goal, joint, link, level, map, ...)
//    must be valid UTF-8 without control characters, so that every name can be
//    printed into a terminal, an SVG or a JSON file as it is.
//  * printable(): a piece of input text for a message, control characters and
//    invalid UTF-8 as \xNN, cut after a number of characters.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "mrmha/engine/input_error.h"

namespace mrmha::world {

/// The largest input file any parser reads (256 MiB): the largest shipped input
/// (a Moving AI scenario) is 0.7 MB, Atlas's largest mesh 1 MB.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;

/// The input-file checks without reading: InputError(file, 0, ...) unless `file`
/// is a regular file of at most kMaxInputFileBytes. `what` names the kind of
/// file in the messages ("file", "URDF file", "mesh file"); `not_found` replaces
/// "WHAT not found" when given.
inline void check_input_file(const std::filesystem::path& file, const std::string& what,
                             const std::string& not_found = {}, std::uintmax_t max_bytes = kMaxInputFileBytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(st)) {
    throw InputError(file.string(), 0, not_found.empty() ? what + " not found" : not_found);
  }
  if (std::filesystem::is_directory(st)) throw InputError(file.string(), 0, "is a directory, not a file");
  if (!std::filesystem::is_regular_file(st)) {
    throw InputError(file.string(), 0, "not a regular file (a device, FIFO or socket cannot be read as " + what + ")");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(file.string(), 0, "cannot read the size of the " + what);
  if (size > max_bytes) {
    throw InputError(
        file.string(), 0,
        what + " of " + std::to_string(size) + " bytes is too large (at most " + std::to_string(max_bytes) + ")");
  }
}

/// The whole of a checked input file (check_input_file) as bytes.
inline std::string read_input_file(const std::filesystem::path& file, const std::string& what,
                                   const std::string& not_found = {}, std::uintmax_t max_bytes = kMaxInputFileBytes) {
  check_input_file(file, what, not_found, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot open the " + what);
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), 0, "error while reading the " + what);
  std::string text = std::move(s).str();
  // The file grew after the check (a log being written): refuse rather than hold an unbounded text.
  if (text.size() > max_bytes) throw InputError(file.string(), 0, what + " is too large");
  return text;
}

/// The line (from 1, lines ending in LF) of the first carriage return that is not
/// followed by a line feed, 0 when there is none: CR-only line endings (old Mac
/// files) make a whole file one line, and every parser refuses them.
inline std::size_t lone_cr_line(std::string_view text) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) return line;
  }
  return 0;
}

/// The message for lone_cr_line().
inline const char* lone_cr_message() {
  return "a carriage return without a line feed (CR-only line endings are not supported; use LF or CR LF)";
}

namespace detail {

/// Length of the valid UTF-8 sequence at s[i] (1..4), 0 when it is not one
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
inline std::size_t utf8_length(std::string_view s, std::size_t i, char32_t& cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
    cp = c & 0x1Fu;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    cp = c & 0x0Fu;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3Fu);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) || (cp >= 0xD800 && cp <= 0xDFFF)) {
    return 0;
  }
  return n;
}

inline bool is_control(char32_t cp) { return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F); }

inline void append_hex_byte(std::string& out, unsigned char u) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[u >> 4];
  out += kHex[u & 0xF];
}

}  // namespace detail

/// `s` for a message: valid UTF-8 kept, control characters and invalid bytes
/// as \xNN, at most `limit` characters (then "...").
inline std::string printable(std::string_view s, std::size_t limit = 40) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < s.size();) {
    if (shown++ == limit) {
      out += "...";
      break;
    }
    char32_t cp = 0;
    const std::size_t n = detail::utf8_length(s, i, cp);
    if (n == 0 || detail::is_control(cp)) {
      if (n <= 1) {
        detail::append_hex_byte(out, static_cast<unsigned char>(s[i]));
        ++i;
      } else {
        for (std::size_t k = 0; k < n; ++k) detail::append_hex_byte(out, static_cast<unsigned char>(s[i + k]));
        i += n;
      }
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

/// `s` with every byte that is not part of a valid UTF-8 sequence replaced by
/// U+FFFD (the replacement character), so that any text (a file name from the
/// command line, a name from a file) can go into SVG or JSON, which must be UTF-8.
/// With `controls`, control characters (U+0000..U+001F, U+007F..U+009F) are
/// replaced too (XML 1.0 cannot hold most of them, not even as references).
inline std::string valid_utf8(std::string_view s, bool controls = false) {
  static constexpr std::string_view kReplacement = "\xEF\xBF\xBD";
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const std::size_t n = detail::utf8_length(s, i, cp);
    if (n == 0 || (controls && detail::is_control(cp))) {
      out += kReplacement;
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

/// Text for XML and HTML (SVG drawings, the 3D viewer's page): valid_utf8(s, true), then & < > " ' as entities
/// (&#39; for the apostrophe, which both read).
inline std::string markup_text(std::string_view s) {
  const std::string valid = valid_utf8(s, true);
  std::string out;
  out.reserve(valid.size());
  for (const char c : valid) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

/// What is wrong with `name` as a name, or nullopt: it must be valid UTF-8 and
/// hold no control character (U+0000..U+001F, U+007F..U+009F: tabs, newlines,
/// escape sequences). The message names the byte offset.
inline std::optional<std::string> name_problem(std::string_view name) {
  for (std::size_t i = 0; i < name.size();) {
    char32_t cp = 0;
    const std::size_t n = detail::utf8_length(name, i, cp);
    if (n == 0) {
      std::string byte;
      detail::append_hex_byte(byte, static_cast<unsigned char>(name[i]));
      return "is not valid UTF-8 (byte " + byte + " at offset " + std::to_string(i) + ")";
    }
    if (detail::is_control(cp)) {
      std::string ch;
      for (std::size_t k = 0; k < n; ++k) detail::append_hex_byte(ch, static_cast<unsigned char>(name[i + k]));
      return "holds the control character " + ch + " at offset " + std::to_string(i);
    }
    i += n;
  }
  return std::nullopt;
}

}  // namespace mrmha::world
