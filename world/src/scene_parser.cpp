// The YAML scene format (docs/scenes.md): yaml-cpp builds the node tree, this
// file reads it strictly (unknown keys, duplicate keys, missing fields, wrong
// types and bad values are errors at the line they are on), then the shared
// rules of scene.cpp check the scene as a whole.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "mrmha/world/input_text.h"
#include "mrmha/world/scene.h"

#include "checks.h"
#include "world_util.h"

namespace mrmha::world {

namespace {

using detail::cat;
using detail::Check;
using detail::in_quotes;

std::size_t line_of(const YAML::Node& n) {
  const int l = n.Mark().line;
  return l >= 0 ? static_cast<std::size_t>(l) + 1 : 0;
}

std::string kind_text(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: {
      // Printable characters only, at most 40 of them.
      std::string t;
      for (const char c : n.Scalar()) {
        if (t.size() == 40) {
          t += "...";
          break;
        }
        const auto u = static_cast<unsigned char>(c);
        t += u >= 0x20 && u < 0x7f ? c : '?';
      }
      return cat("'", t, "'");
    }
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "?";
}

bool is_quoted(const YAML::Node& n) { return n.Tag() == "!"; }

/// YAML 1.2 core schema floats, then plain decimal numbers.
std::optional<double> scalar_number(const YAML::Node& n) {
  if (!n.IsScalar() || is_quoted(n)) return std::nullopt;
  std::string_view s = n.Scalar();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  for (const std::string_view inf : {".inf", ".Inf", ".INF"}) {
    if (s == inf || (s.size() == inf.size() + 1 && s.substr(1) == inf && s[0] == '+')) {
      return std::numeric_limits<double>::infinity();
    }
    if (s.size() == inf.size() + 1 && s.substr(1) == inf && s[0] == '-')
      return -std::numeric_limits<double>::infinity();
  }
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range)
    return s[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (ec != std::errc{} || p != s.data() + s.size()) return std::nullopt;
  return v;
}

/// Counts the documents of a YAML stream without building nodes. YAML::LoadAll loops forever
/// (and allocates without bound) on a stream that starts with a flow indicator, ",w" (the
/// parser returns an empty document without consuming the token, again and again), so the
/// documents are counted first and a document that starts where the previous one started stops.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    firsts.push_back(mark);
    seen = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                       YAML::EmitterStyle::value /*style*/) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    node(mark);
  }
  void OnMapEnd() override {}

  std::vector<YAML::Mark> starts;  // where each document starts
  std::vector<YAML::Mark> firsts;  // its first node (the document's start when it has none)

 private:
  void node(const YAML::Mark& mark) {
    if (!seen && !firsts.empty()) firsts.back() = mark;
    seen = true;
  }
  bool seen = false;
};

class Parser;

/// The keys of one YAML map, checked against the allowed ones on construction.
class Fields {
 public:
  Fields(const Parser& parser, const YAML::Node& node, std::size_t line, std::string what,
         std::initializer_list<std::string_view> allowed, std::string_view hint = {});

  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::string& what() const { return what_; }
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  [[nodiscard]] std::size_t key_line(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

  /// The value of a key that must be there.
  [[nodiscard]] const YAML::Node& need(std::string_view key) const;

  [[nodiscard]] double number(std::string_view key, std::optional<double> fallback = std::nullopt) const;
  [[nodiscard]] double finite(std::string_view key, std::optional<double> fallback = std::nullopt) const;
  [[nodiscard]] double positive(std::string_view key, std::optional<double> fallback = std::nullopt) const;
  [[nodiscard]] double non_negative(std::string_view key, std::optional<double> fallback = std::nullopt) const;
  [[nodiscard]] int count(std::string_view key) const;
  [[nodiscard]] bool boolean(std::string_view key, bool fallback) const;
  [[nodiscard]] std::string text(std::string_view key, std::optional<std::string> fallback = std::nullopt) const;
  /// A list of exactly n numbers, each checked by `rule` ("finite" or "positive").
  template <int N>
  [[nodiscard]] Eigen::Matrix<double, N, 1> vector(std::string_view key, bool positive_entries) const;
  [[nodiscard]] Pose pose(std::string_view key, bool roll_pitch, bool z_required) const;
  [[nodiscard]] Fields map(std::string_view key, std::string what,
                           std::initializer_list<std::string_view> allowed) const;

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    std::size_t line;
  };
  [[nodiscard]] const Entry* find(std::string_view key) const;
  [[nodiscard]] double checked(std::string_view key, std::optional<double> fallback,
                               Check (*rule)(std::string_view, double)) const;

