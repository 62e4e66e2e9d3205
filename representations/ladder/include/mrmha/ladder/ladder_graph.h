#pragma once
// LadderGraph: the ladder representation of thesis 2.5.3 as a search graph
// over the contact lattice of one ladder (LadderSpace).
//
// State: the (rung, slot) contact of each of the four limbs (types.h). Any
// limb may move next (free order, docs/ladder.md "Gait"), so a state holds no
// "next limb" and every configuration of contacts has exactly one id.
//
// Successors: candidate k (0 .. 4 * moves_per_limb() - 1) moves limb k /
// moves_per_limb() (left leg, right leg, left arm, right arm) by drung =
// (k % moves_per_limb()) / 3 - max_rung_step rungs to slot (k % 3) - 1, the
// other three limbs keeping their contacts; it is an edge when
// LadderSpace::check_move() accepts it (the no-op candidate never is). Cost:
// LadderParams::move_cost + the 3D travel of the moving contact. Every move is
// executable by the ladder controller (LadderMove::executable is always true:
// the tracking phase of thesis 2.5 runs the controller, no full-body search).
//
// Threads: successors()/evaluate_candidate() may run on several threads at
// once, each with its own context (make_context(): a LadderCheckContext, a
// world query context and a robot context).
// New states are registered under a std::shared_mutex (lookups shared,
// insertions exclusive); state() copies under the shared lock.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mrmha/engine/graph.h"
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
  std::array<int, humanoid::kLimbCount> min_rung{1, 1, 1, 1};
  std::array<int, humanoid::kLimbCount> max_rung{1000, 1000, 1000, 1000};

  /// Both hands on the top `count` rungs of a ladder of `rungs` rungs (feet anywhere).
  [[nodiscard]] static LadderGoal hands_on_top(int rungs, int count = 2);
  [[nodiscard]] bool contains(const LadderState& s) const;
  [[nodiscard]] std::string describe() const;
};

class LadderGraph final : public Graph {
 public:
  /// Builds the LadderSpace of ladder `ladder` of `scene`; `robot` must outlive the graph.
  LadderGraph(const world::Scene& scene, std::string_view ladder, const humanoid::Robot& robot,
              LadderParams params = {});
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
  [[nodiscard]] std::size_t state_count() const;
  /// Forgets every registered state (their ids become invalid). Not during a search.
  void clear_states();

  /// Moves per limb: (2 max_rung_step + 1) rung changes x 3 slots (one of them the no-op).
  [[nodiscard]] std::size_t moves_per_limb() const noexcept { return moves_per_limb_; }
  /// The state candidate k leads to from `s`, unchecked (nullopt: k out of range).
  [[nodiscard]] std::optional<LadderState> candidate_state(const LadderState& s, std::size_t k) const;
  /// The moves along a path of states (consecutive ids of a search result).
  [[nodiscard]] std::vector<LadderMove> moves(const std::vector<StateId>& path) const;

  // Graph
  void successors(StateId s, GraphContext& ctx, std::vector<Edge>& out) const override;
  [[nodiscard]] std::unique_ptr<GraphContext> make_context() const override;
  [[nodiscard]] std::size_t state_capacity() const override { return state_count(); }
  [[nodiscard]] bool is_valid_state(StateId s) const override;
  [[nodiscard]] double min_edge_cost() const override { return space_.params().move_cost; }
  [[nodiscard]] bool costly_edges() const override { return true; }
  [[nodiscard]] std::size_t candidate_count(StateId s) const override;
  [[nodiscard]] bool evaluate_candidate(StateId s, std::size_t k, GraphContext& ctx, Edge& out) const override;
  [[nodiscard]] std::string representation_name(RepresentationId r) const override;
  [[nodiscard]] std::string describe(StateId s) const override;

  [[nodiscard]] const LadderSpace& space() const noexcept { return space_; }
  /// The check context inside a GraphContext made by make_context().
  [[nodiscard]] static LadderCheckContext& check_context(GraphContext& ctx);

  using Packed = std::array<std::int16_t, 2 * humanoid::kLimbCount>;  // rung, slot per limb
  struct PackedHash {
    std::size_t operator()(const Packed& p) const noexcept;
  };

 private:
  [[nodiscard]] StateId intern(const LadderState& s) const;  // registers under the lock (logically const)

  LadderSpace space_;
  std::size_t moves_per_limb_ = 0;
  mutable std::shared_mutex registry_mutex_;
  mutable std::vector<Packed> states_;
  mutable std::unordered_map<Packed, std::uint32_t, PackedHash> index_;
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
