#include "mrmha/ladder/heuristics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/world/geometry.h"
#include "mrmha/world/voxel_grid.h"

namespace mrmha::ladder {

namespace {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

using HeapEntry = std::pair<double, std::size_t>;
struct HeapGreater {
  bool operator()(const HeapEntry& a, const HeapEntry& b) const noexcept { return a.first > b.first; }
};

/// The fewest single-limb moves from c to g (see heuristics.h).
int moves_between(const Contact& c, const Contact& g, int max_step) {
  if (c == g) return 0;
  const int dr = std::abs(c.rung - g.rung);
  return std::max(1, (dr + max_step - 1) / max_step);
}

}  // namespace

FreeSpaceField::FreeSpaceField(const world::Scene& scene, const Eigen::AlignedBox3d& region,
                               const std::vector<Eigen::Vector3d>& seeds, const FreeSpaceFieldOptions& options)
    : options_(options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!std::isfinite(options.resolution) || options.resolution <= 0.0 || !std::isfinite(options.margin) ||
      options.margin < 0.0)
    throw std::invalid_argument("free space field: resolution must be finite and > 0, margin finite and >= 0");
  if (seeds.empty()) throw std::invalid_argument("free space field: no seeds");
  for (const Eigen::Vector3d& s : seeds) {
    if (!s.allFinite()) throw std::invalid_argument("free space field: a seed is not finite");
  }
  heuristics::FieldClock clock("free space field", options.deadline, options.progress, options.progress_seconds);
  clock.check();
  const double r = options.resolution;
  const world::VoxelGrid grid = world::make_voxel_grid(scene, r, region);
  clock.check();
  origin_ = grid.origin();
  dims_ = grid.dims();
  dist_.assign(grid.size(), kUnreachable);
  std::vector<bool> free(grid.size(), false);
  for (int z = 0; z < dims_[2]; ++z) {
    clock.check();
    for (int y = 0; y < dims_[1]; ++y) {
      for (int x = 0; x < dims_[0]; ++x) {
        if (!grid.occupied(x, y, z)) {
          free[grid.linear(x, y, z)] = true;
          ++nodes_;
        }
      }
    }
  }
  std::vector<HeapEntry> heap;
  for (const Eigen::Vector3d& s : seeds) {
    const auto v = grid.index_of(s);
    if (!v) continue;
    for (int z = v->z - 2; z <= v->z + 2; ++z) {
      for (int y = v->y - 2; y <= v->y + 2; ++y) {
        for (int x = v->x - 2; x <= v->x + 2; ++x) {
          if (!grid.in_bounds(x, y, z)) continue;
          const std::size_t i = grid.linear(x, y, z);
          if (!free[i]) continue;
          const double d = (grid.centre(world::VoxelIndex{x, y, z}) - s).norm();
          if (d < dist_[i]) {
            dist_[i] = d;
            heap.emplace_back(d, i);
          }
        }
      }
    }
  }
  if (heap.empty())
    throw std::invalid_argument("free space field: no seed has a free voxel within 2 voxels inside the region");
  // 26 neighbours with their lengths.
  struct Offset {
    int dx, dy, dz;
    double w;
  };
  std::vector<Offset> offsets;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        offsets.push_back({dx, dy, dz, r * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz))});
      }
    }
  }
  const std::size_t nx = static_cast<std::size_t>(dims_[0]);
  const std::size_t nxy = nx * static_cast<std::size_t>(dims_[1]);
  std::make_heap(heap.begin(), heap.end(), HeapGreater{});
  std::size_t pops = 0;
  while (!heap.empty()) {
    if ((++pops & 4095U) == 0) clock.check();
    std::pop_heap(heap.begin(), heap.end(), HeapGreater{});
    const HeapEntry top = heap.back();
    heap.pop_back();
    if (top.first > dist_[top.second]) continue;
    const int x = static_cast<int>(top.second % nx);
    const int y = static_cast<int>((top.second / nx) % static_cast<std::size_t>(dims_[1]));
    const int z = static_cast<int>(top.second / nxy);
    for (const Offset& o : offsets) {
      const int jx = x + o.dx;
      const int jy = y + o.dy;
      const int jz = z + o.dz;
      if (!grid.in_bounds(jx, jy, jz)) continue;
      const std::size_t j = grid.linear(jx, jy, jz);
      if (!free[j]) continue;
      const double nd = top.first + o.w;
      if (nd < dist_[j]) {
        dist_[j] = nd;
        heap.emplace_back(nd, j);
        std::push_heap(heap.begin(), heap.end(), HeapGreater{});
      }
    }
  }
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double FreeSpaceField::at(const Eigen::Vector3d& p) const noexcept {
  if (!p.allFinite()) return kUnreachable;
  const double r = options_.resolution;
  const Eigen::Vector3d t = (p - origin_) / r;
  if ((t.array() < -3.0).any() || t.x() > dims_[0] + 3.0 || t.y() > dims_[1] + 3.0 || t.z() > dims_[2] + 3.0)
    return kUnreachable;
  const int ix = static_cast<int>(std::floor(t.x()));
  const int iy = static_cast<int>(std::floor(t.y()));
  const int iz = static_cast<int>(std::floor(t.z()));
  double best = kUnreachable;
  for (int z = iz - 2; z <= iz + 2; ++z) {
    for (int y = iy - 2; y <= iy + 2; ++y) {
      for (int x = ix - 2; x <= ix + 2; ++x) {
        if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) continue;
        const std::size_t i =
            static_cast<std::size_t>(x) +
            static_cast<std::size_t>(dims_[0]) *
                (static_cast<std::size_t>(y) + static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(z));
        if (!(dist_[i] < kUnreachable)) continue;
        const Eigen::Vector3d c = origin_ + r * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        best = std::min(best, dist_[i] + (p - c).norm());
      }
    }
  }
  return best;
}

