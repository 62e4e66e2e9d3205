// SVG drawings: both views, the names, goals and start region, overlays of
// every kind, and refused options and overlays.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "mrmha/world/input_text.h"
#include "mrmha/world/output_file.h"
#include "mrmha/world/svg.h"

#include "world/world_test_support.h"

namespace mrmha::world {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Svg, IndustrialSceneHasBothViewsAndLabels) {
  const Scene s = load_scene(test::kScenes / "industrial.yaml");
  const std::string svg = render_svg(s);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_NE(svg.find("top view"), std::string::npos);
  EXPECT_NE(svg.find("side view"), std::string::npos);
  for (const char* name : {"goal1", "goal2", "platform_a", "platform_b", "stairs_a", "stairs_b", "ladder_a",
                           "crawl_duct", ">start<", " m</text>"}) {
    EXPECT_NE(svg.find(name), std::string::npos) << name;
  }
  // Every solid is drawn in each view, plus the frame's grid lines and the overlays (none here).
  EXPECT_GE(count(svg, "<polygon"), 2 * 136u);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  SvgOptions o;
  o.labels = false;
  o.side_view = false;
  const std::string top = render_svg(s, {}, o);
  EXPECT_EQ(top.find("side view"), std::string::npos);
  EXPECT_EQ(top.find("platform_a"), std::string::npos);
  EXPECT_NE(top.find("goal1"), std::string::npos);  // goals are always named
}

TEST(Svg, OverlaysAreDrawnInBothViews) {
  const Scene s = load_scene(test::kScenes / "industrial.yaml");
  SvgOverlay o;
  OverlayCapsule c;
  c.a = {10, 4, 0.3};
  c.b = {10, 4, 1.5};
  c.radius = 0.25;
  c.label = "torso";
  o.capsules.push_back(c);
  OverlayBox b;
  b.size = {0.25, 0.13, 0.05};
  b.pose = test::at(10, 3.8, 0.025, 0.3);
  b.label = "left foot";
  b.style.fill = "#1f77b4";
  o.boxes.push_back(b);
  OverlayPolyline l;
  l.points = {{8, 3, 0}, {9, 3.5, 0}, {10, 4, 0}};
  l.label = "plan";
  o.polylines.push_back(l);
  OverlayPoint p;
  p.position = {9, 5, 0};
  p.label = "expanded";
  o.points.push_back(p);
  const std::string svg = render_svg(s, o);
  for (const char* label : {"torso", "left foot", "plan", "expanded"}) {
    EXPECT_EQ(count(svg, std::string(">") + label + "<"), 2u) << label;
  }
  EXPECT_EQ(count(svg, "fill=\"#1f77b4\""), 2u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
}

TEST(Svg, EscapesNamesAndRefusesBadInput) {
  Scene s;
  s.boxes.push_back(test::make_box("a<b&c", {0, 0, 0.5}, {1, 1, 1}));
  const std::string svg = render_svg(s);
  EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_EQ(svg.find("a<b"), std::string::npos);
  EXPECT_NO_THROW((void)render_svg(Scene{}));  // an empty world draws an empty frame
  SvgOptions bad;
  bad.pixels_per_metre = 0;
  EXPECT_THROW((void)render_svg(s, {}, bad), std::invalid_argument);
  bad = SvgOptions{};
  bad.top_view = false;
  bad.side_view = false;
  EXPECT_THROW((void)render_svg(s, {}, bad), std::invalid_argument);
  SvgOverlay o;
  OverlayPoint p;
  p.position = {std::numeric_limits<double>::quiet_NaN(), 0, 0};
  o.points.push_back(p);
  EXPECT_THROW((void)render_svg(s, o), std::invalid_argument);
}

TEST(Svg, WritesFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrmha_test_svg";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "scene.svg";
  Scene s;
  s.boxes.push_back(test::make_box("b", {0, 0, 0.5}, {1, 1, 1}));
  write_svg(file, s);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), render_svg(s));
  EXPECT_THROW(write_svg(dir / "missing" / "scene.svg", s), std::runtime_error);
  std::filesystem::remove_all(dir);
}

