#include "mrmha/robot/inverse_kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>

#include "robot_context.h"

namespace mrmha::robot {

namespace {

using Vec = IkScratch::Vec;

/// SplitMix64: a tiny seeded generator (restarts need a few numbers, not a big state).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double uniform() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
    z ^= z >> 31U;
    return static_cast<double>(z >> 11U) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

struct Chain {
  const RobotModel& model;
  const LimbChain& limb;
  Eigen::Isometry3d root;
  Eigen::Isometry3d ee_frame;
  std::array<int, 64> var{};  // per path entry: index into the limb's joints, -1 when fixed
  Eigen::VectorXd lower, upper;
};

struct Pose6 {
  Eigen::Vector3d position_error;
  Eigen::Vector3d rotation_error;
  double energy = 0.0;
};

/// End-effector pose of the chain at limb joint values qc; with `jacobian`,
/// also the 6 x n Jacobian (rows: position, rotation) in the world frame.
Eigen::Isometry3d chain_pose(const Chain& c, const Vec& qc, IkScratch::Jacobian* jacobian) {
  Eigen::Isometry3d t = c.root;
  std::array<Eigen::Vector3d, IkScratch::kMaxJoints> axes;
  std::array<Eigen::Vector3d, IkScratch::kMaxJoints> origins;
  std::array<bool, IkScratch::kMaxJoints> prismatic{};
  for (std::size_t p = 0; p < c.limb.path.size(); ++p) {
    const Joint& j = c.model.joint(c.limb.path[p]);
    const int k = c.var[p];
    if (k < 0) {
      t = t * j.origin;
      continue;
    }
    const Eigen::Isometry3d frame = t * j.origin;
    const auto kk = static_cast<std::size_t>(k);
    axes[kk] = frame.linear() * j.axis;
    origins[kk] = frame.translation();
    prismatic[kk] = j.type == JointType::Prismatic;
    t = t * j.transform(qc[k]);
  }
  t = t * c.ee_frame;
  if (jacobian != nullptr) {
    const auto n = static_cast<Eigen::Index>(c.limb.joints.size());
    jacobian->resize(6, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (prismatic[kk]) {
        jacobian->col(k) << axes[kk], Eigen::Vector3d::Zero();
      } else {
        jacobian->col(k) << axes[kk].cross(t.translation() - origins[kk]), axes[kk];
      }
    }
  }
  return t;
}

Pose6 pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target, double w) {
  Pose6 e;
  e.position_error = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.rotation_error = aa.angle() * aa.axis();
  if (!e.rotation_error.allFinite()) e.rotation_error.setZero();
  e.energy = 0.5 * (e.position_error.squaredNorm() + w * w * e.rotation_error.squaredNorm());
  return e;
}

bool converged(const Pose6& e, const IkOptions& o) {
  return e.position_error.norm() <= o.position_tolerance &&
         (o.orientation_weight <= 0.0 || e.rotation_error.norm() <= o.orientation_tolerance);
}

}  // namespace

