// Scene data and the rules every scene must keep (docs/scenes.md, "Rules"),
// shared by the YAML parser (SceneError) and scenes built in code
// (std::invalid_argument).
#include "mrmha/world/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>

#include "mrmha/world/geometry.h"
#include "mrmha/world/support.h"

#include "checks.h"
#include "fcl_shapes.h"
#include "world_util.h"

namespace mrmha::world {

using detail::cat;
using detail::in_quotes;

Eigen::Isometry3d Pose::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, z));
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return t;
}

std::string_view to_string(ElementKind kind) noexcept {
  switch (kind) {
    case ElementKind::Ground: return "ground";
    case ElementKind::Box: return "box";
    case ElementKind::Obstacle: return "obstacle";
    case ElementKind::Platform: return "platform";
    case ElementKind::Staircase: return "staircase";
    case ElementKind::Ladder: return "ladder";
    case ElementKind::Handrail: return "handrail";
    case ElementKind::LowPassage: return "low passage";
  }
  return "?";
}

namespace {

/// The YAML list an element kind lives in ("boxes"), for unnamed elements.
std::string_view list_name(ElementKind kind) {
  switch (kind) {
    case ElementKind::Ground: return "ground";
    case ElementKind::Box: return "boxes";
    case ElementKind::Obstacle: return "obstacles";
    case ElementKind::Platform: return "platforms";
    case ElementKind::Staircase: return "staircases";
    case ElementKind::Ladder: return "ladders";
    case ElementKind::Handrail: return "handrails";
    case ElementKind::LowPassage: return "low_passages";
  }
  return "?";
}

template <class T>
void add_refs(std::vector<ElementRef>& out, ElementKind kind, const std::vector<T>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(ElementRef{kind, i});
}

template <class T>
const T* find_named(const std::vector<T>& v, std::string_view name) {
  for (const T& x : v) {
    if (x.name == name) return &x;
  }
  return nullptr;
}

const std::string kGroundName = "ground";

}  // namespace

std::vector<ElementRef> Scene::elements() const {
  std::vector<ElementRef> out;
  if (ground) out.push_back(ElementRef{ElementKind::Ground, 0});
  add_refs(out, ElementKind::Box, boxes);
  add_refs(out, ElementKind::Obstacle, obstacles);
  add_refs(out, ElementKind::Platform, platforms);
  add_refs(out, ElementKind::Staircase, staircases);
  add_refs(out, ElementKind::Ladder, ladders);
  add_refs(out, ElementKind::Handrail, handrails);
  add_refs(out, ElementKind::LowPassage, low_passages);
  return out;
}

std::optional<ElementRef> Scene::find(std::string_view n) const {
  for (const ElementRef e : elements()) {
    if (e.kind != ElementKind::Ground && name_of(e) == n) return e;
  }
  return std::nullopt;
}

const Goal* Scene::find_goal(std::string_view n) const { return find_named(goals, n); }
const Platform* Scene::find_platform(std::string_view n) const { return find_named(platforms, n); }

const std::string& Scene::name_of(ElementRef e) const {
  switch (e.kind) {
    case ElementKind::Ground: return kGroundName;
    case ElementKind::Box: return boxes.at(e.index).name;
    case ElementKind::Obstacle: return obstacles.at(e.index).name;
    case ElementKind::Platform: return platforms.at(e.index).name;
    case ElementKind::Staircase: return staircases.at(e.index).name;
    case ElementKind::Ladder: return ladders.at(e.index).name;
    case ElementKind::Handrail: return handrails.at(e.index).name;
    case ElementKind::LowPassage: return low_passages.at(e.index).name;
  }
  return kGroundName;
}