// Issue 15: names and file names with invalid UTF-8 or control characters made invalid SVG. Everything
// written is valid UTF-8 without control characters (U+FFFD in their place).
TEST(Svg, TextIsValidUtf8WithoutControlCharacters) {
  EXPECT_EQ(valid_utf8("a\xff"
                       "b\xc3\xa9\x1b[31m"),
            "a\xEF\xBF\xBD"
            "b\xc3\xa9\x1b[31m");
  EXPECT_EQ(valid_utf8("a\xff\x1b\xc2\x85z", true), "a\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBDz");  // C1 control U+0085
  EXPECT_EQ(valid_utf8("\xe2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // a cut sequence: each byte replaced
  Scene s;
  s.file = "dir\xff/sce\x1bne.yaml";
  s.boxes.push_back(test::make_box("crate", {0, 0, 0.5}, {1, 1, 1}));
  const std::string svg = render_svg(s);
  EXPECT_NE(svg.find("dir\xEF\xBF\xBD/sce\xEF\xBF\xBDne.yaml"), std::string::npos);
  EXPECT_EQ(valid_utf8(svg), svg);
  for (const char c : svg) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << int(c);
}

/// A directory of its own for one test (test cases run in parallel processes).
class OutputDir {
 public:
  OutputDir() : path_(std::filesystem::temp_directory_path() / ("mrmha_test_output_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~OutputDir() { std::filesystem::remove_all(path_); }
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path_), {}));
  }

 private:
  std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string output_error(const std::filesystem::path& path, const std::string& content) {
  try {
    write_output_file(path, content);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "<no error>";
}

// Issue 15, point 5: a failed write (a full disk) was exit 0 with a truncated file. Every output is written
// to a temporary file and renamed into place; a failure leaves the old file and no temporary file.
TEST(OutputFile, AllOrNothingWithTheReason) {
  const OutputDir dir;
  const std::filesystem::path file = dir.path() / "report.json";
  write_output_file(file, "first");
  EXPECT_EQ(read_text(file), "first");
  ::chmod(file.c_str(), 0640);
  write_output_file(file, "second, longer");
  EXPECT_EQ(read_text(file), "second, longer");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);  // the replaced file keeps its permissions
  EXPECT_EQ(dir.entries(), 1u);         // no temporary file left

  // A file size limit makes write(2) fail (EFBIG) as a full disk would (ENOSPC): /dev/full below.
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string error = output_error(file, std::string(5000, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error, file.string() + ": cannot write: File too large");
  EXPECT_EQ(read_text(file), "second, longer");
  EXPECT_EQ(dir.entries(), 1u);

  // Devices are written in place (renaming onto one would replace it), with the same checks.
  EXPECT_EQ(output_error("/dev/full", "x"), "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(output_error("/dev/null", "x"), "<no error>");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));

  // A symbolic link: the file it names is replaced, the link stays.
  const std::filesystem::path link = dir.path() / "link.json";
  std::filesystem::create_symlink(file, link);
  write_output_file(link, "third");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(read_text(file), "third");
}

TEST(OutputFile, PathsAreCheckedBeforeTheWork) {
  const OutputDir dir;
  EXPECT_EQ(output_path_problem(""), "an empty file name");
  EXPECT_EQ(output_path_problem(dir.path()), "is a directory");
  EXPECT_EQ(output_path_problem(dir.path() / "no" / "a.svg"),
            "the directory " + (dir.path() / "no").string() + " does not exist");
  std::ofstream(dir.path() / "plain") << "x";
  EXPECT_EQ(output_path_problem(dir.path() / "plain" / "a.svg"),
            (dir.path() / "plain").string() + " is not a directory");
  EXPECT_EQ(output_path_problem(dir.path() / "a.svg"), std::nullopt);
  EXPECT_EQ(output_path_problem("a.svg"), std::nullopt);        // the working directory
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a.svg"));  // nothing created
  EXPECT_EQ(output_error(dir.path(), "x"), dir.path().string() + ": cannot write: is a directory");
  // write_svg() writes through write_output_file().
  Scene s;
  s.boxes.push_back(test::make_box("b", {0, 0, 0.5}, {1, 1, 1}));
  try {
    write_svg(dir.path() / "missing" / "scene.svg", s);
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "missing" / "scene.svg").string() +
                                         ": cannot write: the directory " + (dir.path() / "missing").string() +
                                         " does not exist");
  }
}

}  // namespace
}  // namespace mrmha::world
