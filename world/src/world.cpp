#include "mrmha/world/world.h"

#include <stdexcept>

#include "mrmha/world/geometry.h"

namespace mrmha::world {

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

const DistanceField& World::field() const {
  std::call_once(field_once_, [this] {
    field_ = std::make_unique<const DistanceField>(collision_);
    field_built_.store(true, std::memory_order_release);
  });
  return *field_;
}

}  // namespace mrmha::world
