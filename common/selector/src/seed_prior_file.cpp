#include "lagat/selector/seed_prior_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace fs = std::filesystem;

namespace lagat {

namespace {

nlohmann::json to_json(const SeedFeatures& f, int count) {
  nlohmann::json a = nlohmann::json::array();
  for (int k = 0; k < count; ++k) a.push_back(f[k]);
  return a;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw Error(path + ": not a lagat seed prior: " + why);
}

double finite_number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number()) refuse(path, "no number \"" + key + "\"");
  const double x = j[key].get<double>();
  if (!(std::abs(x) <= 1e30)) refuse(path, "\"" + key + "\" is not a finite number");
  return x;
}

// The first `count` entries of *out from the array `key`; the others are left as they are.
void read_features(const nlohmann::json& j, const std::string& key, int count,
                   const std::string& path, SeedFeatures* out) {
  if (!j.contains(key) || !j[key].is_array() || static_cast<int>(j[key].size()) != count)
    refuse(path, "\"" + key + "\" is not an array of " + std::to_string(count) + " numbers");
  for (int k = 0; k < count; ++k) {
    const nlohmann::json& x = j[key][k];
    // nlohmann writes NaN and infinities as null; beyond 1e30 a float overflows in use.
    if (!x.is_number() || !(std::abs(x.get<double>()) <= 1e30))
      refuse(path, "\"" + key + "\"[" + std::to_string(k) + "] is not a finite number");
    (*out)[k] = x.get<float>();
  }
}

}  // namespace

std::string seed_prior_json(const SeedPrior& prior, const nlohmann::json& training) {
  nlohmann::json j;
  j["format"] = "lagat-seed-prior";
  j["version"] = kSeedPriorVersion;
  j["target_map"] = {{"fingerprint", prior.map_fingerprint}, {"name", prior.map_name}};
  nlohmann::json names = nlohmann::json::array();
  for (int k = 0; k < prior.features; ++k) names.push_back(std::string(seed_feature_names()[k]));
  j["features"] = names;
  j["mean"] = to_json(prior.mean, prior.features);
  j["scale"] = to_json(prior.scale, prior.features);
  j["weights"] = to_json(prior.weights, prior.features);
  j["bias"] = prior.bias;
  j["strength"] = prior.strength;
  j["training"] = training;
  return j.dump(2) + "\n";
}

void save_seed_prior(const std::string& path, const SeedPrior& prior,
                     const nlohmann::json& training) {
  write_file_atomically(path, seed_prior_json(prior, training));
}

SeedPrior load_seed_prior(const std::string& path) {
  return parse_seed_prior(read_file(path), path);
}

SeedPrior parse_seed_prior(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    refuse(path, "bad JSON at byte " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception& e) {  // e.g. a number beyond a double
    refuse(path, std::string("bad JSON: ") + e.what());
  }
  if (!j.is_object()) refuse(path, "not a JSON object");
  auto string_at = [&](const nlohmann::json& o, const char* key) -> std::string {
    const auto it = o.find(key);
    return it != o.end() && it->is_string() ? it->get<std::string>() : "";
  };
  if (string_at(j, "format") != "lagat-seed-prior")
    refuse(path, "no \"format\": \"lagat-seed-prior\"");
  const std::string reads = "this build reads version " + std::to_string(kSeedPriorVersion);
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer())
    refuse(path, "no integer \"version\" (" + reads + ")");
  if (version->get<long long>() != kSeedPriorVersion)
    refuse(path, "version " + std::to_string(version->get<long long>()) + ", " + reads);
  // The plan's features alone, or those and MAGAT*'s.
  const int count = j.contains("features") && j["features"].is_array()
                        ? static_cast<int>(j["features"].size())
                        : -1;
  if (count != kSeedPlanFeatureCount && count != kSeedFeatureCount)
    refuse(path, "its features are not this build's first " +
                     std::to_string(kSeedPlanFeatureCount) + " or all " +
                     std::to_string(kSeedFeatureCount));
  for (int k = 0; k < count; ++k)
    if (!j["features"][k].is_string() ||
        j["features"][k].get<std::string>() != seed_feature_names()[k])
      refuse(path, "feature " + std::to_string(k) + " is not this build's \"" +
                       std::string(seed_feature_names()[k]) + "\"");
  SeedPrior p;
  p.source = path;
  if (j.contains("target_map") && j["target_map"].is_object()) {
    p.map_fingerprint = string_at(j["target_map"], "fingerprint");
    p.map_name = string_at(j["target_map"], "name");
  }
  if (p.map_fingerprint.empty()) refuse(path, "no target_map.fingerprint");
  p.features = count;
  read_features(j, "mean", count, path, &p.mean);
  read_features(j, "scale", count, path, &p.scale);
  read_features(j, "weights", count, path, &p.weights);
  for (int k = 0; k < count; ++k)
    if (!(p.scale[k] > 0)) refuse(path, "scale[" + std::to_string(k) + "] is not positive");
  p.bias = finite_number(j, "bias", path);
  p.strength = finite_number(j, "strength", path);
  if (p.strength < 0) refuse(path, "\"strength\" is negative");
  return p;
}

std::vector<std::shared_ptr<const SeedPrior>> load_seed_priors(const std::string& path) {
  std::vector<std::shared_ptr<const SeedPrior>> out;
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    out.push_back(std::make_shared<const SeedPrior>(load_seed_prior(path)));
    return out;
  }
  for (const std::string& f : files_in_subfolders(path, kSeedPriorFile))
    out.push_back(std::make_shared<const SeedPrior>(load_seed_prior(f)));
  return out;
}

}  // namespace lagat
