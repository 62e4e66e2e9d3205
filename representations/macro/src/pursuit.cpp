#include "mrmha/macro/pursuit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "eigen_index.h"

namespace mrmha::macro {

namespace pursuit_detail {

using detail::idx;

Eigen::Isometry3d frame_of(const footstep::FootPose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p.position();
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

std::vector<double> tails(const std::vector<Eigen::Vector3d>& path) {
  std::vector<double> t(path.size(), 0.0);
  for (std::size_t k = path.size(); k-- > 1;) t[k - 1] = t[k] + (path[k] - path[k - 1]).norm();
  return t;
}

/// |x - p| + len(p, e), p `lookahead` points past the point of `path` nearest x.
double pursue(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& tail, const Eigen::Vector3d& x,
              std::size_t lookahead) {
  std::size_t near = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double d = (path[k] - x).squaredNorm();
    if (d < best) {
      best = d;
      near = k;
    }
  }
  const std::size_t p = std::min(path.size() - 1, near + lookahead);
  return (x - path[p]).norm() + tail[p];
}

}  // namespace pursuit_detail

using detail::idx;

MacroActionSet::MacroActionSet(BilinearModel left, BilinearModel right, const LegKinematics& legs,
                               MacroRequest defaults)
    : left_(std::move(left)), right_(std::move(right)), legs_(legs), defaults_(std::move(defaults)) {
  if (left_.foot != footstep::Foot::Left || right_.foot != footstep::Foot::Right)
    throw std::invalid_argument("macro: the macro-action set needs a left and a right model");
}

StepGuide MacroActionSet::guide(const fullbody::Tunnel& tunnel, std::size_t step) const {
  using pursuit_detail::frame_of;
  const footstep::Foot moving = tunnel.moving.at(step);
  const footstep::Foot stance = footstep::other(moving);
  const Eigen::Isometry3d st = frame_of(tunnel.stances.at(step).foot(stance));
  const Eigen::Vector3d from = tunnel.stances.at(step).foot(moving).position();
  const Eigen::Vector3d to = tunnel.stances.at(step + 1).foot(moving).position();
  const Eigen::Vector3d end = st.inverse() * to;
  MacroRequest q = defaults_;
  q.length = end.x();
  q.width = end.y();
  q.height = end.z();
  const auto key = std::make_tuple(moving == footstep::Foot::Left ? 0 : 1, std::lround(end.x() * 1000.0),
                                   std::lround(end.y() * 1000.0), std::lround(end.z() * 1000.0));
  MacroResult r;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      it = cache_.emplace(key, generate_macro_action(model(moving), legs_, q)).first;
      seconds_ += it->second.seconds;
    }
    r = it->second;
  }
  StepGuide g;
  g.seconds = r.seconds;
  if (r.status != MacroStatus::Generated) {
    g.message = std::string(to_string(r.status)) + ": " + r.message;
    for (int k = 0; k <= 10; ++k) g.sole.emplace_back(from + (to - from) * (k / 10.0));
    g.com = {st.translation() + Eigen::Vector3d(0, 0, 0.9)};
    return g;
  }
  g.generated = true;
  g.frames = r.frames;
  const Eigen::Index n = r.frames.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd l = r.frames.row(k).head(idx(kLegJoints)).transpose();
    const Eigen::Vector3d sole = st * legs_.swing_in_stance(moving, l);
    g.sole.push_back(sole);
    g.com.push_back(st * Eigen::Vector3d(r.frames.row(k).tail(3).transpose()));
  }
  // The path starts at the moving foot's foothold: its start error faded out linearly (the end is exact).
  const Eigen::Vector3d offset = from - g.sole.front();
  for (Eigen::Index k = 0; k < n; ++k)
    g.sole[static_cast<std::size_t>(k)] += offset * (1.0 - static_cast<double>(k) / static_cast<double>(n - 1));
  return g;
}

std::size_t MacroActionSet::generated() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return cache_.size();
}

double MacroActionSet::generation_seconds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return seconds_;
}

PursuitHeuristic::PursuitHeuristic(const fullbody::FullBodyGraph& graph, const fullbody::Tunnel& tunnel,
                                   const MacroActionSet& set, PursuitParams params)
    : graph_(graph), tunnel_(tunnel), params_(params) {
  for (std::size_t i = 0; i < tunnel.steps(); ++i) {
    guides_.push_back(set.guide(tunnel, i));
    sole_tail_.push_back(pursuit_detail::tails(guides_.back().sole));
    com_tail_.push_back(pursuit_detail::tails(guides_.back().com));
  }
}

double PursuitHeuristic::value(std::size_t stance, bool swinging, const fullbody::StateFeatures& f) const {
  const double events = params_.event_weight * static_cast<double>(tunnel_.remaining_events(stance, swinging));
  if (stance >= tunnel_.steps()) {
    const Eigen::Vector3d mid = tunnel_.stances.at(stance).midpoint();
    return events + params_.term_weight * (f.com.head<2>() - mid.head<2>()).norm();
  }
  if (swinging) {
    const std::size_t foot = tunnel_.moving[stance] == footstep::Foot::Left ? 0 : 1;
    const Eigen::Vector3d sole = f.soles[foot].head<3>();
    return events + params_.term_weight *
                        pursuit_detail::pursue(guides_[stance].sole, sole_tail_[stance], sole, params_.lookahead);
  }
  return events +
         params_.term_weight * pursuit_detail::pursue(guides_[stance].com, com_tail_[stance], f.com, params_.lookahead);
}

double PursuitHeuristic::evaluate(StateId s) const {
  const fullbody::PackedBody p = graph_.lattice_point(s);
  return value(p.stance, p.swinging != 0, p.features);
}

fullbody::ExtraHeuristicFactory pursuit_heuristic(std::shared_ptr<const MacroActionSet> set, PursuitParams params) {
  return [set = std::move(set), params](const fullbody::FullBodyGraph& graph,
                                        const fullbody::Tunnel& tunnel) -> std::unique_ptr<Heuristic> {
    return std::make_unique<PursuitHeuristic>(graph, tunnel, *set, params);
  };
}

}  // namespace mrmha::macro