IkResult solve_limb_ik(const Robot& robot, Limb limb, const Eigen::Isometry3d& target, Configuration& q,
                       RobotContext& ctx, const IkOptions& options) {
  robot.check_context(ctx);
  const RobotModel& model = robot.model();
  if (static_cast<std::size_t>(q.joints.size()) != model.dof_count()) {
    throw std::invalid_argument("solve_limb_ik: configuration has the wrong number of joints");
  }
  if (!target.matrix().allFinite()) throw std::invalid_argument("solve_limb_ik: target is not finite");
  if (!(options.orientation_weight >= 0.0) || options.max_iterations < 1 || options.max_restarts < 0) {
    throw std::invalid_argument("solve_limb_ik: bad options");
  }
  RobotContext::Scratch& s = ctx.scratch();
  IkScratch& w = s.ik;
  const RobotDescription& d = robot.description();
  const LimbChain& lc = d.limb(limb);
  if (lc.joints.empty()) throw std::invalid_argument(std::string("solve_limb_ik: the robot has no ") + to_string(limb));
  if (lc.path.size() > 64) throw std::invalid_argument("solve_limb_ik: limb path longer than 64 joints");

  model.forward_kinematics(q, s.poses);
  Chain c{model, lc, s.poses[lc.root_link], d.end_effectors[lc.end_effector].frame, {}, {}, {}};
  const auto n = static_cast<Eigen::Index>(lc.joints.size());
  c.lower.resize(n);
  c.upper.resize(n);
  for (std::size_t p = 0; p < lc.path.size(); ++p) {
    c.var[p] = -1;
    for (std::size_t k = 0; k < lc.joints.size(); ++k) {
      if (lc.joints[k] == lc.path[p]) c.var[p] = static_cast<int>(k);
    }
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    const Joint& j = model.joint(lc.joints[static_cast<std::size_t>(k)]);
    c.lower[k] = std::max(j.lower, -std::numbers::pi);
    c.upper[k] = std::min(j.upper, std::numbers::pi);
    if (j.type == JointType::Continuous) {
      c.lower[k] = -std::numbers::pi;
      c.upper[k] = std::numbers::pi;
    }
    if (j.type == JointType::Prismatic) {
      c.lower[k] = j.lower;
      c.upper[k] = j.upper;
    }
  }
  const double wr = options.orientation_weight;
  const std::array<double, 6> weight = {1.0, 1.0, 1.0, wr * wr, wr * wr, wr * wr};

  w.q.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    w.q[k] =
        std::clamp(q.joints[static_cast<Eigen::Index>(lc.dofs[static_cast<std::size_t>(k)])], c.lower[k], c.upper[k]);
  }
  w.best_q = w.q;
  double best_energy = std::numeric_limits<double>::infinity();
  IkResult result;
  SplitMix rng(options.seed);

  for (int attempt = 0; attempt <= options.max_restarts; ++attempt) {
    if (attempt > 0) {
      ++result.restarts;
      for (Eigen::Index k = 0; k < n; ++k) w.q[k] = c.lower[k] + rng.uniform() * (c.upper[k] - c.lower[k]);
    }
    Pose6 e = pose_error(chain_pose(c, w.q, &w.jacobian), target, wr);
    double scale = 1.0;
    bool done = false;
    for (int it = 0; it < options.max_iterations; ++it) {
      ++result.iterations;
      if (e.energy < best_energy) {
        best_energy = e.energy;
        w.best_q = w.q;
      }
      if (converged(e, options)) {
        done = true;
        break;
      }
      Eigen::Matrix<double, 6, 1> err;
      err << e.position_error, e.rotation_error;
      for (int r = 0; r < 6; ++r) err[r] *= weight[static_cast<std::size_t>(r)];
      w.gradient = w.jacobian.transpose() * err;  // J^T W e
      // Joints pinned at a limit with the gradient pointing out leave the system.
      std::array<bool, IkScratch::kMaxJoints> pinned{};
      for (Eigen::Index k = 0; k < n; ++k) {
        const double span = 1e-12 * std::max(1.0, c.upper[k] - c.lower[k]);
        pinned[static_cast<std::size_t>(k)] = (w.q[k] <= c.lower[k] + span && w.gradient[k] < 0.0) ||
                                              (w.q[k] >= c.upper[k] - span && w.gradient[k] > 0.0);
      }
      w.normal.resize(n, n);
      for (Eigen::Index a = 0; a < n; ++a) {
        for (Eigen::Index b = 0; b < n; ++b) {
          double v = 0.0;
          for (int r = 0; r < 6; ++r) v += w.jacobian(r, a) * weight[static_cast<std::size_t>(r)] * w.jacobian(r, b);
          w.normal(a, b) = v;
        }
      }
      for (Eigen::Index k = 0; k < n; ++k) {
        if (!pinned[static_cast<std::size_t>(k)]) continue;
        w.normal.row(k).setZero();
        w.normal.col(k).setZero();
        w.normal(k, k) = 1.0;
        w.gradient[k] = 0.0;
      }
      bool improved = false;
      while (scale < 1e10) {
        const double lambda = scale * e.energy + 1e-12;
        IkScratch::Square a = w.normal;
        a.diagonal().array() += lambda;
        w.step = a.ldlt().solve(w.gradient);
        w.q_trial = (w.q + w.step).cwiseMax(c.lower).cwiseMin(c.upper);
        const Eigen::Isometry3d pose = chain_pose(c, w.q_trial, nullptr);
        const Pose6 trial = pose_error(pose, target, wr);
        if (trial.energy < e.energy) {
          w.q = w.q_trial;
          e = pose_error(chain_pose(c, w.q, &w.jacobian), target, wr);
          scale = std::max(scale * 0.3, 1e-3);
          improved = true;
          break;
        }
        scale *= 10.0;
      }
      if (!improved) break;  // stalled: restart
    }
    if (e.energy < best_energy) {
      best_energy = e.energy;
      w.best_q = w.q;
    }
    if (done || converged(e, options)) {
      result.success = true;
      break;
    }
  }

  for (Eigen::Index k = 0; k < n; ++k)
    q.joints[static_cast<Eigen::Index>(lc.dofs[static_cast<std::size_t>(k)])] = w.best_q[k];
  const Pose6 final_error = pose_error(chain_pose(c, w.best_q, nullptr), target, wr);
  result.position_error = final_error.position_error.norm();
  result.orientation_error = final_error.rotation_error.norm();
  result.success = converged(final_error, options);
  return result;
}

