#include "mrmha/multilevel/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "mrmha/world/input_text.h"

namespace mrmha::multilevel {

std::ptrdiff_t Scene::level_index(std::string_view level_name) const noexcept {
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (levels[i].name == level_name) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

const NamedPoint* Scene::find_point(std::string_view point_name) const noexcept {
  for (const NamedPoint& p : points) {
    if (p.name == point_name) return &p;
  }
  return nullptr;
}

double stair_move_cost(const CostModel& costs, Cell2 a, double za, Cell2 b, double zb) noexcept {
  const double dx = static_cast<double>(a.x) - static_cast<double>(b.x);
  const double dy = static_cast<double>(a.y) - static_cast<double>(b.y);
  return costs.stair_move * std::sqrt(dx * dx + dy * dy) + costs.stair_climb * std::abs(zb - za);
}

double rung_height(const Scene& scene, const Ladder& ladder, std::int32_t i) noexcept {
  const double za = scene.levels[ladder.a.level].z;
  const double zb = scene.levels[ladder.b.level].z;
  return za + (zb - za) * static_cast<double>(i + 1) / static_cast<double>(ladder.rungs + 1);
}

namespace {

constexpr std::string_view kCellChars = ".#-SL";

std::string cell_text(Cell2 c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// The whitespace-separated tokens of a line, up to a token starting with '#'.
std::vector<std::string_view> tokenize(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i >= line.size()) break;
    if (line[i] == '#') break;
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j])) ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

/// A printable rendering of a character for messages.
std::string char_text(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7F) return std::string("'") + c + "'";
  std::ostringstream os;
  os << "byte 0x" << std::hex << static_cast<unsigned>(u);
  return os.str();
}

class SceneParser {
 public:
  SceneParser(std::string_view text, std::string file) : file_(std::move(file)) {
    if (const std::size_t l = world::lone_cr_line(text)) fail(l, world::lone_cr_message());
    split_lines(text);
  }

  Scene parse() {
    scene_.file = file_;
    std::size_t i = 0;
    bool header = false;
    while (i < lines_.size()) {
      const std::size_t lineno = i + 1;
      const std::vector<std::string_view> tok = tokenize(lines_[i]);
      ++i;
      if (tok.empty()) continue;
      if (!header) {
        parse_header(tok, lineno);
        header = true;
        continue;
      }
      const std::string_view kw = tok[0];
      if (kw == "name") {
        parse_name(tok, lineno);
      } else if (kw == "size") {
        parse_size(tok, lineno);
      } else if (kw == "cost") {
        parse_cost(tok, lineno);
      } else if (kw == "level") {
        i = parse_level(tok, lineno, i);
      } else if (kw == "stairs") {
        i = parse_stairs(tok, lineno, i);
      } else if (kw == "ladder") {
        parse_ladder(tok, lineno);
      } else if (kw == "point") {
        parse_point(tok, lineno);
      } else if (kw == "step" || kw == "end") {
        fail(lineno, "'" + std::string(kw) + "' outside a stairs block");
      } else {
        fail(lineno,
             "unknown keyword '" + std::string(kw) + "' (expected name, size, cost, level, stairs, ladder or point)");
      }
    }
    if (!header) fail(0, "empty scene: expected 'mrmha-scene 1' as the first line");
    if (!size_line_) fail(0, "missing 'size WIDTH HEIGHT' line");
    if (scene_.levels.empty()) fail(0, "the scene has no levels");
    resolve_levels();
    validate_scene(scene_);
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const { throw ParseError(file_, line, message); }

  void split_lines(std::string_view text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t nl = text.find('\n', start);
      std::string_view line = text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      if (nl == std::string_view::npos) break;
      start = nl + 1;
    }
    // A final newline does not start another (empty) line.
    if (!lines_.empty() && lines_.back().empty() && !text.empty() && text.back() == '\n') lines_.pop_back();
  }

  void expect_fields(const std::vector<std::string_view>& tok, std::size_t n, std::size_t line,
                     std::string_view usage) const {
    if (tok.size() != n) {
      fail(line, "'" + std::string(tok[0]) + "' expects " + std::to_string(n - 1) + " field" + (n == 2 ? "" : "s") +
                     " (" + std::string(usage) + "), got " + std::to_string(tok.size() - 1));
    }
  }

