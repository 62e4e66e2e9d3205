#pragma once
// The full-body outputs `mrmha track` and `mrmha plan` share (docs/plan.md): configurations, trajectories and
// validator reports as JSON and text, and a motion drawn over the scene (robots at a few waypoints, the
// soles' and the COM's paths).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrmha/cli/json_writer.h"
#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/fullbody/trajectory.h"
#include "mrmha/fullbody/validator.h"
#include "mrmha/robot/robot.h"
#include "mrmha/world/svg.h"

namespace mrmha::cli {

/// Colours of the full-body drawings (docs/plan.md, "mrmha track").
constexpr const char* kTrackLeft = "#1f77b4";   // left footholds and the left sole's path
constexpr const char* kTrackRight = "#2ca02c";  // right footholds and the right sole's path
constexpr const char* kTrackCom = "#d62728";    // the centre of mass's path

/// "base": xyz, rpy (Z-Y-X), quaternion; "joints": name -> value.
void write_configuration(JsonWriter& w, const robot::Configuration& q, const std::vector<std::string>& names);
/// The trajectory as an object: duration, interpolation, joint_names, waypoints (t, base, joints, contacts,
/// stance), edge_kinds, edge_costs.
void write_trajectory(JsonWriter& w, const fullbody::FullBodyTrajectory& t,
                      const std::vector<fullbody::PrimitiveKind>& kinds, const std::vector<double>& costs,
                      const std::vector<std::string>& names);
/// The validator's report as an object (ok, mode, counts, violations), or null when there is none.
void write_validator(JsonWriter& w, const std::optional<fullbody::TrajectoryReport>& report);
/// "ok (N configurations checked, ...)" or "K violations (...)"; `indent` before each violation line (at most
/// 10 are listed).
[[nodiscard]] std::string validator_text(const fullbody::TrajectoryReport& report, const std::string& indent);
/// "transfer 3, break 10, ...": the count of each primitive kind, in the enum's order.
[[nodiscard]] std::string edge_text(const std::vector<fullbody::PrimitiveKind>& kinds);

[[nodiscard]] world::OverlayPolyline path_line(std::vector<Eigen::Vector3d> points, const char* colour, double width,
                                               const std::string& label = "");
/// The motion over the scene: the robot at the first and last waypoints and at arrivals in double support (at
/// most `max_robots`, evenly thinned), the soles' paths thin and the COM's path red (labelled "COM").
void draw_motion(world::SvgOverlay& overlay, const robot::Robot& robot, const std::vector<fullbody::Waypoint>& way,
                 std::size_t max_robots);

}  // namespace mrmha::cli
