#pragma once
// Support surfaces: the horizontal top faces a foot can stand on, and the
// query "is this foot polygon fully on one of them, at which height".
//
// Surfaces: the ground's top, the top of every box that is neither rolled nor
// pitched, every platform's top and every stair tread. Legs, handrails,
// ladders, low passages and obstacles are not surfaces.
//
// support(polygon, z_min, z_max) returns the highest surface whose height is
// in [z_min, z_max] such that
//   1. every vertex of the polygon lies in the surface's top rectangle (edges
//      included, to kEdgeTolerance): a polygon hanging over an edge by more
//      than that, or straddling two treads, is not supported; and
//   2. nothing stands on that part of the surface: no solid of the scene
//      reaches into the thin slab between kEdgeTolerance and kProbeHeight
//      above the surface within the polygon (so the ground under a staircase
//      or under a crate does not support a foot).
// The polygon must be convex (any polygon works for 1; 2 uses its convex hull).
// It says nothing about the rest of the robot: check the foot's and legs'
// volumes with CollisionWorld.
//
// Thread safety: an immutable value after construction; every const member
// may be called from any number of threads at once. Copyable.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/world/geometry.h"
#include "mrmha/world/scene.h"

namespace mrmha::world {

struct SupportSurface {
  ElementRef element;
  std::size_t part = 0;  // tread index from 0 for staircases, 0 otherwise
  std::string name;      // "platform 'platform_a'", "staircase 'stairs_a' step 3"
  double height = 0.0;   // z of the top face
  Eigen::Vector2d centre{0.0, 0.0};
  Eigen::Vector2d half_size{0.0, 0.0};  // along the rectangle's own axes
  double yaw = 0.0;

  /// Whether the planar point lies in the top rectangle, edges included within `tolerance`.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p, double tolerance) const;
  /// The four corners, counter-clockwise.
  [[nodiscard]] std::vector<Eigen::Vector2d> corners() const;
};

struct SupportHit {
  std::size_t surface = 0;  // index into SupportSurfaces::surfaces()
  double height = 0.0;
};

class SupportSurfaces {
 public:
  /// Validates the scene (std::invalid_argument) and collects its surfaces.
  explicit SupportSurfaces(const Scene& scene);

  [[nodiscard]] const std::vector<SupportSurface>& surfaces() const noexcept { return surfaces_; }

  /// See the header comment. Throws std::invalid_argument for an empty
  /// polygon, non-finite coordinates or z_min > z_max.
  [[nodiscard]] std::optional<SupportHit> support(std::span<const Eigen::Vector2d> polygon, double z_min,
                                                  double z_max) const;
  /// support() of a single point.
  [[nodiscard]] std::optional<SupportHit> support_at(const Eigen::Vector2d& point, double z_min, double z_max) const;

  /// The surface a staircase's top leads onto: a strip as wide as the flight
  /// and `run` deep just beyond its last tread, at the landing height
  /// (within kLevelTolerance). nullopt when the flight ends in the air.
  /// The strip is inset by kJoinTolerance on every side, so that a landing
  /// written with rounded coordinates (a turned flight's, to 4 decimals) still
  /// joins the flight it meets.
  [[nodiscard]] std::optional<SupportHit> staircase_top(const Staircase& stairs) const;
  /// The surface the staircase starts from (a strip `run` deep in front of tread 1, at its floor height;
  /// inset by kJoinTolerance likewise).
  [[nodiscard]] std::optional<SupportHit> staircase_bottom(const Staircase& stairs) const;
  /// The surface a ladder's top leads onto: a strip as wide as the rungs and
  /// 0.2 m deep, starting kLadderReach beyond the top rung's axis, on a
  /// surface at most one rung spacing above or below the top rung.
  [[nodiscard]] std::optional<SupportHit> ladder_top(const Ladder& ladder) const;
  /// The surface at the ladder's foot: a 0.2 m strip behind the foot (where the climber stands).
  [[nodiscard]] std::optional<SupportHit> ladder_bottom(const Ladder& ladder) const;

  /// Vertex-in-rectangle tolerance (1e-9 m): "exactly on the edge" counts.
  static constexpr double kEdgeTolerance = 1e-9;
  /// Height of the slab above a surface that must be free (condition 2).
  static constexpr double kProbeHeight = 0.01;
  /// How far a landing may be off the height it should have.
  static constexpr double kLevelTolerance = 1e-3;
  /// How far a landing's edge may be from where a flight ends or starts (0.1 mm), across or along it.
  static constexpr double kJoinTolerance = 1e-4;
  /// How far beyond the top rung's axis a ladder's landing may begin.
  static constexpr double kLadderReach = 0.4;

 private:
  friend std::optional<SceneProblem> find_scene_problem(const Scene& scene);
  friend class World;
  /// Without validation: used by the validation itself and by World, on a scene already checked.
  SupportSurfaces(const Scene& scene, bool validate);
  /// Rule 2 of the header comment for surface `surface` (into surfaces_).
  [[nodiscard]] bool clear_above(const std::vector<Eigen::Vector2d>& hull, std::size_t surface) const;

  /// A solid that reaches into a surface's probe slab: its bounds in x-y and its cut through the slab.
  struct SlabCut {
    Eigen::AlignedBox2d bounds;
    std::vector<Eigen::Vector2d> cut;  // footprint_in_band(solid, height + kEdgeTolerance, height + kProbeHeight)
  };

  std::vector<SupportSurface> surfaces_;
  std::vector<std::size_t> by_height_;  // surface indices, highest first
  std::vector<Solid> solids_;
  std::vector<Eigen::AlignedBox3d> solid_boxes_;
  // Precomputed at construction (the same answers, no per-query trigonometry or cuts): each surface's
  // cos/sin of yaw and the solids in its probe slab, in solid order.
  std::vector<Eigen::Vector2d> surface_axes_;    // (cos yaw, sin yaw)
  std::vector<std::vector<SlabCut>> slab_cuts_;  // [surface]
};

}  // namespace mrmha::world
