#pragma once
// A learned prior for agent-walk's seed (SeedRule::kLearned): logistic regression over
// an agent's SeedFeatures, the probability that a group seeded by that agent lowers the
// plan's cost. Trained per map from counterfactual labels (`dataset lns-log`, `train
// selector`); read and written by lagat/selector/seed_prior_file.hpp. Microseconds per
// decision: one dot product per candidate.
#include <array>
#include <cmath>
#include <string>

#include "lagat/mapf/grid.hpp"
#include "lagat/refine/seed_features.hpp"

namespace lagat {

inline SeedFeatures unit_scale() {
  SeedFeatures s;
  s.fill(1.0f);
  return s;
}

struct SeedPrior {
  std::string map_fingerprint;  // the map it was trained on (map_fingerprint)
  std::string map_name;
  std::string source;  // the file it was read from (result.txt's selector=)
  // Standardisation: (x - mean) / scale, scale > 0 (1 for the features it was not fitted on).
  SeedFeatures mean{}, scale = unit_scale();
  SeedFeatures weights{};
  // The features it was fitted on: the first kSeedPlanFeatureCount (the plan's alone) or
  // all kSeedFeatureCount (with MAGAT*'s); the weights of the others are 0.
  int features = kSeedFeatureCount;
  double bias = 0;
  // Pseudo-counts the prior lends each candidate's Beta posterior (ADDRESS's success
  // counts): a candidate's own outcomes outweigh it after a few groups.
  double strength = 4;

  // A NaN feature (model signals not yet at hand) counts as its training mean.
  double logit(const SeedFeatures& f) const {
    double z = bias;
    for (int k = 0; k < features; ++k)
      if (!std::isnan(f[k])) z += weights[k] * (f[k] - mean[k]) / scale[k];
    return z;
  }
  // Whether it needs ModelSignals (the refinement then runs MAGAT* beside it).
  bool uses_model() const {
    return features > kModelNllFeature &&
           (weights[kModelNllFeature] != 0 || weights[kModelWantsMoveFeature] != 0);
  }
  double probability(const SeedFeatures& f) const;
};

// Throws lagat::Error naming the prior's file when it was trained on another map than
// `grid` (by map_fingerprint).
void check_seed_prior_map(const SeedPrior& prior, const Grid& grid);

}  // namespace lagat
