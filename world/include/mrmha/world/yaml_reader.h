#pragma once
// YamlReader: reading helpers for the project's YAML input files (robot
// descriptions, footstep sets) that turn every problem into an InputError:
// "FILE:LINE: what is wrong", lines from 1, 0 for the file as a whole.
// Includes yaml-cpp's headers (a public dependency of mrmha::world).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "mrmha/engine/input_error.h"
#include "mrmha/world/input_text.h"

namespace mrmha::world {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw InputError(file_, m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0, what);
  }

  void expect_map(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, what + " must be a mapping");
  }

  /// Refuses keys not in `allowed` (typos must not pass silently).
  void only_keys(const YAML::Node& n, std::initializer_list<std::string_view> allowed, const std::string& what) const {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = scalar(it->first, what + " key");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(it->first, what + ": unknown key '" + key + "' (allowed: " + list + ")");
      }
    }
  }

  YAML::Node required(const YAML::Node& map, const char* key, const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, what + ": '" + key + "' is missing");
    return n;
  }

  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a single value");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, what + " must be finite");
      return v;
    } catch (const YAML::BadConversion&) {
      fail(n, what + " must be a number, not '" + n.Scalar() + "'");
    }
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, what + " must be a list of 3 numbers");
    return {number(n[0], what), number(n[1], what), number(n[2], what)};
  }

  std::vector<std::string> names(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence()) fail(n, what + " must be a list");
    std::vector<std::string> out;
    for (const YAML::Node& e : n) out.push_back(scalar(e, what + " entry"));
    return out;
  }

  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// YAML::Load with parse errors as InputError(file, line, "invalid YAML: ..."); CR-only line
/// endings and nesting deeper than yaml-cpp's limit get messages of their own.
inline YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  if (const std::size_t l = lone_cr_line(text)) throw InputError(file, l, lone_cr_message());
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(
        file, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
        "invalid YAML: lists and maps nested too deep (more than " + std::to_string(e.depth() - 1) + " levels)");
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, "invalid YAML: " + e.msg);
  }
}

/// The whole file as text; InputError(file, 0, ...) when it is missing, not a regular file, too large or
/// unreadable (read_input_file). `what` names it ("robot description").
inline std::string read_text_file(const std::filesystem::path& file, const std::string& what) {
  return read_input_file(file, what);
}

}  // namespace mrmha::world
