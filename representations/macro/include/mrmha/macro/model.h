#pragma once
// The bilinear spatiotemporal model of one stepping behaviour (thesis 3.3-3.4, after Akhter et al. 2012;
// docs/macro_actions.md, "The model"; the model is the subject of US patent 9,041,718, see
// third_party_notes/bilinear_basis_patent.md).
//
// A step's frames T (F x n: 12 leg joints, COM x, y, z) become its action S = map(R T): R is the difference
// transform (row 0 zero, row k = T_k - T_{k-1}), map() sends a joint's difference alpha to 2 sin(alpha / 2)
// (the thesis's a = 2 R sin(alpha / 2) with R = 1: the chord of the unit circle, so angles live in the reals)
// and leaves the COM's as they are. Then S ~ theta C B^T with theta = the first K_t orthonormal DCT-II vectors
// of length F, B = the first K_s right singular vectors of all training actions stacked (Eigen's BDCSVD),
// and each training step's coefficients C_j = theta^T S_j B (K_t x K_s).
// A trajectory is rebuilt from an action and a start frame T_0: T_k = T_{k-1} + unmap(S_k), unmap(a) =
// 2 asin(a / 2) for the joints.
// Threads: a value type, immutable once learnt; const members are thread-safe.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mrmha/footstep/types.h"
#include "mrmha/macro/dataset.h"

namespace mrmha::macro {

/// F x K: the first K orthonormal DCT-II vectors of length F (column a: sqrt((a ? 2 : 1) / F) cos(pi (k + 1/2) a / F)).
[[nodiscard]] Eigen::MatrixXd dct_basis(std::size_t frames, std::size_t k);
/// F x F: the difference transform R of the thesis (row 0 zero, row k: -1 at k - 1, +1 at k).
[[nodiscard]] Eigen::MatrixXd difference_transform(std::size_t frames);
/// S = map(R T) (see above); `circular` flags the DOFs mapped by 2 sin(alpha / 2).
[[nodiscard]] Eigen::MatrixXd to_action(const Eigen::MatrixXd& frames, const std::vector<bool>& circular);
/// T from S and the start frame (row 0 of S is ignored). Throws std::domain_error when a circular entry is
/// outside [-2, 2] (no angle maps there).
[[nodiscard]] Eigen::MatrixXd from_action(const Eigen::MatrixXd& action, const Eigen::RowVectorXd& start,
                                          const std::vector<bool>& circular);

struct BilinearModel {
  footstep::Foot foot = footstep::Foot::Left;  // the swing foot of the behaviour
  std::size_t frames = kFrames;
  std::vector<std::string> dofs;
  std::vector<bool> circular;                          // per DOF: a joint angle
  Eigen::MatrixXd theta;                               // frames x K_t
  Eigen::MatrixXd basis;                               // B: n x K_s
  std::vector<Eigen::MatrixXd> coefficients;           // C_j, K_t x K_s, one per training step
  std::vector<std::string> sources;                    // the training steps
  Eigen::RowVectorXd start;                            // the mean first frame of the training steps
  Eigen::Vector3d mean_end = Eigen::Vector3d::Zero();  // the mean end of the swing sole in the stance frame
  [[nodiscard]] std::size_t kt() const noexcept { return static_cast<std::size_t>(theta.cols()); }
  [[nodiscard]] std::size_t ks() const noexcept { return static_cast<std::size_t>(basis.cols()); }
  /// C = theta^T map(R T) B.
  [[nodiscard]] Eigen::MatrixXd project(const Eigen::MatrixXd& frames) const;
  /// The action theta C B^T.
  [[nodiscard]] Eigen::MatrixXd action(const Eigen::MatrixXd& c) const;
  /// The trajectory of coefficients c from `start_frame`.
  [[nodiscard]] Eigen::MatrixXd trajectory(const Eigen::MatrixXd& c, const Eigen::RowVectorXd& start_frame) const;
};

/// Learns the model of `steps` (all of one swing foot, >= 1, frames and DOFs as `dofs`, the last 3 the COM)
/// with K_t temporal and K_s spatial basis vectors (1 <= K_t <= frames, 1 <= K_s <= DOFs). Throws
/// std::invalid_argument naming what is wrong.
[[nodiscard]] BilinearModel learn_model(const std::vector<StepSample>& steps, const std::vector<std::string>& dofs,
                                        std::size_t kt, std::size_t ks);

/// How well a model rebuilds steps: each step's frames projected (C = theta^T S B) and rebuilt from its own
/// first frame. Joints in radians, COM in metres; RMS over every frame and DOF, max the largest.
struct ReconstructionError {
  double joint_rms = 0.0;
  double joint_max = 0.0;
  double com_rms = 0.0;
  double com_max = 0.0;
  std::size_t steps = 0;
};
[[nodiscard]] ReconstructionError reconstruction_error(const BilinearModel& model,
                                                       const std::vector<StepSample>& steps);

/// One row of the rank table: the error on held-out steps with K_t, K_s.
struct RankChoice {
  std::size_t kt = 0;
  std::size_t ks = 0;
  ReconstructionError held_out;
};
/// Every K_t, K_s in 1..max_k learnt on `train`, measured on `held_out`, and the chosen pair: the smallest
/// K_t + K_s (then K_s) whose held-out joint RMS <= joint_tolerance and COM RMS <= com_tolerance (none: the
/// pair with the lowest joint RMS). `table` is in (K_t, K_s) order.
struct RankSelection {
  std::vector<RankChoice> table;
  RankChoice chosen;
  bool within_tolerance = false;
};
[[nodiscard]] RankSelection choose_ranks(const std::vector<StepSample>& train, const std::vector<StepSample>& held_out,
                                         const std::vector<std::string>& dofs, std::size_t max_k,
                                         double joint_tolerance, double com_tolerance);

/// The model file (text; docs/macro_actions.md, "Model file"). read_model throws DatasetError naming the file
/// and line.
void write_model(const BilinearModel& model, std::ostream& out);
void write_model_file(const BilinearModel& model, const std::filesystem::path& path);
[[nodiscard]] BilinearModel parse_model(const std::string& text, const std::string& name);
[[nodiscard]] BilinearModel read_model(const std::filesystem::path& path);

}  // namespace mrmha::macro
