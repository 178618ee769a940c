#include "lagat/selector/seed_prior_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace fs = std::filesystem;

namespace lagat {

namespace {

nlohmann::json to_json(const SeedFeatures& f) {
  nlohmann::json a = nlohmann::json::array();
  for (float x : f) a.push_back(x);
  return a;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(path + ": not a lagat seed prior: " + why);
}

double finite_number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number()) refuse(path, "no number \"" + key + "\"");
  const double x = j[key].get<double>();
  if (!std::isfinite(x)) refuse(path, "\"" + key + "\" is not finite");
  return x;
}

SeedFeatures features_of(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_array() ||
      static_cast<int>(j[key].size()) != kSeedFeatureCount)
    refuse(path,
           "\"" + key + "\" is not an array of " + std::to_string(kSeedFeatureCount) + " numbers");
  SeedFeatures f{};
  for (int k = 0; k < kSeedFeatureCount; ++k) {
    const nlohmann::json& x = j[key][k];
    // nlohmann writes NaN and infinities as null.
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      refuse(path, "\"" + key + "\"[" + std::to_string(k) + "] is not a finite number");
    f[k] = x.get<float>();
  }
  return f;
}

}  // namespace

void save_seed_prior(const std::string& path, const SeedPrior& prior,
                     const nlohmann::json& training) {
  nlohmann::json j;
  j["format"] = "lagat-seed-prior";
  j["version"] = kSeedPriorVersion;
  j["target_map"] = {{"fingerprint", prior.map_fingerprint}, {"name", prior.map_name}};
  nlohmann::json names = nlohmann::json::array();
  for (std::string_view n : seed_feature_names()) names.push_back(std::string(n));
  j["features"] = names;
  j["mean"] = to_json(prior.mean);
  j["scale"] = to_json(prior.scale);
  j["weights"] = to_json(prior.weights);
  j["bias"] = prior.bias;
  j["strength"] = prior.strength;
  j["training"] = training;
  write_file_atomically(path, j.dump(2) + "\n");
}

SeedPrior load_seed_prior(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    refuse(path, "bad JSON at byte " + std::to_string(e.byte));
  }
  if (!j.is_object() || j.value("format", "") != "lagat-seed-prior")
    refuse(path, "no \"format\": \"lagat-seed-prior\"");
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kSeedPriorVersion)
    refuse(path, "version " + (j.contains("version") ? j["version"].dump() : "missing") +
                     ", this build reads version " + std::to_string(kSeedPriorVersion));
  if (!j.contains("features") || !j["features"].is_array() ||
      static_cast<int>(j["features"].size()) != kSeedFeatureCount)
    refuse(path, "its features are not this build's " + std::to_string(kSeedFeatureCount));
  for (int k = 0; k < kSeedFeatureCount; ++k)
    if (!j["features"][k].is_string() ||
        j["features"][k].get<std::string>() != seed_feature_names()[k])
      refuse(path, "feature " + std::to_string(k) + " is " + j["features"][k].dump() +
                       ", this build's is \"" + std::string(seed_feature_names()[k]) + "\"");
  SeedPrior p;
  p.source = path;
  const nlohmann::json& map = j.value("target_map", nlohmann::json::object());
  p.map_fingerprint = map.value("fingerprint", "");
  p.map_name = map.value("name", "");
  if (p.map_fingerprint.empty()) refuse(path, "no target_map.fingerprint");
  p.mean = features_of(j, "mean", path);
  p.scale = features_of(j, "scale", path);
  p.weights = features_of(j, "weights", path);
  for (int k = 0; k < kSeedFeatureCount; ++k)
    if (!(p.scale[k] > 0)) refuse(path, "scale[" + std::to_string(k) + "] is not positive");
  p.bias = finite_number(j, "bias", path);
  p.strength = finite_number(j, "strength", path);
  if (p.strength < 0) refuse(path, "\"strength\" is negative");
  return p;
}

SeedPrior load_seed_prior_for(const std::string& path, const Grid& grid) {
  SeedPrior p = load_seed_prior(path);
  const std::string fp = map_fingerprint(grid);
  if (p.map_fingerprint != fp)
    throw Error(path + ": trained on map " + (p.map_name.empty() ? "?" : p.map_name) + " (" +
                p.map_fingerprint + "), not on this map (" + fp + ")");
  return p;
}

std::vector<std::shared_ptr<const SeedPrior>> load_seed_priors(const std::string& path) {
  std::vector<std::shared_ptr<const SeedPrior>> out;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    out.push_back(std::make_shared<const SeedPrior>(load_seed_prior(path)));
    return out;
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const fs::path file = entry.path() / kSeedPriorFile;
    if (fs::is_regular_file(file, ec)) files.push_back(file.string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& f : files)
    out.push_back(std::make_shared<const SeedPrior>(load_seed_prior(f)));
  return out;
}

}  // namespace lagat