  [[nodiscard]] std::int32_t parse_int(std::string_view s, std::size_t line, std::string_view what) const {
    std::int64_t v = 0;
    const char* end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data(), end, v);
    if (ec != std::errc{} || ptr != end) fail(line, "bad integer '" + std::string(s) + "' for " + std::string(what));
    if (v < INT32_MIN || v > INT32_MAX)
      fail(line, "integer '" + std::string(s) + "' for " + std::string(what) + " is out of range");
    return static_cast<std::int32_t>(v);
  }

  [[nodiscard]] double parse_double(std::string_view s, std::size_t line, std::string_view what) const {
    double v = 0.0;
    const char* end = s.data() + s.size();
    const char* begin = s.data();
    if (begin != end && *begin == '+') ++begin;  // from_chars does not take a leading '+'
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (ec != std::errc{} || ptr != end || begin == end || !std::isfinite(v)) {
      fail(line, "bad number '" + std::string(s) + "' for " + std::string(what));
    }
    return v;
  }

  void check_name(std::string_view name, std::size_t line, std::string_view what) const {
    for (const char c : name) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x21 || u > 0x7E) fail(line, "bad " + std::string(what) + " name: " + char_text(c) + " is not allowed");
    }
  }

  void parse_header(const std::vector<std::string_view>& tok, std::size_t line) const {
    if (tok[0] != "mrmha-scene")
      fail(line, "expected 'mrmha-scene 1' as the first line, got '" + std::string(tok[0]) + "'");
    if (tok.size() != 2) fail(line, "expected 'mrmha-scene 1' as the first line");
    if (tok[1] != "1")
      fail(line, "unsupported scene format version '" + std::string(tok[1]) + "' (this reader knows 1)");
  }

  void parse_name(const std::vector<std::string_view>& tok, std::size_t line) {
    expect_fields(tok, 2, line, "name NAME");
    if (name_line_ != 0) fail(line, "duplicate 'name' line (first on line " + std::to_string(name_line_) + ")");
    check_name(tok[1], line, "scene");
    scene_.name = std::string(tok[1]);
    name_line_ = line;
  }

  void parse_size(const std::vector<std::string_view>& tok, std::size_t line) {
    expect_fields(tok, 3, line, "size WIDTH HEIGHT");
    if (size_line_ != 0) fail(line, "duplicate 'size' line (first on line " + std::to_string(size_line_) + ")");
    const std::int32_t w = parse_int(tok[1], line, "WIDTH");
    const std::int32_t h = parse_int(tok[2], line, "HEIGHT");
    if (w < 1 || h < 1 || w > kMaxSceneSide || h > kMaxSceneSide) {
      fail(line, "size " + std::to_string(w) + " x " + std::to_string(h) + " out of range (1 .. " +
                     std::to_string(kMaxSceneSide) + " per side)");
    }
    scene_.width = w;
    scene_.height = h;
    size_line_ = line;
  }

  void parse_cost(const std::vector<std::string_view>& tok, std::size_t line) {
    expect_fields(tok, 3, line, "cost KEY VALUE");
    const std::string key(tok[1]);
    double* slot = nullptr;
    if (key == "stair_move") slot = &scene_.costs.stair_move;
    if (key == "stair_climb") slot = &scene_.costs.stair_climb;
    if (key == "rung") slot = &scene_.costs.rung;
    if (key == "mount") slot = &scene_.costs.mount;
    if (key == "dismount") slot = &scene_.costs.dismount;
    if (slot == nullptr) {
      fail(line, "unknown cost '" + key + "' (expected stair_move, stair_climb, rung, mount or dismount)");
    }
    const double v = parse_double(tok[2], line, "cost " + key);
    if (key == "stair_climb" ? v < 0.0 : v <= 0.0) {
      fail(line,
           "cost " + key + " must be " + (key == "stair_climb" ? ">= 0" : "> 0") + ", got " + std::string(tok[2]));
    }
    if (auto [it, fresh] = cost_lines_.emplace(key, line); !fresh) {
      fail(line, "duplicate cost '" + key + "' (first on line " + std::to_string(it->second) + ")");
    }
    *slot = v;
  }

  /// Reads the level header at `line` and its rows from lines_[next...];
  /// returns the index of the first line after the grid.
  std::size_t parse_level(const std::vector<std::string_view>& tok, std::size_t line, std::size_t next) {
    expect_fields(tok, 3, line, "level NAME Z");
    if (size_line_ == 0) fail(line, "'level' before the 'size' line");
    check_name(tok[1], line, "level");
    Level lv;
    lv.name = std::string(tok[1]);
    lv.z = parse_double(tok[2], line, "Z of level '" + lv.name + "'");
    lv.line = line;
    if (std::abs(lv.z) > 1e6) fail(line, "Z of level '" + lv.name + "' is out of range (|Z| <= 1e6)");
    for (const Level& other : scene_.levels) {
      if (other.name == lv.name) {
        fail(line, "duplicate level name '" + lv.name + "' (first defined on line " + std::to_string(other.line) + ")");
      }
    }
    const std::size_t total =
        (scene_.levels.size() + 1) * static_cast<std::size_t>(scene_.width) * static_cast<std::size_t>(scene_.height);
    if (total > kMaxSceneCells)
      fail(line, "too many cells in all levels together (limit " + std::to_string(kMaxSceneCells) + ")");

    const auto w = static_cast<std::size_t>(scene_.width);
    const auto h = static_cast<std::size_t>(scene_.height);
    std::vector<std::uint8_t> cells(w * h, 0);
    for (std::size_t r = 0; r < h; ++r) {
      const std::size_t row_line = next + r + 1;
      if (next + r >= lines_.size()) {
        fail(line, "level '" + lv.name + "' has " + std::to_string(r) + " of " + std::to_string(h) +
                       " rows when the file ends");
      }
      const std::string_view row = lines_[next + r];
      if (row.size() != w) {
        fail(row_line, "row " + std::to_string(r) + " of level '" + lv.name + "' has " + std::to_string(row.size()) +
                           " characters, expected " + std::to_string(w));
      }
      for (std::size_t x = 0; x < w; ++x) {
        const char c = row[x];
        if (kCellChars.find(c) == std::string_view::npos) {
          fail(row_line, "unknown cell character " + char_text(c) + " at column " + std::to_string(x) + " of row " +
                             std::to_string(r) + " of level '" + lv.name + "' (expected one of " +
                             std::string(kCellChars) + ")");
        }
        cells[r * w + x] = c == '.' ? 1 : 0;
      }
      lv.rows.emplace_back(row);
    }
    lv.walkable = OccupancyGrid2D(scene_.width, scene_.height, std::move(cells));
    scene_.levels.push_back(std::move(lv));
    return next + h;
  }

  void check_connector_name(std::string_view name, std::size_t line) {
    check_name(name, line, "stairs or ladder");
    auto [it, fresh] = connector_lines_.emplace(std::string(name), line);
    if (!fresh) {
      fail(line, "duplicate stairs or ladder name '" + std::string(name) + "' (first defined on line " +
                     std::to_string(it->second) + ")");
    }
  }

  [[nodiscard]] Cell2 parse_cell(std::string_view x, std::string_view y, std::size_t line,
                                 const std::string& what) const {
    return Cell2{parse_int(x, line, "X of " + what), parse_int(y, line, "Y of " + what)};
  }

  std::size_t parse_stairs(const std::vector<std::string_view>& tok, std::size_t line, std::size_t next) {
    expect_fields(tok, 8, line, "stairs NAME LEVEL_A XA YA LEVEL_B XB YB");
    check_connector_name(tok[1], line);
    Stairs st;
    st.name = std::string(tok[1]);
    st.line = line;
    const std::string who = "stairs '" + st.name + "'";
    st.a.cell = parse_cell(tok[3], tok[4], line, "end A of " + who);
    st.b.cell = parse_cell(tok[6], tok[7], line, "end B of " + who);
    const std::string level_a(tok[2]);
    const std::string level_b(tok[5]);
    std::size_t i = next;
    bool closed = false;
    while (i < lines_.size()) {
      const std::size_t lineno = i + 1;
      const std::vector<std::string_view> t = tokenize(lines_[i]);
      ++i;
      if (t.empty()) continue;
      if (t[0] == "end") {
        expect_fields(t, 1, lineno, "end");
        closed = true;
        break;
      }
      if (t[0] != "step") {
        fail(lineno, "expected 'step X Y Z' or 'end' in " + who + ", got '" + std::string(t[0]) + "'");
      }
      expect_fields(t, 4, lineno, "step X Y Z");
      if (st.steps.size() >= kMaxStairSteps)
        fail(lineno, who + " has too many steps (limit " + std::to_string(kMaxStairSteps) + ")");
      if (++connector_states_ > kMaxConnectorStates) {
        fail(lineno, "too many stair steps and ladder rungs in all together (limit " +
                         std::to_string(kMaxConnectorStates) + ")");
      }
      StairStep s;
      const std::string what = "step " + std::to_string(st.steps.size()) + " of " + who;
      s.cell = parse_cell(t[1], t[2], lineno, what);
      s.z = parse_double(t[3], lineno, "Z of " + what);
      if (std::abs(s.z) > 1e6) fail(lineno, "Z of " + what + " is out of range (|Z| <= 1e6)");
      s.line = lineno;
      st.steps.push_back(s);
    }
    if (!closed) fail(line, who + " is not closed by 'end'");
    scene_.stairs.push_back(std::move(st));
    // Pointers into scene_ vectors are taken after all items are read (resolve_levels).
    pending_.push_back(Pending{Kind::StairsA, scene_.stairs.size() - 1, level_a, line});
    pending_.push_back(Pending{Kind::StairsB, scene_.stairs.size() - 1, level_b, line});
    return i;
  }

  void parse_ladder(const std::vector<std::string_view>& tok, std::size_t line) {
    expect_fields(tok, 9, line, "ladder NAME LEVEL_A XA YA LEVEL_B XB YB RUNGS");
    check_connector_name(tok[1], line);
    Ladder ld;
    ld.name = std::string(tok[1]);
    ld.line = line;
    const std::string who = "ladder '" + ld.name + "'";
    ld.a.cell = parse_cell(tok[3], tok[4], line, "the foot of " + who);
    ld.b.cell = parse_cell(tok[6], tok[7], line, "the top of " + who);
    ld.rungs = parse_int(tok[8], line, "RUNGS of " + who);
    if (ld.rungs > 0 && ld.rungs <= kMaxLadderRungs &&
        (connector_states_ += static_cast<std::size_t>(ld.rungs)) > kMaxConnectorStates) {
      fail(line,
           "too many stair steps and ladder rungs in all together (limit " + std::to_string(kMaxConnectorStates) + ")");
    }
    scene_.ladders.push_back(std::move(ld));
    pending_.push_back(Pending{Kind::LadderA, scene_.ladders.size() - 1, std::string(tok[2]), line});
    pending_.push_back(Pending{Kind::LadderB, scene_.ladders.size() - 1, std::string(tok[5]), line});
  }

  void parse_point(const std::vector<std::string_view>& tok, std::size_t line) {
    expect_fields(tok, 5, line, "point NAME LEVEL X Y");
    check_name(tok[1], line, "point");
    NamedPoint p;
    p.name = std::string(tok[1]);
    p.line = line;
    for (const NamedPoint& other : scene_.points) {
      if (other.name == p.name) {
        fail(line, "duplicate point name '" + p.name + "' (first defined on line " + std::to_string(other.line) + ")");
      }
    }
    p.at.cell = parse_cell(tok[3], tok[4], line, "point '" + p.name + "'");
    scene_.points.push_back(std::move(p));
    pending_.push_back(Pending{Kind::Point, scene_.points.size() - 1, std::string(tok[2]), line});
  }

  enum class Kind { StairsA, StairsB, LadderA, LadderB, Point };
  struct Pending {
    Kind kind;
    std::size_t index;
    std::string level;
    std::size_t line;
  };

  void resolve_levels() {
    for (const Pending& p : pending_) {
      const std::ptrdiff_t l = scene_.level_index(p.level);
      if (l < 0) fail(p.line, "unknown level '" + p.level + "'");
      const auto lv = static_cast<std::size_t>(l);
      switch (p.kind) {
        case Kind::StairsA: scene_.stairs[p.index].a.level = lv; break;
        case Kind::StairsB: scene_.stairs[p.index].b.level = lv; break;
        case Kind::LadderA: scene_.ladders[p.index].a.level = lv; break;
        case Kind::LadderB: scene_.ladders[p.index].b.level = lv; break;
        case Kind::Point: scene_.points[p.index].at.level = lv; break;
      }
    }
  }

  std::string file_;
  std::vector<std::string_view> lines_;
  Scene scene_;
  std::size_t size_line_ = 0;
  std::size_t name_line_ = 0;
  std::map<std::string, std::size_t> cost_lines_;
  std::map<std::string, std::size_t> connector_lines_;
  std::vector<Pending> pending_;
  std::size_t connector_states_ = 0;  // steps and rungs so far (kMaxConnectorStates)
};