  const Parser& parser_;
  std::size_t line_;
  std::string what_;
  std::vector<Entry> entries_;
};

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(std::size_t line, const std::string& message) const { throw SceneError(file_, line, message); }

  Scene parse(std::string_view text);

 private:
  template <class T, class F>
  void read_list(const Fields& root, std::string_view key, std::vector<T>& out, F&& read_one);
  /// "platform 'a'" from the entry's name key, or "platforms[2]".
  [[nodiscard]] std::string entry_what(const YAML::Node& entry, std::string_view kind, std::string_view list,
                                       std::size_t index) const;

  [[nodiscard]] Ground read_ground(const Fields& f) const;
  [[nodiscard]] Box read_box(const Fields& f) const;
  [[nodiscard]] Obstacle read_obstacle(const Fields& f) const;
  [[nodiscard]] Platform read_platform(const Fields& f) const;
  [[nodiscard]] Staircase read_staircase(const Fields& f) const;
  [[nodiscard]] Ladder read_ladder(const Fields& f) const;
  [[nodiscard]] Handrail read_handrail(const Fields& f) const;
  [[nodiscard]] LowPassage read_low_passage(const Fields& f) const;
  [[nodiscard]] Goal read_goal(const Fields& f) const;
  [[nodiscard]] StartRegion read_start(const Fields& f) const;

  std::string file_;
};

// ---------------------------------------------------------------------------
// Fields
// ---------------------------------------------------------------------------

Fields::Fields(const Parser& parser, const YAML::Node& node, std::size_t line, std::string what,
               std::initializer_list<std::string_view> allowed, std::string_view hint)
    : parser_(parser), line_(line), what_(std::move(what)) {
  if (!node.IsMap()) parser_.fail(line_, cat(what_, " must be a map (key: value), got ", kind_text(node)));
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Copies: it->first is a member of a temporary (yaml-cpp's iterator proxy).
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    const std::size_t kl = line_of(k);
    if (!k.IsScalar()) parser_.fail(kl, cat(what_, ": keys must be plain names, got ", kind_text(k)));
    const std::string key = k.Scalar();
    for (const Entry& e : entries_) {
      if (e.key == key) {
        parser_.fail(kl, cat(what_, ": duplicate key ", in_quotes(key), " (first at line ", e.line, ')'));
      }
    }
    bool known = false;
    for (const std::string_view a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const std::string_view a : allowed) list += list.empty() ? std::string(a) : cat(", ", a);
      parser_.fail(kl, cat(what_, ": unknown key ", in_quotes(key), " (expected one of: ", list, hint, ')'));
    }
    entries_.push_back(Entry{key, v, kl});
  }
}

