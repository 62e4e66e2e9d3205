#include "mrmha/heuristics/heading_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "mrmha/engine/termination.h"
#include "mrmha/world/geometry.h"
#include "mrmha/world/text.h"
#include "mrmha/world/voxel_grid.h"

namespace mrmha::heuristics {

namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr double kFullTurn = 2.0 * std::numbers::pi;

std::string heading_num(double v) { return world::shortest_text(v); }

double wrap_heading(double a) {
  a = std::fmod(a, kFullTurn);
  if (a > std::numbers::pi) a -= kFullTurn;
  if (a < -std::numbers::pi) a += kFullTurn;
  return a;
}

void check_heading_options(const HeadingFieldOptions& o) {
  const auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || !(v > 0.0))
      throw std::invalid_argument(std::string("heading field: ") + name + " must be finite and > 0, got " +
                                  heading_num(v));
  };
  positive("resolution", o.resolution);
  positive("voxel", o.voxel);
  positive("forward", o.forward);
  positive("backward", o.backward);
  positive("sideways", o.sideways);
  positive("turn", o.turn);
  positive("step_height", o.step_height);
  if (o.headings < 4 || o.headings > 32)
    throw std::invalid_argument("heading field: headings must be in [4, 32], got " + std::to_string(o.headings));
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(o.body_min[i]) || !std::isfinite(o.body_max[i]) || !(o.body_min[i] < o.body_max[i]))
      throw std::invalid_argument("heading field: the body box must be finite with body_min < body_max");
  }
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(o.legs_min[i]) || !std::isfinite(o.legs_max[i]) || !(o.legs_min[i] < o.legs_max[i]))
      throw std::invalid_argument("heading field: the legs' rectangle must be finite with legs_min < legs_max");
  }
  if (!std::isfinite(o.sway) || o.sway < 0.0 || !std::isfinite(o.tolerance_xy) || o.tolerance_xy < 0.0 ||
      !std::isfinite(o.tolerance_yaw) || o.tolerance_yaw < 0.0)
    throw std::invalid_argument("heading field: sway and the goal's tolerances must be finite and >= 0");
  if (!(o.step_height < o.body_min.z()))
    throw std::invalid_argument("heading field: step_height must be below the body box's bottom (body_min.z)");
  if (o.max_nodes == 0) throw std::invalid_argument("heading field: max_nodes must be > 0");
}

/// A rectangle of the stance frame (x-y).
struct FootRect {
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;
  [[nodiscard]] double reach() const {  // the farthest corner from the origin
    return std::hypot(std::max(-lo.x(), hi.x()), std::max(-lo.y(), hi.y()));
  }
};

}  // namespace