class SceneValidator {
 public:
  explicit SceneValidator(const Scene& scene) : s_(scene) {}

  void run() const {
    if (s_.width < 1 || s_.height < 1 || s_.width > kMaxSceneSide || s_.height > kMaxSceneSide) {
      fail(0, "scene size " + std::to_string(s_.width) + " x " + std::to_string(s_.height) + " out of range");
    }
    if (s_.levels.empty()) fail(0, "the scene has no levels");
    if (s_.levels.size() * static_cast<std::size_t>(s_.width) * static_cast<std::size_t>(s_.height) > kMaxSceneCells) {
      fail(0, "too many cells in all levels together");
    }
    check_costs();
    for (std::size_t i = 0; i < s_.levels.size(); ++i) {
      const Level& lv = s_.levels[i];
      if (lv.walkable.width() != s_.width || lv.walkable.height() != s_.height) {
        fail(lv.line, "level '" + lv.name + "' is not " + std::to_string(s_.width) + " x " + std::to_string(s_.height));
      }
      if (!std::isfinite(lv.z)) fail(lv.line, "level '" + lv.name + "' has a height that is not finite");
      for (std::size_t j = 0; j < i; ++j) {
        if (s_.levels[j].name == lv.name) {
          fail(lv.line, "duplicate level name '" + lv.name + "' (first defined on line " +
                            std::to_string(s_.levels[j].line) + ")");
        }
      }
    }
    std::size_t connector_states = 0;
    for (const Stairs& st : s_.stairs) connector_states += st.steps.size();
    for (const Ladder& ld : s_.ladders) connector_states += static_cast<std::size_t>(std::max(0, ld.rungs));
    if (connector_states > kMaxConnectorStates) {
      fail(0,
           "too many stair steps and ladder rungs in all together (limit " + std::to_string(kMaxConnectorStates) + ")");
    }
    std::map<std::string, std::size_t> connectors;
    for (const Stairs& st : s_.stairs) {
      unique_connector(connectors, st.name, st.line);
      check_stairs(st);
    }
    for (const Ladder& ld : s_.ladders) {
      unique_connector(connectors, ld.name, ld.line);
      check_ladder(ld);
    }
    for (std::size_t i = 0; i < s_.points.size(); ++i) {
      const NamedPoint& p = s_.points[i];
      for (std::size_t j = 0; j < i; ++j) {
        if (s_.points[j].name == p.name) {
          fail(p.line, "duplicate point name '" + p.name + "' (first defined on line " +
                           std::to_string(s_.points[j].line) + ")");
        }
      }
      check_end(p.at, p.line, "point '" + p.name + "'");
    }
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw ParseError(s_.file, line, message);
  }

