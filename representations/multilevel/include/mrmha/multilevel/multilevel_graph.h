#pragma once
// MultiLevelGraph: the search graph of a multi-level scene (thesis Fig. 2.4),
// with three representations:
//
//   0 "walk"   (level, x, y) on the walkable cells of every level; 8-connected
//              Moving AI moves (1 straight, sqrt(2) diagonal, no corner
//              cutting), see heuristics/occupancy_grid.h.
//   1 "stairs" (staircase, step index); moves to the neighbouring steps and,
//              from the first / last step, to the walkable end cell A / B, each
//              at stair_move * planar distance + stair_climb * |dz|.
//   2 "ladder" (ladder, rung index); rung i <-> i+1 at `rung`, foot cell <->
//              rung 0 at `mount`, highest rung <-> top cell at `dismount`.
//
// Every move is reversible at the same cost (the graph is symmetric); the
// transitions between representations (walk <-> stairs at the stair ends,
// walk <-> ladder at foot and top) cost what is stated above, all > 0.
//
// States are dense and fixed at construction: ids 0 .. walk_count-1 are the
// walk states, level by level, row-major within a level; then every step of
// every staircase in scene order; then every rung of every ladder. The
// adjacency is precomputed (compressed rows); successors() copies one row:
// const, thread-safe, allocation-free apart from the caller's vector growing.
// GraphContext is not used.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/engine/graph.h"
#include "mrmha/engine/state_id.h"
#include "mrmha/multilevel/scene.h"

namespace mrmha::multilevel {

inline constexpr RepresentationId kWalk = 0;
inline constexpr RepresentationId kStairs = 1;
inline constexpr RepresentationId kLadder = 2;

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

[[nodiscard]] double distance(const Vec3& a, const Vec3& b) noexcept;

/// What a StateId stands for.
struct StateInfo {
  RepresentationId rep = kWalk;
  std::uint32_t owner = 0;  // level (walk), staircase (stairs) or ladder (ladder) index
  std::uint32_t index = 0;  // walk: cell index y * width + x; stairs: step; ladder: rung
  Cell2 cell;               // planar cell (rungs: the foot cell)
  double z = 0.0;
};

/// SplitMix64: a tiny, seedable generator whose output is the same on every
/// platform (unlike std:: distributions), for sampling start/goal states.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }
  /// Uniform in [0, n). Precondition: n > 0.
  std::uint64_t below(std::uint64_t n) noexcept {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t v = next();
    while (v >= limit) v = next();
    return v % n;
  }

 private:
  std::uint64_t state_;
};

class MultiLevelGraph final : public Graph {
 public:
  /// Validates the scene (validate_scene: throws ParseError) and builds all
  /// states and edges.
  explicit MultiLevelGraph(Scene scene);

  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::size_t state_capacity() const override { return info_.size(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override { return s.valid() && s.value() < info_.size(); }
  [[nodiscard]] double min_edge_cost() const override { return min_edge_cost_; }
  [[nodiscard]] RepresentationId representation_of(StateId s) const override {
    return s.value() < info_.size() ? info_[s.value()].rep : kWalk;
  }
  [[nodiscard]] std::size_t representation_count() const override { return 3; }
  /// "walk", "stairs", "ladder".
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  /// "walk ground (3, 4)", "stairs main step 2/8 (5, 10) z=0.5", "ladder east rung 3/12 z=1.2".
  [[nodiscard]] std::string describe(StateId s) const override;

  /// The same successors as successors(), without the virtual call and the vector.
  template <class F>
  void for_each_successor(StateId s, F&& f) const {
    if (!is_valid_state(s)) return;
    for (std::uint32_t e = row_[s.value()]; e < row_[s.value() + 1]; ++e) f(edges_[e].to, edges_[e].cost);
  }
  [[nodiscard]] std::size_t edge_count() const noexcept { return edges_.size(); }

  [[nodiscard]] const Scene& scene() const noexcept { return scene_; }
  /// Precondition: is_valid_state(s).
  [[nodiscard]] const StateInfo& info(StateId s) const { return info_.at(s.value()); }
  [[nodiscard]] Vec3 position(StateId s) const;

  /// Lookups; StateId::invalid() when there is no such state (out of range,
  /// not walkable).
  [[nodiscard]] StateId walk_state(std::size_t level, Cell2 cell) const noexcept;
  [[nodiscard]] StateId walk_state(const LevelCell& c) const noexcept { return walk_state(c.level, c.cell); }
  [[nodiscard]] StateId stair_state(std::size_t stairs, std::size_t step) const noexcept;
  [[nodiscard]] StateId ladder_state(std::size_t ladder, std::size_t rung) const noexcept;
  /// The walk state of a named point; throws std::invalid_argument when the
  /// scene has no point of that name.
  [[nodiscard]] StateId point_state(std::string_view name) const;

  [[nodiscard]] std::size_t walk_state_count() const noexcept { return walk_count_; }
  /// Walk states of level l are the ids [level_begin(l), level_begin(l + 1)).
  [[nodiscard]] std::uint32_t level_begin(std::size_t l) const { return level_begin_.at(l); }
  /// The level with the greatest height (the first of them on ties).
  [[nodiscard]] std::size_t top_level() const noexcept;

  /// A uniformly random walk state of level `l` (or StateId::invalid() when
  /// the level has no walkable cell).
  [[nodiscard]] StateId sample_walk_state(SplitMix64& rng, std::size_t level) const;
  /// A uniformly random valid state of any representation.
  [[nodiscard]] StateId sample_state(SplitMix64& rng) const;

  /// The largest k such that k * |position(s) - position(s')| <= c(s, s') on
  /// every edge (edges of zero displacement ignored; 1 when there are no
  /// edges with displacement). Euclidean3D uses it.
  [[nodiscard]] double cost_per_distance() const noexcept { return cost_per_distance_; }

 private:
  void add_edge(std::vector<std::vector<Edge>>& adj, StateId a, StateId b, double cost);

  Scene scene_;
  std::vector<StateInfo> info_;
  std::vector<std::vector<std::uint32_t>> walk_index_;  // [level][cell] -> id, UINT32_MAX if not walkable
  std::vector<std::uint32_t> level_begin_;              // levels + 1 entries
  std::vector<std::uint32_t> stair_begin_;              // staircases + 1 entries
  std::vector<std::uint32_t> ladder_begin_;             // ladders + 1 entries
  std::size_t walk_count_ = 0;
  std::vector<std::uint32_t> row_;  // states + 1 entries
  std::vector<Edge> edges_;
  double min_edge_cost_ = 1.0;
  double cost_per_distance_ = 1.0;
};

}  // namespace mrmha::multilevel
