#pragma once
// Snap actions (thesis 3.5.2, E-graph style; docs/macro_actions.md, "In the tracking search"): extra successor
// candidates of the full-body tracking search (fullbody::ExtraCandidates) to the states of the macro-action
// trajectory of the state's step, applied at the nominal pose: the same macro-actions the pursuit heuristic
// follows (MacroActionSet::guide). Trajectory state k of step i, seen from a state with configuration q, is q
// with the 12 leg joints of frame k and the base where the stance leg puts it with the stance sole at its
// foothold (LegKinematics::configuration's rule; the arms, torso and neck keep q's joints). The candidates of
// a swinging state at stance i are the trajectory states k* + o for o in SnapParams::offsets, k* the frame
// nearest q in the 12 leg joints: from a search state a snap onto the trajectory ahead of where it is nearest
// (o = 0 would snap onto the nearest frame itself), from a trajectory state the states after it.
// FullBodyGraph makes each a held motion (the stance foot by IK at waypoints 0.02 m apart; FullBodyGraph::
// extra_motion) and checks every edge of it exactly like every other edge (joint limits, every interpolated
// configuration in the search's collision mode, stability, contacts, swing clearance, the tunnel), its cost
// the sum of those edges' costs.
// Only swinging states have them: in double support the moving foot is in contact, which the frames do not
// keep exactly; breaking and making contacts stays with the primitives (contact_cost each), so the full-body
// anchor stays consistent and the bound is the search's w1 x w2. A step whose macro-action is infeasible has
// none. Threads: immutable after construction; target() is const and thread-safe.

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/macro/pursuit.h"

namespace mrmha::macro {

struct SnapParams {
  /// Frames past the nearest one (0: the nearest itself). Each is one candidate of every swinging state.
  /// Measured (docs/macro_actions.md, with snaps along one straight interpolation): 0, 1, 2, 4, 8, 16 gave the
  /// same expansions or a few fewer and up to 1.7 times the time per expansion on the thesis's flight.
  std::vector<std::size_t> offsets = {1, 2, 4, 8};
};

class SnapActions final : public fullbody::ExtraCandidates {
 public:
  /// The trajectories of every step of `tunnel` (MacroActionSet::guide: generated once per step shape).
  SnapActions(const fullbody::Tunnel& tunnel, const MacroActionSet& set, SnapParams params = {});
  [[nodiscard]] std::size_t count(bool swinging) const override { return swinging ? params_.offsets.size() : 0; }
  [[nodiscard]] bool target(std::size_t stance, bool swinging, const robot::Configuration& q,
                            const fullbody::StateFeatures& f, std::size_t k, robot::Configuration& out) const override;
  /// Frames of step i's trajectory (0: its macro-action is infeasible, no snap actions).
  [[nodiscard]] std::size_t frames(std::size_t step) const { return steps_.at(step).legs.size(); }
  /// Trajectory state k of step i seen from q (see above).
  [[nodiscard]] robot::Configuration trajectory_state(std::size_t step, std::size_t k,
                                                      const robot::Configuration& q) const;
  /// The frame of step i nearest q in the 12 leg joints.
  [[nodiscard]] std::size_t nearest_frame(std::size_t step, const robot::Configuration& q) const;

 private:
  struct Step {
    std::vector<Eigen::VectorXd> legs;     // per frame: the 12 leg joints
    std::vector<Eigen::Isometry3d> bases;  // per frame: the base with the stance sole at its foothold
  };
  std::vector<Step> steps_;
  std::array<std::size_t, kLegJoints> dofs_{};
  SnapParams params_;
};

/// The factory of TrackRequest::extra_candidates for `set` (shared: it must outlive every search).
[[nodiscard]] fullbody::ExtraCandidatesFactory snap_actions(std::shared_ptr<const MacroActionSet> set,
                                                            SnapParams params = {});

/// The macro-actions in a tracking request: the pure-pursuit heuristic (one more queue) and the snap actions
/// (`mrmha track --macro-actions`, `mrmha plan --macro-actions`, `mrmha macro track`).
void add_macro_actions(fullbody::TrackRequest& request, const std::shared_ptr<const MacroActionSet>& set,
                       PursuitParams pursuit = {}, SnapParams snap = {});

}  // namespace mrmha::macro