std::size_t Scene::line_of(ElementRef e) const {
  switch (e.kind) {
    case ElementKind::Ground: return ground ? ground->line : 0;
    case ElementKind::Box: return boxes.at(e.index).line;
    case ElementKind::Obstacle: return obstacles.at(e.index).line;
    case ElementKind::Platform: return platforms.at(e.index).line;
    case ElementKind::Staircase: return staircases.at(e.index).line;
    case ElementKind::Ladder: return ladders.at(e.index).line;
    case ElementKind::Handrail: return handrails.at(e.index).line;
    case ElementKind::LowPassage: return low_passages.at(e.index).line;
  }
  return 0;
}

std::string Scene::describe(ElementRef e) const {
  if (e.kind == ElementKind::Ground) return "ground";
  const std::string& n = name_of(e);
  if (n.empty()) return cat(list_name(e.kind), '[', e.index, ']');
  return cat(to_string(e.kind), ' ', in_quotes(n));
}

// ---------------------------------------------------------------------------
// Validation
// ---------------------------------------------------------------------------

namespace {

using detail::Check;
using detail::count;
using detail::finite;
using detail::non_negative;
using detail::positive;

Check pose_check(const Pose& p, bool roll_pitch) {
  for (const auto& [k, v] : {std::pair{"pose.x", p.x}, {"pose.y", p.y}, {"pose.z", p.z}, {"pose.yaw", p.yaw}}) {
    if (Check c = finite(k, v)) return c;
  }
  if (!roll_pitch && (p.roll != 0.0 || p.pitch != 0.0)) return {"only boxes and obstacles may have roll or pitch"};
  if (Check c = finite("pose.roll", p.roll)) return c;
  if (Check c = finite("pose.pitch", p.pitch)) return c;
  return {};
}

Check vec_positive(std::string_view what, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (Check c = positive(cat(what, '[', i, ']'), v[i])) return c;
  }
  return {};
}

Check ground_check(const Ground& g) {
  if (Check c = finite("z", g.z)) return c;
  if (Check c = positive("thickness", g.thickness)) return c;
  for (int i = 0; i < 2; ++i) {
    if (Check c = finite(cat("min[", i, ']'), g.min[i])) return c;
    if (Check c = finite(cat("max[", i, ']'), g.max[i])) return c;
  }
  if (!(g.min.x() < g.max.x()) || !(g.min.y() < g.max.y())) {
    return {cat("min must be below max in x and in y, got min [", g.min.x(), ", ", g.min.y(), "] and max [", g.max.x(),
                ", ", g.max.y(), ']')};
  }
  return {};
}

Check platform_check(const Platform& p) {
  if (Check c = positive("size[0]", p.size.x())) return c;
  if (Check c = positive("size[1]", p.size.y())) return c;
  if (Check c = positive("thickness", p.thickness)) return c;
  if (Check c = pose_check(p.pose, false)) return c;
  if (Check c = non_negative("legs.size", p.leg_size)) return c;
  if (Check c = finite("legs.base", p.leg_base)) return c;
  if (p.leg_size > 0.0) {
    if (p.leg_size > 0.5 * std::min(p.size.x(), p.size.y())) {
      return {cat("legs.size ", p.leg_size, " is more than half the platform's smaller side ",
                  std::min(p.size.x(), p.size.y()))};
    }
    const double underside = p.pose.z - p.thickness;
    if (!(p.leg_base < underside)) {
      return {cat("legs.base ", p.leg_base, " must be below the platform's underside at ", underside)};
    }
  }
  return {};
}

Check staircase_check(const Staircase& s) {
  if (Check c = count("steps", s.steps)) return c;
  if (Check c = positive("rise", s.rise)) return c;
  if (Check c = positive("run", s.run)) return c;
  if (Check c = positive("width", s.width)) return c;
  if (Check c = pose_check(s.pose, false)) return c;
  if (Check c = non_negative("tread", s.tread)) return c;
  if (s.tread > s.rise) return {cat("tread ", s.tread, " must not be thicker than the rise ", s.rise)};
  if (Check c = positive("handrail_height", s.handrail_height)) return c;
  if (s.handrails != StairHandrails::None && s.width <= 0.1) {
    return {cat("width ", s.width, " leaves no room between the handrails (their posts are 0.05 wide)")};
  }
  if (Check c = finite("steps * run", s.length())) return c;
  if (Check c = finite("(steps + 1) * rise", s.climb())) return c;
  return {};
}

