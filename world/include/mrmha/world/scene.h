#pragma once
// Scenes of the humanoid world (thesis Fig. 2.1, 2.9): ground, boxes,
// obstacles, platforms, staircases, ladders, handrails and low passages, plus
// named goals and a start region. This header holds the scene as plain data
// and its YAML file format; geometry.h expands a scene into primitive solids,
// collision_world.h puts them into FCL, support.h answers "is this foot on a
// surface", voxel_grid.h voxelises the scene and svg.h draws it.
//
// Units are metres and radians. The world frame is right-handed with z up;
// yaw turns about z (counter-clockwise seen from above), pitch about the
// local y axis, roll about the local x axis: R = Rz(yaw) * Ry(pitch) * Rx(roll).
// The file format, with every key, default and rule, is in docs/scenes.md.
//
// Two ways to get a Scene, one set of rules:
//  * load_scene()/parse_scene_text() read YAML and throw SceneError, whose
//    what() reads "FILE:LINE: what is wrong" (lines from 1; line 0 is the file
//    as a whole: it cannot be read, is empty, or holds no shape).
//    Numbers in messages are printed in their shortest round-trip form.
//  * A Scene built in code is checked by validate_scene() (CollisionWorld,
//    make_voxel_grid() and SupportSurfaces call it too), which throws
//    std::invalid_argument with the same message text, naming the element.
// Either way, no non-finite, negative or degenerate shape ever reaches FCL
// (FCL 0.7 silently answers "no collision" for a NaN pose or a negative box,
// and aborts or crashes in distance() for some of them).
//
// Copying a Scene copies plain data; it owns nothing else.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/input_error.h"

namespace mrmha::world {

/// Bad scene files: "FILE:LINE: what is wrong" (LINE 0: the file as a whole).
using SceneError = InputError;

/// Position and orientation. Which point of an element the position names is
/// said at each element (the centre of a box, the top face of a platform, ...).
/// Only boxes and obstacles may have roll or pitch.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;
  double roll = 0.0;
  double pitch = 0.0;

  [[nodiscard]] Eigen::Vector3d position() const { return {x, y, z}; }
  /// Rz(yaw) * Ry(pitch) * Rx(roll), translated to the position.
  [[nodiscard]] Eigen::Isometry3d transform() const;
};

/// The floor: a slab whose top face is at z, covering [min, max] in x-y.
struct Ground {
  double z = 0.0;
  double thickness = 0.1;
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{0.0, 0.0};
  std::size_t line = 0;  // line of the `ground` key, 0 when built in code
};

/// A solid box; pose = its centre. Its top face is a support surface when it
/// is neither rolled nor pitched (crates, walls, pallets).
struct Box {
  std::string name;
  Eigen::Vector3d size{0.0, 0.0, 0.0};  // full extents along the local axes
  Pose pose;
  std::size_t line = 0;
};

enum class ObstacleShape { Box, Cylinder };

/// Something to keep away from (pumps, pipes, tanks); never a support surface.
/// pose = the centre; a cylinder's axis is its local z axis.
struct Obstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::Box;
  Eigen::Vector3d size{0.0, 0.0, 0.0};  // Box
  double radius = 0.0;                  // Cylinder
  double length = 0.0;                  // Cylinder, along the axis
  Pose pose;
  std::size_t line = 0;
};

/// A raised floor: a slab of `size` (x, y extents in its own frame) whose top
/// face is centred at pose (x, y, z = height of the top face), turned by yaw.
/// Optional square legs (side leg_size) at its four corners reach down to leg_base.
struct Platform {
  std::string name;
  Eigen::Vector2d size{0.0, 0.0};
  double thickness = 0.2;
  Pose pose;
  double leg_size = 0.0;  // 0: no legs
  double leg_base = 0.0;
  std::size_t line = 0;

  [[nodiscard]] double top() const { return pose.z; }
};

enum class StairHandrails { None, Left, Right, Both };

