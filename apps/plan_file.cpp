// Reading the plan JSON of `mrmha plan --json` back (plan_file.h), with
// nlohmann::json (third_party_notes/nlohmann_json.md).
#include "plan_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

namespace mrmha::cli {
namespace plan_file_detail {
namespace {

using nlohmann::json;

/// The errors past parsing: "FILE: WHERE: WHAT".
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  [[nodiscard]] static std::string got(const json& j) { return std::string("got ") + j.type_name(); }

  [[nodiscard]] const json& member(const json& obj, const char* key, const std::string& where) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where, std::string("missing field \"") + key + "\"");
    return *it;
  }
  [[nodiscard]] static std::string path(const std::string& where, const char* key) {
    return where.empty() ? std::string(key) : where + "." + key;
  }
  [[nodiscard]] static std::string item(const std::string& where, std::size_t i) {
    return where + "[" + std::to_string(i) + "]";
  }

  [[nodiscard]] const json& object(const json& j, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected an object, " + got(j));
    return j;
  }
  [[nodiscard]] const json& array(const json& obj, const char* key, const std::string& where) const {
    const json& j = member(obj, key, where);
    if (!j.is_array()) fail(path(where, key), "expected an array, " + got(j));
    return j;
  }
  [[nodiscard]] std::string string(const json& obj, const char* key, const std::string& where) const {
    const json& j = member(obj, key, where);
    if (!j.is_string()) fail(path(where, key), "expected a string, " + got(j));
    return j.get<std::string>();
  }
  [[nodiscard]] std::optional<std::string> optional_string(const json& obj, const char* key,
                                                           const std::string& where) const {
    if (!obj.contains(key)) return std::nullopt;
    return string(obj, key, where);
  }
  /// A finite number; null (JsonWriter's NaN) gives NaN when `null_ok`.
  [[nodiscard]] double number(const json& obj, const char* key, const std::string& where, bool null_ok) const {
    const json& j = member(obj, key, where);
    if (j.is_null() && null_ok) return std::nan("");
    if (!j.is_number()) fail(path(where, key), "expected a number, " + got(j));
    const double d = j.get<double>();
    if (!std::isfinite(d)) fail(path(where, key), "expected a finite number");
    return d;
  }
  [[nodiscard]] std::size_t index(const json& obj, const char* key, const std::string& where) const {
    const json& j = member(obj, key, where);
    if (!j.is_number_unsigned()) {
      fail(path(where, key), "expected a non-negative integer, " + (j.is_number() ? "got " + j.dump() : got(j)));
    }
    return j.get<std::size_t>();
  }
  [[nodiscard]] bool boolean(const json& obj, const char* key, const std::string& where) const {
    const json& j = member(obj, key, where);
    if (!j.is_boolean()) fail(path(where, key), "expected true or false, " + got(j));
    return j.get<bool>();
  }
  /// An array of exactly n finite numbers.
  template <std::size_t N>
  [[nodiscard]] std::array<double, N> numbers(const json& obj, const char* key, const std::string& where) const {
    const json& j = member(obj, key, where);
    const std::string at = path(where, key);
    const std::string expected = "expected " + std::to_string(N) + " numbers";
    if (!j.is_array()) fail(at, expected + ", " + got(j));
    if (j.size() != N) fail(at, expected + ", got " + std::to_string(j.size()) + " values");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!j[i].is_number()) fail(at, expected + ", value " + std::to_string(i) + " is a " + j[i].type_name());
      out[i] = j[i].get<double>();
      if (!std::isfinite(out[i])) fail(at, expected + ", value " + std::to_string(i) + " is not finite");
    }
    return out;
  }

  [[nodiscard]] footstep::FootPose pose(const json& obj, const char* key, const std::string& where) const {
    const std::array<double, 4> v = numbers<4>(obj, key, where);
    footstep::FootPose p;
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    p.yaw = v[3];
    return p;
  }

  [[nodiscard]] PlanFileState state(const json& j, const std::string& where) const {
    (void)object(j, where);
    PlanFileState s;
    s.rep = string(j, "rep", where);
    const std::array<double, 3> p = numbers<3>(j, "point", where);
    s.point = Eigen::Vector3d(p[0], p[1], p[2]);
    if (s.rep == "bipedal") {
      footstep::FootstepState b;
      b.left = pose(j, "left", where);
      b.right = pose(j, "right", where);
      s.bipedal = b;
    } else if (s.rep != "ladder" && s.rep != "crawl") {
      fail(path(where, "rep"), "unknown representation '" + s.rep + "' (expected bipedal, ladder or crawl)");
    }
    return s;
  }

  [[nodiscard]] PlanFileSegment segment(const json& j, const std::string& where) const {
    (void)object(j, where);
    PlanFileSegment s;
    s.rep = string(j, "rep", where);
    s.element = string(j, "element", where);
    s.first = index(j, "first", where);
    s.last = index(j, "last", where);
    s.cost = number(j, "cost", where, true);
    s.executable = boolean(j, "executable", where);
    if (s.first > s.last) {
      fail(where, "first " + std::to_string(s.first) + " is after last " + std::to_string(s.last));
    }
    return s;
  }

  [[nodiscard]] PlanFileRun run(const json& j, std::size_t i) const {
    const std::string where = item("runs", i);
    (void)object(j, where);
    if (!j.contains("segments") && j.contains("steps")) {
      fail(where,
           "a plan of `mrmha plan --representations bipedal` (steps, no segments); `mrmha track` reads "
           "the plans of --representations all (the default)");
    }
    PlanFileRun r;
    r.index = i;
    r.status = string(j, "status", where);
    if (j.contains("message")) r.message = string(j, "message", where);
    const json& segs = array(j, "segments", where);
    const json& states = array(j, "states", where);
    for (std::size_t k = 0; k < states.size(); ++k) r.states.push_back(state(states[k], item(where + ".states", k)));
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const std::string at = item(where + ".segments", k);
      PlanFileSegment s = segment(segs[k], at);
      if (s.last >= r.states.size()) {
        fail(at, "states " + std::to_string(s.first) + ".." + std::to_string(s.last) + " but the run has " +
                     std::to_string(r.states.size()) + " states");
      }
      r.segments.push_back(std::move(s));
    }
    return r;
  }

  [[nodiscard]] PlanFile plan(const json& top) const {
    if (!top.is_object()) fail("", "expected a JSON object (the output of `mrmha plan --json`), " + got(top));
    PlanFile p;
    p.path = file_;
    if (top.contains("representations")) {
      const std::string reps = string(top, "representations", "");
      if (reps != "all") fail("representations", R"(expected "all", got ")" + reps + "\"");
    }
    p.scene = string(top, "scene", "");
    p.scene_digest = optional_string(top, "scene_digest", "");
    p.goal = string(top, "goal", "");
    if (top.contains("robot")) p.robot = string(top, "robot", "");
    const json& runs = array(top, "runs", "");
    for (std::size_t i = 0; i < runs.size(); ++i) p.runs.push_back(run(runs[i], i));
    return p;
  }

 private:
  const std::string& file_;
};

/// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column 5: " prefix.
std::string reason(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0) {
    const auto close = s.find("] ");
    if (close != std::string::npos) s = s.substr(close + 2);
  }
  if (s.rfind("parse error", 0) == 0) {
    const auto colon = s.find(": ");
    if (colon != std::string::npos) s = s.substr(colon + 2);
  }
  return s;
}

/// "LINE:COLUMN" of the 1-based byte position `byte` (the last character read) in `text`.
std::string line_column(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(std::max<std::size_t>(byte, 1), text.size() + 1) - 1;  // 0-based
  const auto first = text.begin();
  const auto at = first + static_cast<std::ptrdiff_t>(std::min(end, text.size()));
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(first, at, '\n'));
  const auto nl = std::find(std::make_reverse_iterator(at), text.rend(), '\n');
  const std::size_t column = static_cast<std::size_t>(std::distance(nl.base(), at)) + 1;
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace
}  // namespace plan_file_detail

PlanFile parse_plan_file(const std::string& text, const std::string& path) {
  nlohmann::json top;
  try {
    top = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ":" + plan_file_detail::line_column(text, e.byte) +
                             ": malformed JSON: " + plan_file_detail::reason(e.what()));
  } catch (const nlohmann::json::exception& e) {  // out_of_range 406: a number too large
    throw std::runtime_error(path + ": malformed JSON: " + plan_file_detail::reason(e.what()));
  }
  return plan_file_detail::Reader(path).plan(top);
}

PlanFile read_plan_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    throw std::runtime_error(path + ": cannot open (" + (ec ? ec.message() : std::string("no such file")) + ")");
  }
  if (!fs::is_regular_file(st)) {
    throw std::runtime_error(path + ": not a regular file" + (fs::is_directory(st) ? " (a directory)" : ""));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  const auto too_large = [&](std::uintmax_t n) {
    return std::runtime_error(path + ": " + std::to_string(n) + " bytes, more than a plan file may have (" +
                              std::to_string(kMaxPlanFileBytes >> 20U) + " MiB)");
  };
  if (!ec && size > kMaxPlanFileBytes) throw too_large(size);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::generic_category().message(errno) + ")");
  std::string text;
  if (!ec) text.reserve(static_cast<std::size_t>(size));
  std::array<char, 1 << 16> chunk{};
  while (in) {  // the limit again: the file may have grown since the stat
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxPlanFileBytes) throw too_large(text.size());
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return parse_plan_file(text, path);
}

}  // namespace mrmha::cli