const Fields::Entry* Fields::find(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::size_t Fields::key_line(std::string_view key) const {
  const Entry* e = find(key);
  return e != nullptr ? e->line : line_;
}

void Fields::fail(std::string_view key, const std::string& message) const {
  parser_.fail(key_line(key), cat(what_, ": ", message));
}

void Fields::fail_here(const std::string& message) const { parser_.fail(line_, cat(what_, ": ", message)); }

const YAML::Node& Fields::need(std::string_view key) const {
  const Entry* e = find(key);
  if (e == nullptr) fail_here(cat("missing key ", in_quotes(key)));
  return e->value;
}

double Fields::number(std::string_view key, std::optional<double> fallback) const {
  const Entry* e = find(key);
  if (e == nullptr) {
    if (fallback) return *fallback;
    fail_here(cat("missing key ", in_quotes(key)));
  }
  const std::optional<double> v = scalar_number(e->value);
  if (!v) {
    fail(key, cat(key, " must be a number, got ",
                  is_quoted(e->value) ? cat("the quoted string ", in_quotes(e->value.Scalar())) : kind_text(e->value)));
  }
  return *v;
}

double Fields::checked(std::string_view key, std::optional<double> fallback,
                       Check (*rule)(std::string_view, double)) const {
  const double v = number(key, fallback);
  if (Check c = rule(key, v)) fail(key, c.problem);
  return v;
}

double Fields::finite(std::string_view key, std::optional<double> fallback) const {
  return checked(key, fallback, &detail::finite);
}
double Fields::positive(std::string_view key, std::optional<double> fallback) const {
  return checked(key, fallback, &detail::positive);
}
double Fields::non_negative(std::string_view key, std::optional<double> fallback) const {
  return checked(key, fallback, &detail::non_negative);
}

int Fields::count(std::string_view key) const {
  const YAML::Node& n = need(key);
  long long v = 0;
  bool ok = n.IsScalar() && !is_quoted(n);
  if (ok) {
    std::string_view s = n.Scalar();
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    ok = !s.empty() && ec == std::errc{} && p == s.data() + s.size();
  }
  if (!ok) fail(key, cat(key, " must be an integer from 1 to ", kMaxCount, ", got ", kind_text(n)));
  if (Check c = detail::count(key, v)) fail(key, c.problem);
  return static_cast<int>(v);
}

bool Fields::boolean(std::string_view key, bool fallback) const {
  const Entry* e = find(key);
  if (e == nullptr) return fallback;
  if (e->value.IsScalar() && !is_quoted(e->value)) {
    const std::string& s = e->value.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail(key, cat(key, " must be true or false, got ", kind_text(e->value)));
}

std::string Fields::text(std::string_view key, std::optional<std::string> fallback) const {
  const Entry* e = find(key);
  if (e == nullptr) {
    if (fallback) return *fallback;
    fail_here(cat("missing key ", in_quotes(key)));
  }
  if (!e->value.IsScalar()) fail(key, cat(key, " must be a string, got ", kind_text(e->value)));
  if (e->value.Scalar().empty()) fail(key, cat(key, " must not be empty"));
  if (key == "name") {
    if (const auto p = name_problem(e->value.Scalar()))
      fail(key, cat("name '", printable(e->value.Scalar()), "' ", *p));
  }
  return e->value.Scalar();
}

template <int N>
Eigen::Matrix<double, N, 1> Fields::vector(std::string_view key, bool positive_entries) const {
  const YAML::Node& n = need(key);
  const char* shape = N == 2 ? "[x, y]" : "[x, y, z]";
  if (!n.IsSequence()) fail(key, cat(key, " must be a list of ", N, " numbers ", shape, ", got ", kind_text(n)));
  if (n.size() != static_cast<std::size_t>(N)) {
    fail(key, cat(key, " must be a list of ", N, " numbers ", shape, ", got ", n.size(),
                  n.size() == 1 ? " number" : " numbers"));
  }
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    const YAML::Node& x = n[static_cast<std::size_t>(i)];
    const std::string name = cat(key, '[', i, ']');
    const std::optional<double> v = scalar_number(x);
    const std::size_t l = line_of(x) > 0 ? line_of(x) : key_line(key);
    if (!v) parser_.fail(l, cat(what_, ": ", name, " must be a number, got ", kind_text(x)));
    if (Check c = positive_entries ? detail::positive(name, *v) : detail::finite(name, *v)) {
      parser_.fail(l, cat(what_, ": ", c.problem));
    }
    out[i] = *v;
  }
  return out;
}

Fields Fields::map(std::string_view key, std::string what, std::initializer_list<std::string_view> allowed) const {
  return Fields(parser_, need(key), key_line(key), std::move(what), allowed);
}

Pose Fields::pose(std::string_view key, bool roll_pitch, bool z_required) const {
  const std::string w = cat(what_, ' ', key);
  const std::string_view hint = roll_pitch ? std::string_view{} : "; only boxes and obstacles may have roll or pitch";
  const Fields f = roll_pitch ? Fields(parser_, need(key), key_line(key), w, {"x", "y", "z", "yaw", "roll", "pitch"})
                              : Fields(parser_, need(key), key_line(key), w, {"x", "y", "z", "yaw"}, hint);
  Pose p;
  p.x = f.finite("x");
  p.y = f.finite("y");
  p.z = z_required ? f.finite("z") : f.finite("z", 0.0);
  p.yaw = f.finite("yaw", 0.0);
  if (roll_pitch) {
    p.roll = f.finite("roll", 0.0);
    p.pitch = f.finite("pitch", 0.0);
  }
  return p;
}

// ---------------------------------------------------------------------------
// Elements
// ---------------------------------------------------------------------------

Ground Parser::read_ground(const Fields& f) const {
  Ground g;
  g.line = f.line();
  g.z = f.finite("z", 0.0);
  g.thickness = f.positive("thickness", 0.1);
  g.min = f.vector<2>("min", false);
  g.max = f.vector<2>("max", false);
  if (!(g.min.x() < g.max.x()) || !(g.min.y() < g.max.y())) {
    f.fail("max", cat("min must be below max in x and in y, got min [", g.min.x(), ", ", g.min.y(), "] and max [",
                      g.max.x(), ", ", g.max.y(), ']'));
  }
  return g;
}

Box Parser::read_box(const Fields& f) const {
  Box b;
  b.line = f.line();
  if (f.has("name")) b.name = f.text("name");
  b.size = f.vector<3>("size", true);
  b.pose = f.pose("pose", true, true);
  return b;
}

Obstacle Parser::read_obstacle(const Fields& f) const {
  Obstacle o;
  o.line = f.line();
  if (f.has("name")) o.name = f.text("name");
  const std::string shape = f.text("shape", "box");
  if (shape == "box") {
    o.shape = ObstacleShape::Box;
    if (f.has("radius") || f.has("length")) {
      f.fail(f.has("radius") ? "radius" : "length", "a box obstacle has a size, not a radius or length");
    }
    o.size = f.vector<3>("size", true);
  } else if (shape == "cylinder") {
    o.shape = ObstacleShape::Cylinder;
    if (f.has("size")) f.fail("size", "a cylinder obstacle has a radius and a length, not a size");
    o.radius = f.positive("radius");
    o.length = f.positive("length");
  } else {
    f.fail("shape", cat("shape must be box or cylinder, got ", in_quotes(shape)));
  }
  o.pose = f.pose("pose", true, true);
  return o;
}

Platform Parser::read_platform(const Fields& f) const {
  Platform p;
  p.line = f.line();
  p.name = f.text("name");
  p.size = f.vector<2>("size", true);
  p.thickness = f.positive("thickness", 0.2);
  p.pose = f.pose("pose", false, true);
  if (f.has("legs")) {
    const Fields legs = f.map("legs", cat(f.what(), " legs"), {"size", "base"});
    p.leg_size = legs.positive("size");
    p.leg_base = legs.finite("base", 0.0);
  }
  return p;
}

Staircase Parser::read_staircase(const Fields& f) const {
  Staircase s;
  s.line = f.line();
  s.name = f.text("name");
  s.steps = f.count("steps");
  s.rise = f.positive("rise");
  s.run = f.positive("run");
  s.width = f.positive("width");
  s.pose = f.pose("pose", false, false);
  s.tread = f.non_negative("tread", 0.0);
  const std::string rails = f.text("handrails", "none");
  if (rails == "none") {
    s.handrails = StairHandrails::None;
  } else if (rails == "left") {
    s.handrails = StairHandrails::Left;
  } else if (rails == "right") {
    s.handrails = StairHandrails::Right;
  } else if (rails == "both") {
    s.handrails = StairHandrails::Both;
  } else {
    f.fail("handrails", cat("handrails must be none, left, right or both, got ", in_quotes(rails)));
  }
  s.handrail_height = f.positive("handrail_height", 0.9);
  return s;
}

Ladder Parser::read_ladder(const Fields& f) const {
  Ladder l;
  l.line = f.line();
  l.name = f.text("name");
  l.rungs = f.count("rungs");
  l.spacing = f.positive("spacing");
  l.first_rung = f.positive("first_rung", l.spacing);
  l.rung_radius = f.positive("rung_radius", 0.02);
  l.width = f.positive("width");
  l.incline = f.non_negative("incline", 0.0);
  l.pose = f.pose("pose", false, false);
  if (f.has("rails")) {
    const YAML::Node& r = f.need("rails");
    if (r.IsScalar()) {
      l.rails.enabled = f.boolean("rails", true);
    } else {
      const Fields rf = f.map("rails", cat(f.what(), " rails"), {"width", "depth", "extension"});
      l.rails.width = rf.positive("width", l.rails.width);
      l.rails.depth = rf.positive("depth", l.rails.depth);
      l.rails.extension = rf.non_negative("extension", l.rails.extension);
    }
  }
  return l;
}

Handrail Parser::read_handrail(const Fields& f) const {
  Handrail h;
  h.line = f.line();
  if (f.has("name")) h.name = f.text("name");
  h.from = f.vector<3>("from", false);
  h.to = f.vector<3>("to", false);
  h.height = f.positive("height", 1.0);
  h.post_spacing = f.positive("post_spacing", 1.5);
  h.thickness = f.positive("thickness", 0.05);
  if (Check c = detail::handrail_posts_check(h)) f.fail(f.has("post_spacing") ? "post_spacing" : "to", c.problem);
  return h;
}

LowPassage Parser::read_low_passage(const Fields& f) const {
  LowPassage p;
  p.line = f.line();
  p.name = f.text("name");
  p.length = f.positive("length");
  p.width = f.positive("width");
  p.clearance = f.positive("clearance");
  p.ceiling_thickness = f.positive("ceiling_thickness", 0.2);
  p.walls = f.boolean("walls", true);
  p.wall_thickness = f.positive("wall_thickness", 0.2);
  p.pose = f.pose("pose", false, false);
  return p;
}

Goal Parser::read_goal(const Fields& f) const {
  Goal g;
  g.line = f.line();
  g.name = f.text("name");
  g.pose = f.pose("pose", false, true);
  if (f.has("tolerance")) {
    const Fields t = f.map("tolerance", cat(f.what(), " tolerance"), {"xy", "yaw"});
    g.tolerance_xy = t.positive("xy", g.tolerance_xy);
    g.tolerance_yaw = t.positive("yaw", g.tolerance_yaw);
    if (Check c = detail::goal_tolerance_check(g))
      t.fail(c.problem.starts_with("tolerance.xy") ? "xy" : "yaw", c.problem);
  }
  return g;
}

StartRegion Parser::read_start(const Fields& f) const {
  StartRegion r;
  r.line = f.line();
  r.name = f.text("name", "start");
  r.min = f.vector<2>("min", false);
  r.max = f.vector<2>("max", false);
  r.z = f.finite("z", 0.0);
  if (!(r.min.x() < r.max.x()) || !(r.min.y() < r.max.y())) f.fail("max", "min must be below max in x and in y");
  return r;
}

std::string Parser::entry_what(const YAML::Node& entry, std::string_view kind, std::string_view list,
                               std::size_t index) const {
  if (entry.IsMap()) {
    const YAML::Node n = entry["name"];
    if (n && n.IsScalar() && !n.Scalar().empty()) return cat(kind, ' ', in_quotes(printable(n.Scalar())));
  }
  return cat(list, '[', index, ']');
}

template <class T, class F>
void Parser::read_list(const Fields& root, std::string_view key, std::vector<T>& out, F&& read_one) {
  if (!root.has(key)) return;
  const YAML::Node& list = root.need(key);
  if (list.IsNull()) return;
  if (!list.IsSequence()) {
    root.fail(key, cat(key, " must be a list (lines starting with '- '), got ", kind_text(list)));
  }
  // Bounded before the entries are read (the scene as a whole: find_scene_problem).
  const std::size_t limit = key == "goals" ? kMaxGoals : kMaxElements;
  if (list.size() > limit) {
    root.fail(key, cat(key, " has ", list.size(), " entries, more than the ", limit,
                       key == "goals" ? " goals" : " elements", " a scene may have"));
  }
  std::size_t i = 0;
  for (auto it = list.begin(); it != list.end(); ++it, ++i) {
    const YAML::Node entry = *it;
    const std::size_t l = line_of(entry) > 0 ? line_of(entry) : root.key_line(key);
    out.push_back(read_one(entry, l, i));
  }
}

Scene Parser::parse(std::string_view text) {
  if (const std::size_t l = lone_cr_line(text)) fail(l, lone_cr_message());
  std::vector<YAML::Node> docs;
  try {
    const std::string copy(text);
    std::istringstream in(copy);
    YAML::Parser stream(in);
    DocumentCounter counter;
    while (stream.HandleNextDocument(counter)) {
      const std::vector<YAML::Mark>& s = counter.starts;
      if (s.size() >= 2 && s[s.size() - 1].pos == s[s.size() - 2].pos) {
        const auto at = static_cast<std::size_t>(std::max(0, s.back().pos));
        fail(static_cast<std::size_t>(std::max(0, s.back().line)) + 1,
             cat("YAML syntax error: unexpected ", at < copy.size() ? in_quotes(printable(copy.substr(at, 1))) : "end",
                 " where a document should start"));
      }
      if (s.size() >= 2) break;  // more than one document: reported below
    }
    docs.push_back(YAML::Load(copy));
    if (counter.starts.size() >= 2) {
      docs.push_back(YAML::Node());
      if (!docs[0].IsNull()) {
        fail(static_cast<std::size_t>(std::max(0, counter.firsts[1].line)) + 1,
             "the file holds more than one YAML document ('---'); a scene is one");
      }
    }
  } catch (const YAML::DeepRecursion& e) {
    fail(e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0,
         cat("YAML syntax error: lists and maps nested too deep (more than ", e.depth() - 1, " levels)"));
  } catch (const YAML::Exception& e) {
    fail(e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, cat("YAML syntax error: ", e.msg));
  }
  if (docs.empty() || docs[0].IsNull()) {
    fail(0, "the file is empty (expected a YAML map with 'version: 1' and the scene's elements)");
  }
  const YAML::Node& doc = docs[0];
  const Fields root(*this, doc, line_of(doc) > 0 ? line_of(doc) : 1, "scene",
                    {"version", "name", "ground", "boxes", "obstacles", "platforms", "staircases", "ladders",
                     "handrails", "low_passages", "goals", "start"});
  if (!root.has("version")) root.fail_here("missing key 'version' (this format: version: 1)");
  {
    const YAML::Node& v = root.need("version");
    if (!v.IsScalar() || is_quoted(v) || v.Scalar() != "1") {
      root.fail("version", cat("version must be 1, got ", kind_text(v)));
    }
  }

  Scene scene;
  scene.file = file_;
  scene.name = root.text("name", std::string());
  if (root.has("ground")) {
    scene.ground = read_ground(
        Fields(*this, root.need("ground"), root.key_line("ground"), "ground", {"z", "thickness", "min", "max"}));
  }
  read_list(root, "boxes", scene.boxes, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_box(Fields(*this, n, l, entry_what(n, "box", "boxes", i), {"name", "size", "pose"}));
  });
  read_list(root, "obstacles", scene.obstacles, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_obstacle(Fields(*this, n, l, entry_what(n, "obstacle", "obstacles", i),
                                {"name", "shape", "size", "radius", "length", "pose"}));
  });
  read_list(root, "platforms", scene.platforms, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_platform(
        Fields(*this, n, l, entry_what(n, "platform", "platforms", i), {"name", "size", "thickness", "pose", "legs"}));
  });
  read_list(root, "staircases", scene.staircases, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_staircase(
        Fields(*this, n, l, entry_what(n, "staircase", "staircases", i),
               {"name", "steps", "rise", "run", "width", "pose", "tread", "handrails", "handrail_height"}));
  });
  read_list(root, "ladders", scene.ladders, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_ladder(
        Fields(*this, n, l, entry_what(n, "ladder", "ladders", i),
               {"name", "rungs", "spacing", "first_rung", "rung_radius", "width", "incline", "pose", "rails"}));
  });
  read_list(root, "handrails", scene.handrails, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_handrail(Fields(*this, n, l, entry_what(n, "handrail", "handrails", i),
                                {"name", "from", "to", "height", "post_spacing", "thickness"}));
  });
  read_list(root, "low_passages", scene.low_passages, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_low_passage(
        Fields(*this, n, l, entry_what(n, "low passage", "low_passages", i),
               {"name", "length", "width", "clearance", "ceiling_thickness", "walls", "wall_thickness", "pose"}));
  });
  read_list(root, "goals", scene.goals, [&](const YAML::Node& n, std::size_t l, std::size_t i) {
    return read_goal(Fields(*this, n, l, entry_what(n, "goal", "goals", i), {"name", "pose", "tolerance"}));
  });
  if (root.has("start")) {
    scene.start =
        read_start(Fields(*this, root.need("start"), root.key_line("start"), "start", {"name", "min", "max", "z"}));
  }

  if (scene.elements().empty()) {
    fail(0,
         "the scene has no shapes (ground, boxes, obstacles, platforms, staircases, ladders, handrails or "
         "low passages)");
  }
  if (auto p = find_scene_problem(scene)) fail(p->line, p->message);
  return scene;
}

std::string read_text(const std::filesystem::path& path) {
  return read_input_file(path, "file", {}, kMaxSceneFileBytes);
}

}  // namespace

Scene parse_scene_text(std::string_view text, const std::string& file) { return Parser(file).parse(text); }

Scene load_scene(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  return parse_scene_text(text, path.string());
}

}  // namespace mrmha::world