/// A straight flight of `steps` treads. pose = the middle of the front edge of
/// the first step at floor level (z = the floor the flight starts from); yaw =
/// the climbing direction. Tread i (1..steps) spans [(i-1) run, i run] along
/// the climbing direction, is `width` wide and has its top at z + i rise; the
/// landing the flight leads to is one rise higher: z + (steps + 1) rise, starting
/// at distance steps * run. Steps are solid down to z unless `tread` > 0 gives
/// them that thickness. Handrails (posts on the treads at the sides, a rail
/// handrail_height above the pitch line) are part of the staircase.
struct Staircase {
  std::string name;
  int steps = 0;
  double rise = 0.0;
  double run = 0.0;
  double width = 0.0;
  Pose pose;
  double tread = 0.0;  // 0: solid steps
  StairHandrails handrails = StairHandrails::None;
  double handrail_height = 0.9;
  std::size_t line = 0;

  /// Height of the landing above the floor: (steps + 1) * rise.
  [[nodiscard]] double climb() const { return (steps + 1) * rise; }
  /// Horizontal length of the flight: steps * run.
  [[nodiscard]] double length() const { return steps * run; }
};

struct LadderRails {
  bool enabled = true;
  double width = 0.05;     // across the ladder
  double depth = 0.06;     // front to back
  double extension = 1.0;  // how far the rails go on beyond the top rung, along the ladder
};

/// A ladder. pose = its foot: the floor point below the first rung's axis,
/// midway between the rails; yaw = the direction the climber faces (towards
/// what the ladder leans on). Rung k (1..rungs) is a cylinder of rung_radius
/// and length `width` whose axis is first_rung + (k-1) spacing above the foot
/// and leans (height * tan(incline)) forwards; incline is measured from the
/// vertical. Rails (boxes) run on both sides from the floor to `extension`
/// beyond the top rung.
struct Ladder {
  std::string name;
  int rungs = 0;
  double spacing = 0.3;
  double first_rung = 0.3;
  double rung_radius = 0.02;
  double width = 0.6;
  double incline = 0.0;
  Pose pose;
  LadderRails rails;
  std::size_t line = 0;

  /// Height of rung k's axis above the foot (k from 1).
  [[nodiscard]] double rung_height(int k) const { return first_rung + (k - 1) * spacing; }
  [[nodiscard]] double top_rung_height() const { return rung_height(rungs); }
};

/// A free-standing guard rail: posts every post_spacing (at most) from `from`
/// to `to` (points on the floor they stand on) and a rail whose top is `height`
/// above the line between them. Square profile of side `thickness`.
struct Handrail {
  std::string name;
  Eigen::Vector3d from{0.0, 0.0, 0.0};
  Eigen::Vector3d to{0.0, 0.0, 0.0};
  double height = 1.0;
  double post_spacing = 1.5;
  double thickness = 0.05;
  std::size_t line = 0;
};

/// A passage only a crawling robot fits through: a ceiling slab `clearance`
/// above the floor over a free space `length` long (along yaw) and `width`
/// wide, with side walls up to the ceiling unless walls = false.
/// pose = the floor point at the centre of the passage.
struct LowPassage {
  std::string name;
  double length = 0.0;
  double width = 0.0;
  double clearance = 0.0;
  double ceiling_thickness = 0.2;
  double wall_thickness = 0.2;
  bool walls = true;
  Pose pose;
  std::size_t line = 0;
};

/// A named goal: where the feet should be (z = the surface height), facing yaw.
struct Goal {
  std::string name;
  Pose pose;
  double tolerance_xy = 0.25;
  double tolerance_yaw = 0.5;
  std::size_t line = 0;
};

/// Where random starts are drawn from: the rectangle [min, max] at height z.
struct StartRegion {
  std::string name = "start";
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{0.0, 0.0};
  double z = 0.0;
  std::size_t line = 0;
};

enum class ElementKind { Ground, Box, Obstacle, Platform, Staircase, Ladder, Handrail, LowPassage };

/// "ground", "box", "obstacle", "platform", "staircase", "ladder", "handrail", "low passage".
[[nodiscard]] std::string_view to_string(ElementKind kind) noexcept;

/// One element of a scene: its kind and its index in that kind's list.
struct ElementRef {
  ElementKind kind = ElementKind::Ground;
  std::size_t index = 0;

