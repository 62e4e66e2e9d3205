#include "mrmha/world/world.h"

#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "mrmha/world/geometry.h"

namespace mrmha::world {

bool box_collides(const CollisionWorld& collision, const DistanceField* field, const Eigen::Isometry3d& frame,
                  const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, WorldQueryContext& ctx) {
  const Eigen::Vector3d size = hi - lo;
  if (size.minCoeff() <= 0.0) return false;  // (NaN goes on: the field and FCL refuse it)
  Eigen::Isometry3d pose = frame;
  pose.translate(0.5 * (lo + hi));
  if (field != nullptr && field->box_free(pose, 0.5 * size)) return false;
  return collision.box_collides(size, pose, ctx);
}

const char* to_string(VolumeChecks v) noexcept {
  switch (v) {
    case VolumeChecks::Field: return "field";
    case VolumeChecks::Fcl: return "fcl";
  }
  return "?";
}

VolumeChecks parse_volume_checks(const std::string& text, const std::string& option) {
  if (text == "field") return VolumeChecks::Field;
  if (text == "fcl") return VolumeChecks::Fcl;
  throw std::invalid_argument(option + ": '" + text + "' is neither 'field' nor 'fcl'");
}

World::World(const Scene& scene) : collision_(scene), scene_(collision_.scene()), surfaces_(collision_.scene(), false) {
  rung_solids_.resize(scene_.ladders.size());
  for (std::size_t i = 0; i < scene_.ladders.size(); ++i)
    rung_solids_[i].assign(static_cast<std::size_t>(scene_.ladders[i].rungs), collision_.solids().size());
  for (std::size_t i = 0; i < collision_.solids().size(); ++i) {
    const Solid& s = collision_.solids()[i];
    if (s.element.kind == ElementKind::Ladder && s.role == SolidRole::Rung)
      rung_solids_.at(s.element.index).at(s.part) = i;
  }
  for (const std::vector<std::size_t>& rungs : rung_solids_)
    for (const std::size_t r : rungs)
      if (r == collision_.solids().size()) throw std::logic_error("World: a ladder rung has no solid");
}

World::~World() = default;

namespace world_field_registry {

struct Entry {
  std::vector<Solid> solids;
  std::weak_ptr<const DistanceField> field;
};

/// What the field depends on: every solid's shape, sizes and pose.
bool same_geometry(const std::vector<Solid>& a, const std::vector<Solid>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].shape != b[i].shape || a[i].size != b[i].size || a[i].pose.matrix() != b[i].pose.matrix()) return false;
  }
  return true;
}

/// The field of `w`'s solids: a living one of the same geometry, else built (under the lock: a second
/// thread asking for the same geometry waits for it instead of building it again).
std::shared_ptr<const DistanceField> shared_field(const CollisionWorld& w) {
  static std::mutex mutex;
  static std::vector<Entry> entries;
  const std::lock_guard<std::mutex> lock(mutex);
  std::erase_if(entries, [](const Entry& e) { return e.field.expired(); });
  for (const Entry& e : entries) {
    if (!same_geometry(e.solids, w.solids())) continue;
    if (std::shared_ptr<const DistanceField> f = e.field.lock()) return f;
  }
  auto f = std::make_shared<const DistanceField>(w);
  entries.push_back({w.solids(), f});
  return f;
}

}  // namespace world_field_registry

const DistanceField& World::field() const {
  std::call_once(field_once_, [this] {
    field_ = world_field_registry::shared_field(collision_);
    field_built_.store(true, std::memory_order_release);
  });
  return *field_;
}

}  // namespace mrmha::world
