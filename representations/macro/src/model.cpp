#include "mrmha/macro/model.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/SVD>

#include "eigen_index.h"

namespace mrmha::macro {

namespace model_detail {

using detail::idx;

/// Lines of a text file with their numbers, comments and blank lines skipped.
class LineReader {
 public:
  LineReader(const std::string& text, std::string name) : in_(text), name_(std::move(name)) {}
  /// The next line's tokens; empty at the end.
  std::vector<std::string> next() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      std::istringstream s(line);
      std::vector<std::string> t;
      std::string w;
      while (s >> w) t.push_back(w);
      if (!t.empty() && t[0][0] != '#') return t;
    }
    return {};
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw DatasetError(name_ + ":" + std::to_string(line_) + ": " + what);
  }
  double number(const std::string& s, const std::string& what) const {
    double v = 0.0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
      fail(what + ": '" + s + "' is not a finite number");
    return v;
  }
  std::size_t count(const std::string& s, const std::string& what, std::size_t lo, std::size_t hi) const {
    const double v = number(s, what);
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(what + " must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " + s);
    return static_cast<std::size_t>(v);
  }
  /// A line "key v1 ... vn" (n values; key checked).
  std::vector<std::string> keyed(const std::string& key, std::size_t n) {
    std::vector<std::string> t = next();
    if (t.empty()) fail("ends before '" + key + "'");
    if (t[0] != key) fail("expected '" + key + "', found '" + t[0] + "'");
    if (t.size() != n + 1)
      fail("'" + key + "' takes " + std::to_string(n) + " values, this line has " + std::to_string(t.size() - 1));
    t.erase(t.begin());
    return t;
  }
  /// A row of n numbers.
  Eigen::RowVectorXd row(std::size_t n, const std::string& what) {
    const std::vector<std::string> t = next();
    if (t.empty()) fail("ends inside " + what);
    if (t.size() != n) fail(what + ": expected " + std::to_string(n) + " numbers, found " + std::to_string(t.size()));
    Eigen::RowVectorXd r(idx(n));
    for (std::size_t i = 0; i < n; ++i) r[idx(i)] = number(t[i], what);
    return r;
  }
  Eigen::MatrixXd matrix(std::size_t rows, std::size_t cols, const std::string& what) {
    Eigen::MatrixXd m(idx(rows), idx(cols));
    for (std::size_t r = 0; r < rows; ++r) m.row(idx(r)) = row(cols, what + " row " + std::to_string(r));
    return m;
  }

 private:
  std::istringstream in_;
  std::string name_;
  std::size_t line_ = 0;
};

void check_steps(const std::vector<StepSample>& steps, const std::vector<std::string>& dofs) {
  if (steps.empty()) throw std::invalid_argument("macro: no training steps");
  if (dofs.size() < 4) throw std::invalid_argument("macro: a step needs the COM and at least one joint");
  for (const StepSample& s : steps) {
    if (s.foot != steps.front().foot)
      throw std::invalid_argument("macro: step " + s.source + " swings the other foot than " + steps.front().source);
    if (s.frames.rows() != steps.front().frames.rows() || s.frames.cols() != idx(dofs.size()) || s.frames.rows() < 2)
      throw std::invalid_argument("macro: step " + s.source + " has " + std::to_string(s.frames.rows()) + " x " +
                                  std::to_string(s.frames.cols()) + " frames");
  }
}

}  // namespace model_detail

using detail::idx;

Eigen::MatrixXd dct_basis(std::size_t frames, std::size_t k) {
  if (frames == 0 || k == 0 || k > frames) throw std::invalid_argument("macro: DCT basis needs 1 <= K <= F");
  Eigen::MatrixXd t(idx(frames), idx(k));
  const auto f = static_cast<double>(frames);
  for (std::size_t a = 0; a < k; ++a) {
    const double s = std::sqrt((a == 0 ? 1.0 : 2.0) / f);
    for (std::size_t i = 0; i < frames; ++i)
      t(idx(i), idx(a)) = s * std::cos(std::numbers::pi * (static_cast<double>(i) + 0.5) * static_cast<double>(a) / f);
  }
  return t;
}

Eigen::MatrixXd difference_transform(std::size_t frames) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(idx(frames), idx(frames));
  for (std::size_t k = 1; k < frames; ++k) {
    r(idx(k), idx(k - 1)) = -1.0;
    r(idx(k), idx(k)) = 1.0;
  }
  return r;
}

Eigen::MatrixXd to_action(const Eigen::MatrixXd& frames, const std::vector<bool>& circular) {
  if (frames.cols() != idx(circular.size())) throw std::invalid_argument("macro: circular flags do not match");
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(frames.rows(), frames.cols());
  for (Eigen::Index k = 1; k < frames.rows(); ++k) s.row(k) = frames.row(k) - frames.row(k - 1);  // R T
  for (Eigen::Index d = 0; d < s.cols(); ++d)
    if (circular[static_cast<std::size_t>(d)]) s.col(d) = (s.col(d).array() / 2.0).sin() * 2.0;
  return s;
}