HeadingField::HeadingField(const world::Scene& scene, const world::SupportSurfaces& surfaces,
                           const Eigen::Vector3d& goal, double goal_yaw, HeadingFieldOptions options)
    : options_(std::move(options)) {
  const auto t0 = std::chrono::steady_clock::now();
  check_heading_options(options_);
  if (!goal.allFinite() || !std::isfinite(goal_yaw))
    throw std::invalid_argument("heading field: the goal pose must be finite");
  FieldClock clock("heading field", options_.deadline, options_.progress, options_.progress_seconds);
  const int h = options_.headings;
  const double v = options_.voxel;
  floor_z_ = goal.z();

  // The grid: the scene's x-y bounds, a cell centre on the goal.
  const Eigen::AlignedBox3d bounds = world::solids_bounds(world::scene_solids(scene));
  if (bounds.isEmpty() || goal.x() < bounds.min().x() || goal.y() < bounds.min().y() || goal.x() > bounds.max().x() ||
      goal.y() > bounds.max().y())
    throw std::invalid_argument("heading field: the goal is outside the scene");
  r_ = options_.resolution;
  for (;;) {
    origin_.x() = goal.x() - r_ * (std::floor((goal.x() - bounds.min().x()) / r_) + 0.5);
    origin_.y() = goal.y() - r_ * (std::floor((goal.y() - bounds.min().y()) / r_) + 0.5);
    const double cx = std::ceil((bounds.max().x() - origin_.x()) / r_);
    const double cy = std::ceil((bounds.max().y() - origin_.y()) / r_);
    if (cx * cy * h <= static_cast<double>(options_.max_nodes) && cx < 1e6 && cy < 1e6) {
      nx_ = static_cast<int>(cx);
      ny_ = static_cast<int>(cy);
      break;
    }
    r_ *= 2.0;
  }
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

  // The voxels of the floor's band: from below the floor to the body box's top.
  Eigen::AlignedBox3d region = bounds;
  region.min().z() = floor_z_ - 2.0 * v;
  region.max().z() = floor_z_ + options_.body_max.z() + v;
  clock.check();
  const world::VoxelGrid grid = world::make_voxel_grid(scene, v, region);
  clock.check();
  const int gx = grid.nx();
  const int gy = grid.ny();
  const std::size_t columns = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
  // Per column: bit 0 the floor, bit 1 an obstacle of the body's band, bit 2 one of the legs' band.
  std::vector<std::uint8_t> column(columns, 0);
  const double oz = grid.origin().z();
  for (int iy = 0; iy < gy; ++iy) {
    for (int ix = 0; ix < gx; ++ix) {
      std::uint8_t bits = 0;
      // The floor: a support surface (not any voxel top: a pipe's is none) at the floor's height or a step above.
      const Eigen::Vector2d c = grid.origin().head<2>() + v * Eigen::Vector2d(ix + 0.5, iy + 0.5);
      const std::optional<world::SupportHit> hit =
          surfaces.support_at(c, floor_z_ - v, floor_z_ + options_.step_height);
      if (hit) bits |= 1U;
      const double base = hit ? hit->height : floor_z_;  // obstacles of the legs' band are above it
      for (int iz = 0; iz < grid.nz(); ++iz) {
        if (!grid.occupied(ix, iy, iz)) continue;
        const double bottom = oz + v * iz;
        const double centre = bottom + 0.5 * v;
        if (centre >= floor_z_ + options_.body_min.z() && centre <= floor_z_ + options_.body_max.z()) {
          bits |= 2U;
        } else if (bottom >= base - 1e-9 && centre < floor_z_ + options_.body_min.z()) {
          // Wholly above the surface: the voxel a surface between voxel faces (z 1.12 at 0.05) lies in is not one.
          bits |= 4U;
        }
      }
      column[static_cast<std::size_t>(ix) + static_cast<std::size_t>(gx) * static_cast<std::size_t>(iy)] = bits;
    }
    if ((iy & 63) == 0) clock.check();
  }
  peak_bytes_ = grid.size() + columns;

  const auto fine_index = [&](const Eigen::Vector2d& p, int& ix, int& iy) {
    ix = static_cast<int>(std::floor((p.x() - grid.origin().x()) / v));
    iy = static_cast<int>(std::floor((p.y() - grid.origin().y()) / v));
    return ix >= 0 && iy >= 0 && ix < gx && iy < gy;
  };
  const auto fine = [&](int ix, int iy) -> std::uint8_t {
    if (ix < 0 || iy < 0 || ix >= gx || iy >= gy) return 0;  // outside the scene: no floor, no obstacle
    return column[static_cast<std::size_t>(ix) + static_cast<std::size_t>(gx) * static_cast<std::size_t>(iy)];
  };

  // The cells' floor and the footprints' masks: each obstacle column on the boundary of its band's map marks the
  // cells whose footprint at angle a holds its centre (rectangles grown by half a voxel); a cell whose own centre
  // is an obstacle is blocked at every angle (a footprint holding no boundary column lies wholly inside or outside).
  floor_.assign(cells, 0);
  blocked_.assign(cells, 0);
  const int angles = 2 * h;
  const std::uint64_t all = angles == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << angles) - 1U;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d c = origin_ + r_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
      int fx = 0;
      int fy = 0;
      const std::uint8_t bits = fine_index(c, fx, fy) ? fine(fx, fy) : 0;
      const std::size_t i = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
      floor_[i] = (bits & 1U) != 0 ? 1 : 0;
      if ((bits & 6U) != 0) blocked_[i] = all;
    }
  }
  const double g = 0.5 * v;
  const std::array<FootRect, 2> rects{{
      {Eigen::Vector2d(options_.body_min.x() - g, options_.body_min.y() - options_.sway - g),
       Eigen::Vector2d(options_.body_max.x() + g, options_.body_max.y() + options_.sway + g)},
      {options_.legs_min - Eigen::Vector2d::Constant(g), options_.legs_max + Eigen::Vector2d::Constant(g)},
  }};
  std::vector<double> cosa(static_cast<std::size_t>(angles));
  std::vector<double> sina(static_cast<std::size_t>(angles));
  for (int a = 0; a < angles; ++a) {
    cosa[static_cast<std::size_t>(a)] = std::cos(std::numbers::pi * a / h);
    sina[static_cast<std::size_t>(a)] = std::sin(std::numbers::pi * a / h);
  }
  for (int band = 0; band < 2; ++band) {
    const std::uint8_t bit = band == 0 ? 2U : 4U;
    const FootRect& rect = rects[static_cast<std::size_t>(band)];
    const double reach = rect.reach();
    const int span = static_cast<int>(std::ceil(reach / r_)) + 1;
    for (int fy = 0; fy < gy; ++fy) {
      for (int fx = 0; fx < gx; ++fx) {
        if ((fine(fx, fy) & bit) == 0) continue;
        bool boundary = false;
        for (int dy = -1; dy <= 1 && !boundary; ++dy)
          for (int dx = -1; dx <= 1 && !boundary; ++dx) boundary = (fine(fx + dx, fy + dy) & bit) == 0;
        if (!boundary) continue;
        const Eigen::Vector2d o = grid.origin().head<2>() + v * Eigen::Vector2d(fx + 0.5, fy + 0.5);
        const int cx = static_cast<int>(std::floor((o.x() - origin_.x()) / r_));
        const int cy = static_cast<int>(std::floor((o.y() - origin_.y()) / r_));
        for (int iy = std::max(0, cy - span); iy <= std::min(ny_ - 1, cy + span); ++iy) {
          for (int ix = std::max(0, cx - span); ix <= std::min(nx_ - 1, cx + span); ++ix) {
            const std::size_t i =
                static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
            if (floor_[i] == 0 || blocked_[i] == all) continue;
            const Eigen::Vector2d d = o - (origin_ + r_ * Eigen::Vector2d(ix + 0.5, iy + 0.5));
            if (d.squaredNorm() > reach * reach) continue;
            std::uint64_t mask = blocked_[i];
            for (int a = 0; a < angles; ++a) {
              const double ca = cosa[static_cast<std::size_t>(a)];
              const double sa = sina[static_cast<std::size_t>(a)];
              const double lx = d.x() * ca + d.y() * sa;
              const double ly = -d.x() * sa + d.y() * ca;
              if (lx >= rect.lo.x() && lx <= rect.hi.x() && ly >= rect.lo.y() && ly <= rect.hi.y())
                mask |= std::uint64_t{1} << a;
            }
            blocked_[i] = mask;
          }
        }
      }
      if ((fy & 63) == 0) clock.check();
    }
  }

  // Dijkstra from the goal's nodes, over reversed moves (the predecessor u of a popped node).
  const std::size_t n_nodes = cells * static_cast<std::size_t>(h);
  if (n_nodes >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("heading field: too many nodes (" + std::to_string(n_nodes) + ")");
  dist_.assign(n_nodes, std::numeric_limits<float>::infinity());
  struct Move {
    int dx;
    int dy;
  };
  constexpr std::array<Move, 16> kMoves{{{1, 0},
                                         {-1, 0},
                                         {0, 1},
                                         {0, -1},
                                         {1, 1},
                                         {1, -1},
                                         {-1, 1},
                                         {-1, -1},
                                         {2, 1},
                                         {2, -1},
                                         {-2, 1},
                                         {-2, -1},
                                         {1, 2},
                                         {1, -2},
                                         {-1, 2},
                                         {-1, -2}}};
  // cost[k][m]: moving by kMoves[m] at heading k.
  std::vector<double> move_cost(static_cast<std::size_t>(h) * kMoves.size());
  for (int k = 0; k < h; ++k) {
    const double heading = kFullTurn * k / h;
    for (std::size_t m = 0; m < kMoves.size(); ++m) {
      const double len = r_ * std::hypot(kMoves[m].dx, kMoves[m].dy);
      const double a = std::atan2(kMoves[m].dy, kMoves[m].dx) - heading;
      const double along = std::cos(a);
      const double cx = along >= 0.0 ? options_.forward : options_.backward;
      move_cost[static_cast<std::size_t>(k) * kMoves.size() + m] =
          len * std::hypot(cx * along, options_.sideways * std::sin(a));
    }
  }
  const double turn_cost = options_.turn * kFullTurn / h;
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  int gcx = 0;
  int gcy = 0;
  if (!cell(goal.x(), goal.y(), gcx, gcy)) throw std::invalid_argument("heading field: the goal is off the grid");
  const int span = static_cast<int>(std::ceil(options_.tolerance_xy / r_));
  const int goal_k = static_cast<int>(std::lround(wrap_heading(goal_yaw) / (kFullTurn / h))) % h;
  const int goal_k_pos = (goal_k + h) % h;
  for (int iy = gcy - span; iy <= gcy + span; ++iy) {
    for (int ix = gcx - span; ix <= gcx + span; ++ix) {
      if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) continue;
      if (r_ * std::hypot(ix - gcx, iy - gcy) > options_.tolerance_xy + 1e-9) continue;
      const double off = std::hypot(origin_.x() + r_ * (ix + 0.5) - goal.x(), origin_.y() + r_ * (iy + 0.5) - goal.y());
      for (int k = 0; k < h; ++k) {
        const bool own = ix == gcx && iy == gcy && k == goal_k_pos;
        const double turn = std::abs(wrap_heading(kFullTurn * k / h - goal_yaw));
        if (!own && (!free(ix, iy, k) || turn > options_.tolerance_yaw + 1e-9)) continue;
        // No plateau: the seeds cost their way to the goal's pose, so the field falls all the way to it.
        const float d0 = own ? 0.0F : static_cast<float>(options_.forward * off + options_.turn * turn);
        const std::size_t n = index(ix, iy, k);
        if (d0 < dist_[n]) {
          dist_[n] = d0;
          heap.emplace(d0, static_cast<std::uint32_t>(n));
        }
      }
    }
  }
  std::size_t pops = 0;
  while (!heap.empty()) {
    const Entry top = heap.top();
    const float d = top.first;
    const std::uint32_t id = top.second;
    heap.pop();
    if ((++pops & 4095U) == 0) clock.check();
    if (d > dist_[id]) continue;
    const int k = static_cast<int>(id % static_cast<std::uint32_t>(h));
    const std::uint32_t c = id / static_cast<std::uint32_t>(h);
    const int x = static_cast<int>(c % static_cast<std::uint32_t>(nx_));
    const int y = static_cast<int>(c / static_cast<std::uint32_t>(nx_));
    const auto relax = [&](int ux, int uy, int uk, double w) {
      // Compared as stored (float): a double below the stored value that rounds back to it is no decrease.
      const std::size_t u = index(ux, uy, uk);
      const auto nd = static_cast<float>(static_cast<double>(d) + w);
      if (nd < dist_[u]) {
        dist_[u] = nd;
        heap.emplace(nd, static_cast<std::uint32_t>(u));
      }
    };
    for (std::size_t m = 0; m < kMoves.size(); ++m) {
      const int ux = x - kMoves[m].dx;
      const int uy = y - kMoves[m].dy;
      if (ux < 0 || uy < 0 || ux >= nx_ || uy >= ny_ || !free(ux, uy, k)) continue;
      relax(ux, uy, k, move_cost[static_cast<std::size_t>(k) * kMoves.size() + m]);
    }
    // Turns: from heading k + 1 (swept angle 2k + 1) or k - 1 (swept angle 2k - 1) to k.
    const std::uint64_t mask = blocked_[c];
    const int up = (k + 1) % h;
    const int down = (k + h - 1) % h;
    if (free(x, y, up) && ((mask >> (2 * k + 1)) & 1U) == 0) relax(x, y, up, turn_cost);
    if (free(x, y, down) && ((mask >> ((2 * k + angles - 1) % angles)) & 1U) == 0) relax(x, y, down, turn_cost);
    peak_bytes_ = std::max(peak_bytes_, grid.size() + columns + memory_bytes() + heap.size() * sizeof(Entry));
  }
  build_seconds_ = seconds_since(t0);
}

