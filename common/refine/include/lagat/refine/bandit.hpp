#pragma once
// Thompson sampling over a few arms with rewards in [0, 1] (Beta-Bernoulli with
// fractional updates: alpha += r, beta += 1 - r), the online learner of the LNS
// refinement: which destroy heuristic and which group size (BALANCE, Phan et al.,
// AAAI 2024), and which of the most delayed agents seeds a group (ADDRESS, Phan et
// al., AAAI 2025). Deterministic given the random stream.
#include <random>
#include <vector>

namespace lagat {

class ThompsonBandit {
 public:
  explicit ThompsonBandit(int arms = 0) { reset(arms); }
  void reset(int arms);  // every arm back to the uniform prior Beta(1, 1)
  int arms() const { return static_cast<int>(alpha_.size()); }

  // The arm whose posterior draw is highest, among arms [0, limit) (all: limit < 0).
  int pick(std::mt19937_64& rng, int limit = -1) const;
  // Adds one outcome; r is clamped to [0, 1].
  void update(int arm, double r);
  // One posterior draw of an arm; extra_alpha/extra_beta (>= 0) add pseudo-counts of a
  // prior to this draw only (a learned prior that the arm's own outcomes outweigh).
  double draw(int arm, std::mt19937_64& rng, double extra_alpha = 0, double extra_beta = 0) const;
  // The posterior mean of an arm.
  double mean(int arm) const { return alpha_[arm] / (alpha_[arm] + beta_[arm]); }

 private:
  std::vector<double> alpha_, beta_;
};

// Draws from Beta(a, b) (a, b > 0) with two Gamma draws.
double sample_beta(double a, double b, std::mt19937_64& rng);

// A reward scale for gains of unknown size: each gain divided by the largest seen so
// far, so rewards lie in [0, 1] (0 for no gain).
class RewardScale {
 public:
  double operator()(double gain) {
    if (gain <= 0) return 0;
    if (gain > max_) max_ = gain;
    return gain / max_;
  }

 private:
  double max_ = 0;
};

}  // namespace lagat
