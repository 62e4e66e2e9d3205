#include "mrmha/world/svg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "mrmha/world/geometry.h"
#include "mrmha/world/input_text.h"
#include "mrmha/world/output_file.h"

#include "world_util.h"

namespace mrmha::world {

namespace {

using detail::cat;
using Eigen::Vector2d;
using Eigen::Vector3d;

/// A number for SVG attributes: fixed, two decimals.
std::string px(double v) {
  char buf[48];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  if (ec != std::errc{}) return "0";
  return std::string(buf, end);
}

}  // namespace

SolidColours solid_colours(SolidRole r) noexcept {
  switch (r) {
    case SolidRole::Ground: return {"#ececec", "#b4b4b4", 1.0};
    case SolidRole::Box: return {"#d9b38c", "#8c6239", 1.0};
    case SolidRole::Obstacle: return {"#e58f8f", "#a33a3a", 1.0};
    case SolidRole::Platform: return {"#8fb3e0", "#2b5d9c", 0.9};
    case SolidRole::Leg: return {"#5a7fa8", "#2b4a6e", 1.0};
    case SolidRole::Step: return {"#f2c46d", "#8a5a00", 1.0};
    case SolidRole::HandrailPost:
    case SolidRole::HandrailRail: return {"#666666", "#333333", 1.0};
    case SolidRole::Rung: return {"#7a5a2e", "#4d3819", 1.0};
    case SolidRole::Rail: return {"#9c7a45", "#5c4420", 1.0};
    case SolidRole::Ceiling: return {"#b58ed6", "#6a3d96", 0.55};
    case SolidRole::Wall: return {"#9677b8", "#5b3d80", 1.0};
  }
  return {"#cccccc", "#000000", 1.0};
}

namespace {

/// Treads get darker the higher they are (1 at the top of the scene).
std::string step_fill(double t) {
  const double a = std::clamp(t, 0.0, 1.0);
  auto mix = [a](int lo, int hi) { return static_cast<int>(std::lround(lo + (hi - lo) * a)); };
  char buf[8];
  const int r = mix(0xf7, 0xc0);
  const int g = mix(0xd9, 0x7a);
  const int b = mix(0x8a, 0x10);
  static constexpr char kHex[] = "0123456789abcdef";
  buf[0] = '#';
  const int v[3] = {r, g, b};
  for (int i = 0; i < 3; ++i) {
    buf[1 + 2 * i] = kHex[(v[i] >> 4) & 0xf];
    buf[2 + 2 * i] = kHex[v[i] & 0xf];
  }
  return std::string(buf, 7);
}

/// A nice length for a scale bar near `target` metres.
double nice_length(double target) {
  double best = 0.1;
  for (const double base : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    if (base <= target) best = base;
  }
  return best;
}

/// One view: maps world points to pixels.
struct View {
  double left = 0.0;
  double top = 0.0;
  double ppm = 1.0;
  double u0 = 0.0;  // world coordinate at the left edge
  double v1 = 0.0;  // world coordinate at the top edge
  double width = 0.0;
  double height = 0.0;
  bool side = false;  // false: (x, y); true: (x, z)