std::size_t FreeSpaceField::reachable_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(dist_.begin(), dist_.end(), [](double d) { return d < kUnreachable; }));
}

LadderGoalFields make_ladder_goal_fields(const LadderGraph& graph, const LadderGoal& goal,
                                         const FreeSpaceFieldOptions& options) {
  const LadderSpace& space = graph.space();
  const LadderParams& params = space.params();
  const int n = space.rungs();
  LadderGoalFields f;
  f.goal = goal;
  std::array<int, robot::kLimbCount> lo{};
  std::array<int, robot::kLimbCount> hi{};
  for (const Limb l : kAllLimbs) {
    lo[index(l)] = std::max(1, goal.min_rung[index(l)]);
    hi[index(l)] = std::min(n, goal.max_rung[index(l)]);
  }
  // A hand and a foot of one state are within reach of one body: their rungs
  // differ by at most `span` (triangle inequality over the two reaches and the
  // distance of their roots), which bounds the feet's enumeration.
  const ClimbingBody& body = space.body();
  double roots = 0.0;
  for (const Limb a : {Limb::LeftArm, Limb::RightArm}) {
    for (const Limb g : {Limb::LeftLeg, Limb::RightLeg})
      roots = std::max(roots, (body.root[index(a)] - body.root[index(g)]).norm());
  }
  const double reach = std::max(body.max_reach[index(Limb::LeftArm)], body.max_reach[index(Limb::RightArm)]) +
                       std::max(body.max_reach[index(Limb::LeftLeg)], body.max_reach[index(Limb::RightLeg)]) + roots;
  const double rung_along = space.ladder().spacing / std::cos(space.ladder().incline);
  const int span = static_cast<int>(std::ceil(reach / rung_along)) + 1;
  const auto ctx = space.make_check_context();
  std::array<std::vector<bool>, robot::kLimbCount> seen{};
  for (auto& v : seen) v.assign(static_cast<std::size_t>(3 * n), false);
  LadderState s;
  heuristics::FieldClock clock("ladder goal states", options.deadline, options.progress, options.progress_seconds);
  for (int la = lo[index(Limb::LeftArm)]; la <= hi[index(Limb::LeftArm)]; ++la) {
    for (int ra = lo[index(Limb::RightArm)]; ra <= hi[index(Limb::RightArm)]; ++ra) {
      clock.check();
      if (std::abs(la - ra) > params.max_pair_spread) continue;
      const int foot_max = std::min(la, ra) - params.min_hand_foot_rungs;
      const int foot_min = std::max(la, ra) - span;
      for (int ll = std::max(lo[index(Limb::LeftLeg)], foot_min); ll <= std::min(hi[index(Limb::LeftLeg)], foot_max);
           ++ll) {
        for (int rl = std::max(lo[index(Limb::RightLeg)], foot_min);
             rl <= std::min(hi[index(Limb::RightLeg)], foot_max); ++rl) {
          if (std::abs(ll - rl) > params.max_pair_spread) continue;
          for (int k = 0; k < 81; ++k) {
            s[Limb::LeftLeg] = {ll, k % 3 - 1};
            s[Limb::RightLeg] = {rl, (k / 3) % 3 - 1};
            s[Limb::LeftArm] = {la, (k / 9) % 3 - 1};
            s[Limb::RightArm] = {ra, (k / 27) % 3 - 1};
            if (space.check_state(s, *ctx) != LadderCheck::Ok) continue;
            ++f.goal_states;
            for (const Limb l : kAllLimbs) {
              const Contact c = s[l];
              const auto key = static_cast<std::size_t>(3 * (c.rung - 1) + c.slot + 1);
              if (seen[index(l)][key]) continue;
              seen[index(l)][key] = true;
              f.contacts[index(l)].push_back(c);
              f.points[index(l)].push_back(space.contact_point(l, c));
            }
          }
        }
      }
    }
  }
  if (f.goal_states == 0)
    throw std::invalid_argument("ladder goal fields: no valid state of ladder '" + space.ladder().name +
                                "' satisfies the goal (" + goal.describe() + ")");
  // The fields' region: the ladder's solids and the goal points, grown by the margin.
  Eigen::AlignedBox3d region;
  for (const world::Solid& solid :
       world::element_solids(space.scene(), {world::ElementKind::Ladder, space.ladder_index()}))
    region.extend(solid.aabb());
  for (const auto& pts : f.points) {
    for (const Eigen::Vector3d& p : pts) region.extend(p);
  }
  region.min() -= Eigen::Vector3d::Constant(options.margin);
  region.max() += Eigen::Vector3d::Constant(options.margin);
  for (const Limb l : kAllLimbs) {
    // One field per limb (both feet, and both hands, have different goal slots).
    f.fields[index(l)] = std::make_unique<FreeSpaceField>(space.scene(), region, f.points[index(l)], options);
  }
  return f;
}

LadderHeuristic::LadderHeuristic(const LadderGraph& graph, const LadderGoalFields& fields, LadderHeuristicKind kind)
    : graph_(graph), fields_(fields), kind_(kind) {}

double LadderHeuristic::evaluate(StateId s) const { return evaluate(graph_.state(s)); }

double LadderHeuristic::evaluate(const LadderState& s) const {
  const LadderSpace& space = graph_.space();
  double h = 0.0;
  for (const Limb l : kAllLimbs) {
    const Eigen::Vector3d p = space.contact_point(l, s[l]);
    if (kind_ == LadderHeuristicKind::Dijkstra) {
      h += fields_.fields[index(l)]->at(p);
      continue;
    }
    const auto& goals = fields_.contacts[index(l)];
    const auto& points = fields_.points[index(l)];
    double best = kUnreachable;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const double v = space.params().move_cost * moves_between(s[l], goals[i], space.params().max_rung_step) +
                       (p - points[i]).norm();
      best = std::min(best, v);
    }
    h += best;
  }
  return h;
}

std::string LadderHeuristic::name() const {
  return kind_ == LadderHeuristicKind::Anchor ? "ladder_anchor" : "ladder_dijkstra";
}

}  // namespace mrmha::ladder
