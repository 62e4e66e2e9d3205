#include "mrmha/grid/movingai.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include "mrmha/world/input_text.h"

#include "text_util.h"

namespace mrmha::grid {

namespace {

constexpr std::int64_t kMaxSide = 1 << 20;  // generous: Moving AI maps are at most a few thousand wide

/// For messages: non-printable bytes as \xNN, cut after `limit` characters.
std::string quote_text(std::string_view s, std::size_t limit = 40) {
  std::string out = "'";
  std::size_t n = 0;
  for (char c : s) {
    if (n++ == limit) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    }
  }
  out += "'";
  return out;
}

bool is_blank(char c) noexcept { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

bool is_blank_line(std::string_view s) noexcept { return trim(s).empty(); }

std::vector<std::string_view> split_blanks(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::size_t b = i;
    while (i < s.size() && !is_blank(s[i])) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

/// Lines without their terminators ("\n" or "\r\n"); a final line without a
/// newline counts, an empty text after the last newline does not.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t b = 0;
  while (b < text.size()) {
    std::size_t e = text.find('\n', b);
    const bool last = e == std::string_view::npos;
    if (last) e = text.size();
    std::string_view line = text.substr(b, e - b);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    b = last ? text.size() : e + 1;
  }
  return lines;
}

std::string read_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  world::check_input_file(path, "file");  // regular files of at most 256 MiB only
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(file, 0, "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseError(file, 0, "error while reading file");
  return std::move(ss).str();
}

bool parse_int(std::string_view s, std::int64_t& out) noexcept {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;  // from_chars rejects a leading '+'
  if (b == e) return false;
  const auto [p, ec] = std::from_chars(b, e, out);
  return ec == std::errc{} && p == e;
}

bool parse_double(std::string_view s, double& out) noexcept {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  const auto [p, ec] = std::from_chars(b, e, out, std::chars_format::general);
  return ec == std::errc{} && p == e;
}

enum class CellKind { Passable, Blocked, Unknown };

CellKind classify(char c) noexcept {
  switch (c) {
    case '.':
    case 'G': return CellKind::Passable;
    case '@':
    case 'T':
    case 'O':
    case 'S':
    case 'W': return CellKind::Blocked;
    default: return CellKind::Unknown;
  }
}

std::string cell_text(Cell2 c) { return detail::cat('(', c.x, ", ", c.y, ')'); }

}  // namespace

std::string_view base_name(std::string_view path) noexcept {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

// ---------------------------------------------------------------------------
// .map
// ---------------------------------------------------------------------------

MovingAiMap parse_map(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return parse_map_text(text, path.string());
}

MovingAiMap parse_map_text(std::string_view text, const std::string& file) {
  auto fail = [&](std::size_t line, const std::string& message) { throw ParseError(file, line, message); };
  if (const std::size_t l = world::lone_cr_line(text)) fail(l, world::lone_cr_message());
  const std::vector<std::string_view> lines = split_lines(text);

  // Line 1: "type octile".
  if (lines.empty()) fail(1, "empty file, expected 'type octile'");
  {
    const auto tok = split_blanks(lines[0]);
    if (tok.size() != 2 || tok[0] != "type" || tok[1] != "octile") {
      fail(1, detail::cat("expected 'type octile', found ", quote_text(lines[0])));
    }
  }

  // "height H" and "width W" in either order, then "map".
  std::int64_t dims[2] = {-1, -1};  // height, width
  static constexpr const char* kDimName[2] = {"height", "width"};
  std::size_t i = 1;
  for (;; ++i) {
    if (i >= lines.size()) {
      fail(i + 1, "file ends before the 'map' line");
    }
    const std::size_t ln = i + 1;
    const auto tok = split_blanks(lines[i]);
    if (tok.size() == 1 && tok[0] == "map") {
      for (int d = 0; d < 2; ++d) {
        if (dims[d] < 0) fail(ln, detail::cat("missing '", kDimName[d], "' line before 'map'"));
      }
      break;
    }
    int d = -1;
    if (!tok.empty() && tok[0] == "height") d = 0;
    if (!tok.empty() && tok[0] == "width") d = 1;
    if (d < 0) {
      const bool have_both = dims[0] >= 0 && dims[1] >= 0;
      fail(ln, detail::cat(have_both ? "expected 'map'" : "expected 'height H', 'width W' or 'map'", ", found ",
                           quote_text(lines[i])));
    }
    const std::string name = kDimName[d];
    if (dims[d] >= 0) fail(ln, detail::cat("duplicate '", name, "' line"));
    if (tok.size() != 2) fail(ln, detail::cat("expected '", name, " N', found ", quote_text(lines[i])));
    std::int64_t v = 0;
    if (!parse_int(tok[1], v)) fail(ln, detail::cat(name, " is not an integer: ", quote_text(tok[1])));
    if (v <= 0) fail(ln, detail::cat(name, " must be positive, found ", v));
    if (v > kMaxSide) fail(ln, detail::cat(name, ' ', v, " is too large (at most ", kMaxSide, ')'));
    dims[d] = v;
  }
  const std::size_t map_line = i + 1;  // 1-based line of "map"
  const auto height = static_cast<std::int32_t>(dims[0]);
  const auto width = static_cast<std::int32_t>(dims[1]);
  if (static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) >=
      std::numeric_limits<std::uint32_t>::max()) {
    fail(map_line, detail::cat("map of ", width, 'x', height, " cells is too large"));
  }

  // The rows the header claims must be in the file before their cells are allocated: a short
  // file claiming a huge map is refused at its first missing row.
  if (lines.size() - map_line < static_cast<std::size_t>(height)) {
    const std::size_t present = lines.size() - map_line;
    fail(lines.size() + 1, detail::cat("map ends after ", present, " of ", height, " rows"));
  }
  std::vector<std::uint8_t> cells;
  cells.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const auto w = static_cast<std::size_t>(width);
  for (std::int32_t r = 0; r < height; ++r) {
    const std::size_t idx = map_line + static_cast<std::size_t>(r);  // 0-based index of the row's line
    const std::size_t ln = idx + 1;
    if (idx >= lines.size()) {
      fail(ln, detail::cat("map ends after ", r, " of ", height, " rows"));
    }
    const std::string_view row = lines[idx];
    if (row.size() != w) {
      std::string msg = detail::cat("row has ", row.size(), row.size() == 1 ? " character" : " characters",
                                    ", expected ", w, " (the width)");
      if (row.size() > w && is_blank_line(row.substr(w))) msg += "; it ends in trailing whitespace";
      fail(ln, msg);
    }
    for (std::size_t x = 0; x < w; ++x) {
      const CellKind k = classify(row[x]);
      if (k == CellKind::Unknown) {
        fail(ln, detail::cat("unknown map character ", quote_text(row.substr(x, 1)), " at column ", x + 1, " (x=", x,
                             "); expected one of . G @ T O S W"));
      }
      cells.push_back(k == CellKind::Passable ? 1 : 0);
    }
  }
  for (std::size_t idx = map_line + static_cast<std::size_t>(height); idx < lines.size(); ++idx) {
    if (!is_blank_line(lines[idx])) {
      fail(idx + 1,
           detail::cat("unexpected text after the last of the ", height, " map rows: ", quote_text(lines[idx])));
    }
  }
  return MovingAiMap{std::string(base_name(file)), OccupancyGrid2D(width, height, std::move(cells))};
}

// ---------------------------------------------------------------------------
// .scen
// ---------------------------------------------------------------------------

std::vector<ScenarioProblem> parse_scenario(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  return parse_scenario_text(text, path.string());
}

std::vector<ScenarioProblem> parse_scenario_text(std::string_view text, const std::string& file) {
  auto fail = [&](std::size_t line, const std::string& message) { throw ParseError(file, line, message); };
  if (const std::size_t l = world::lone_cr_line(text)) fail(l, world::lone_cr_message());
  const std::vector<std::string_view> lines = split_lines(text);

  if (lines.empty()) fail(1, "empty file, expected 'version 1'");
  {
    const auto tok = split_blanks(lines[0]);
    if (tok.size() != 2 || tok[0] != "version" || (tok[1] != "1" && tok[1] != "1.0")) {
      fail(1, detail::cat("expected 'version 1', found ", quote_text(lines[0])));
    }
  }

  static constexpr const char* kField[9] = {"bucket",  "map",    "width",  "height",        "start_x",
                                            "start_y", "goal_x", "goal_y", "optimal_length"};
  std::vector<ScenarioProblem> problems;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t ln = i + 1;
    const std::string_view line = lines[i];
    if (is_blank_line(line)) continue;

    std::vector<std::string_view> f;
    if (line.find('\t') != std::string_view::npos) {
      std::size_t b = 0;
      while (true) {
        const std::size_t e = line.find('\t', b);
        f.push_back(trim(line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b)));
        if (e == std::string_view::npos) break;
        b = e + 1;
      }
      // A trailing tab (or blanks) at the end of the line is not a field.
      while (f.size() > 9 && f.back().empty()) f.pop_back();
    } else {
      f = split_blanks(line);
    }
    if (f.size() != 9) {
      fail(ln, detail::cat("expected 9 tab-separated fields (bucket map width height start_x start_y goal_x goal_y "
                           "optimal_length), found ",
                           f.size()));
    }
    auto field_error = [&](std::size_t k, const std::string& what) {
      fail(ln, detail::cat("field ", k + 1, " (", kField[k], ") ", what));
    };
    std::int64_t v[9] = {};
    for (std::size_t k : {0u, 2u, 3u, 4u, 5u, 6u, 7u}) {
      if (f[k].empty()) field_error(k, "is empty");
      if (!parse_int(f[k], v[k])) field_error(k, detail::cat("is not an integer: ", quote_text(f[k])));
    }
    if (f[1].empty()) field_error(1, "is empty");
    if (const auto bad = world::name_problem(f[1])) field_error(1, detail::cat(quote_text(f[1]), ' ', *bad));
    if (v[0] < 0) field_error(0, detail::cat("must be >= 0, found ", v[0]));
    for (std::size_t k : {2u, 3u}) {
      if (v[k] <= 0 || v[k] > kMaxSide) field_error(k, detail::cat("must be in 1..", kMaxSide, ", found ", v[k]));
    }
    for (std::size_t k : {4u, 5u, 6u, 7u}) {
      if (v[k] < std::numeric_limits<std::int32_t>::min() || v[k] > std::numeric_limits<std::int32_t>::max()) {
        field_error(k, detail::cat("is out of range: ", quote_text(f[k])));
      }
    }
    double opt = 0.0;
    if (f[8].empty()) field_error(8, "is empty");
    if (!parse_double(f[8], opt) || !std::isfinite(opt))
      field_error(8, detail::cat("is not a number: ", quote_text(f[8])));
    if (opt < 0.0) field_error(8, detail::cat("must be >= 0, found ", quote_text(f[8])));
    try {
      (void)optimal_tolerance(f[8]);
    } catch (const std::invalid_argument&) {
      field_error(8, detail::cat("is not a plain decimal number: ", quote_text(f[8])));
    }