  [[nodiscard]] Vector2d plane(const Vector3d& p) const { return side ? Vector2d(p.x(), p.z()) : p.head<2>(); }
  [[nodiscard]] Vector2d to_px(const Vector2d& q) const {
    return {left + (q.x() - u0) * ppm, top + (v1 - q.y()) * ppm};
  }
  [[nodiscard]] Vector2d to_px(const Vector3d& p) const { return to_px(plane(p)); }
};

class Writer {
 public:
  void raw(std::string_view s) { out_ += s; }
  void polygon(const View& v, const std::vector<Vector2d>& pts, std::string_view fill, std::string_view stroke,
               double stroke_width, double opacity, std::string_view extra = {}) {
    if (pts.empty()) return;
    out_ += "<polygon points=\"";
    for (const Vector2d& p : pts) {
      const Vector2d q = v.to_px(p);
      out_ += cat(px(q.x()), ',', px(q.y()), ' ');
    }
    out_ += cat("\" fill=\"", fill, "\" stroke=\"", stroke, "\" stroke-width=\"", px(stroke_width), '"');
    if (opacity < 1.0) out_ += cat(" opacity=\"", px(opacity), '"');
    out_ += cat(extra, "/>\n");
  }
  void polyline(const View& v, const std::vector<Vector2d>& pts, std::string_view stroke, double stroke_width,
                double opacity, bool closed, std::string_view extra = {}) {
    if (pts.empty()) return;
    out_ += closed ? "<polygon points=\"" : "<polyline points=\"";
    for (const Vector2d& p : pts) {
      const Vector2d q = v.to_px(p);
      out_ += cat(px(q.x()), ',', px(q.y()), ' ');
    }
    out_ += cat(R"(" fill="none" stroke=")", stroke, R"(" stroke-width=")", px(stroke_width), '"');
    if (opacity < 1.0) out_ += cat(" opacity=\"", px(opacity), '"');
    out_ += cat(extra, "/>\n");
  }
  void line_px(const Vector2d& a, const Vector2d& b, std::string_view stroke, double w, std::string_view extra = {}) {
    out_ += cat("<line x1=\"", px(a.x()), "\" y1=\"", px(a.y()), "\" x2=\"", px(b.x()), "\" y2=\"", px(b.y()),
                "\" stroke=\"", stroke, "\" stroke-width=\"", px(w), '"', extra, "/>\n");
  }
  void circle_px(const Vector2d& c, double r, std::string_view fill, std::string_view stroke, double w) {
    out_ += cat("<circle cx=\"", px(c.x()), "\" cy=\"", px(c.y()), "\" r=\"", px(r), "\" fill=\"", fill, "\" stroke=\"",
                stroke, "\" stroke-width=\"", px(w), "\"/>\n");
  }
  void text_px(const Vector2d& p, std::string_view text, double size, std::string_view anchor = "middle",
               std::string_view weight = "normal", std::string_view fill = "#111111") {
    // A white halo keeps labels readable over any fill.
    out_ += cat("<text x=\"", px(p.x()), "\" y=\"", px(p.y()), "\" font-size=\"", px(size), "\" text-anchor=\"", anchor,
                "\" font-weight=\"", weight, "\" fill=\"", fill,
                R"(" stroke="#ffffff" stroke-width="3" paint-order="stroke" stroke-linejoin="round">)",
                markup_text(text), "</text>\n");
  }
  [[nodiscard]] std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::vector<Vector2d> projected_hull(const View& v, const std::vector<Vector3d>& pts) {
  std::vector<Vector2d> q;
  q.reserve(pts.size());
  for (const Vector3d& p : pts) q.push_back(v.plane(p));
  return convex_hull(std::move(q));
}

std::vector<Vector3d> overlay_box_points(const OverlayBox& b) {
  std::vector<Vector3d> out;
  for (int i = 0; i < 8; ++i) {
    const Vector3d l((i & 1) ? 0.5 * b.size.x() : -0.5 * b.size.x(), (i & 2) ? 0.5 * b.size.y() : -0.5 * b.size.y(),
                     (i & 4) ? 0.5 * b.size.z() : -0.5 * b.size.z());
    out.push_back(b.pose * l);
  }
  return out;
}

/// The capsule's outline in a view: hull of the two projected end circles.
std::vector<Vector2d> capsule_outline(const View& v, const OverlayCapsule& c) {
  std::vector<Vector2d> pts;
  for (const Vector3d& e : {c.a, c.b}) {
    const Vector2d q = v.plane(e);
    for (int i = 0; i < 24; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 24.0;
      pts.emplace_back(q.x() + c.radius * std::cos(a), q.y() + c.radius * std::sin(a));
    }
  }
  return convex_hull(std::move(pts));
}

void check_finite(const Vector3d& p, const char* what) {
  if (!p.allFinite()) throw std::invalid_argument(cat("render_svg: ", what, " has a non-finite coordinate"));
}

void check_overlay(const SvgOverlay& o) {
  for (const OverlayBox& b : o.boxes) {
    check_finite(b.size, "an overlay box size");
    if (!b.pose.matrix().allFinite()) throw std::invalid_argument("render_svg: an overlay box pose is not finite");
  }
  for (const OverlayCapsule& c : o.capsules) {
    check_finite(c.a, "an overlay capsule");
    check_finite(c.b, "an overlay capsule");
    if (!std::isfinite(c.radius) || c.radius < 0.0) {
      throw std::invalid_argument("render_svg: an overlay capsule radius must be finite and >= 0");
    }
  }
  for (const OverlayPolyline& l : o.polylines) {
    for (const Vector3d& p : l.points) check_finite(p, "an overlay polyline");
  }
  for (const OverlayPoint& p : o.points) {
    check_finite(p.position, "an overlay point");
    if (!std::isfinite(p.radius_px) || p.radius_px < 0.0) {
      throw std::invalid_argument("render_svg: an overlay point radius must be finite and >= 0");
    }
  }
}

/// Label position of an element in the top view (world x-y) and in the side view (x-z).
struct Label {
  std::string text;
  Vector3d at;
  bool clutter = false;  // boxes and obstacles: labelled in the top view only
};

std::vector<Label> element_labels(const Scene& s) {
  std::vector<Label> out;
  for (const Platform& p : s.platforms) out.push_back({p.name, p.pose.position()});
  for (const Staircase& st : s.staircases) {
    const Vector3d u(std::cos(st.pose.yaw), std::sin(st.pose.yaw), 0.0);
    out.push_back({st.name, st.pose.position() + u * (0.5 * st.length()) + Vector3d(0, 0, 0.5 * st.climb())});
  }
  for (const Ladder& l : s.ladders) {
    const Vector3d u(std::cos(l.pose.yaw), std::sin(l.pose.yaw), 0.0);
    out.push_back({l.name, l.pose.position() - 0.45 * u + Vector3d(0, 0, 0.5 * l.top_rung_height())});
  }
  for (const LowPassage& p : s.low_passages) {
    out.push_back({p.name, p.pose.position() + Vector3d(0, 0, p.clearance + p.ceiling_thickness)});
  }
  for (const Box& b : s.boxes) {
    if (!b.name.empty()) out.push_back({b.name, b.pose.position(), true});
  }
  for (const Obstacle& o : s.obstacles) {
    if (!o.name.empty()) out.push_back({o.name, o.pose.position(), true});
  }
  return out;
}

/// Frame, header and 1 m grid of a view.
void draw_grid(Writer& w, const View& v, const std::string& header) {
  w.text_px(Vector2d(v.left, v.top - 8.0), header, 13.0, "start", "bold", "#333333");
  w.raw(cat("<rect x=\"", px(v.left), "\" y=\"", px(v.top), "\" width=\"", px(v.width), "\" height=\"", px(v.height),
            "\" fill=\"#fbfbfb\" stroke=\"#999999\" stroke-width=\"1\"/>\n"));
  const double v0 = v.v1 - v.height / v.ppm;
  const double label_step = v.ppm >= 40.0 ? 1.0 : (v.ppm >= 15.0 ? 2.0 : 5.0);
  for (double x = std::ceil(v.u0); x <= v.u0 + v.width / v.ppm; x += 1.0) {
    const Vector2d a = v.to_px(Vector2d(x, v.v1));
    const Vector2d b = v.to_px(Vector2d(x, v0));
    w.line_px(a, b, "#e2e2e2", 0.7);
    if (std::fmod(std::abs(x), label_step) < 1e-9) w.text_px(b + Vector2d(0, 12), detail::format_number(x + 0.0), 9.0);
  }
  for (double q = std::ceil(v0); q <= v.v1; q += 1.0) {
    const Vector2d a = v.to_px(Vector2d(v.u0, q));
    const Vector2d b = v.to_px(Vector2d(v.u0 + v.width / v.ppm, q));
    w.line_px(a, b, "#e2e2e2", 0.7);
    if (std::fmod(std::abs(q), label_step) < 1e-9) {
      w.text_px(a + Vector2d(-4, 3), detail::format_number(q + 0.0), 9.0, "end");
    }
  }
}

/// The solids in painter's order (top view: lowest first; side view: farthest first); treads shaded by height
/// up to `top_z`.
void draw_solids(Writer& w, const View& v, const std::vector<Solid>& solids, double top_z) {
  std::vector<std::size_t> order(solids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(solids.size());
  for (const Solid& s : solids) boxes.push_back(s.aabb());
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (v.side) return boxes[a].center().y() > boxes[b].center().y();
    return boxes[a].max().z() < boxes[b].max().z();
  });
  for (const std::size_t i : order) {
    const Solid& s = solids[i];
    const SolidColours c = solid_colours(s.role);
    const std::string fill = s.role == SolidRole::Step ? step_fill(boxes[i].max().z() / std::max(1.0, top_z)) : c.fill;
    w.polygon(v, projected_hull(v, hull_points(s, 24)), fill, c.stroke, 0.8,
              v.side ? std::min(c.opacity, 0.9) : c.opacity);
  }
}

/// The start region, the element names (with `labels`) and the goals (a disc with the heading).
void draw_marks(Writer& w, const View& v, const Scene& scene, bool labels) {
  if (scene.start) {
    const StartRegion& r = *scene.start;
    if (!v.side) {
      const std::vector<Vector2d> rect = {r.min, Vector2d(r.max.x(), r.min.y()), r.max, Vector2d(r.min.x(), r.max.y())};
      w.polyline(v, rect, "#1b7a2f", 2.0, 1.0, true, " stroke-dasharray=\"8,5\"");
      w.text_px(v.to_px(Vector2d(r.min.x(), r.max.y())) + Vector2d(4, 14), r.name, 12.0, "start", "bold", "#1b7a2f");
    } else {
      const Vector2d a = v.to_px(Vector2d(r.min.x(), r.z));
      const Vector2d b = v.to_px(Vector2d(r.max.x(), r.z));
      w.line_px(a + Vector2d(0, -3), b + Vector2d(0, -3), "#1b7a2f", 3.0, " stroke-dasharray=\"8,5\"");
      w.text_px(a + Vector2d(4, -8), r.name, 11.0, "start", "bold", "#1b7a2f");
    }
  }
  if (labels) {
    for (const Label& l : element_labels(scene)) {
      if (!v.side || !l.clutter) w.text_px(v.to_px(l.at), l.text, 11.0);
    }
  }
  for (const Goal& g : scene.goals) {
    const Vector2d c = v.to_px(g.pose.position());
    if (!v.side) {
      const Vector2d h(std::cos(g.pose.yaw), -std::sin(g.pose.yaw));
      w.line_px(c, c + 16.0 * h, "#0b6e1f", 2.5);
    }
    w.circle_px(c, 6.0, "#2ca02c", "#0b4d16", 1.5);
    w.text_px(c + Vector2d(9, -7), g.name, 12.0, "start", "bold", "#0b4d16");
  }
}

/// The overlays, in the order given.
void draw_overlay(Writer& w, const View& v, const SvgOverlay& overlay) {
  for (const OverlayBox& b : overlay.boxes) {
    w.polygon(v, projected_hull(v, overlay_box_points(b)), b.style.fill, b.style.stroke, b.style.stroke_width,
              b.style.opacity);
    if (!b.label.empty()) w.text_px(v.to_px(Vector3d(b.pose.translation())), b.label, 10.0);
  }
  for (const OverlayCapsule& c : overlay.capsules) {
    w.polygon(v, capsule_outline(v, c), c.style.fill, c.style.stroke, c.style.stroke_width, c.style.opacity);
    if (!c.label.empty()) w.text_px(v.to_px(Vector3d(0.5 * (c.a + c.b))), c.label, 10.0);
  }
  for (const OverlayPolyline& l : overlay.polylines) {
    std::vector<Vector2d> pts;
    for (const Vector3d& p : l.points) pts.push_back(v.plane(p));
    w.polyline(v, pts, l.style.stroke, l.style.stroke_width, l.style.opacity, l.closed);
    if (!l.label.empty() && !l.points.empty()) w.text_px(v.to_px(l.points.front()), l.label, 10.0);
  }
  for (const OverlayPoint& p : overlay.points) {
    const std::string fill = p.style.fill == "none" ? p.style.stroke : p.style.fill;
    w.circle_px(v.to_px(p.position), p.radius_px, fill, p.style.stroke, p.radius_px > 3.0 ? 1.0 : 0.0);
    if (!p.label.empty()) w.text_px(v.to_px(p.position) + Vector2d(0, -p.radius_px - 3), p.label, 10.0);
  }
}

/// A scale bar, bottom left inside the frame.
void draw_scale_bar(Writer& w, const View& v) {
  const double len = nice_length(120.0 / v.ppm);
  const Vector2d a(v.left + 12.0, v.top + v.height - 12.0);
  const Vector2d b = a + Vector2d(len * v.ppm, 0.0);
  w.line_px(a, b, "#000000", 3.0);
  w.line_px(a + Vector2d(0, -5), a + Vector2d(0, 5), "#000000", 1.5);
  w.line_px(b + Vector2d(0, -5), b + Vector2d(0, 5), "#000000", 1.5);
  w.text_px(0.5 * (a + b) + Vector2d(0, -7), cat(detail::format_number(len), " m"), 11.0);
}

void check_options(const SvgOptions& options) {
  if (!std::isfinite(options.pixels_per_metre) || options.pixels_per_metre < 1.0 || options.pixels_per_metre > 1000.0) {
    throw std::invalid_argument(
        cat("render_svg: pixels_per_metre must be in [1, 1000], got ", options.pixels_per_metre));
  }
  if (!options.top_view && !options.side_view) throw std::invalid_argument("render_svg: no view selected");
}

/// What the drawing covers: the solids, the goals and the start region, padded by 0.5 m.
Eigen::AlignedBox3d drawn_bounds(const Scene& scene, const std::vector<Solid>& solids) {
  Eigen::AlignedBox3d world = solids_bounds(solids);
  for (const Goal& g : scene.goals) world.extend(g.pose.position());
  if (scene.start) {
    world.extend(Vector3d(scene.start->min.x(), scene.start->min.y(), scene.start->z));
    world.extend(Vector3d(scene.start->max.x(), scene.start->max.y(), scene.start->z));
  }
  if (world.isEmpty()) world = Eigen::AlignedBox3d(Vector3d(-1, -1, -1), Vector3d(1, 1, 1));  // an empty world
  const double pad = 0.5;
  world.min().array() -= pad;
  world.max().array() += pad;
  return world;
}

}  // namespace