  void check_costs() const {
    const CostModel& c = s_.costs;
    auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!positive(c.stair_move) || !positive(c.rung) || !positive(c.mount) || !positive(c.dismount) ||
        !std::isfinite(c.stair_climb) || c.stair_climb < 0.0) {
      fail(0, "costs must be finite, stair_climb >= 0 and all others > 0");
    }
  }

  void unique_connector(std::map<std::string, std::size_t>& seen, const std::string& name, std::size_t line) const {
    auto [it, fresh] = seen.emplace(name, line);
    if (!fresh) {
      fail(line,
           "duplicate stairs or ladder name '" + name + "' (first defined on line " + std::to_string(it->second) + ")");
    }
  }

  void check_in_bounds(Cell2 c, std::size_t line, const std::string& what) const {
    if (c.x < 0 || c.y < 0 || c.x >= s_.width || c.y >= s_.height) {
      fail(line, what + " " + cell_text(c) + " is out of bounds (the scene is " + std::to_string(s_.width) + " x " +
                     std::to_string(s_.height) + ")");
    }
  }

  void check_end(const LevelCell& e, std::size_t line, const std::string& what) const {
    if (e.level >= s_.levels.size())
      fail(line, what + " names level index " + std::to_string(e.level) + " that does not exist");
    check_in_bounds(e.cell, line, what);
    const Level& lv = s_.levels[e.level];
    if (!lv.walkable.passable(e.cell)) {
      fail(line, what + " " + cell_text(e.cell) + " is not a walkable cell of level '" + lv.name + "'");
    }
  }

  static bool neighbours(Cell2 a, Cell2 b) {
    const std::int32_t dx = std::abs(a.x - b.x);
    const std::int32_t dy = std::abs(a.y - b.y);
    return std::max(dx, dy) == 1;
  }

  void check_stairs(const Stairs& st) const {
    const std::string who = "stairs '" + st.name + "'";
    check_end(st.a, st.line, "end A of " + who);
    check_end(st.b, st.line, "end B of " + who);
    if (st.a.level == st.b.level) fail(st.line, who + " connects level '" + s_.levels[st.a.level].name + "' to itself");
    if (st.steps.empty()) fail(st.line, who + " has no steps");
    if (st.steps.size() > kMaxStairSteps) fail(st.line, who + " has too many steps");
    Cell2 prev = st.a.cell;
    std::string prev_what = "end A";
    for (std::size_t i = 0; i < st.steps.size(); ++i) {
      const StairStep& step = st.steps[i];
      const std::string what = "step " + std::to_string(i) + " of " + who;
      check_in_bounds(step.cell, step.line, what);
      if (!std::isfinite(step.z)) fail(step.line, what + " has a height that is not finite");
      if (!neighbours(prev, step.cell)) {
        std::string msg = what;
        msg += " " + cell_text(step.cell) + " is not next to " + prev_what + " " + cell_text(prev);
        fail(step.line, msg);
      }
      prev = step.cell;
      prev_what = "step " + std::to_string(i);
    }
    if (!neighbours(prev, st.b.cell)) {
      fail(st.steps.back().line,
           "the last step of " + who + " " + cell_text(prev) + " is not next to end B " + cell_text(st.b.cell));
    }
  }

  void check_ladder(const Ladder& ld) const {
    const std::string who = "ladder '" + ld.name + "'";
    check_end(ld.a, ld.line, "the foot of " + who);
    check_end(ld.b, ld.line, "the top of " + who);
    if (ld.a.level == ld.b.level) fail(ld.line, who + " connects level '" + s_.levels[ld.a.level].name + "' to itself");
    if (ld.rungs < 1 || ld.rungs > kMaxLadderRungs) {
      fail(ld.line,
           who + " has " + std::to_string(ld.rungs) + " rungs (expected 1 .. " + std::to_string(kMaxLadderRungs) + ")");
    }
    const std::int32_t dx = std::abs(ld.a.cell.x - ld.b.cell.x);
    const std::int32_t dy = std::abs(ld.a.cell.y - ld.b.cell.y);
    if (std::max(dx, dy) > 1) {
      fail(ld.line, "the top of " + who + " " + cell_text(ld.b.cell) + " is more than one cell away from its foot " +
                        cell_text(ld.a.cell));
    }
  }

  const Scene& s_;
};

}  // namespace

void validate_scene(const Scene& scene) { SceneValidator(scene).run(); }

Scene parse_scene_text(std::string_view text, const std::string& file) { return SceneParser(text, file).parse(); }

Scene parse_scene(const std::filesystem::path& path) {
  const std::string file = path.string();
  // Regular files of at most 256 MiB only (not /dev/zero, a directory or a FIFO).
  world::check_input_file(path, "scene file", "cannot open the file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(file, 0, "cannot open the file");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw ParseError(file, 0, "cannot read the file");
  const std::string text = buf.str();
  return parse_scene_text(text, file);
}

}  // namespace mrmha::multilevel
