#include "mrmha/macro/snap.h"

#include <limits>
#include <stdexcept>
#include <utility>

#include "eigen_index.h"

namespace mrmha::macro {

using detail::idx;

SnapActions::SnapActions(const fullbody::Tunnel& tunnel, const MacroActionSet& set, SnapParams params)
    : dofs_(set.legs().dofs()), params_(std::move(params)) {
  const LegKinematics& legs = set.legs();
  for (std::size_t i = 0; i < tunnel.steps(); ++i) {
    Step step;
    const StepGuide g = set.guide(tunnel, i);
    if (g.generated) {
      const footstep::Foot stance = footstep::other(tunnel.moving[i]);
      const Eigen::Isometry3d hold = tunnel.stances[i].foot(stance).transform();
      for (Eigen::Index k = 0; k < g.frames.rows(); ++k) {
        Eigen::VectorXd l = g.frames.row(k).head(idx(kLegJoints)).transpose();
        step.bases.push_back(hold * legs.sole_in_root(stance, l).inverse());
        step.legs.push_back(std::move(l));
      }
    }
    steps_.push_back(std::move(step));
  }
}

std::size_t SnapActions::nearest_frame(std::size_t step, const robot::Configuration& q) const {
  const Step& st = steps_.at(step);
  Eigen::VectorXd l(idx(kLegJoints));
  for (std::size_t j = 0; j < kLegJoints; ++j) l[idx(j)] = q.joints[idx(dofs_[j])];
  std::size_t near = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < st.legs.size(); ++k) {
    const double d = (st.legs[k] - l).squaredNorm();
    if (d < best) {
      best = d;
      near = k;
    }
  }
  return near;
}

robot::Configuration SnapActions::trajectory_state(std::size_t step, std::size_t k,
                                                   const robot::Configuration& q) const {
  const Step& st = steps_.at(step);
  robot::Configuration out = q;
  for (std::size_t j = 0; j < kLegJoints; ++j) out.joints[idx(dofs_[j])] = st.legs.at(k)[idx(j)];
  out.base = st.bases.at(k);
  return out;
}

bool SnapActions::target(std::size_t stance, bool swinging, const robot::Configuration& q,
                         const fullbody::StateFeatures& /*f*/, std::size_t k, robot::Configuration& out) const {
  if (!swinging || stance >= steps_.size() || k >= params_.offsets.size()) return false;
  const Step& st = steps_[stance];
  if (st.legs.empty()) return false;
  const std::size_t frame = nearest_frame(stance, q) + params_.offsets[k];
  if (frame >= st.legs.size()) return false;
  out = trajectory_state(stance, frame, q);
  return true;
}

fullbody::ExtraCandidatesFactory snap_actions(std::shared_ptr<const MacroActionSet> set, SnapParams params) {
  if (!set) throw std::invalid_argument("macro: snap_actions needs a macro-action set");
  return [set = std::move(set), params = std::move(params)](
             const fullbody::FullBodyGraph& /*graph*/,
             const fullbody::Tunnel& tunnel) -> std::shared_ptr<const fullbody::ExtraCandidates> {
    return std::make_shared<const SnapActions>(tunnel, *set, params);
  };
}

void add_macro_actions(fullbody::TrackRequest& request, const std::shared_ptr<const MacroActionSet>& set,
                       PursuitParams pursuit, SnapParams snap) {
  request.extra_heuristics.push_back(pursuit_heuristic(set, pursuit));
  request.extra_candidates.push_back(snap_actions(set, std::move(snap)));
}

}  // namespace mrmha::macro