Eigen::MatrixXd from_action(const Eigen::MatrixXd& action, const Eigen::RowVectorXd& start,
                            const std::vector<bool>& circular) {
  if (action.cols() != start.size() || action.cols() != idx(circular.size()) || action.rows() < 1)
    throw std::invalid_argument("macro: action, start and circular flags do not match");
  Eigen::MatrixXd t(action.rows(), action.cols());
  t.row(0) = start;
  for (Eigen::Index k = 1; k < action.rows(); ++k) {
    for (Eigen::Index d = 0; d < action.cols(); ++d) {
      double a = action(k, d);
      if (circular[static_cast<std::size_t>(d)]) {
        if (!(std::abs(a) <= 2.0)) throw std::domain_error("macro: a circular action value outside [-2, 2]");
        a = 2.0 * std::asin(a / 2.0);
      }
      t(k, d) = t(k - 1, d) + a;
    }
  }
  return t;
}

Eigen::MatrixXd BilinearModel::project(const Eigen::MatrixXd& f) const {
  return theta.transpose() * to_action(f, circular) * basis;
}

Eigen::MatrixXd BilinearModel::action(const Eigen::MatrixXd& c) const { return theta * c * basis.transpose(); }

Eigen::MatrixXd BilinearModel::trajectory(const Eigen::MatrixXd& c, const Eigen::RowVectorXd& start_frame) const {
  return from_action(action(c), start_frame, circular);
}

BilinearModel learn_model(const std::vector<StepSample>& steps, const std::vector<std::string>& dofs, std::size_t kt,
                          std::size_t ks) {
  model_detail::check_steps(steps, dofs);
  const auto frames = static_cast<std::size_t>(steps.front().frames.rows());
  if (kt < 1 || kt > frames) throw std::invalid_argument("macro: K_t must be in 1.." + std::to_string(frames));
  if (ks < 1 || ks > dofs.size())
    throw std::invalid_argument("macro: K_s must be in 1.." + std::to_string(dofs.size()));
  BilinearModel m;
  m.foot = steps.front().foot;
  m.frames = frames;
  m.dofs = dofs;
  m.circular.assign(dofs.size(), true);
  for (std::size_t d = dofs.size() - 3; d < dofs.size(); ++d) m.circular[d] = false;  // the COM
  m.theta = dct_basis(frames, kt);
  // The spatial basis: right singular vectors of every training action stacked (P F x n).
  Eigen::MatrixXd stacked(idx(steps.size() * frames), idx(dofs.size()));
  m.start = Eigen::RowVectorXd::Zero(idx(dofs.size()));
  for (std::size_t j = 0; j < steps.size(); ++j) {
    stacked.middleRows(idx(j * frames), idx(frames)) = to_action(steps[j].frames, m.circular);
    m.start += steps[j].frames.row(0);
    m.mean_end += steps[j].end;
  }
  m.start /= static_cast<double>(steps.size());
  m.mean_end /= static_cast<double>(steps.size());
  // JacobiSVD (QR-preconditioned for the tall matrix): the same V to rounding, and a third of BDCSVD's compile time
  // (12 s against 32 s for this file, g++ 12 -O3): docs/testing.md, "CI time".
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeThinV);
  m.basis = svd.matrixV().leftCols(idx(ks));
  for (const StepSample& s : steps) {
    m.coefficients.push_back(m.project(s.frames));
    m.sources.push_back(s.source);
  }
  return m;
}

ReconstructionError reconstruction_error(const BilinearModel& model, const std::vector<StepSample>& steps) {
  ReconstructionError e;
  double js = 0.0;
  double cs = 0.0;
  std::size_t jn = 0;
  std::size_t cn = 0;
  for (const StepSample& s : steps) {
    const Eigen::MatrixXd r = model.trajectory(model.project(s.frames), s.frames.row(0));
    for (Eigen::Index d = 0; d < r.cols(); ++d) {
      const Eigen::ArrayXd diff = (r.col(d) - s.frames.col(d)).array().abs();
      if (model.circular[static_cast<std::size_t>(d)]) {
        js += diff.square().sum();
        jn += static_cast<std::size_t>(diff.size());
        e.joint_max = std::max(e.joint_max, diff.maxCoeff());
      } else {
        cs += diff.square().sum();
        cn += static_cast<std::size_t>(diff.size());
        e.com_max = std::max(e.com_max, diff.maxCoeff());
      }
    }
  }
  e.steps = steps.size();
  e.joint_rms = jn > 0 ? std::sqrt(js / static_cast<double>(jn)) : 0.0;
  e.com_rms = cn > 0 ? std::sqrt(cs / static_cast<double>(cn)) : 0.0;
  return e;
}