std::string render_svg(const Scene& scene, const SvgOverlay& overlay, const SvgOptions& options) {
  validate_scene(scene);
  check_options(options);
  check_overlay(overlay);

  const std::vector<Solid> solids = scene_solids(scene);
  const Eigen::AlignedBox3d world = drawn_bounds(scene, solids);
  const double ppm = options.pixels_per_metre;
  const double margin_left = 50.0;
  const double margin_right = 20.0;
  const double title_h = 34.0;
  const double header_h = 24.0;
  const double gap = 30.0;
  const double width_px = margin_left + world.sizes().x() * ppm + margin_right;
  View top{margin_left,
           title_h + header_h,
           ppm,
           world.min().x(),
           world.max().y(),
           world.sizes().x() * ppm,
           world.sizes().y() * ppm,
           false};
  View side{margin_left, 0.0, ppm, world.min().x(), world.max().z(), world.sizes().x() * ppm, world.sizes().z() * ppm,
            true};
  double y = title_h;
  if (options.top_view) y += header_h + top.height + gap;
  side.top = y + header_h;
  if (options.side_view) y += header_h + side.height + gap;
  const double height_px = y;

  Writer w;
  w.raw(cat(R"(<svg xmlns="http://www.w3.org/2000/svg" width=")", px(width_px), "\" height=\"", px(height_px),
            "\" viewBox=\"0 0 ", px(width_px), ' ', px(height_px), "\" font-family=\"sans-serif\">\n"));
  w.raw(
      cat(R"(<rect x="0" y="0" width=")", px(width_px), R"(" height=")", px(height_px), R"(" fill="#ffffff"/>)", '\n'));
  const std::string title = !options.title.empty()
                                ? options.title
                                : cat("scene ", scene.name.empty() ? std::string("(unnamed)") : scene.name,
                                      scene.file.empty() ? std::string() : cat(" (", scene.file, ')'));
  w.text_px(Vector2d(margin_left, 22.0), title, 16.0, "start", "bold");
  const auto draw_view = [&](const View& v, const std::string& header) {
    draw_grid(w, v, header);
    draw_solids(w, v, solids, world.max().z());
    draw_marks(w, v, scene, options.labels);
    draw_overlay(w, v, overlay);
    draw_scale_bar(w, v);
  };
  if (options.top_view) draw_view(top, "top view (x to the right, y up)");
  if (options.side_view) draw_view(side, "side view, looking along +y (x to the right, z up)");
  w.raw("</svg>\n");
  return w.take();
}

void write_svg(const std::filesystem::path& path, const Scene& scene, const SvgOverlay& overlay,
               const SvgOptions& options) {
  write_output_file(path, render_svg(scene, overlay, options));
}

}  // namespace mrmha::world
