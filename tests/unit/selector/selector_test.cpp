#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "lagat/gen/layouts.hpp"
#include "lagat/h5/h5_file.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/model_spec/model_catalog.hpp"
#include "lagat/selector/seed_fit.hpp"
#include "lagat/selector/seed_labels.hpp"
#include "lagat/selector/seed_prior_file.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "unit/refine/refine_cases.hpp"

namespace fs = std::filesystem;

namespace lagat {
namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lagat_selector_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

SeedPrior some_prior(const Grid& grid) {
  SeedPrior p;
  p.map_fingerprint = map_fingerprint(grid);
  p.map_name = grid.name();
  for (int k = 0; k < kSeedFeatureCount; ++k) {
    p.mean[k] = 0.1f * k;
    p.scale[k] = 1 + 0.5f * k;
    p.weights[k] = 0.25f * (k % 3) - 0.2f;
  }
  p.bias = -2.5;
  p.strength = 3;
  return p;
}

// Equal feature rows, NaN (the model's features without a model) equal to NaN.
bool same_features(const std::vector<SeedFeatures>& a, const std::vector<SeedFeatures>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < kSeedFeatureCount; ++k)
      if (!(a[i][k] == b[i][k] || (std::isnan(a[i][k]) && std::isnan(b[i][k])))) return false;
  return true;
}