RankSelection choose_ranks(const std::vector<StepSample>& train, const std::vector<StepSample>& held_out,
                           const std::vector<std::string>& dofs, std::size_t max_k, double joint_tolerance,
                           double com_tolerance) {
  model_detail::check_steps(train, dofs);
  if (held_out.empty()) throw std::invalid_argument("macro: no held-out steps");
  const auto frames = static_cast<std::size_t>(train.front().frames.rows());
  RankSelection sel;
  bool have = false;
  double best_rms = std::numeric_limits<double>::infinity();
  RankChoice best;
  for (std::size_t kt = 1; kt <= std::min(max_k, frames); ++kt) {
    for (std::size_t ks = 1; ks <= std::min(max_k, dofs.size()); ++ks) {
      RankChoice c{kt, ks, reconstruction_error(learn_model(train, dofs, kt, ks), held_out)};
      sel.table.push_back(c);
      if (c.held_out.joint_rms < best_rms) {
        best_rms = c.held_out.joint_rms;
        best = c;
      }
      const bool ok = c.held_out.joint_rms <= joint_tolerance && c.held_out.com_rms <= com_tolerance;
      if (ok && (!have || kt + ks < sel.chosen.kt + sel.chosen.ks ||
                 (kt + ks == sel.chosen.kt + sel.chosen.ks && ks < sel.chosen.ks))) {
        sel.chosen = c;
        have = true;
      }
    }
  }
  sel.within_tolerance = have;
  if (!have) sel.chosen = best;
  return sel;
}

void write_model(const BilinearModel& m, std::ostream& out) {
  out << "mrmha-macro-model 1\n# docs/macro_actions.md, \"Model file\"\n";
  out << "foot " << (m.foot == footstep::Foot::Left ? "left" : "right") << "\nframes " << m.frames << "\nkt " << m.kt()
      << "\nks " << m.ks() << "\ndofs";
  for (const std::string& d : m.dofs) out << ' ' << d;
  out << "\ncircular";
  for (bool c : m.circular) out << (c ? " 1" : " 0");
  out << std::setprecision(17) << "\nstart";
  for (Eigen::Index i = 0; i < m.start.size(); ++i) out << ' ' << m.start[i];
  out << "\nmean_end " << m.mean_end.x() << ' ' << m.mean_end.y() << ' ' << m.mean_end.z() << "\nbasis\n";
  auto mat = [&](const Eigen::MatrixXd& a) {
    for (Eigen::Index r = 0; r < a.rows(); ++r) {
      for (Eigen::Index c = 0; c < a.cols(); ++c) out << (c == 0 ? "" : " ") << a(r, c);
      out << '\n';
    }
  };
  mat(m.basis);
  out << "coefficients " << m.coefficients.size() << '\n';
  for (std::size_t j = 0; j < m.coefficients.size(); ++j) {
    out << "step " << m.sources[j] << '\n';
    mat(m.coefficients[j]);
  }
}

void write_model_file(const BilinearModel& model, const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw DatasetError(path.string() + ": cannot open for writing");
  write_model(model, f);
  f.close();
  if (!f) throw DatasetError(path.string() + ": write failed");
}

BilinearModel parse_model(const std::string& text, const std::string& name) {
  model_detail::LineReader in(text, name);
  BilinearModel m;
  std::vector<std::string> t = in.next();
  if (t.size() != 2 || t[0] != "mrmha-macro-model")
    in.fail("not a macro-action model (expected 'mrmha-macro-model 1')");
  if (t[1] != "1") in.fail("version " + t[1] + " is not supported (1 is)");
  const std::string foot = in.keyed("foot", 1)[0];
  if (foot != "left" && foot != "right") in.fail("the foot is 'left' or 'right', not '" + foot + "'");
  m.foot = foot == "left" ? footstep::Foot::Left : footstep::Foot::Right;
  m.frames = in.count(in.keyed("frames", 1)[0], "frames", 2, 10000);
  const std::size_t kt = in.count(in.keyed("kt", 1)[0], "kt", 1, m.frames);
  const std::size_t ks = in.count(in.keyed("ks", 1)[0], "ks", 1, kStepDofs);
  m.dofs = in.keyed("dofs", kStepDofs);
  for (const std::string& c : in.keyed("circular", kStepDofs)) {
    if (c != "0" && c != "1") in.fail("circular flags are 0 or 1, not '" + c + "'");
    m.circular.push_back(c == "1");
  }
  const std::vector<std::string> st = in.keyed("start", kStepDofs);
  m.start.resize(idx(kStepDofs));
  for (std::size_t i = 0; i < kStepDofs; ++i) m.start[idx(i)] = in.number(st[i], "start");
  const std::vector<std::string> me = in.keyed("mean_end", 3);
  for (int i = 0; i < 3; ++i) m.mean_end[i] = in.number(me[static_cast<std::size_t>(i)], "mean_end");
  (void)in.keyed("basis", 0);
  m.basis = in.matrix(kStepDofs, ks, "basis");
  const std::size_t n = in.count(in.keyed("coefficients", 1)[0], "coefficients", 1, 1000000);
  for (std::size_t j = 0; j < n; ++j) {
    m.sources.push_back(in.keyed("step", 1)[0]);
    m.coefficients.push_back(in.matrix(kt, ks, "coefficients of step " + m.sources.back()));
  }
  if (!in.next().empty()) in.fail("unexpected content after the last coefficient matrix");
  m.theta = dct_basis(m.frames, kt);
  return m;
}

BilinearModel read_model(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DatasetError(path.string() + ": cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return parse_model(s.str(), path.string());
}

}  // namespace mrmha::macro
