#pragma once
// The heuristics of the ladder representation (thesis 2.5.3: "sum of 3D grid
// search (Dijkstra) from goal to all four end-effectors") over a LadderGraph,
// for one LadderGoal. make_ladder_goal_fields() collects, per limb, the contacts
// G_l it has in the goal region's valid states (std::invalid_argument when the
// region holds none).
//  anchor   (consistent, admissible, never infinite): the sum over limbs of the
//           least move_cost x (fewest moves to g) + |p(c_l) - p(g)| over g in G_l.
//  dijkstra (inadmissible): the sum over limbs of D_l(p(c_l)), D_l a
//           FreeSpaceField (a 3D grid Dijkstra through the free voxels around
//           the ladder) seeded at the points of G_l.
// Definitions and the proof of consistency: docs/ladder.md, "Heuristics".
// Threads: all immutable after construction; evaluate() and at() may be called
// from any number of threads (LadderGraph::state() takes its shared lock).

#include <array>
#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mrmha/engine/heuristic.h"
#include "mrmha/heuristics/distance_field.h"
#include "mrmha/ladder/ladder_graph.h"
#include "mrmha/world/scene.h"

namespace mrmha::ladder {

struct FreeSpaceFieldOptions {
  double resolution = 0.05;  // voxel edge, metres
  double margin = 1.0;       // the region beyond the ladder's solids and the goal contacts, metres
  /// heuristics::FieldTimeout past it (the goal states' enumeration and each field's build check it).
  std::chrono::steady_clock::time_point deadline = heuristics::kNoFieldDeadline;
  heuristics::FieldProgress progress;                           // reports of a long build
  double progress_seconds = heuristics::kFieldProgressSeconds;  // between two reports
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
  std::size_t goal_states = 0;                                           // valid states of the goal region
  std::array<std::vector<Contact>, robot::kLimbCount> contacts{};        // G_l
  std::array<std::vector<Eigen::Vector3d>, robot::kLimbCount> points{};  // p(G_l)
  std::array<std::unique_ptr<FreeSpaceField>, robot::kLimbCount> fields{};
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
