#include "lagat/refine/seed_prior.hpp"

#include <cmath>

#include "lagat/util/error.hpp"

namespace lagat {

double SeedPrior::probability(const SeedFeatures& f) const {
  const double z = logit(f);
  return z >= 0 ? 1 / (1 + std::exp(-z)) : std::exp(z) / (1 + std::exp(z));
}

void check_seed_prior_map(const SeedPrior& prior, const Grid& grid) {
  const std::string fp = map_fingerprint(grid);
  if (prior.map_fingerprint != fp)
    throw Error(prior.source + ": a seed prior trained on map " + prior.map_name + " (" +
                prior.map_fingerprint + "), not on map " + grid.name() + " (" + fp + ")");
}

}  // namespace lagat
