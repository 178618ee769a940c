#include "lagat/refine/seed_prior.hpp"

#include <cmath>

namespace lagat {

double SeedPrior::probability(const SeedFeatures& f) const {
  const double z = logit(f);
  return z >= 0 ? 1 / (1 + std::exp(-z)) : std::exp(z) / (1 + std::exp(z));
}

}  // namespace lagat
