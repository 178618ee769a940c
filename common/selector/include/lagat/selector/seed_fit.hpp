#pragma once
// Fits the learned seed prior (SeedPrior) to counterfactual labels, on standardised
// SeedFeatures, holding out a share of the instances to measure it.
// - SeedFitTarget::kGain (default): a ridge regression of the gain ranks the candidates
//   (what a seed's group is expected to remove), then a logistic fit of "the group
//   lowered the cost" on that score calibrates it (Platt scaling), so the prior's
//   probability is a success rate, as the seed posteriors count, ordered by gain.
// - kSuccess: L2-regularised logistic regression of success on the features directly.
// Both by Eigen (closed form; Newton's method). Measured on the held-out rows: log loss
// against the base rate, AUC, and per held-out decision the gain of the seed the prior
// ranks first against the most delayed one's, a random candidate's and the best
// candidate's (the oracle).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "lagat/refine/seed_prior.hpp"
#include "lagat/selector/seed_labels.hpp"

namespace lagat {

enum class SeedFitTarget { kGain, kSuccess };
const char* to_string(SeedFitTarget t);
SeedFitTarget parse_seed_fit_target(const std::string& name);  // throws lagat::Error

struct SeedFitOptions {
  SeedFitTarget target = SeedFitTarget::kGain;
  double l2 = 1e-2;       // on the standardised weights, per row
  int iterations = 30;    // Newton steps at most
  double holdout = 0.25;  // share of the instances (of the decisions when one instance)
  double strength = 4;    // SeedPrior::strength of the result
  // Fit on MAGAT*'s features too (when every row has them), else on the plan's alone.
  bool model_features = true;
};

struct SeedFitReport {
  int features = 0;  // how many of SeedFeatures the fit used (SeedPrior::features)
  int64_t train_rows = 0, test_rows = 0, test_decisions = 0;
  double base_rate = 0;  // training rows that improved
  double test_log_loss = 0, test_log_loss_base = 0, test_auc = 0;
  // Mean gain per held-out decision of the seed each rule takes.
  double gain_prior_first = 0, gain_most_delayed = 0, gain_random = 0, gain_oracle = 0;
  nlohmann::json to_json() const;
};

// Whether every row has the model features (labels made with a model beside the LNS).
bool labels_have_model_features(const SeedLabels& labels);

// Throws when there are fewer than two decisions or no row of either outcome.
SeedPrior fit_seed_prior(const SeedLabels& labels, const SeedFitOptions& options,
                         SeedFitReport* report);

}  // namespace lagat