Check ladder_check(const Ladder& l) {
  if (Check c = count("rungs", l.rungs)) return c;
  if (Check c = positive("spacing", l.spacing)) return c;
  if (Check c = positive("first_rung", l.first_rung)) return c;
  if (Check c = positive("rung_radius", l.rung_radius)) return c;
  if (Check c = positive("width", l.width)) return c;
  if (Check c = non_negative("incline", l.incline)) return c;
  if (l.incline > std::numbers::pi / 3.0) {
    return {cat("incline ", l.incline, " must be at most pi/3 (60 degrees from the vertical)")};
  }
  if (Check c = pose_check(l.pose, false)) return c;
  if (!(2.0 * l.rung_radius < l.spacing)) {
    return {cat("rung_radius ", l.rung_radius, " is too large for the spacing ", l.spacing, " (rungs would touch)")};
  }
  if (!(l.rung_radius < l.first_rung)) {
    return {cat("first_rung ", l.first_rung, " must be above the rung radius ", l.rung_radius, " (rung in the floor)")};
  }
  if (Check c = finite("top rung height", l.top_rung_height())) return c;
  if (l.rails.enabled) {
    if (Check c = positive("rails.width", l.rails.width)) return c;
    if (Check c = positive("rails.depth", l.rails.depth)) return c;
    if (Check c = non_negative("rails.extension", l.rails.extension)) return c;
  }
  return {};
}

Check handrail_check(const Handrail& h) {
  for (int i = 0; i < 3; ++i) {
    if (Check c = finite(cat("from[", i, ']'), h.from[i])) return c;
    if (Check c = finite(cat("to[", i, ']'), h.to[i])) return c;
  }
  if (Check c = positive("height", h.height)) return c;
  if (Check c = positive("post_spacing", h.post_spacing)) return c;
  if (Check c = positive("thickness", h.thickness)) return c;
  if (!(h.thickness < h.height)) return {cat("thickness ", h.thickness, " must be below the height ", h.height)};
  if (std::hypot(h.to.x() - h.from.x(), h.to.y() - h.from.y()) < h.thickness) {
    return {"from and to must be at least one thickness apart in x-y"};
  }
  return detail::handrail_posts_check(h);
}

Check low_passage_check(const LowPassage& p) {
  if (Check c = positive("length", p.length)) return c;
  if (Check c = positive("width", p.width)) return c;
  if (Check c = positive("clearance", p.clearance)) return c;
  if (Check c = positive("ceiling_thickness", p.ceiling_thickness)) return c;
  if (p.walls) {
    if (Check c = positive("wall_thickness", p.wall_thickness)) return c;
  }
  return pose_check(p.pose, false);
}

Check element_check(const Scene& s, ElementRef e) {
  switch (e.kind) {
    case ElementKind::Ground: return ground_check(*s.ground);
    case ElementKind::Box: {
      const Box& b = s.boxes[e.index];
      if (Check c = vec_positive("size", b.size)) return c;
      return pose_check(b.pose, true);
    }
    case ElementKind::Obstacle: {
      const Obstacle& o = s.obstacles[e.index];
      if (o.shape == ObstacleShape::Box) {
        if (Check c = vec_positive("size", o.size)) return c;
      } else {
        if (Check c = positive("radius", o.radius)) return c;
        if (Check c = positive("length", o.length)) return c;
      }
      return pose_check(o.pose, true);
    }
    case ElementKind::Platform: return platform_check(s.platforms[e.index]);
    case ElementKind::Staircase: return staircase_check(s.staircases[e.index]);
    case ElementKind::Ladder: return ladder_check(s.ladders[e.index]);
    case ElementKind::Handrail: return handrail_check(s.handrails[e.index]);
    case ElementKind::LowPassage: return low_passage_check(s.low_passages[e.index]);
  }
  return {};
}

