#pragma once
// SVG drawings of a scene: a top view (x right, y up) above a side view
// (x right, z up, looking along +y), on the same x scale, with a 1 m grid,
// scale bars, element names, the goals (with their heading) and the start
// region.
//
// Overlays: anything else in the world frame (robot links, footstep plans,
// expanded states) is passed as primitives (boxes, capsules, polylines,
// points) with their own style and optional label; each is drawn on top of
// the scene in both views, in the order given.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/geometry.h"
#include "mrmha/world/scene.h"

namespace mrmha::world {

/// The colours a solid of each role is drawn in: by the SVG views and by the 3D viewer (apps/viewer_html.cpp).
struct SolidColours {
  const char* fill;
  const char* stroke;
  double opacity;
};
[[nodiscard]] SolidColours solid_colours(SolidRole role) noexcept;

struct SvgStyle {
  std::string stroke = "#d62728";  // any SVG colour; "none" for no outline
  std::string fill = "none";
  double stroke_width = 1.5;  // pixels
  double opacity = 1.0;       // of the whole primitive
};

struct OverlayBox {
  Eigen::Vector3d size{0.0, 0.0, 0.0};                     // full extents along the local axes
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre
  SvgStyle style;
  std::string label;
};

/// A capsule: the segment a-b swept by a sphere of `radius`.
struct OverlayCapsule {
  Eigen::Vector3d a{0.0, 0.0, 0.0};
  Eigen::Vector3d b{0.0, 0.0, 0.0};
  double radius = 0.0;
  SvgStyle style;
  std::string label;
};

struct OverlayPolyline {
  std::vector<Eigen::Vector3d> points;
  bool closed = false;
  SvgStyle style;
  std::string label;
};

/// A dot of a fixed size on screen (expanded states, waypoints).
struct OverlayPoint {
  Eigen::Vector3d position{0.0, 0.0, 0.0};
  double radius_px = 2.0;
  SvgStyle style;
  std::string label;
};

struct SvgOverlay {
  std::vector<OverlayBox> boxes;
  std::vector<OverlayCapsule> capsules;
  std::vector<OverlayPolyline> polylines;
  std::vector<OverlayPoint> points;

  [[nodiscard]] bool empty() const { return boxes.empty() && capsules.empty() && polylines.empty() && points.empty(); }
};

struct SvgOptions {
  double pixels_per_metre = 50.0;
  std::string title;   // default: the scene's name and file
  bool labels = true;  // element names
  bool top_view = true;
  bool side_view = true;
};

/// The drawing as SVG text. Validates the scene (std::invalid_argument), the
/// options (pixels_per_metre finite and in [1, 1000], at least one view) and
/// every overlay coordinate (finite).
[[nodiscard]] std::string render_svg(const Scene& scene, const SvgOverlay& overlay = {},
                                     const SvgOptions& options = {});

/// render_svg() written to `path` (all or nothing: world::write_output_file()); throws
/// OutputError "PATH: cannot write: REASON" when it cannot be written.
void write_svg(const std::filesystem::path& path, const Scene& scene, const SvgOverlay& overlay = {},
               const SvgOptions& options = {});

}  // namespace mrmha::world
