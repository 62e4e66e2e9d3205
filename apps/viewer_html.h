#pragma once
// The 3D viewer (docs/viewer.md): one self-contained HTML page with the scene's solids, the robot's meshes
// (decimated), a plan (footsteps coloured by representation and executable flag, ladder contacts, crawl
// poses, labelled transitions, the expanded states as a point cloud that can be hidden) and the full-body
// trajectory as an animation (play/pause, time slider, the current segment shown). three.js and its
// OrbitControls (Debian's libjs-three, read at run time from three_js_dir()) are inlined: the page fetches
// nothing when it is viewed. `mrmha plan --html`, `mrmha scene --html` and `mrmha view` write it.
//
// The plan comes as its JSON document (`mrmha plan --json`, docs/plan.md): `mrmha plan --html` renders its
// own document and parses it back, so a page of `mrmha plan` and of `mrmha view` of its JSON draw the same
// (the page of `plan` also has the expanded states, which the JSON does not hold).
//
// What the page draws, exactly (the browser test, tests/viewer/, checks the counts it reports):
//   footsteps   one sole per distinct (foot, x, y, z, yaw) over the run's bipedal states, in state order;
//               coloured by the first state that has it (plan_colours.h)
//   frames      every waypoint of every tracked chain of the run (runs[R].tracking.chains[].trajectory),
//               chains one after the other in time
// The page writes them into <pre id="viewer-status"> ("footsteps=N frames=M ... errors=E ready=1").
//
// Errors: std::runtime_error (a plan document of the wrong shape: "PLAN: runs[0].states[3].left: expected 3
// or 4 numbers", PLAN being ViewerInput::plan_name; a missing three.js names the file and the package). Threads: the
// functions are reentrant.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "mrmha/robot/configuration.h"
#include "mrmha/robot/robot_model.h"
#include "mrmha/world/scene.h"

namespace mrmha::cli {

/// Where libjs-three installs three.js: $MRMHA_THREE_JS_DIR when set and not empty, else the CMake cache
/// variable MRMHA_THREE_JS_DIR (default /usr/share/javascript/three).
[[nodiscard]] std::string three_js_dir();

/// The scripts a page inlines.
struct ViewerScripts {
  std::string three;  // three.min.js
  std::string orbit;  // examples/js/controls/OrbitControls.js
};
/// Reads them; throws std::runtime_error "FILE not found: install libjs-three (scripts/setup.sh)".
[[nodiscard]] ViewerScripts load_viewer_scripts();

/// The robot meshes are decimated with cubes of this side (robot::decimate_mesh).
inline constexpr double kViewerMeshCell = 0.025;

/// What a page shows.
struct ViewerInput {
  std::string title;                         // empty: made from the scene and the plan
  const world::Scene* scene = nullptr;       // required
  const robot::RobotModel* robot = nullptr;  // null: no robot
  const nlohmann::json* plan = nullptr;      // a plan document (`mrmha plan --json`); null: none
  std::string plan_name = "plan";            // names the document in errors (its file)
  std::size_t run = 0;                       // which of its runs
  std::vector<Eigen::Vector3d> expanded;     // the expanded states drawn (thinned already)
  std::size_t expanded_total = 0;            // of how many
  std::optional<robot::Configuration> pose;  // no plan: the robot at this configuration (one frame)
};

/// What a page holds (printed by the commands).
struct ViewerSummary {
  std::size_t solids = 0;
  std::size_t footsteps = 0;
  std::size_t ladder_contacts = 0;
  std::size_t crawl_poses = 0;
  std::size_t transitions = 0;
  std::size_t expanded = 0;
  std::size_t frames = 0;
  std::size_t triangles = 0;         // robot triangles drawn (decimated)
  std::size_t source_triangles = 0;  // ... of how many in the robot's meshes
  std::size_t bytes = 0;             // the page's size
  /// "1234567 bytes; 120 solids, 104 footsteps, ..., 4324 frames, robot 5000 of 20065 triangles".
  [[nodiscard]] std::string text() const;
};

/// The page. Throws std::runtime_error.
[[nodiscard]] std::string viewer_html(const ViewerInput& in, const ViewerScripts& scripts,
                                      ViewerSummary* summary = nullptr);
/// viewer_html() written to `path` (world::write_output_file: all or nothing).
ViewerSummary write_viewer_html(const std::string& path, const ViewerInput& in, const ViewerScripts& scripts);

/// JSON for inside a <script> element: '<', '>' and '&' (which JSON text holds only inside strings) as
/// \u003c, \u003e, \u0026, so that no "</script" or "<!--" can end or confuse the element.
[[nodiscard]] std::string script_json(const nlohmann::json& j);

}  // namespace mrmha::cli
