#pragma once
// Generating a new macro-action (thesis 3.4.1, test phase, Eq. 3.1-3.3; docs/macro_actions.md,
// "Generation"): the coefficients C (K_t x K_s) that minimise sum_j ||C - C_j||_F over the model's training
// coefficients, subject to
//   g(C) <= 0: every leg joint within its limits at every frame (2 x 12 x F inequalities), and
//   h(C) = 0:  the swing sole's end, in the stance sole's frame, at (length, width, height),
// the trajectory rebuilt from the request's start frame (default: the model's mean start). Solved by NLopt's
// SLSQP (LD_SLSQP) with analytic gradients (objective_and_gradient / constraints_and_jacobian, exposed for the
// finite-difference test). C is boxed to keep the inverse circular map defined (|S| < 2 everywhere).
//
// Outcomes (MacroStatus): `generated` only when our own check of SLSQP's result passes (every joint limit
// within limit_tolerance, the end within end_tolerance); `infeasible` otherwise (SLSQP ended, successfully or
// not, at a C that misses a constraint: the message says which and by how much), and at once for a request
// beyond the legs' reach; `invalid_request` for a non-finite or bad request. Never a motion that misses a
// constraint: `frames` is filled only when `generated`.
// Threads: one nlopt::opt per call, no shared state: concurrent calls are safe (third_party_notes/nlopt.md).

#include <cstddef>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "mrmha/macro/leg_kinematics.h"
#include "mrmha/macro/model.h"

namespace mrmha::macro {

struct MacroRequest {
  double length = 0.3;                      // x of the swing sole's end in the stance sole frame (metres)
  double height = 0.25;                     // z of it
  std::optional<double> width;              // y of it (default: the training steps' mean end)
  std::optional<Eigen::RowVectorXd> start;  // the first frame (15 DOFs; default: the model's mean start)
  double end_tolerance = 1e-4;              // metres
  double limit_tolerance = 1e-6;            // radians
  int max_evaluations = 400;
  double xtol_rel = 1e-6;
  /// SLSQP sees the joint limits at every `limit_stride`-th frame (and the last); every frame is checked after
  /// it, and a result that misses a limit at a frame in between is solved again with every frame (stride 1).
  /// Fewer constraints make each SQP iteration's least-squares problem smaller (docs/macro_actions.md).
  std::size_t limit_stride = 5;
};

enum class MacroStatus { Generated, Infeasible, InvalidRequest };
/// "generated", "infeasible", "invalid_request".
[[nodiscard]] const char* to_string(MacroStatus s) noexcept;

struct MacroResult {
  MacroStatus status = MacroStatus::InvalidRequest;
  std::string message;
  std::string nlopt_result;                       // NLopt's own outcome ("xtol_reached", "roundoff_limited", ...)
  Eigen::MatrixXd coefficients;                   // the last C (also when not generated)
  Eigen::MatrixXd frames;                         // F x 15: generated only
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // the swing sole's end reached by the last C
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double end_error = 0.0;        // |end - target|
  double limit_violation = 0.0;  // the largest joint-limit violation of the last C (0: none)
  double objective = 0.0;        // sum_j ||C - C_j||_F
  int evaluations = 0;
  std::size_t solves = 0;  // 2 when the strided solve missed a limit between its frames and was run again
  double seconds = 0.0;
};

/// The problem of one request, with the functions SLSQP calls (exposed for tests).
class MacroProblem {
 public:
  /// Throws std::invalid_argument when the model does not fit the legs (DOF count). The joint limits are
  /// constrained at frames stride, 2 stride, ... and the last (stride 1: every frame after the start).
  MacroProblem(const BilinearModel& model, const LegKinematics& legs, const MacroRequest& request,
               std::size_t stride = 1);
  [[nodiscard]] std::size_t variables() const noexcept { return model_->kt() * model_->ks(); }
  /// 2 x 12 per constrained frame: lower then upper limit, frame by frame (frame 0 is the request's start).
  [[nodiscard]] std::size_t inequalities() const noexcept { return 2 * kLegJoints * limited_.size(); }
  [[nodiscard]] const Eigen::Vector3d& target() const noexcept { return target_; }
  [[nodiscard]] const Eigen::RowVectorXd& start() const noexcept { return start_; }
  /// f(C) and, when grad is not null, its gradient (C column-major, variables() entries).
  double objective(const double* x, double* grad) const;
  /// g(C) (inequalities() values) and its Jacobian (row-major, inequalities() x variables()).
  void inequality(const double* x, double* g, double* jac) const;
  /// h(C) = end - target (3 values) and its Jacobian (row-major 3 x variables()).
  void equality(const double* x, double* h, double* jac) const;
  /// The box on C: per entry the training range widened by `margin` times its span (and so that |S| < 2).
  void bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// The trajectory of x (throws std::domain_error outside the circular map's domain).
  [[nodiscard]] Eigen::MatrixXd frames(const double* x) const;
  /// The end of the swing sole reached by x.
  [[nodiscard]] Eigen::Vector3d end(const double* x) const;
  /// The largest joint-limit violation of x at any frame (radians, 0 when within).
  [[nodiscard]] double limit_violation(const double* x) const;

 private:
  /// The joint angles per frame and the derivative weights w = d unmap / d S for the leg DOFs.
  void leg_path(const double* x, Eigen::MatrixXd& q, Eigen::MatrixXd& w) const;

  const BilinearModel* model_;
  const LegKinematics* legs_;
  Eigen::Vector3d target_;
  Eigen::RowVectorXd start_;
  std::vector<std::size_t> limited_;  // the frames whose limits are constrained
};

/// Solves one request (see above). Throws nothing for a bad request (status invalid_request).
[[nodiscard]] MacroResult generate_macro_action(const BilinearModel& model, const LegKinematics& legs,
                                                const MacroRequest& request);

}  // namespace mrmha::macro