bool HeadingField::cell(double x, double y, int& ix, int& iy) const noexcept {
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  const double fx = std::floor((x - origin_.x()) / r_);
  const double fy = std::floor((y - origin_.y()) / r_);
  if (fx < 0.0 || fy < 0.0 || fx >= nx_ || fy >= ny_) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

bool HeadingField::free(int ix, int iy, int k) const noexcept {
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_ || k < 0 || k >= options_.headings) return false;
  const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
  return floor_[c] != 0 && ((blocked_[c] >> (2 * k)) & 1U) == 0;
}

double HeadingField::node(int ix, int iy, int k) const noexcept {
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_ || k < 0 || k >= options_.headings) return kUnreached;
  return static_cast<double>(dist_[index(ix, iy, k)]);
}

bool HeadingField::covers(const Eigen::Vector3d& p) const noexcept {
  int ix = 0;
  int iy = 0;
  if (!cell(p.x(), p.y(), ix, iy)) return false;
  return p.z() >= floor_z_ - options_.voxel && p.z() <= floor_z_ + options_.step_height;
}

double HeadingField::at(double x, double y, double yaw) const noexcept {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return kUnreached;
  const int h = options_.headings;
  const double u = (x - origin_.x()) / r_ - 0.5;
  const double w = (y - origin_.y()) / r_ - 0.5;
  const double t = (yaw - kFullTurn * std::floor(yaw / kFullTurn)) / (kFullTurn / h);  // in [0, h]
  const double fu = std::floor(u);
  const double fw = std::floor(w);
  const double ft = std::floor(t);
  if (fu < -1.0 || fw < -1.0 || fu > nx_ || fw > ny_) return kUnreached;
  const int iu = static_cast<int>(fu);
  const int iw = static_cast<int>(fw);
  const int it = static_cast<int>(ft);
  const double au = u - fu;
  const double aw = w - fw;
  const double at = t - ft;
  double sum = 0.0;
  bool all = true;
  double best = kUnreached;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1;
    const int dy = (c >> 1) & 1;
    const int dk = (c >> 2) & 1;
    const double d = node(iu + dx, iw + dy, (it + dk) % h);
    const double weight = (dx != 0 ? au : 1.0 - au) * (dy != 0 ? aw : 1.0 - aw) * (dk != 0 ? at : 1.0 - at);
    if (!(d < kUnreached)) {
      all = false;
      continue;
    }
    sum += weight * d;
    const double off = r_ * std::hypot(dx - au, dy - aw);
    const double turn = (kFullTurn / h) * std::abs(dk - at);
    best = std::min(best, d + options_.forward * off + options_.turn * turn);
  }
  if (all) return sum;
  if (best < kUnreached) return best;
  // A pose the field shows blocked at both headings about it (its footprints are conservative): the cheapest turn
  // to a free heading, from the nearest cell or one around it.
  const int cx = static_cast<int>(std::lround(u));
  const int cy = static_cast<int>(std::lround(w));
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const double off = r_ * std::hypot(cx + dx - u, cy + dy - w);
      for (int k = 0; k < h; ++k) {
        const double d = node(cx + dx, cy + dy, k);
        if (!(d < kUnreached)) continue;
        const double turn = std::abs(wrap_heading(kFullTurn * k / h - yaw));
        best = std::min(best, d + options_.forward * off + options_.turn * turn);
      }
    }
  }
  return best;
}

std::size_t HeadingField::free_count() const noexcept {
  std::size_t n = 0;
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix)
      for (int k = 0; k < options_.headings; ++k) n += free(ix, iy, k) ? 1U : 0U;
  return n;
}

std::size_t HeadingField::reachable_count() const noexcept {
  return static_cast<std::size_t>(std::count_if(dist_.begin(), dist_.end(), [](float d) { return std::isfinite(d); }));
}

std::size_t HeadingField::memory_bytes() const noexcept {
  return dist_.size() * sizeof(float) + blocked_.size() * sizeof(std::uint64_t) + floor_.size();
}

}  // namespace mrmha::heuristics
