#pragma once
// The learned seed prior's file, models/<map>/selector.json beside the map's MAGAT*
// model: {"format": "lagat-seed-prior", "version": 1, "target_map": {"fingerprint",
// "name"}, "features": [names], "mean", "scale", "weights", "bias", "strength",
// "training": {...}}. Reading refuses another format or version, other features, a
// wrong length, a non-finite number or a non-positive scale, naming the file.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/refine/seed_prior.hpp"

namespace lagat {

inline constexpr const char* kSeedPriorFile = "selector.json";
inline constexpr int kSeedPriorVersion = 1;

// `training` (how it was trained, on what, its held-out metrics) is stored as given.
void save_seed_prior(const std::string& path, const SeedPrior& prior,
                     const nlohmann::json& training);
// The file's text (what save_seed_prior writes).
std::string seed_prior_json(const SeedPrior& prior, const nlohmann::json& training);
SeedPrior load_seed_prior(const std::string& path);
// load_seed_prior on text already read; `origin` names it in errors and is its source.
SeedPrior parse_seed_prior(const std::string& text, const std::string& origin);

// The prior `path` names, or every DIR/*/selector.json when it is a folder (in the
// sub-folders' order; each read by load_seed_prior, so a damaged one is an error naming it).
std::vector<std::shared_ptr<const SeedPrior>> load_seed_priors(const std::string& path);

}  // namespace lagat
