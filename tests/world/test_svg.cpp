// SVG drawings: both views, the names, goals and start region, overlays of
// every kind, and refused options and overlays.
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mrmha::world