void expect_refused(const std::string& path, const std::string& why) {
  try {
    load_seed_prior(path);
    FAIL() << "accepted " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(SeedPriorFile, RoundTripsAndRefusesAnotherMap) {
  const fs::path d = temp_dir("roundtrip");
  std::mt19937_64 rng(1);
  auto grid = test::random_grid(8, 8, 0.1, rng);
  const SeedPrior p = some_prior(*grid);
  const std::string path = (d / "selector.json").string();
  save_seed_prior(path, p, {{"note", "test"}});
  const SeedPrior q = load_seed_prior(path);
  check_seed_prior_map(q, *grid);
  EXPECT_EQ(q.map_fingerprint, p.map_fingerprint);
  EXPECT_EQ(q.source, path);
  EXPECT_EQ(q.mean, p.mean);
  EXPECT_EQ(q.scale, p.scale);
  EXPECT_EQ(q.weights, p.weights);
  EXPECT_DOUBLE_EQ(q.bias, p.bias);
  EXPECT_DOUBLE_EQ(q.strength, p.strength);
  SeedFeatures f{};
  f[2] = 1.5f;
  EXPECT_DOUBLE_EQ(q.probability(f), p.probability(f));
  auto other = test::random_grid(8, 8, 0.3, rng);
  EXPECT_THROW(check_seed_prior_map(q, *other), Error);
  // A folder: its */selector.json, found by map.
  fs::create_directories(d / "a");
  fs::copy_file(path, d / "a" / "selector.json");
  const auto priors = load_seed_priors(d.string());
  ASSERT_EQ(priors.size(), 1u);
  EXPECT_EQ(priors[0]->map_fingerprint, p.map_fingerprint);
  // A prior fitted on the plan's features alone lists those and round-trips so.
  SeedPrior plan_only = p;
  plan_only.features = kSeedPlanFeatureCount;
  for (int k = kSeedPlanFeatureCount; k < kSeedFeatureCount; ++k) {
    plan_only.weights[k] = 0;
    plan_only.mean[k] = 0;
    plan_only.scale[k] = 1;
  }
  const std::string plan_path = (d / "plan.json").string();
  save_seed_prior(plan_path, plan_only, {});
  const nlohmann::json pj = nlohmann::json::parse(read_file(plan_path));
  EXPECT_EQ(pj["features"].size(), static_cast<size_t>(kSeedPlanFeatureCount));
  EXPECT_EQ(pj["weights"].size(), static_cast<size_t>(kSeedPlanFeatureCount));
  const SeedPrior r = load_seed_prior(plan_path);
  EXPECT_EQ(r.features, kSeedPlanFeatureCount);
  EXPECT_EQ(r.weights, plan_only.weights);
  EXPECT_EQ(r.scale, plan_only.scale);
  EXPECT_FALSE(r.uses_model());
  EXPECT_TRUE(q.uses_model());
}

TEST(SeedPriorFile, RefusesWrongVersionFeaturesNaNAndScale) {
  const fs::path d = temp_dir("reject");
  std::mt19937_64 rng(2);
  auto grid = test::random_grid(6, 6, 0.1, rng);
  const std::string good = (d / "good.json").string();
  save_seed_prior(good, some_prior(*grid), {});
  const nlohmann::json j = nlohmann::json::parse(read_file(good));
  auto variant = [&](const std::string& name, auto edit) {
    nlohmann::json k = j;
    edit(k);
    const std::string path = (d / name).string();
    write_file_atomically(path, k.dump());
    return path;
  };
  expect_refused(variant("v2.json", [](nlohmann::json& k) { k["version"] = 2; }), "version 2");
  expect_refused(variant("fmt.json", [](nlohmann::json& k) { k["format"] = "other"; }), "format");
  expect_refused(variant("ten.json", [](nlohmann::json& k) { k["features"].erase(10); }),
                 "features are not");
  expect_refused(variant("feat.json", [](nlohmann::json& k) { k["features"][3] = "x"; }),
                 "feature 3");
  expect_refused(variant("nan.json", [](nlohmann::json& k) { k["weights"][1] = nullptr; }),
                 "\"weights\"[1]");
  expect_refused(variant("short.json", [](nlohmann::json& k) { k["mean"].erase(0); }), "\"mean\"");
  expect_refused(variant("scale.json", [](nlohmann::json& k) { k["scale"][0] = 0; }), "scale[0]");
  expect_refused(variant("nomap.json", [](nlohmann::json& k) { k.erase("target_map"); }),
                 "fingerprint");
  const std::string bad = (d / "bad.json").string();
  write_file_atomically(bad, "{\"format\": ");
  expect_refused(bad, "bad JSON");
}

test::RefineCase labels_case() { return test::refine_case(11, 12, 0.15, 24, 3); }

// A short labelling run bounded by its step count (deterministic given the seed).
SeedLogOptions short_log(long long steps) {
  SeedLogOptions o;
  o.seconds = 60;
  o.max_steps = steps;
  o.sample_every = 10;
  o.top_k = 6;
  o.max_group_size = 4;
  o.seed = 9;
  return o;
}

TEST(SeedLabels, LoggingIsDeterministicGivenTheSeedAndRoundTrips) {
  test::RefineCase c = labels_case();
  const SeedLogOptions o = short_log(120);
  SeedLabels a, b;
  a.map_fingerprint = b.map_fingerprint = map_fingerprint(*c.ins.grid);
  log_seed_trials(c.ins, *c.dist, c.plan, o, "i0", &a);
  log_seed_trials(c.ins, *c.dist, c.plan, o, "i0", &b);
  ASSERT_GT(a.rows(), 0);
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_TRUE(same_features(a.features, b.features));
  EXPECT_TRUE(std::isnan(a.features[0][kModelNllFeature]));  // no model beside it
  EXPECT_EQ(a.decisions(), 12);                              // every 10th of 120 steps
  int improved = 0;
  for (int32_t g : a.gain) improved += g > 0;
  EXPECT_GT(improved, 0);

  const fs::path d = temp_dir("labels");
  const std::string path = (d / "labels.h5").string();
  a.map_name = "m";
  write_seed_labels(path, a);
  const SeedLabels r = read_seed_labels(path);
  EXPECT_TRUE(same_features(r.features, a.features));
  EXPECT_EQ(r.gain, a.gain);
  EXPECT_EQ(r.replanned, a.replanned);
  EXPECT_EQ(r.decision, a.decision);
  EXPECT_EQ(r.instances, a.instances);
  EXPECT_EQ(r.map_fingerprint, a.map_fingerprint);
  // Another map's labels do not join these.
  SeedLabels other = a;
  other.map_fingerprint = "0000000000000000";
  SeedLabels joined = a;
  EXPECT_THROW(joined.append(other), Error);
  joined.append(a);
  EXPECT_EQ(joined.decisions(), 2 * a.decisions());
  EXPECT_EQ(joined.instances.size(), 2u);
}

// A board whose worker publishes, for each plan offered, nll = the agent's path length and
// wants_move = 1 / (1 + its index).
class PathLengthBoard : public SeedSignalBoard {
 public:
  PathLengthBoard()
      : thread_([this] {
          Paths plan;
          while (take_plan(&plan)) {
            ModelSignals s;
            for (size_t i = 0; i < plan.size(); ++i) {
              s.nll.push_back(static_cast<float>(plan[i].size()));
              s.wants_move.push_back(1.0f / (1 + i));
            }
            publish(std::move(s));
          }
        }) {}
  ~PathLengthBoard() override {
    close();
    thread_.join();
  }
  std::string source() const override { return "path-length"; }

 private:
  std::thread thread_;
};

// With signals beside it, every row has the model's features (the first decision waits
// for the first plan's), the labels name their source, and labels of another source (or
// none) do not join them.
TEST(SeedLabels, RecordTheModelFeaturesFromTheBoard) {
  test::RefineCase c = labels_case();
  SeedLogOptions o = short_log(60);
  o.signals = [](const Instance&, const SeedPrior*) { return std::make_shared<PathLengthBoard>(); };
  SeedLabels a;
  a.map_fingerprint = map_fingerprint(*c.ins.grid);
  log_seed_trials(c.ins, *c.dist, c.plan, o, "i0", &a);
  ASSERT_GT(a.rows(), 0);
  EXPECT_TRUE(labels_have_model_features(a));
  EXPECT_EQ(a.signal_model, "path-length");
  for (const SeedFeatures& f : a.features) {
    EXPECT_GE(f[kModelNllFeature], 1.0f);  // a path's length
    EXPECT_GT(f[kModelWantsMoveFeature], 0.0f);
  }
  const fs::path d = temp_dir("labels_model");
  const std::string path = (d / "labels.h5").string();
  a.map_name = "m";
  write_seed_labels(path, a);
  const SeedLabels r = read_seed_labels(path);
  EXPECT_EQ(r.signal_model, "path-length");
  EXPECT_TRUE(same_features(r.features, a.features));
  SeedLabels plain;
  o.signals = nullptr;
  plain.map_fingerprint = a.map_fingerprint;
  log_seed_trials(c.ins, *c.dist, c.plan, o, "i1", &plain);
  EXPECT_TRUE(plain.signal_model.empty());
  SeedLabels joined = a;
  EXPECT_THROW(joined.append(plain), Error);
}

TEST(SeedLabels, RefusesAnotherFileAndNonFiniteFeatures) {
  const fs::path d = temp_dir("labels_bad");
  const std::string other = (d / "other.h5").string();
  {
    h5::File f = h5::File::create(other);
    f.write_attr_string("format", "lagat-dataset");
    f.close();
  }
  EXPECT_THROW(read_seed_labels(other), Error);
  SeedLabels l;
  l.map_fingerprint = "f";
  SeedFeatures f{};
  f[4] = std::nanf("");
  l.features = {f};
  l.gain = {1};
  l.replanned = {1};
  l.decision = {0};
  l.instance = {0};
  l.instances = {"x"};
  const std::string nan = (d / "nan.h5").string();
  write_seed_labels(nan, l);
  try {
    read_seed_labels(nan);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_seed_labels((d / "empty.h5").string(), SeedLabels{}), Error);
  EXPECT_FALSE(fs::exists(d / "empty.h5"));
}

// Synthetic labels, 8 instances x 40 decisions x 16 candidates of standard normal
// features (delay_rank: the candidate's place), where a group succeeds with probability
// logistic(2 x[signal] - 2) and then removes 1..3.
SeedLabels synthetic_labels(uint64_t seed, int signal) {
  SeedLabels l;
  l.map_fingerprint = "f";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise;
  std::uniform_real_distribution<double> u;
  for (int inst = 0; inst < 8; ++inst) {
    l.instances.push_back("i" + std::to_string(inst));
    for (int dec = 0; dec < 40; ++dec) {
      const int64_t decision = l.decisions();
      for (int r = 0; r < 16; ++r) {
        SeedFeatures f{};
        for (int k = 0; k < kSeedFeatureCount; ++k) f[k] = static_cast<float>(noise(rng));
        f[kDelayRankFeature] = r / 16.0f;
        const double p = 1 / (1 + std::exp(-(2.0 * f[signal] - 2.0)));
        const bool y = u(rng) < p;
        l.features.push_back(f);
        l.gain.push_back(y ? 1 + static_cast<int>(3 * u(rng)) : 0);
        l.replanned.push_back(1);
        l.decision.push_back(decision);
        l.instance.push_back(inst);
      }
    }
  }
  return l;
}

// Success follows feature 0: the fit finds a positive weight on it, ranks held-out rows
// well (AUC), and its first pick beats a random candidate's gain.
TEST(SeedFit, RecoversASyntheticSignal) {
  const SeedLabels l = synthetic_labels(4, 0);
  SeedFitReport rep;
  const SeedPrior p = fit_seed_prior(l, SeedFitOptions{}, &rep);
  EXPECT_GT(p.weights[0], 1.0);
  for (int k = 1; k < kSeedFeatureCount; ++k) EXPECT_LT(std::abs(p.weights[k]), 0.3) << k;
  EXPECT_GT(rep.test_auc, 0.75);
  EXPECT_LT(rep.test_log_loss, rep.test_log_loss_base);
  EXPECT_GT(rep.gain_prior_first, rep.gain_random);
  EXPECT_EQ(rep.test_decisions, 2 * 40);  // instances 3 and 7 held out
  // Deterministic: the same labels give the same prior.
  const SeedPrior q = fit_seed_prior(l, SeedFitOptions{}, nullptr);
  EXPECT_EQ(p.weights, q.weights);
  // The success target finds the same signal.
  SeedFitOptions success;
  success.target = parse_seed_fit_target("success");
  SeedFitReport srep;
  const SeedPrior s = fit_seed_prior(l, success, &srep);
  EXPECT_GT(s.weights[0], 1.0);
  EXPECT_GT(srep.test_auc, 0.75);
  EXPECT_THROW(parse_seed_fit_target("loss"), Error);
  // Too little to learn from.
  SeedLabels one;
  one.features = {l.features[0]};
  one.gain = {0};
  one.replanned = {1};
  one.decision = {0};
  one.instance = {0};
  one.instances = {"x"};
  EXPECT_THROW(fit_seed_prior(one, SeedFitOptions{}, nullptr), Error);
}

// Labels whose success follows the model's nll: the fit with the model's features finds
// it; without them (asked, or the labels lack them) it uses the plan's nine alone.
TEST(SeedFit, UsesTheModelFeaturesWhenTheLabelsHaveThem) {
  SeedLabels l = synthetic_labels(5, kModelNllFeature);
  ASSERT_TRUE(labels_have_model_features(l));
  SeedFitReport rep;
  const SeedPrior with = fit_seed_prior(l, SeedFitOptions{}, &rep);
  EXPECT_EQ(with.features, kSeedFeatureCount);
  EXPECT_EQ(rep.features, kSeedFeatureCount);
  EXPECT_GT(with.weights[kModelNllFeature], 1.0);
  EXPECT_TRUE(with.uses_model());
  EXPECT_GT(rep.test_auc, 0.75);
  SeedFitOptions plan_only;
  plan_only.model_features = false;
  const SeedPrior without = fit_seed_prior(l, plan_only, &rep);
  EXPECT_EQ(without.features, kSeedPlanFeatureCount);
  EXPECT_EQ(without.weights[kModelNllFeature], 0.0f);
  EXPECT_FALSE(without.uses_model());
  EXPECT_LT(rep.test_auc, 0.6);  // the plan's features carry no signal here
  l.features[3][kModelWantsMoveFeature] = std::nanf("");  // one row without: none are used
  EXPECT_FALSE(labels_have_model_features(l));
  EXPECT_EQ(fit_seed_prior(l, SeedFitOptions{}, nullptr).features, kSeedPlanFeatureCount);
}

// The shipped priors (models/<map>/selector.json) load and match their built-in map.
TEST(SeedPriorFile, ShippedPriorsLoadForTheirMaps) {
  const std::string dir = default_models_dir();
  if (dir.empty()) GTEST_SKIP() << "no models folder";
  for (const char* map : {"dense-room", "dense-maze", "dense-warehouse"}) {
    const std::string path = dir + "/" + map + "/selector.json";
    if (!fs::exists(path)) GTEST_SKIP() << path << " absent";
    const std::optional<Grid> grid = gen::builtin_layout(map);
    ASSERT_TRUE(grid.has_value()) << map;
    const SeedPrior p = load_seed_prior(path);
    check_seed_prior_map(p, *grid);
    EXPECT_GT(p.strength, 0) << path;
  }
  const auto priors = load_seed_priors(dir);
  EXPECT_GE(priors.size(), 3u);
}

}  // namespace
}  // namespace lagat