    ScenarioProblem p;
    p.bucket = v[0];
    p.map = std::string(f[1]);
    p.width = static_cast<std::int32_t>(v[2]);
    p.height = static_cast<std::int32_t>(v[3]);
    p.start = Cell2{static_cast<std::int32_t>(v[4]), static_cast<std::int32_t>(v[5])};
    p.goal = Cell2{static_cast<std::int32_t>(v[6]), static_cast<std::int32_t>(v[7])};
    p.optimal_length = opt;
    p.optimal_text = std::string(f[8]);
    p.line = ln;
    const std::string size = detail::cat(p.width, 'x', p.height);
    for (const auto& [what, c] : {std::pair{"start", p.start}, std::pair{"goal", p.goal}}) {
      if (c.x < 0 || c.y < 0 || c.x >= p.width || c.y >= p.height) {
        fail(ln, detail::cat(what, ' ', cell_text(c), " is outside the ", size, " map"));
      }
    }
    problems.push_back(std::move(p));
  }
  // A scenario without problems is refused: `mrmha grid` reported "solved 0/0" and exit 0 on it.
  if (problems.empty()) fail(1, "the scenario holds no problem (nothing follows the 'version 1' line)");
  return problems;
}

std::optional<std::string> check_problem_against_map(const ScenarioProblem& problem, const MovingAiMap& map) {
  if (!map.name.empty() && base_name(problem.map) != base_name(map.name)) {
    return detail::cat("scenario is for map ", quote_text(problem.map), ", not ", quote_text(map.name));
  }
  const OccupancyGrid2D& g = map.grid;
  if (problem.width != g.width() || problem.height != g.height()) {
    return detail::cat("map size ", problem.width, 'x', problem.height, " (width x height) does not match the map's ",
                       g.width(), 'x', g.height());
  }
  for (const auto& [what, c] : {std::pair{"start", problem.start}, std::pair{"goal", problem.goal}}) {
    if (!g.in_bounds(c)) return detail::cat(what, ' ', cell_text(c), " is outside the map");
    if (!g.passable(c)) return detail::cat(what, ' ', cell_text(c), " is blocked in the map");
  }
  return std::nullopt;
}

