#include "mrmha/macro/generate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

#include "eigen_index.h"

namespace mrmha::macro {

namespace generate_detail {

using detail::idx;

/// The largest |a / 2| the inverse circular map is evaluated at inside the optimiser (the box keeps S below).
constexpr double kMaxHalfChord = 1.0 - 1e-9;

const char* nlopt_name(nlopt::result r) {
  switch (r) {
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid_args";
    case nlopt::OUT_OF_MEMORY: return "out_of_memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff_limited";
    case nlopt::FORCED_STOP: return "forced_stop";
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    default: return "unknown";
  }
}

struct Call {
  const MacroProblem* problem = nullptr;
  int evaluations = 0;
};

double objective_cb(unsigned /*n*/, const double* x, double* grad, void* data) {
  auto* c = static_cast<Call*>(data);
  ++c->evaluations;
  return c->problem->objective(x, grad);
}
void inequality_cb(unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* grad, void* data) {
  static_cast<Call*>(data)->problem->inequality(x, result, grad);
}
void equality_cb(unsigned /*m*/, double* result, unsigned /*n*/, const double* x, double* grad, void* data) {
  static_cast<Call*>(data)->problem->equality(x, result, grad);
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace generate_detail

using detail::idx;

const char* to_string(MacroStatus s) noexcept {
  switch (s) {
    case MacroStatus::Generated: return "generated";
    case MacroStatus::Infeasible: return "infeasible";
    case MacroStatus::InvalidRequest: return "invalid_request";
  }
  return "?";
}

MacroProblem::MacroProblem(const BilinearModel& model, const LegKinematics& legs, const MacroRequest& request,
                           std::size_t stride)
    : model_(&model), legs_(&legs) {
  stride = std::max<std::size_t>(stride, 1);
  for (std::size_t k = stride; k < model.frames; k += stride) limited_.push_back(k);
  if (limited_.empty() || limited_.back() != model.frames - 1) limited_.push_back(model.frames - 1);
  if (model.dofs.size() != kStepDofs || model.basis.rows() != idx(kStepDofs) || model.coefficients.empty())
    throw std::invalid_argument("macro: the model does not have the 15 step DOFs and its training coefficients");
  start_ = request.start ? *request.start : model.start;
  if (start_.size() != idx(kStepDofs)) throw std::invalid_argument("macro: the start frame needs 15 values");
  target_ = Eigen::Vector3d(request.length, request.width ? *request.width : model.mean_end.y(), request.height);
}

double MacroProblem::objective(const double* x, double* grad) const {
  const std::size_t kt = model_->kt();
  const std::size_t ks = model_->ks();
  const Eigen::Map<const Eigen::MatrixXd> c(x, idx(kt), idx(ks));
  double f = 0.0;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(idx(kt), idx(ks));
  for (const Eigen::MatrixXd& cj : model_->coefficients) {
    const double n = (c - cj).norm();
    f += n;
    if (grad != nullptr && n > 1e-12) g += (c - cj) / n;
  }
  if (grad != nullptr) Eigen::Map<Eigen::MatrixXd>(grad, idx(kt), idx(ks)) = g;
  return f;
}

void MacroProblem::leg_path(const double* x, Eigen::MatrixXd& q, Eigen::MatrixXd& w) const {
  const std::size_t kt = model_->kt();
  const std::size_t ks = model_->ks();
  const std::size_t frames = model_->frames;
  const Eigen::Map<const Eigen::MatrixXd> c(x, idx(kt), idx(ks));
  // S for the leg DOFs: theta C B_legs^T (F x 12).
  const Eigen::MatrixXd s = model_->theta * c * model_->basis.topRows(idx(kLegJoints)).transpose();
  q.resize(idx(frames), idx(kLegJoints));
  w.resize(idx(frames), idx(kLegJoints));
  q.row(0) = start_.head(idx(kLegJoints));
  w.row(0).setZero();
  for (std::size_t k = 1; k < frames; ++k) {
    for (std::size_t d = 0; d < kLegJoints; ++d) {
      const double h =
          std::clamp(s(idx(k), idx(d)) / 2.0, -generate_detail::kMaxHalfChord, generate_detail::kMaxHalfChord);
      q(idx(k), idx(d)) = q(idx(k - 1), idx(d)) + 2.0 * std::asin(h);
      w(idx(k), idx(d)) = 1.0 / std::sqrt(1.0 - h * h);
    }
  }
}

void MacroProblem::inequality(const double* x, double* g, double* jac) const {
  const std::size_t kt = model_->kt();
  const std::size_t ks = model_->ks();
  const std::size_t n = kt * ks;
  Eigen::MatrixXd q;
  Eigen::MatrixXd w;
  leg_path(x, q, w);
  const Eigen::MatrixXd& theta = model_->theta;
  const Eigen::MatrixXd& b = model_->basis;
  for (std::size_t d = 0; d < kLegJoints; ++d) {
    Eigen::VectorXd m = Eigen::VectorXd::Zero(idx(kt));  // sum_{1 <= i <= k} w_id theta_i
    std::size_t k = 0;                                   // the frame m is summed to
    for (std::size_t c = 0; c < limited_.size(); ++c) {
      const std::size_t f = limited_[c];
      const std::size_t row = 2 * (kLegJoints * c + d);
      g[row] = legs_->lower()[idx(d)] - q(idx(f), idx(d));
      g[row + 1] = q(idx(f), idx(d)) - legs_->upper()[idx(d)];
      if (jac == nullptr) continue;
      for (; k < f; ++k) m += w(idx(k + 1), idx(d)) * theta.row(idx(k + 1)).transpose();
      double* lo = jac + row * n;
      double* up = lo + n;
      for (std::size_t bb = 0; bb < ks; ++bb) {
        for (std::size_t a = 0; a < kt; ++a) {
          const double v = m[idx(a)] * b(idx(d), idx(bb));
          lo[a + kt * bb] = -v;
          up[a + kt * bb] = v;
        }
      }
    }
  }
}

void MacroProblem::equality(const double* x, double* h, double* jac) const {
  const std::size_t kt = model_->kt();
  const std::size_t ks = model_->ks();
  const std::size_t n = kt * ks;
  Eigen::MatrixXd q;
  Eigen::MatrixXd w;
  leg_path(x, q, w);
  const Eigen::VectorXd last = q.row(q.rows() - 1).transpose();
  Eigen::Matrix<double, 3, Eigen::Dynamic> j;
  const Eigen::Vector3d e = legs_->swing_in_stance(model_->foot, last, jac != nullptr ? &j : nullptr);
  for (int i = 0; i < 3; ++i) h[i] = e[i] - target_[i];
  if (jac == nullptr) return;
  // d q_last,d / d C(a, b) = M_d[a] B(d, b), M_d = sum_{k >= 1} w_kd theta_k.
  const Eigen::MatrixXd m = model_->theta.transpose() * w;  // kt x 12 (row 0 of w is 0)
  std::fill(jac, jac + 3 * n, 0.0);
  for (std::size_t d = 0; d < kLegJoints; ++d) {
    for (std::size_t bb = 0; bb < ks; ++bb) {
      for (std::size_t a = 0; a < kt; ++a) {
        const double v = m(idx(a), idx(d)) * model_->basis(idx(d), idx(bb));
        for (std::size_t i = 0; i < 3; ++i) jac[i * n + a + kt * bb] += j(idx(i), idx(d)) * v;
      }
    }
  }
}

void MacroProblem::bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const std::size_t kt = model_->kt();
  const std::size_t ks = model_->ks();
  // |S_kd| <= sum_ab |theta_ka| |C_ab| |B_db| <= cap * max_k sum_a |theta_ka| * max_d sum_b |B_db|.
  const double tsum = model_->theta.cwiseAbs().rowwise().sum().maxCoeff();
  const double bsum = model_->basis.cwiseAbs().rowwise().sum().maxCoeff();
  const double cap = 1.9 / (tsum * bsum);
  lower.resize(idx(kt * ks));
  upper.resize(idx(kt * ks));
  for (std::size_t bb = 0; bb < ks; ++bb) {
    for (std::size_t a = 0; a < kt; ++a) {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const Eigen::MatrixXd& cj : model_->coefficients) {
        lo = std::min(lo, cj(idx(a), idx(bb)));
        hi = std::max(hi, cj(idx(a), idx(bb)));
      }
      const double span = std::max(hi - lo, 0.05);
      lower[idx(a + kt * bb)] = std::max(lo - span, -cap);
      upper[idx(a + kt * bb)] = std::min(hi + span, cap);
    }
  }
}

Eigen::MatrixXd MacroProblem::frames(const double* x) const {
  const Eigen::Map<const Eigen::MatrixXd> c(x, idx(model_->kt()), idx(model_->ks()));
  return model_->trajectory(c, start_);
}

Eigen::Vector3d MacroProblem::end(const double* x) const {
  double h[3];
  equality(x, h, nullptr);
  return Eigen::Vector3d(h[0], h[1], h[2]) + target_;
}

double MacroProblem::limit_violation(const double* x) const {
  Eigen::MatrixXd q;
  Eigen::MatrixXd w;
  leg_path(x, q, w);
  double v = 0.0;
  for (Eigen::Index k = 1; k < q.rows(); ++k) {
    v = std::max(v, (legs_->lower().transpose() - q.row(k)).maxCoeff());
    v = std::max(v, (q.row(k) - legs_->upper().transpose()).maxCoeff());
  }
  return v;
}

MacroResult generate_macro_action(const BilinearModel& model, const LegKinematics& legs, const MacroRequest& request) {
  using generate_detail::fmt;
  const auto t0 = std::chrono::steady_clock::now();
  MacroResult r;
  auto done = [&]() -> MacroResult {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!std::isfinite(request.length) || !std::isfinite(request.height) ||
      (request.width && !std::isfinite(*request.width))) {
    r.message = "the step's length, width and height must be finite";
    return done();
  }
  if (!(request.end_tolerance > 0) || !(request.limit_tolerance > 0) || request.max_evaluations < 1 ||
      !(request.xtol_rel > 0)) {
    r.message = "tolerances and max_evaluations must be > 0";
    return done();
  }
  if (request.start && (request.start->size() != idx(kStepDofs) || !request.start->allFinite())) {
    r.message = "the start frame needs 15 finite values";
    return done();
  }
  MacroProblem p(model, legs, request);
  r.target = p.target();
  // Reach: the hips' spacing and both legs straight.
  {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(idx(kLegJoints));
    const Eigen::Vector3d sl = legs.sole_in_root(footstep::Foot::Left, zero).translation();
    const Eigen::Vector3d sr = legs.sole_in_root(footstep::Foot::Right, zero).translation();
    // Straight legs hang below the hips: the soles' spacing plus twice the leg length bounds any end.
    const double leg = std::max(std::abs(sl.z()), std::abs(sr.z()));
    const double reach = (sl - sr).norm() + 2.0 * leg;
    if (r.target.norm() > reach) {
      r.status = MacroStatus::Infeasible;
      r.message = "the step's end (" + fmt(r.target.x()) + ", " + fmt(r.target.y()) + ", " + fmt(r.target.z()) +
                  ") is " + fmt(r.target.norm()) + " m from the stance sole, beyond the legs' reach (" + fmt(reach) +
                  " m)";
      return done();
    }
  }
  const std::size_t n = p.variables();
  // Start from the training step whose end, from this start, is nearest the target.
  std::vector<double> x(n);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::MatrixXd& cj : model.coefficients) {
    const double d = (p.end(cj.data()) - r.target).norm();
    if (d < best) {
      best = d;
      std::copy(cj.data(), cj.data() + n, x.begin());
    }
  }
  Eigen::VectorXd lo;
  Eigen::VectorXd hi;
  p.bounds(lo, hi);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], lo[idx(i)], hi[idx(i)]);
  // One SLSQP solve of the problem with joint limits at every `stride`-th frame, from x.
  auto solve = [&](std::size_t stride) {
    const MacroProblem ps(model, legs, request, stride);
    generate_detail::Call call{&ps, 0};
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + n));
    opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + n));
    opt.set_min_objective(generate_detail::objective_cb, &call);
    opt.add_inequality_mconstraint(generate_detail::inequality_cb, &call,
                                   std::vector<double>(ps.inequalities(), request.limit_tolerance * 0.1));
    opt.add_equality_mconstraint(generate_detail::equality_cb, &call,
                                 std::vector<double>(3, request.end_tolerance * 0.1));
    opt.set_xtol_rel(request.xtol_rel);
    opt.set_maxeval(request.max_evaluations);
    double f = 0.0;
    try {
      r.nlopt_result = generate_detail::nlopt_name(opt.optimize(x, f));
    } catch (const nlopt::roundoff_limited&) {
      r.nlopt_result = "roundoff_limited";
    } catch (const nlopt::forced_stop&) {
      r.nlopt_result = "forced_stop";
    } catch (const std::exception& e) {
      r.nlopt_result = std::string("failure: ") + e.what();
    }
    r.evaluations += call.evaluations;
    ++r.solves;
  };
  solve(request.limit_stride);
  if (request.limit_stride > 1 && p.limit_violation(x.data()) > request.limit_tolerance) solve(1);
  r.coefficients = Eigen::Map<const Eigen::MatrixXd>(x.data(), idx(model.kt()), idx(model.ks()));
  r.objective = p.objective(x.data(), nullptr);
  r.end = p.end(x.data());
  r.end_error = (r.end - r.target).norm();
  r.limit_violation = p.limit_violation(x.data());
  // Our own check, whatever NLopt said: the motion must meet every constraint, and the circular map be defined.
  const Eigen::MatrixXd s = model.action(r.coefficients);
  bool in_domain = true;
  for (std::size_t d = 0; d < kStepDofs; ++d)
    if (model.circular[d] && s.col(idx(d)).cwiseAbs().maxCoeff() >= 2.0) in_domain = false;
  if (r.end_error <= request.end_tolerance && r.limit_violation <= request.limit_tolerance && in_domain) {
    r.status = MacroStatus::Generated;
    r.frames = p.frames(x.data());
    return done();
  }
  r.status = MacroStatus::Infeasible;
  r.message = "SLSQP (" + r.nlopt_result + ", " + std::to_string(r.evaluations) + " evaluations, " +
              std::to_string(r.solves) + (r.solves == 1 ? " solve" : " solves") + ") ended ";
  if (r.end_error > request.end_tolerance)
    r.message += fmt(r.end_error) + " m from the step's end (tolerance " + fmt(request.end_tolerance) + " m)";
  if (r.limit_violation > request.limit_tolerance)
    r.message += std::string(r.end_error > request.end_tolerance ? " and " : "") + "with a joint " +
                 fmt(r.limit_violation) + " rad beyond its limit";
  if (!in_domain) r.message += " outside the circular map's domain";
  return done();
}

}  // namespace mrmha::macro
