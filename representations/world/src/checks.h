#pragma once
// Internal: the value rules of docs/scenes.md as functions returning the
// message of a broken rule (empty when the value is fine). The YAML parser
// and validate_scene() both use them, so both say the same thing.

#include <cmath>
#include <string>
#include <string_view>

#include "mrmha/world/scene.h"

#include "world_util.h"

namespace mrmha::world::detail {

struct Check {
  std::string problem;
  explicit operator bool() const { return !problem.empty(); }
};

inline Check finite(std::string_view what, double v) {
  if (!std::isfinite(v)) return {cat(what, " must be finite, got ", v)};
  if (std::abs(v) > kMaxCoordinate) return {cat(what, " must be at most ", kMaxCoordinate, " in magnitude, got ", v)};
  return {};
}
inline Check positive(std::string_view what, double v) {
  if (Check c = finite(what, v)) return c;
  if (!(v > 0.0)) return {cat(what, " must be > 0, got ", v)};
  return {};
}
inline Check non_negative(std::string_view what, double v) {
  if (Check c = finite(what, v)) return c;
  if (v < 0.0) return {cat(what, " must be >= 0, got ", v)};
  return {};
}
inline Check count(std::string_view what, long long v) {
  if (v < 1 || v > kMaxCount) return {cat(what, " must be an integer from 1 to ", kMaxCount, ", got ", v)};
  return {};
}

}  // namespace mrmha::world::detail