IkResult solve_points_ik(const Robot& robot, const std::vector<PointTarget>& targets,
                         const std::vector<std::size_t>& dofs, Configuration& q, RobotContext& ctx,
                         const PointIkOptions& options) {
  robot.check_context(ctx);
  const RobotModel& model = robot.model();
  if (static_cast<std::size_t>(q.joints.size()) != model.dof_count())
    throw std::invalid_argument("solve_points_ik: configuration has the wrong number of joints");
  for (const PointTarget& t : targets) {
    if (t.link >= model.links().size())
      throw std::invalid_argument("solve_points_ik: no link " + std::to_string(t.link));
    if (!t.target.allFinite() || !t.point.allFinite() || !(t.weight > 0.0) || !std::isfinite(t.weight))
      throw std::invalid_argument("solve_points_ik: a target is not finite");
  }
  for (const std::size_t d : dofs)
    if (d >= model.dof_count()) throw std::invalid_argument("solve_points_ik: no joint dof " + std::to_string(d));
  if (!(options.tolerance > 0.0) || options.max_iterations < 0 || !(options.damping >= 0.0) || !(options.delta > 0.0))
    throw std::invalid_argument("solve_points_ik: bad options");
  const Eigen::VectorXd& lo = model.lower_limits();
  const Eigen::VectorXd& hi = model.upper_limits();
  const auto nj = static_cast<Eigen::Index>(dofs.size());
  const Eigen::Index nb = (options.base_height ? 1 : 0) + (options.base_tilt ? 2 : 0);
  const Eigen::Index n = nj + nb;
  const auto m = static_cast<Eigen::Index>(3 * targets.size());
  // Variable k of c moved by v: a joint (clamped into its limits), the base's z, its turn about world x, y.
  const auto move = [&](Configuration& c, Eigen::Index k, double v) {
    if (k < nj) {
      const auto d = static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(k)]);
      c.joints[d] = std::clamp(c.joints[d] + v, lo[d], hi[d]);
      return;
    }
    Eigen::Index b = k - nj;
    if (!options.base_height) ++b;
    if (b == 0) {
      c.base.translation().z() += v;
    } else {
      const Eigen::Vector3d axis = b == 1 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      c.base.linear() = Eigen::AngleAxisd(v, axis).toRotationMatrix() * c.base.linear();
    }
  };
  // The weighted errors, stacked.
  const auto error = [&](const Configuration& c) {
    const std::vector<Eigen::Isometry3d>& p = robot.forward_kinematics(c, ctx);
    Eigen::VectorXd e(m);
    for (std::size_t i = 0; i < targets.size(); ++i)
      e.segment<3>(static_cast<Eigen::Index>(3 * i)) =
          targets[i].weight * (targets[i].target - p[targets[i].link] * targets[i].point);
    return e;
  };
  const auto worst = [&](const Eigen::VectorXd& e) {
    double w = 0.0;
    for (std::size_t i = 0; i < targets.size(); ++i)
      w = std::max(w, e.segment<3>(static_cast<Eigen::Index>(3 * i)).norm() / targets[i].weight);
    return w;
  };
  IkResult r;
  Eigen::VectorXd e = error(q);
  Eigen::MatrixXd jac(m, n);
  for (int it = 0; it < options.max_iterations && worst(e) > options.tolerance; ++it) {
    ++r.iterations;
    for (Eigen::Index k = 0; k < n; ++k) {
      Configuration c = q;
      // Joints are differenced towards the inside of their limits.
      double h = options.delta;
      if (k < nj && c.joints[static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(k)])] + h >
                        hi[static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(k)])])
        h = -h;
      move(c, k, h);
      jac.col(k) = (e - error(c)) / h;  // d(point)/dk, weighted (e = w (target - point))
    }
    // Joints at a limit whose step points outward leave the system (as in solve_limb_ik), a few rounds.
    Eigen::VectorXd step;
    for (int round = 0; round < 4; ++round) {
      const Eigen::MatrixXd a =
          jac * jac.transpose() + options.damping * options.damping * Eigen::MatrixXd::Identity(m, m);
      step = jac.transpose() * a.ldlt().solve(e);
      bool dropped = false;
      for (Eigen::Index k = 0; k < nj; ++k) {
        const auto d = static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(k)]);
        const bool out =
            (step[k] > 0.0 && q.joints[d] >= hi[d] - 1e-9) || (step[k] < 0.0 && q.joints[d] <= lo[d] + 1e-9);
        if (out && jac.col(k).squaredNorm() > 0.0) {
          jac.col(k).setZero();
          dropped = true;
        }
      }
      if (!dropped) break;
    }
    for (Eigen::Index k = 0; k < nj; ++k) {  // what is left pointing outward is clamped away
      const auto d = static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(k)]);
      if ((step[k] > 0.0 && q.joints[d] >= hi[d] - 1e-9) || (step[k] < 0.0 && q.joints[d] <= lo[d] + 1e-9))
        step[k] = 0.0;
    }
    bool improved = false;
    for (double s = 1.0; s >= 1.0 / 64.0; s *= 0.5) {
      Configuration c = q;
      for (Eigen::Index k = 0; k < n; ++k) move(c, k, s * step[k]);
      const Eigen::VectorXd e2 = error(c);
      if (e2.norm() < e.norm()) {
        q = std::move(c);
        e = e2;
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  r.position_error = worst(e);
  r.success = r.position_error <= options.tolerance;
  return r;
}

IkResult solve_point_ik(const Robot& robot, std::size_t link, const Eigen::Vector3d& point,
                        const std::vector<std::size_t>& dofs, const Eigen::Vector3d& target, Configuration& q,
                        RobotContext& ctx, const PointIkOptions& options) {
  return solve_points_ik(robot, {PointTarget{link, point, target, 1.0}}, dofs, q, ctx, options);
}

}  // namespace mrmha::robot