bool name_required(ElementKind k) {
  return k == ElementKind::Platform || k == ElementKind::Staircase || k == ElementKind::Ladder ||
         k == ElementKind::LowPassage;
}

/// Element pairs whose solids may interpenetrate: clutter piled up or
/// composed of several boxes and obstacles.
bool overlap_allowed(ElementKind a, ElementKind b) {
  const bool ca = a == ElementKind::Box || a == ElementKind::Obstacle;
  const bool cb = b == ElementKind::Box || b == ElementKind::Obstacle;
  return ca && cb;
}

std::string point_text(double x, double y, double z) { return cat('(', x, ", ", y, ", ", z, ')'); }

/// Rule 4: the first pair (i, j), i < j in solids order, of solids of different elements that
/// may not overlap and do by more than kOverlapTolerance: the pair the all-pairs loop would
/// find first, found by sort-and-sweep along the scene's longer horizontal axis. Boxes and
/// obstacles may overlap each other, so a box or obstacle is only compared with the other
/// solids ("structure": ground, platforms, stairs, ...), never with another box or obstacle.
std::optional<SceneProblem> first_overlap(const Scene& scene, const std::vector<Solid>& solids) {
  const std::size_t n = solids.size();
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(n);
  const double shrink = 0.5 * kOverlapTolerance;
  Eigen::AlignedBox3d all;
  for (const Solid& s : solids) {
    Eigen::AlignedBox3d b = s.aabb();
    boxes.emplace_back(b.min().array() + shrink, b.max().array() - shrink);
    all.extend(b);
  }
  const int axis = n == 0 || all.sizes().x() >= all.sizes().y() ? 0 : 1;
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return boxes[a].min()[axis] < boxes[b].min()[axis] || (boxes[a].min()[axis] == boxes[b].min()[axis] && a < b);
  });
  const auto clutter = [&](std::uint32_t i) {
    const ElementKind k = solids[i].element.kind;
    return k == ElementKind::Box || k == ElementKind::Obstacle;
  };
  std::optional<std::pair<std::uint32_t, std::uint32_t>> best;
  std::vector<std::uint32_t> active_structure;
  std::vector<std::uint32_t> active_clutter;
  // Compares solid c with the still-active solids of `list`, dropping those that end before c starts.
  const auto sweep = [&](std::vector<std::uint32_t>& list, std::uint32_t c) {
    const double start = boxes[c].min()[axis];
    std::size_t keep = 0;
    for (const std::uint32_t o : list) {
      if (boxes[o].max()[axis] < start) continue;  // ends before c: never overlaps a later solid
      list[keep++] = o;
      const std::uint32_t i = std::min(o, c);
      const std::uint32_t j = std::max(o, c);
      if (best && std::pair{i, j} >= *best) continue;
      const Solid& a = solids[i];
      const Solid& b = solids[j];
      if (a.element == b.element || overlap_allowed(a.element.kind, b.element.kind)) continue;
      if (!boxes[i].intersects(boxes[j])) continue;
      if (!detail::solids_intersect(a, b, shrink)) continue;
      best = std::pair{i, j};
    }
    list.resize(keep);
  };
  for (const std::uint32_t c : order) {
    sweep(active_structure, c);
    if (clutter(c)) {
      active_clutter.push_back(c);
    } else {
      sweep(active_clutter, c);
      active_structure.push_back(c);
    }
  }
  if (!best) return std::nullopt;
  const Solid& a = solids[best->first];
  const Solid& b = solids[best->second];
  // Report at the element defined later in the file, naming the other one.
  const bool a_later = scene.line_of(a.element) > scene.line_of(b.element);
  const Solid& later = a_later ? a : b;
  const Solid& earlier = a_later ? b : a;
  const std::size_t earlier_line = scene.line_of(earlier.element);
  return SceneProblem{scene.line_of(later.element),
                      cat(describe(scene, later), " overlaps ", describe(scene, earlier),
                          earlier_line > 0 ? cat(" (line ", earlier_line, ')') : std::string(), " by more than ",
                          kOverlapTolerance * 1000.0, " mm")};
}

