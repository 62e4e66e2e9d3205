#pragma once
// World: one scene and what every representation derives from it in the same
// way, built once: the scene, its CollisionWorld (the FCL broadphase over the
// scene's solids), its SupportSurfaces, the solid of every ladder rung and, on
// first use, its DistanceField (distance_field.h, default options): every graph
// over one World (a footstep graph on its own or inside a multi-representation
// graph, on any number of threads) shares that one field.
// Graphs, spaces, validators and heuristics borrow it (`const World&`) instead
// of each copying the scene and building their own collision world.
//
// Guarantees: the constructor validates the scene once (validate_scene(),
// std::invalid_argument naming the broken rule); afterwards nothing changes.
// Lifetime: whoever borrows a World keeps a reference into it, so the World
// must outlive every graph, space, validator and heuristic built over it; it
// is neither copyable nor movable.
// Threads: all members are const; any number of threads may use one World at
// once, each collision query with its own context (collision().make_context()).
// WorldHolder: the parameter type of classes that take either a World to
// borrow or a Scene to build (and own) their World from (validators, planners).

#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mrmha/world/collision_world.h"
#include "mrmha/world/distance_field.h"
#include "mrmha/world/scene.h"
#include "mrmha/world/support.h"

namespace mrmha::world {

/// How a representation's fast checks test its robot volumes (boxes) against the world: Field, the World's
/// DistanceField first (World::field(); DistanceField::box_free, conservative: never clear where FCL finds a
/// contact) and FCL for the boxes it does not show free, or Fcl, FCL box queries alone (as before issue 17).
/// Both give FCL's answer (box_collides below); Field is faster. footstep::FootstepParams and
/// crawl::CrawlParams carry one (docs/footsteps.md, docs/crawl.md).
enum class VolumeChecks { Field, Fcl };
[[nodiscard]] const char* to_string(VolumeChecks v) noexcept;
/// "field" or "fcl"; anything else throws std::invalid_argument naming the option (`option`, e.g. "--volume-checks").
[[nodiscard]] VolumeChecks parse_volume_checks(const std::string& text, const std::string& option = "volume_checks");

/// Whether the box with corners `lo`, `hi` given in `frame` (axis-aligned there) hits the world: exactly
/// collision.box_collides() of that box (an empty box never hits). With a field (of the same solids) it answers
/// "free" from the field wherever DistanceField::box_free() shows the box free (a few cell reads; never true
/// where FCL finds a contact, distance_field.h) and asks FCL only for the others: the field saves time without
/// rejecting what FCL accepts (no false rejections) or accepting what it rejects.
[[nodiscard]] bool box_collides(const CollisionWorld& collision, const DistanceField* field,
                                const Eigen::Isometry3d& frame, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                WorldQueryContext& ctx);

class World {
 public:
  /// Validates `scene` (std::invalid_argument) and builds its collision world and support surfaces.
  explicit World(const Scene& scene);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  [[nodiscard]] const Scene& scene() const noexcept { return scene_; }
  [[nodiscard]] const CollisionWorld& collision() const noexcept { return collision_; }
  [[nodiscard]] const SupportSurfaces& surfaces() const noexcept { return surfaces_; }
  /// The scene's distance field (default DistanceFieldOptions), built on the first call (thread-safe:
  /// std::call_once; later calls return the same field) and immutable afterwards. Worlds whose solids
  /// are the same (shape, sizes, pose, compared exactly) share one field within a process while any of
  /// them lives (a registry of weak references), so repeated Worlds of one scene build it once. Throws
  /// what the DistanceField constructor throws (std::invalid_argument: a grid above max_cells); a later
  /// call tries again.
  [[nodiscard]] const DistanceField& field() const;
  /// Whether field() has been built.
  [[nodiscard]] bool has_field() const noexcept { return field_built_.load(std::memory_order_acquire); }
  /// Indices into collision().solids() of the rungs of scene().ladders[ladder], rung k (1..rungs) at k - 1.
  /// Throws std::out_of_range for a ladder index out of range.
  [[nodiscard]] const std::vector<std::size_t>& rung_solids(std::size_t ladder) const {
    return rung_solids_.at(ladder);
  }

 private:
  CollisionWorld collision_;  // validates the scene and keeps the one copy of it
  const Scene& scene_;        // collision_.scene()
  SupportSurfaces surfaces_;
  std::vector<std::vector<std::size_t>> rung_solids_;  // [ladder][rung - 1]
  mutable std::once_flag field_once_;
  mutable std::shared_ptr<const DistanceField> field_;  // set once under field_once_
  mutable std::atomic<bool> field_built_{false};
};

/// A World either borrowed (from a World, which must outlive the holder) or
/// built from a Scene and owned. Both conversions are implicit: a class that
/// takes a WorldHolder accepts either. Movable (the World stays where it is).
class WorldHolder {
 public:
  WorldHolder(const World& world) noexcept : world_(&world) {}
  WorldHolder(const World&&) = delete;  // a temporary World would dangle
  WorldHolder(const Scene& scene) : owned_(std::make_unique<const World>(scene)), world_(owned_.get()) {}

  [[nodiscard]] const World& get() const noexcept { return *world_; }
  [[nodiscard]] bool owned() const noexcept { return owned_ != nullptr; }

 private:
  std::unique_ptr<const World> owned_;
  const World* world_;
};

}  // namespace mrmha::world