  friend bool operator==(const ElementRef&, const ElementRef&) = default;
};

struct Scene {
  std::string name;
  std::string file;  // where it was read from ("" when built in code)
  std::optional<Ground> ground;
  std::vector<Box> boxes;
  std::vector<Obstacle> obstacles;
  std::vector<Platform> platforms;
  std::vector<Staircase> staircases;
  std::vector<Ladder> ladders;
  std::vector<Handrail> handrails;
  std::vector<LowPassage> low_passages;
  std::vector<Goal> goals;
  std::optional<StartRegion> start;

  /// Every element, in the order ground, boxes, obstacles, platforms,
  /// staircases, ladders, handrails, low passages.
  [[nodiscard]] std::vector<ElementRef> elements() const;
  /// The element of that name, if any (goals and the start region are not elements).
  [[nodiscard]] std::optional<ElementRef> find(std::string_view name) const;
  [[nodiscard]] const Goal* find_goal(std::string_view name) const;
  [[nodiscard]] const Platform* find_platform(std::string_view name) const;
  /// The element's name ("ground" for the ground).
  [[nodiscard]] const std::string& name_of(ElementRef e) const;
  /// Line of the element in its file (0 when built in code).
  [[nodiscard]] std::size_t line_of(ElementRef e) const;
  /// For messages: "platform 'platform_a'".
  [[nodiscard]] std::string describe(ElementRef e) const;
};

/// Reads and validates a scene file (YAML, docs/scenes.md). Throws SceneError.
[[nodiscard]] Scene load_scene(const std::filesystem::path& path);
/// Parses and validates YAML text; `file` names it in errors and in Scene::file.
[[nodiscard]] Scene parse_scene_text(std::string_view text, const std::string& file);

/// Checks every rule of docs/scenes.md (finite and positive sizes, no
/// degenerate shape, unique names, no forbidden overlap, goals and start region
/// on support surfaces). Throws std::invalid_argument. A scene built in code
/// may be empty (an empty world); a file must hold at least one shape.
void validate_scene(const Scene& scene);

/// The first broken rule, as the line it concerns (the element's line, 0 when
/// built in code) and the message; nullopt for a valid scene.
struct SceneProblem {
  std::size_t line = 0;
  std::string message;
};
[[nodiscard]] std::optional<SceneProblem> find_scene_problem(const Scene& scene);

/// Limits of the format: every coordinate and size is at most this in magnitude (1 km).
inline constexpr double kMaxCoordinate = 1000.0;
/// At most this many steps per staircase, rungs per ladder.
inline constexpr int kMaxCount = 1000;
/// Scene files are at most this large (16 MiB; yaml-cpp needs about 20 times the text in memory).
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{16} << 20;
/// At most this many elements (ground, boxes, obstacles, platforms, staircases, ladders, handrails
/// and low passages together) ...
inline constexpr std::size_t kMaxElements = 100000;
/// ... expanding into at most this many solids (geometry.h: a staircase is its treads, posts and rails, ...).
inline constexpr std::size_t kMaxSolids = 1000000;
/// At most this many goals.
inline constexpr std::size_t kMaxGoals = 100;
/// At most this many posts per handrail (its length / post_spacing, rounded up, plus one).
inline constexpr int kMaxHandrailPosts = 1000;
/// A goal's tolerance.xy is at most this many metres, its tolerance.yaw at most pi.
inline constexpr double kMaxGoalToleranceXy = 10.0;
/// A goal needs room to stand: no solid reaches into the box kGoalRoom around the goal point (x and y)
/// from kGoalKnee to kGoalHeadroom above it, nor into the column kGoalColumn around it from 1 cm up to
/// kGoalHeadroom (the walk field of the planners needs that room at the goal; docs/scenes.md).
inline constexpr double kGoalHeadroom = 1.0;
inline constexpr double kGoalKnee = 0.25;
inline constexpr double kGoalRoom = 0.25;
inline constexpr double kGoalColumn = 0.05;
/// Overlaps between solids of different elements up to this depth are accepted
/// as touching (1 mm).
inline constexpr double kOverlapTolerance = 1e-3;

}  // namespace mrmha::world
