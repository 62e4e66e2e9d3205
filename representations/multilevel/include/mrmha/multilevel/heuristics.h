#pragma once
// Heuristics over a MultiLevelGraph, for one goal.
//
// Consistent anchors (over all representations):
//  * Euclidean3D    k * |position(s) - position(goal)| with k the graph's
//                   cost_per_distance() (times 1 - 1e-9, so that consistency
//                   holds exactly in floating point). Cheap and weak: the
//                   anchor the tests use, so that search effort matters.
//  * RelaxedDistance  the exact cost-to-go in the relaxed scene where every
//                   level is free of walls: octile distance on a level, plus
//                   the true cost of the staircases and ladders (a Dijkstra
//                   over their end cells). Consistent and admissible.
//  * ExactDistance  the true cost-to-go h*, a backward Dijkstra from the goal
//                   over the reversed edges of the whole graph.
//
// Inadmissible heuristics, per representation (thesis Fig. 2.5: each
// representation has its own list):
//  * walk, RouteHeuristic(connector c), "distance through c": on the level
//    where c is entered (the end of c farther from the goal in the relaxed
//    scene), the octile distance to that end + the cost of c + the relaxed
//    distance from the other end to the goal; on every other level the relaxed
//    distance. One per staircase and per ladder.
//  * stairs, StairProgress: the remaining cost along the staircase to its exit
//    end + the relaxed distance from there.
//  * ladder, LadderProgress: the remaining rungs (and dismount or mount) to its
//    exit end + the relaxed distance from there.
// Walls are invisible to all of them: a ladder whose top lies in a walled-off
// pocket of the goal level looks as good as the real route
// (scenes/local_minimum.txt is built on that).
//
// All values are tabulated per state in the constructor; evaluate() is one
// lookup, const and thread-safe. +infinity for states of other graphs.

#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mrmha/engine/heuristic.h"
#include "mrmha/engine/heuristic_lists.h"
#include "mrmha/multilevel/multilevel_graph.h"

namespace mrmha::multilevel {

/// A heuristic given by a value per state.
class TabulatedHeuristic : public Heuristic {
 public:
  [[nodiscard]] double evaluate(StateId s) const final {
    return s.value() < values_.size() ? values_[s.value()] : std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] bool admissible() const final { return admissible_; }
  [[nodiscard]] bool consistent() const final { return consistent_; }
  [[nodiscard]] std::string name() const final { return name_; }
  [[nodiscard]] const std::vector<double>& values() const noexcept { return values_; }

 protected:
  TabulatedHeuristic(std::string name, bool admissible, bool consistent)
      : name_(std::move(name)), admissible_(admissible), consistent_(consistent) {}
  void set_name(std::string name) { name_ = std::move(name); }
  std::vector<double> values_;  // [StateId]

 private:
  std::string name_;
  bool admissible_;
  bool consistent_;
};

class Euclidean3D final : public TabulatedHeuristic {
 public:
  Euclidean3D(const MultiLevelGraph& graph, StateId goal);
};

class ExactDistance final : public TabulatedHeuristic {
 public:
  /// Cost-to-go to the nearest of `goals` (invalid ids are ignored);
  /// +infinity where no goal can be reached.
  ExactDistance(const MultiLevelGraph& graph, std::span<const StateId> goals);
  ExactDistance(const MultiLevelGraph& graph, StateId goal)
      : ExactDistance(graph, std::span<const StateId>(&goal, 1)) {}
};

/// The relaxed scene: octile distances on wall-free levels, true costs through
/// staircases and ladders. `goal` must be a walk state (else
/// std::invalid_argument).
class RelaxedScene {
 public:
  RelaxedScene(const MultiLevelGraph& graph, StateId goal);

  /// A staircase or ladder, seen from the relaxed scene.
  struct Connector {
    RepresentationId rep = kStairs;
    std::size_t index = 0;  // into scene().stairs or scene().ladders
    LevelCell a;
    LevelCell b;
    double cost = 0.0;  // walk(a) -> ... -> walk(b)
  };

  [[nodiscard]] const std::vector<Connector>& connectors() const noexcept { return connectors_; }
  /// Relaxed cost-to-go of a walk cell.
  [[nodiscard]] double walk_value(std::size_t level, Cell2 cell) const;
  /// Relaxed cost-to-go of the end A / B cell of connector k.
  [[nodiscard]] double end_value(std::size_t k, bool end_b) const { return portal_value_.at(2 * k + (end_b ? 1 : 0)); }
  /// Whether connector k is entered at end B (end B is farther from the goal).
  [[nodiscard]] bool entered_at_b(std::size_t k) const { return end_value(k, true) > end_value(k, false); }
  [[nodiscard]] const MultiLevelGraph& graph() const noexcept { return graph_; }
  [[nodiscard]] StateId goal() const noexcept { return goal_; }
  /// Index into connectors() of staircase i / ladder i.
  [[nodiscard]] std::size_t stairs_connector(std::size_t i) const noexcept { return i; }
  [[nodiscard]] std::size_t ladder_connector(std::size_t i) const noexcept { return graph_.scene().stairs.size() + i; }

 private:
  const MultiLevelGraph& graph_;
  StateId goal_;
  LevelCell goal_cell_;
  std::vector<Connector> connectors_;
  std::vector<double> portal_value_;  // [2k] end A, [2k + 1] end B of connector k
};

class RelaxedDistance final : public TabulatedHeuristic {
 public:
  explicit RelaxedDistance(const RelaxedScene& relaxed);
};

/// Walk: "distance through" connector `connector` of the relaxed scene.
class RouteHeuristic final : public TabulatedHeuristic {
 public:
  RouteHeuristic(const RelaxedScene& relaxed, std::size_t connector);
};

/// Stairs: remaining stair cost to the exit end + relaxed distance from there.
class StairProgress final : public TabulatedHeuristic {
 public:
  explicit StairProgress(const RelaxedScene& relaxed);
};

/// Ladder: remaining climb to the exit end + relaxed distance from there.
class LadderProgress final : public TabulatedHeuristic {
 public:
  explicit LadderProgress(const RelaxedScene& relaxed);
};

enum class AnchorKind { Euclidean3D, Relaxed, Exact };
[[nodiscard]] std::string_view to_string(AnchorKind a) noexcept;
/// "euclidean3d", "relaxed" or "exact"; throws std::invalid_argument otherwise.
[[nodiscard]] AnchorKind parse_anchor_kind(std::string_view s);

/// The heuristics of one goal, owned together, and the HeuristicLists of
/// MR-MHA* over them: walk = one RouteHeuristic per staircase and per ladder
/// (scene order, staircases first), stairs = [StairProgress] when the scene
/// has staircases, ladder = [LadderProgress] when it has ladders.
struct SceneHeuristics {
  std::unique_ptr<RelaxedScene> relaxed;
  std::unique_ptr<Heuristic> anchor;
  std::vector<std::unique_ptr<Heuristic>> walk;
  std::unique_ptr<Heuristic> stairs;  // null without staircases
  std::unique_ptr<Heuristic> ladder;  // null without ladders

  [[nodiscard]] HeuristicLists lists() const;
};

/// `goal` must be a walk state. Throws std::invalid_argument otherwise.
[[nodiscard]] SceneHeuristics make_scene_heuristics(const MultiLevelGraph& graph, StateId goal,
                                                    AnchorKind anchor = AnchorKind::Euclidean3D);

}  // namespace mrmha::multilevel
