#include "mrmha/heuristics/misleading.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mrmha/heuristics/distance.h"

namespace mrmha::heuristics {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, and the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform-enough in [0, n) for n > 0 (the modulo bias is irrelevant here).
  std::size_t below(std::size_t n) noexcept { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

}  // namespace

MisleadingHeuristic::MisleadingHeuristic(const Projection2D& projection, const OccupancyGrid2D& grid, Cell2 goal,
                                         MisleadingOptions options)
    : project_(projection), goal_(goal), options_(options), width_(grid.width()), height_(grid.height()) {
  if (options_.wells < 0) throw std::invalid_argument("MisleadingHeuristic: negative number of wells");
  if (!std::isfinite(options_.depth_fraction) || options_.depth_fraction < 0.0) {
    throw std::invalid_argument("MisleadingHeuristic: depth_fraction must be finite and >= 0");
  }
  if (!std::isfinite(options_.scale) || options_.scale < 0.0) {
    throw std::invalid_argument("MisleadingHeuristic: scale must be finite and >= 0");
  }
  if (!std::isfinite(options_.radius)) throw std::invalid_argument("MisleadingHeuristic: radius must be finite");
  radius_ =
      options_.radius > 0.0 ? options_.radius : std::max(4.0, static_cast<double>(std::min(width_, height_)) / 8.0);

  // Candidate cells for the wells.
  std::vector<std::size_t> candidates;
  double max_dist = 0.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (grid.passable_at(i)) max_dist = std::max(max_dist, octile_distance(grid.cell(i), goal_));
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!grid.passable_at(i)) continue;
    if (options_.placement == WellPlacement::FarFromGoal && octile_distance(grid.cell(i), goal_) < 0.5 * max_dist) {
      continue;
    }
    candidates.push_back(i);
  }
  // Draw without replacement (partial Fisher-Yates).
  SplitMix64 rng(options_.seed);
  const std::size_t n_wells = std::min(candidates.size(), static_cast<std::size_t>(options_.wells));
  for (std::size_t k = 0; k < n_wells; ++k) {
    const std::size_t j = k + rng.below(candidates.size() - k);
    std::swap(candidates[k], candidates[j]);
    wells_.push_back(grid.cell(candidates[k]));
  }

  // Tabulate.
  table_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) table_[i] = options_.scale * octile_distance(grid.cell(i), goal_);
  const auto r = static_cast<std::int32_t>(std::ceil(radius_));
  for (const Cell2& well : wells_) {
    const double depth = options_.depth_fraction * options_.scale * octile_distance(well, goal_);
    for (std::int32_t y = std::max(0, well.y - r); y <= std::min(height_ - 1, well.y + r); ++y) {
      for (std::int32_t x = std::max(0, well.x - r); x <= std::min(width_ - 1, well.x + r); ++x) {
        const double d = euclidean_distance(Cell2{x, y}, well);
        if (d < radius_) table_[grid.index(x, y)] -= depth * (1.0 - d / radius_);
      }
    }
  }
  for (double& h : table_) h = std::max(0.0, h);
  if (grid.in_bounds(goal_)) table_[grid.index(goal_)] = 0.0;

  direct_ = project_.dense_width() > 0 && project_.dense_width() == width_;
}

double MisleadingHeuristic::value_at(Cell2 c) const noexcept {
  if (c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_) {
    return table_[static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x)];
  }
  return options_.scale * octile_distance(c, goal_);
}

std::string MisleadingHeuristic::name() const {
  std::ostringstream os;
  os << "misleading(wells=" << wells_.size() << ",seed=" << options_.seed;
  if (options_.scale != 1.0) os << ",scale=" << options_.scale;
  os << ")";
  return os.str();
}

}  // namespace mrmha::heuristics
