#pragma once
// Macro-actions in the tracking search, as a heuristic (thesis 3.5.1; docs/macro_actions.md, "In the tracking
// search"): for each step of a tunnel, a macro-action is generated for that step's length, width and height
// (the moving foot's next foothold in the stance foothold's frame) and applied at the nominal pose: the stance
// sole at its foothold, the base where the stance leg puts it (LegKinematics::configuration). Its swing sole's
// path (corrected linearly so that it starts at the moving foot's foothold) and its COM path guide a pure-
// pursuit heuristic, inadmissible like the other five of the list:
//   h(s) = event_weight E(s) + term_weight (|x - p| + len(p, e)),
// x the swinging sole (swinging) or the COM (double support before the step), p the path's point `lookahead`
// frames past the point nearest x, e the path's end, len the path length from p to e. At the last stance
// (no step left) h = event_weight E(s) + term_weight |COM_xy - the last stance's midpoint|. A step whose
// macro-action is infeasible is guided by the straight line from its old foothold to its new one.
// The anchor and the bound are the tracking search's own (the heuristic is one more inadmissible queue).
// Threads: MacroActionSet::guide() is thread-safe (a mutex around its cache); PursuitHeuristic::evaluate() is
// const over tables built in its constructor.

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "mrmha/engine/heuristic.h"
#include "mrmha/fullbody/fullbody_graph.h"
#include "mrmha/fullbody/tracker.h"
#include "mrmha/fullbody/tunnel.h"
#include "mrmha/macro/generate.h"
#include "mrmha/macro/leg_kinematics.h"
#include "mrmha/macro/model.h"

namespace mrmha::macro {

/// One step's macro-action applied at its stance foothold, in the world.
struct StepGuide {
  bool generated = false;  // false: the straight line (message says why)
  std::string message;
  std::vector<Eigen::Vector3d> sole;  // the swinging sole, per frame
  std::vector<Eigen::Vector3d> com;   // the COM (the model's COM channel), per frame
  Eigen::MatrixXd frames;             // the macro-action (F x 15: 12 leg joints, COM), generated only
  double seconds = 0.0;               // generation time
};

/// The macro-actions of both feet (one model each) and the generation cache.
class MacroActionSet {
 public:
  /// Throws std::invalid_argument unless `left` and `right` are models of those feet. Keeps a copy of `legs`
  /// (its robot must outlive the set).
  MacroActionSet(BilinearModel left, BilinearModel right, const LegKinematics& legs, MacroRequest defaults = {});
  [[nodiscard]] const BilinearModel& model(footstep::Foot f) const {
    return f == footstep::Foot::Left ? left_ : right_;
  }
  [[nodiscard]] const LegKinematics& legs() const noexcept { return legs_; }
  /// Step i of `tunnel` (i < steps()): generated once per (foot, length, width, height) in millimetres.
  [[nodiscard]] StepGuide guide(const fullbody::Tunnel& tunnel, std::size_t step) const;
  /// How many macro-actions were generated (cache misses) and their total time.
  [[nodiscard]] std::size_t generated() const;
  [[nodiscard]] double generation_seconds() const;

 private:
  BilinearModel left_;
  BilinearModel right_;
  LegKinematics legs_;
  MacroRequest defaults_;
  mutable std::mutex mutex_;
  mutable std::map<std::tuple<int, long, long, long>, MacroResult> cache_;
  mutable double seconds_ = 0.0;
};

struct PursuitParams {
  double event_weight = 2.0;  // as FullBodyHeuristicParams
  double term_weight = 4.0;
  std::size_t lookahead = 5;  // frames
};

class PursuitHeuristic final : public Heuristic {
 public:
  PursuitHeuristic(const fullbody::FullBodyGraph& graph, const fullbody::Tunnel& tunnel, const MacroActionSet& set,
                   PursuitParams params = {});
  [[nodiscard]] double evaluate(StateId s) const override;
  [[nodiscard]] double value(std::size_t stance, bool swinging, const fullbody::StateFeatures& f) const;
  [[nodiscard]] bool admissible() const override { return false; }
  [[nodiscard]] bool consistent() const override { return false; }
  [[nodiscard]] std::string name() const override { return "macro_pursuit"; }
  [[nodiscard]] const std::vector<StepGuide>& guides() const noexcept { return guides_; }

 private:
  const fullbody::FullBodyGraph& graph_;
  const fullbody::Tunnel& tunnel_;
  PursuitParams params_;
  std::vector<StepGuide> guides_;               // per step
  std::vector<std::vector<double>> sole_tail_;  // per step, per frame: path length to the end
  std::vector<std::vector<double>> com_tail_;
};

/// The factory of TrackRequest::extra_heuristics for `set` (shared: it must outlive every search).
[[nodiscard]] fullbody::ExtraHeuristicFactory pursuit_heuristic(std::shared_ptr<const MacroActionSet> set,
                                                                PursuitParams params = {});

}  // namespace mrmha::macro