void validate_scenario_against_map(const std::vector<ScenarioProblem>& problems, const MovingAiMap& map,
                                   const std::string& scenario_file) {
  for (const ScenarioProblem& p : problems) {
    if (auto err = check_problem_against_map(p, map)) throw ParseError(scenario_file, p.line, *err);
  }
}

// ---------------------------------------------------------------------------
// Tolerance
// ---------------------------------------------------------------------------

double optimal_tolerance(std::string_view printed) {
  auto bad = [&]() -> double {
    throw std::invalid_argument(detail::cat("optimal_tolerance: not a decimal number: '", printed, '\''));
  };
  std::size_t i = 0;
  if (i < printed.size() && (printed[i] == '+' || printed[i] == '-')) ++i;
  std::size_t int_digits = 0;
  while (i < printed.size() && printed[i] >= '0' && printed[i] <= '9') ++i, ++int_digits;
  std::int64_t decimals = 0;
  if (i < printed.size() && printed[i] == '.') {
    ++i;
    while (i < printed.size() && printed[i] >= '0' && printed[i] <= '9') ++i, ++decimals;
  }
  if (int_digits == 0 && decimals == 0) return bad();
  std::int64_t exponent = 0;
  if (i < printed.size() && (printed[i] == 'e' || printed[i] == 'E')) {
    ++i;
    if (!parse_int(printed.substr(i), exponent) || exponent < -300 || exponent > 300) return bad();
    i = printed.size();
  }
  if (i != printed.size()) return bad();
  return std::pow(10.0, static_cast<double>(exponent - decimals)) + 1e-6;
}

bool matches_optimal(const ScenarioProblem& problem, double cost) {
  return std::abs(cost - problem.optimal_length) <= optimal_tolerance(problem.optimal_text);
}

}  // namespace mrmha::grid
