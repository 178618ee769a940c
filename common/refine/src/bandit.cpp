#include "lagat/refine/bandit.hpp"

#include <algorithm>

namespace lagat {

void ThompsonBandit::reset(int arms) {
  alpha_.assign(arms, 1.0);
  beta_.assign(arms, 1.0);
}

double sample_beta(double a, double b, std::mt19937_64& rng) {
  const double x = std::gamma_distribution<double>(a, 1.0)(rng);
  const double y = std::gamma_distribution<double>(b, 1.0)(rng);
  return x + y > 0 ? x / (x + y) : 0.5;
}

double ThompsonBandit::draw(int arm, std::mt19937_64& rng, double extra_alpha,
                            double extra_beta) const {
  return sample_beta(alpha_[arm] + extra_alpha, beta_[arm] + extra_beta, rng);
}

int ThompsonBandit::pick(std::mt19937_64& rng, int limit) const {
  const int n = limit < 0 ? arms() : std::min(limit, arms());
  int best = 0;
  double best_draw = -1;
  for (int k = 0; k < n; ++k) {
    const double d = draw(k, rng);
    if (d > best_draw) {
      best_draw = d;
      best = k;
    }
  }
  return best;
}

void ThompsonBandit::update(int arm, double r) {
  r = std::clamp(r, 0.0, 1.0);
  alpha_[arm] += r;
  beta_[arm] += 1 - r;
}

}  // namespace lagat
