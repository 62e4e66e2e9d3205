#pragma once
// Internal: the value rules of docs/scenes.md as functions returning the
// message of a broken rule (empty when the value is fine). The YAML parser
// and validate_scene() both use them, so both say the same thing.

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "mrmha/world/geometry.h"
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

/// A goal's tolerances: tolerance.xy in (0, kMaxGoalToleranceXy], tolerance.yaw in (0, pi].
inline Check goal_tolerance_check(const Goal& g) {
  if (Check c = positive("tolerance.xy", g.tolerance_xy)) return c;
  if (Check c = positive("tolerance.yaw", g.tolerance_yaw)) return c;
  if (g.tolerance_xy > kMaxGoalToleranceXy) {
    return {cat("tolerance.xy must be at most ", kMaxGoalToleranceXy, " m, got ", g.tolerance_xy)};
  }
  if (g.tolerance_yaw > std::numbers::pi) return {cat("tolerance.yaw must be at most pi, got ", g.tolerance_yaw)};
  return {};
}

/// The post count of a handrail within kMaxHandrailPosts (post_spacing 1e-6 m would make billions).
inline Check handrail_posts_check(const Handrail& h) {
  const double intervals = handrail_intervals(h);
  if (intervals + 1.0 > static_cast<double>(kMaxHandrailPosts)) {
    const double horizontal = std::hypot(h.to.x() - h.from.x(), h.to.y() - h.from.y());
    return {cat("post_spacing ", h.post_spacing, " gives more than ", kMaxHandrailPosts, " posts over the ", horizontal,
                " m of the handrail (post_spacing must be at least ", horizontal / (kMaxHandrailPosts - 1), ')')};
  }
  return {};
}

}  // namespace mrmha::world::detail