/// Rule 5b: the solid that takes a goal's standing room (see kGoalRoom), if any.
const Solid* goal_room_taken(const Goal& g, const std::vector<Solid>& solids) {
  const Eigen::Vector3d p = g.pose.position();
  const Eigen::AlignedBox3d knee(p + Eigen::Vector3d(-kGoalRoom, -kGoalRoom, kGoalKnee),
                                 p + Eigen::Vector3d(kGoalRoom, kGoalRoom, kGoalHeadroom));
  const Eigen::AlignedBox3d column(p + Eigen::Vector3d(-kGoalColumn, -kGoalColumn, 0.01),
                                   p + Eigen::Vector3d(kGoalColumn, kGoalColumn, kGoalHeadroom));
  for (const Eigen::AlignedBox3d& room : {knee, column}) {
    Solid r;
    r.shape = SolidShape::Box;
    r.size = room.sizes();
    r.pose = Eigen::Isometry3d::Identity();
    r.pose.translation() = room.center();
    for (const Solid& s : solids) {
      if (!s.aabb().intersects(room)) continue;
      if (detail::solids_intersect(r, s, 0.5 * kOverlapTolerance)) return &s;
    }
  }
  return nullptr;
}

}  // namespace

std::optional<SceneProblem> find_scene_problem(const Scene& scene) {
  const std::vector<ElementRef> elements = scene.elements();
  // 1. Every element on its own.
  for (const ElementRef e : elements) {
    if (name_required(e.kind) && scene.name_of(e).empty()) {
      return SceneProblem{scene.line_of(e), cat(scene.describe(e), ": a ", to_string(e.kind), " needs a name")};
    }
    if (Check c = element_check(scene, e)) {
      return SceneProblem{scene.line_of(e), cat(scene.describe(e), ": ", c.problem)};
    }
  }
  if (elements.size() > kMaxElements) {
    const ElementRef e = elements[kMaxElements];
    return SceneProblem{scene.line_of(e), cat(scene.describe(e), ": more than ", kMaxElements, " elements")};
  }
  if (scene.goals.size() > kMaxGoals) {
    return SceneProblem{scene.goals[kMaxGoals].line, cat("more than ", kMaxGoals, " goals")};
  }
  for (const Goal& g : scene.goals) {
    const std::string what = cat("goal ", in_quotes(g.name));
    if (g.name.empty()) return SceneProblem{g.line, "a goal needs a name"};
    if (Check c = pose_check(g.pose, false)) return SceneProblem{g.line, cat(what, ": ", c.problem)};
    if (Check c = detail::goal_tolerance_check(g)) return SceneProblem{g.line, cat(what, ": ", c.problem)};
  }
  if (scene.start) {
    const StartRegion& r = *scene.start;
    for (int i = 0; i < 2; ++i) {
      if (Check c = finite(cat("min[", i, ']'), r.min[i])) return SceneProblem{r.line, cat("start: ", c.problem)};
      if (Check c = finite(cat("max[", i, ']'), r.max[i])) return SceneProblem{r.line, cat("start: ", c.problem)};
    }
    if (Check c = finite("z", r.z)) return SceneProblem{r.line, cat("start: ", c.problem)};
    if (!(r.min.x() < r.max.x()) || !(r.min.y() < r.max.y())) {
      return SceneProblem{r.line, "start: min must be below max in x and in y"};
    }
  }

  // 2. Names: unique among elements and goals; the later use (by line) is the duplicate.
  struct Named {
    std::size_t line;
    std::string name;
    std::string what;
  };
  std::vector<Named> named;
  for (const ElementRef e : elements) {
    if (e.kind != ElementKind::Ground && !scene.name_of(e).empty()) {
      named.push_back({scene.line_of(e), scene.name_of(e), scene.describe(e)});
    }
  }
  for (const Goal& g : scene.goals) named.push_back({g.line, g.name, cat("goal ", in_quotes(g.name))});
  std::stable_sort(named.begin(), named.end(), [](const Named& a, const Named& b) { return a.line < b.line; });
  std::map<std::string, std::size_t, std::less<>> first_line;
  for (const Named& n : named) {
    const auto [it, fresh] = first_line.emplace(n.name, n.line);
    if (!fresh) {
      return SceneProblem{
          n.line, cat(n.what, ": duplicate name ", in_quotes(n.name),
                      it->second > 0 ? cat(" (first used at line ", it->second, ')') : std::string(" (used twice)"))};
    }
  }

  // 3. (A file must describe at least one shape: the parser checks that. A
  // scene built in code may be empty: an empty world.) At most kMaxSolids solids,
  // counted before they are made.
  std::size_t solid_count = 0;
  for (const ElementRef e : elements) {
    solid_count += element_solid_count(scene, e);
    if (solid_count > kMaxSolids) {
      return SceneProblem{scene.line_of(e), cat(scene.describe(e), ": the scene has more than ", kMaxSolids,
                                                " solids (treads, rungs, posts, ...) with this element")};
    }
  }
  const std::vector<Solid> solids = scene_solids(scene);

  // 4. No forbidden overlap between the solids of different elements.
  if (auto p = first_overlap(scene, solids)) return p;

  // 5. Goals on a support surface, the start region over support surfaces.
  const SupportSurfaces surfaces(scene, false);
  for (const Goal& g : scene.goals) {
    if (!surfaces.support_at(Eigen::Vector2d(g.pose.x, g.pose.y), g.pose.z - SupportSurfaces::kLevelTolerance,
                             g.pose.z + SupportSurfaces::kLevelTolerance)) {
      return SceneProblem{g.line, cat("goal ", in_quotes(g.name), " at ", point_text(g.pose.x, g.pose.y, g.pose.z),
                                      " is not on a free support surface (ground, box top, platform or stair tread "
                                      "at that height)")};
    }
  }
  for (const Goal& g : scene.goals) {
    if (const Solid* s = goal_room_taken(g, solids)) {
      return SceneProblem{g.line,
                          cat("goal ", in_quotes(g.name), " at ", point_text(g.pose.x, g.pose.y, g.pose.z),
                              " has no room to stand: ", describe(scene, *s), " is less than ", kGoalHeadroom,
                              " m above it or within ", kGoalRoom, " m of it above knee height ", kGoalKnee, " m")};
    }
  }
  if (scene.start) {
    const StartRegion& r = *scene.start;
    const std::array<Eigen::Vector2d, 5> probes = {r.min, Eigen::Vector2d(r.max.x(), r.min.y()), r.max,
                                                   Eigen::Vector2d(r.min.x(), r.max.y()), 0.5 * (r.min + r.max)};
    for (const Eigen::Vector2d& p : probes) {
      const bool on = std::any_of(surfaces.surfaces().begin(), surfaces.surfaces().end(), [&](const SupportSurface& s) {
        return std::abs(s.height - r.z) <= SupportSurfaces::kLevelTolerance &&
               s.contains(p, SupportSurfaces::kEdgeTolerance);
      });
      if (!on) {
        return SceneProblem{r.line, cat("start: the point ", point_text(p.x(), p.y(), r.z),
                                        " of the region is not over a support surface at height ", r.z)};
      }
    }
  }
  return std::nullopt;
}

void validate_scene(const Scene& scene) {
  if (auto p = find_scene_problem(scene)) {
    throw std::invalid_argument(
        cat("scene", scene.name.empty() ? std::string() : cat(' ', in_quotes(scene.name)), ": ", p->message));
  }
}

}  // namespace mrmha::world
