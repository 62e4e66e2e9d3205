#pragma once
// The heuristics of the ladder representation (thesis 2.5.3: "sum of 3D grid
// search (Dijkstra) from goal to all four end-effectors") over a LadderGraph,
// for one LadderGoal.
//
// Goal contacts: make_ladder_goal_fields() enumerates every state of the goal
// region that LadderSpace::check_state() accepts (the limits, the torso box,
// the kinematic check) and collects, per limb l, the set G_l of contacts l
// has in one of them (and their contact points). It throws
// std::invalid_argument when the region holds no valid state.
//
//  anchor  (consistent, admissible):
//            h(s) = sum over limbs l of min over g in G_l of
//                   ( move_cost * moves(c_l, g) + |p(c_l) - p(g)| ),
//          c_l the limb's contact in s, p() its contact point (LadderSpace),
//          moves(c, g) = 0 when c == g, else max(1, ceil(|rung(c) - rung(g)| /
//          max_rung_step)): the fewest moves of one limb from c to g (a move
//          changes one limb's rung by at most max_rung_step, to any slot).
//          Proof of consistency: an edge s -> s' moves one limb j from c to c'
//          (c != c') at cost move_cost + |p(c) - p(c')|; moves() is the
//          shortest-path metric of the single-limb move graph, so moves(c, g)
//          <= 1 + moves(c', g), and |p(c) - p(g)| <= |p(c) - p(c')| + |p(c') -
//          p(g)|. Taking g the minimiser of j's term at c', j's term at c is at
//          most cost(s, s') + j's term at c'; the other limbs' terms do not
//          change. So h(s) <= c(s, s') + h(s'). In a valid goal state every
//          c_l is in G_l (G_l was collected from all of them), so h = 0 there:
//          consistent, hence admissible. Never infinite.
//  dijkstra (inadmissible): h(s) = sum over limbs l of D_l(p(c_l)), D_l a
//          FreeSpaceField seeded at the points of G_l: the length of a path
//          through free space (around the rungs, rails and the rest of the
//          scene) from the contact to the nearest goal contact of that limb.
//
// FreeSpaceField: a 3D grid Dijkstra over the free voxels of
// world::make_voxel_grid(scene, resolution, region) (26-connected, edge cost
// = the distance of the voxel centres; region: the ladder's solids and the
// goal contacts grown by `margin`). Seeds: the free voxels within 2 voxels (in
// x, y and z) of each seed point, at their distance to it (a contact point
// lies on or in a rung, whose voxels are occupied). at(p) = the least D(n) +
// |p - c(n)| over the free voxels n within 2 voxels of p's voxel; +inf
// outside the region or when none is reached.
//
// Thread safety: all immutable after construction; evaluate() and at() may
// be called from any number of threads (LadderGraph::state() takes its
// shared lock).

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/heuristic.h"
#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

struct FreeSpaceFieldOptions {
  double resolution = 0.05;  // voxel edge, metres
  double margin = 1.0;       // the region beyond the ladder's solids and the goal contacts, metres
};

class FreeSpaceField {
 public:
  /// Voxelises `scene` over `region` and runs Dijkstra from `seeds`. Throws
  /// std::invalid_argument for invalid options, a non-finite seed, an empty
  /// seed list, or seeds none of which has a free voxel within 2 voxels.
  FreeSpaceField(const world::Scene& scene, const Eigen::AlignedBox3d& region,
                 const std::vector<Eigen::Vector3d>& seeds, const FreeSpaceFieldOptions& options = {});

  [[nodiscard]] double at(const Eigen::Vector3d& p) const noexcept;
  [[nodiscard]] std::size_t node_count() const noexcept { return nodes_; }
  [[nodiscard]] std::size_t reachable_count() const noexcept;
  [[nodiscard]] double build_seconds() const noexcept { return build_seconds_; }
  [[nodiscard]] const FreeSpaceFieldOptions& options() const noexcept { return options_; }

 private:
  FreeSpaceFieldOptions options_;
  Eigen::Vector3d origin_;
  std::array<int, 3> dims_{};
  std::vector<double> dist_;  // per voxel; +inf for occupied or unreached
  std::size_t nodes_ = 0;
  double build_seconds_ = 0.0;
};

struct LadderGoalFields {
  LadderGoal goal;
  std::size_t goal_states = 0;                                              // valid states of the goal region
  std::array<std::vector<Contact>, humanoid::kLimbCount> contacts{};        // G_l
  std::array<std::vector<Eigen::Vector3d>, humanoid::kLimbCount> points{};  // p(G_l)
  std::array<std::unique_ptr<FreeSpaceField>, humanoid::kLimbCount> fields{};
};

/// See the header comment. Enumerates the goal region's states (pruned by the
/// partner, hand-above-foot and spread limits before the costlier checks).
[[nodiscard]] LadderGoalFields make_ladder_goal_fields(const LadderGraph& graph, const LadderGoal& goal,
                                                       const FreeSpaceFieldOptions& options = {});

enum class LadderHeuristicKind { Anchor, Dijkstra };

class LadderHeuristic final : public Heuristic {
 public:
  LadderHeuristic(const LadderGraph& graph, const LadderGoalFields& fields, LadderHeuristicKind kind);
  [[nodiscard]] double evaluate(StateId s) const override;
  [[nodiscard]] double evaluate(const LadderState& s) const;
  [[nodiscard]] bool admissible() const override { return kind_ == LadderHeuristicKind::Anchor; }
  [[nodiscard]] bool consistent() const override { return kind_ == LadderHeuristicKind::Anchor; }
  [[nodiscard]] std::string name() const override;

 private:
  const LadderGraph& graph_;
  const LadderGoalFields& fields_;
  LadderHeuristicKind kind_;
};

}  // namespace mrmha::ladder
