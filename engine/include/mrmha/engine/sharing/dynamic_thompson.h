#pragma once
// Dynamic Thompson Sampling belief (Gupta, Granmo, Agrawala, "Thompson
// sampling for dynamic multi-armed bandits", ICMLA 2011).
//
// Each arm (here: an inadmissible queue of MHA*) keeps a Beta(alpha, beta)
// belief over its Bernoulli reward rate. An observed reward r in {0, 1} updates
// it with window C:
//     if alpha + beta < C:  alpha += r;  beta += 1 - r
//     else:                 alpha = (alpha + r) * C / (C + 1)
//                           beta  = (beta + 1 - r) * C / (C + 1)
// so that alpha + beta never grows past C and old observations fade
// geometrically: the belief tracks a reward rate that changes over time.
//
// In MHA* (section 2.5.2) the reward of an expansion from queue i is 1 when the
// expanded state improved the best h_i value that queue has expanded so far.

#include <random>

namespace mrmha {

struct DtsParameters {
  /// Window C: the largest alpha + beta. Small C forgets fast. Default 10:
  /// the belief follows the last ~10 expansions of its queue, quick enough to
  /// notice a queue stuck in a depression within a few dozen expansions.
  double window = 10.0;
  /// Prior Beta(1, 1): uniform, mean 0.5.
  double alpha0 = 1.0;
  double beta0 = 1.0;
};

class DtsBelief {
 public:
  DtsBelief() = default;
  DtsBelief(double alpha, double beta) : alpha_(alpha), beta_(beta) {}

  void update(double reward, double window) {
    if (alpha_ + beta_ < window) {
      alpha_ += reward;
      beta_ += 1.0 - reward;
    } else {
      const double scale = window / (window + 1.0);
      alpha_ = (alpha_ + reward) * scale;
      beta_ = (beta_ + 1.0 - reward) * scale;
    }
  }

  [[nodiscard]] double mean() const noexcept { return alpha_ / (alpha_ + beta_); }
  [[nodiscard]] double alpha() const noexcept { return alpha_; }
  [[nodiscard]] double beta() const noexcept { return beta_; }

  /// A draw from Beta(alpha, beta).
  template <class Rng>
  [[nodiscard]] double sample(Rng& rng) const {
    std::gamma_distribution<double> ga(alpha_, 1.0);
    std::gamma_distribution<double> gb(beta_, 1.0);
    const double x = ga(rng);
    const double y = gb(rng);
    return x + y > 0.0 ? x / (x + y) : 0.5;
  }

 private:
  double alpha_ = 1.0;
  double beta_ = 1.0;
};

}  // namespace mrmha
