#include "mrmha/fullbody/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrmha::fullbody {

double substep_count(const robot::Configuration& a, const robot::Configuration& b, const Interpolation& in) {
  if (a.joints.size() != b.joints.size()) throw std::invalid_argument("substeps: configurations of different sizes");
  const double translation = (b.base.translation() - a.base.translation()).norm();
  const double rotation = Eigen::AngleAxisd(a.base.linear().transpose() * b.base.linear()).angle();
  const double joint = a.joints.size() == 0 ? 0.0 : (b.joints - a.joints).cwiseAbs().maxCoeff();
  const double n = std::max({translation / in.max_translation, rotation / in.max_rotation, joint / in.max_joint, 1.0});
  if (!std::isfinite(n)) return std::numeric_limits<double>::infinity();  // NaN too
  return std::max(1.0, std::ceil(n - 1e-9));
}

std::size_t substeps(const robot::Configuration& a, const robot::Configuration& b, const Interpolation& in) {
  const double n = substep_count(a, b, in);
  if (!std::isfinite(n) || n > 1e15) throw std::invalid_argument("substeps: the motion is not finite");
  return static_cast<std::size_t>(n);
}

robot::Configuration interpolate(const robot::Configuration& a, const robot::Configuration& b, double t) {
  robot::Configuration q;
  if (t >= 1.0) return b;
  if (t <= 0.0) return a;
  const Eigen::Quaterniond qa(a.base.linear());
  const Eigen::Quaterniond qb(b.base.linear());
  q.base = Eigen::Isometry3d::Identity();
  q.base.linear() = qa.slerp(t, qb).toRotationMatrix();
  q.base.translation() = (1.0 - t) * a.base.translation() + t * b.base.translation();
  q.joints = (1.0 - t) * a.joints + t * b.joints;
  return q;
}

}  // namespace mrmha::fullbody
