#pragma once
// What the learned seed prior (seed_prior.hpp) sees of an agent that could seed an
// agent-walk group: its delay, how busy and how narrow the cells of its path are, and
// how much traffic crosses its goal. The same function serves the labels
// (`dataset lns-log`) and the refinement, so both see identical features.
#include <array>
#include <string_view>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

inline constexpr int kSeedFeatureCount = 9;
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

SeedFeatures seed_features(int agent, const Paths& paths, const std::vector<int>& delay,
                           const DistTable& dist, const CollisionTable& ct, int rank,
                           int candidates);

}  // namespace lagat
