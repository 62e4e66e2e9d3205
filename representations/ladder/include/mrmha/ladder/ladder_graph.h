#pragma once
// LadderGraph: the ladder representation of thesis 2.5.3 as a search graph
// over the contact lattice of one ladder (LadderSpace).
// State: the (rung, slot) contact of each of the four limbs (types.h); any limb
// may move next (docs/ladder.md, "Gait"), so every configuration of contacts
// has exactly one id. Candidate k (0 .. 4 moves_per_limb() - 1) moves limb k /
// moves_per_limb() by (k % moves_per_limb()) / 3 - max_rung_step rungs to slot
// (k % 3) - 1; it is an edge when LadderSpace::check_move() accepts it. Cost:
// move_cost + the moving contact's 3D travel. Every move is executable by the
// ladder controller (LadderMove::executable).
// Threads: successors()/evaluate_candidate() may run on several threads, each
// with its own context (make_context(): a LadderCheckContext); states are
// registered in a ConcurrentStateRegistry (ids dense, thread-safe).

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrmha/engine/lazy_graph.h"
#include "mrmha/engine/problem.h"
#include "mrmha/ladder/ladder_space.h"
#include "mrmha/ladder/types.h"

namespace mrmha::ladder {

/// One move of a plan, for execution.
struct LadderMove {
  Limb limb = Limb::LeftLeg;
  Contact from;
  Contact to;
  ContactPose from_pose;
  ContactPose to_pose;
  double cost = 0.0;
  bool executable = true;  // by the ladder controller: always (see the header comment)
};

/// A goal region: each limb's rung within [min_rung, max_rung].
struct LadderGoal {
  std::array<int, robot::kLimbCount> min_rung{1, 1, 1, 1};
  std::array<int, robot::kLimbCount> max_rung{1000, 1000, 1000, 1000};

  /// Both hands on the top `count` rungs of a ladder of `rungs` rungs (feet anywhere).
  [[nodiscard]] static LadderGoal hands_on_top(int rungs, int count = 2);
  [[nodiscard]] bool contains(const LadderState& s) const;
  [[nodiscard]] std::string describe() const;
};

/// A ladder state as the registry keeps it: rung and slot per limb.
using PackedLadderState = std::array<std::int16_t, 2 * robot::kLimbCount>;
struct PackedLadderStateHash {
  std::size_t operator()(const PackedLadderState& p) const noexcept;
};

class LadderGraph final : public LazyGraph<PackedLadderState, PackedLadderStateHash> {
 public:
  /// Builds the LadderSpace of ladder `ladder` of `world`; `world` and `robot` must outlive the graph.
  LadderGraph(const world::World& world, std::string_view ladder, const robot::Robot& robot, LadderParams params = {});
  LadderGraph(const world::World&&, std::string_view, const robot::Robot&, LadderParams = {}) = delete;  // would dangle
  ~LadderGraph() override;

  struct AddResult {
    LadderCheck check = LadderCheck::Ok;
    StateId id;           // valid when ok()
    std::string message;  // why not, "" when ok()
    [[nodiscard]] bool ok() const noexcept { return check == LadderCheck::Ok; }
  };
  /// Registers a state (a start configuration) after check_state().
  [[nodiscard]] AddResult add_state(const LadderState& s);

  [[nodiscard]] LadderState state(StateId s) const;
  /// Forgets every registered state (their ids become invalid). Not during a search.

  /// Moves per limb: (2 max_rung_step + 1) rung changes x 3 slots (one of them the no-op).
  [[nodiscard]] std::size_t moves_per_limb() const noexcept { return moves_per_limb_; }
  /// The state candidate k leads to from `s`, unchecked (nullopt: k out of range).
  [[nodiscard]] std::optional<LadderState> candidate_state(const LadderState& s, std::size_t k) const;
  /// The moves along a path of states (consecutive ids of a search result).
  [[nodiscard]] std::vector<LadderMove> moves(const std::vector<StateId>& path) const;

  // Graph
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] double min_edge_cost() const override { return space_.params().move_cost; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const LadderSpace& space() const noexcept { return space_; }
  /// The check context inside a GraphContext made by make_context().
  [[nodiscard]] static LadderCheckContext& check_context(GraphContext& ctx);

 private:
  [[nodiscard]] StateId intern_state(const LadderState& s) const;  // registers it (thread-safe, logically const)

  LadderSpace space_;
  std::size_t moves_per_limb_ = 0;
};

/// The goal test of a LadderGoal on a graph's states (mrmha::Goal, thread-safe).
class LadderStateGoal final : public Goal {
 public:
  LadderStateGoal(const LadderGraph& graph, LadderGoal goal) : graph_(graph), goal_(goal) {}
  [[nodiscard]] bool contains(StateId s) const override { return goal_.contains(graph_.state(s)); }
  [[nodiscard]] std::string describe() const override { return goal_.describe(); }
  [[nodiscard]] const LadderGoal& goal() const noexcept { return goal_; }

 private:
  const LadderGraph& graph_;
  LadderGoal goal_;
};

}  // namespace mrmha::ladder
