#pragma once
// What the learned seed prior (seed_prior.hpp) sees of an agent that could seed an
// agent-walk group: its delay, how busy and how narrow the cells of its path are, and
// how much traffic crosses its goal, and (when a learned policy runs beside the
// refinement: seed_signals.hpp) what MAGAT* thinks of its moves. The same functions
// serve the labels (`dataset lns-log`) and the refinement, so both see identical features.
#include <array>
#include <string_view>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

// The first kSeedPlanFeatureCount come from the plan alone; the last two from the model
// (ModelSignals): NaN when no signals are at hand, which the prior reads as "unknown"
// (SeedPrior::logit: as the training mean).
inline constexpr int kSeedPlanFeatureCount = 9;
inline constexpr int kSeedFeatureCount = 11;
inline constexpr int kModelNllFeature = 9;
inline constexpr int kModelWantsMoveFeature = 10;
using SeedFeatures = std::array<float, kSeedFeatureCount>;
// The features' names, in order (stored with the labels and the model file).
const std::array<std::string_view, kSeedFeatureCount>& seed_feature_names();

// Features of `agent` (path paths[agent], its delay = cost minus its lower bound) among
// the candidates, `rank` its place in the candidates' delay order (0 = most delayed) of
// `candidates`. `ct` must hold exactly `paths`. O(length of the agent's path).
// delay_rank's value: `rank` (0 = most delayed) over the candidates' count.
inline float delay_rank_feature(int rank, int candidates) {
  return candidates > 1 ? static_cast<float>(static_cast<double>(rank) / candidates) : 0.0f;
}
inline constexpr int kDelayRankFeature = 7;  // its index in SeedFeatures

// The model features are left NaN.
SeedFeatures seed_features(int agent, const Paths& paths, const std::vector<int>& delay,
                           const DistTable& dist, const CollisionTable& ct, int rank,
                           int candidates);
// Sets the model features of `agent` from `signals` (NaN when nullptr).
void set_model_features(int agent, const ModelSignals* signals, SeedFeatures* f);

}  // namespace lagat
