#include "lagat/selector/seed_labels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "lagat/h5/h5_file.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/search/expert_run.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/deadline.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

namespace lagat {

namespace {
constexpr const char* kFormat = "lagat-seed-labels";
constexpr long long kVersion = 1;

std::string feature_list() {
  std::string s;
  for (std::string_view n : seed_feature_names()) s += (s.empty() ? "" : ",") + std::string(n);
  return s;
}
}  // namespace

void SeedLabels::append(const SeedLabels& other) {
  if (other.rows() == 0) return;
  if (!map_fingerprint.empty() && map_fingerprint != other.map_fingerprint)
    throw Error("seed labels of map " + other.map_name + " cannot join those of map " + map_name);
  if (rows() > 0 && signal_model != other.signal_model)
    throw Error("seed labels with the model features of " +
                (other.signal_model.empty() ? std::string("no model") : other.signal_model) +
                " cannot join those of " +
                (signal_model.empty() ? std::string("no model") : signal_model));
  map_fingerprint = other.map_fingerprint;
  map_name = other.map_name;
  signal_model = other.signal_model;
  const int64_t base = decisions();
  const int32_t first = static_cast<int32_t>(instances.size());
  features.insert(features.end(), other.features.begin(), other.features.end());
  gain.insert(gain.end(), other.gain.begin(), other.gain.end());
  replanned.insert(replanned.end(), other.replanned.begin(), other.replanned.end());
  for (int64_t d : other.decision) decision.push_back(base + d);
  for (int32_t i : other.instance) instance.push_back(first + i);
  instances.insert(instances.end(), other.instances.begin(), other.instances.end());
}

void log_seed_trials(const Instance& ins, const DistTable& dist, const Solution& first,
                     const SeedLogOptions& options, const std::string& instance_id,
                     SeedLabels* out) {
  RefinerConfig cfg;  // the search's helpers' settings
  cfg.objective = Objective::kSoc;
  cfg.max_group_size = options.max_group_size;
  LnsSession session(ins, dist, first, cfg);
  std::mt19937_64 rng(options.seed);
  const std::shared_ptr<SeedSignalBoard> board =
      options.signals ? options.signals(ins, nullptr) : nullptr;
  if (board) {
    if (out->signal_model.empty()) out->signal_model = board->source();
    board->offer(session.paths());
    board->wait_for_signals();
  }
  const Deadline deadline(options.seconds * 1000);
  const StopCondition stop{&deadline, nullptr};
  const int32_t instance = static_cast<int32_t>(out->instances.size());
  out->instances.push_back(instance_id);
  std::vector<int> candidates;
  for (long long step = 1; !deadline.expired(); ++step) {
    if (options.max_steps > 0 && step > options.max_steps) break;
    if (options.sample_every > 0 && step % options.sample_every == 0) {
      most_delayed(session.delays(), options.top_k, &candidates);
      if (candidates.size() >= 2) {
        const int k = static_cast<int>(candidates.size());
        const int size = std::uniform_int_distribution<int>(1, cfg.max_group_size)(rng);
        std::shared_ptr<const ModelSignals> signals;
        if (board) {
          board->offer(session.paths());
          signals = board->latest();
        }
        std::vector<SeedFeatures> f;
        for (int r = 0; r < k; ++r) {
          f.push_back(seed_features(candidates[r], session.paths(), session.delays(), dist,
                                    session.collision_table(), r, k));
          set_model_features(candidates[r], signals.get(), &f.back());
        }
        const std::vector<SeedTrial> trials = session.try_seeds(candidates, size, rng, stop);
        if (stop.reached()) break;  // the last trials may have been cut short
        const int64_t decision = out->decisions();
        for (int r = 0; r < k; ++r) {
          out->features.push_back(f[r]);
          out->gain.push_back(trials[r].gain);
          out->replanned.push_back(trials[r].replanned ? 1 : 0);
          out->decision.push_back(decision);
          out->instance.push_back(instance);
        }
      }
    }
    session.step(rng, stop);
  }
}

void write_seed_labels(const std::string& path, const SeedLabels& labels) {
  const hsize_t n = static_cast<hsize_t>(labels.rows());
  if (n == 0) throw Error(path + ": no seed labels to write");
  write_through_temporary(path, [&](const std::string& tmp) {
    h5::File f = h5::File::create(tmp);
    std::vector<float> flat;
    flat.reserve(n * kSeedFeatureCount);
    for (const SeedFeatures& row : labels.features) flat.insert(flat.end(), row.begin(), row.end());
    f.write_array("features", h5::Type::kF32, {n, static_cast<hsize_t>(kSeedFeatureCount)},
                  flat.data());
    f.write_array("gain", h5::Type::kI32, {n}, labels.gain.data());
    f.write_array("replanned", h5::Type::kU8, {n}, labels.replanned.data());
    f.write_array("decision", h5::Type::kI64, {n}, labels.decision.data());
    f.write_array("instance", h5::Type::kI32, {n}, labels.instance.data());
    f.create_column("instance_ids", h5::Type::kString, 64);
    f.write_strings("instance_ids", 0, labels.instances);
    f.write_attr_string("format", kFormat);
    f.write_attr_i64s("version", {kVersion});
    f.write_attr_string("features", feature_list());
    f.write_attr_string("map_fingerprint", labels.map_fingerprint);
    f.write_attr_string("map_name", labels.map_name);
    if (!labels.signal_model.empty()) f.write_attr_string("signal_model", labels.signal_model);
    f.close();
  });
}

SeedLabels read_seed_labels(const std::string& path) {
  const h5::File f = h5::File::open(path, false);
  auto refuse = [&](const std::string& why) {
    throw Error(path + ": not lagat seed labels: " + why);
  };
  if (!f.has_attr("format") || f.read_attr_string("format") != kFormat)
    refuse("no format attribute \"" + std::string(kFormat) + "\"");
  if (f.read_attr_i64s("version") != std::vector<long long>{kVersion})
    refuse("another version (this build reads " + std::to_string(kVersion) + ")");
  if (f.read_attr_string("features") != feature_list())
    refuse("other features than this build's (" + feature_list() + ")");
  const std::vector<hsize_t> dims = f.dims("features");
  if (dims.size() != 2 || dims[1] != static_cast<hsize_t>(kSeedFeatureCount))
    refuse("features is not n x " + std::to_string(kSeedFeatureCount));
  const hsize_t n = dims[0];
  for (const char* column : {"gain", "replanned", "decision", "instance"})
    if (f.dims(column) != std::vector<hsize_t>{n})
      refuse(std::string(column) + " has not " + std::to_string(n) + " rows");
  SeedLabels l;
  l.map_fingerprint = f.read_attr_string("map_fingerprint");
  l.map_name = f.read_attr_string("map_name");
  if (f.has_attr("signal_model")) l.signal_model = f.read_attr_string("signal_model");
  std::vector<float> flat(n * kSeedFeatureCount);
  f.read_array("features", h5::Type::kF32, flat.data());
  l.features.resize(n);
  for (hsize_t i = 0; i < n; ++i)
    for (int k = 0; k < kSeedFeatureCount; ++k) l.features[i][k] = flat[i * kSeedFeatureCount + k];
  l.gain.resize(n);
  l.replanned.resize(n);
  l.decision.resize(n);
  l.instance.resize(n);
  f.read_array("gain", h5::Type::kI32, l.gain.data());
  f.read_array("replanned", h5::Type::kU8, l.replanned.data());
  f.read_array("decision", h5::Type::kI64, l.decision.data());
  f.read_array("instance", h5::Type::kI32, l.instance.data());
  const hsize_t ids = f.extent("instance_ids");
  l.instances = f.read_strings("instance_ids", 0, ids);
  for (hsize_t i = 0; i < n; ++i) {
    if (l.instance[i] < 0 || static_cast<hsize_t>(l.instance[i]) >= ids)
      refuse("row " + std::to_string(i) + " names instance " + std::to_string(l.instance[i]) +
             " of " + std::to_string(ids));
    if (l.decision[i] < 0 || (i > 0 && l.decision[i] < l.decision[i - 1]))
      refuse("decisions are not numbered in order at row " + std::to_string(i));
    for (int k = 0; k < kSeedFeatureCount; ++k)  // the model's are NaN without a model
      if (std::isinf(l.features[i][k]) ||
          (std::isnan(l.features[i][k]) && k < kSeedPlanFeatureCount))
        refuse("row " + std::to_string(i) + " has a non-finite feature");
  }
  return l;
}

SeedLabels collect_seed_labels(const InstanceIndex& index, const SeedLogOptions& options,
                               bool progress) {
  const std::shared_ptr<const Grid> grid = single_grid(index);
  if (!grid) throw Error(index.path + ": the instances are not all on one map");
  SeedLabels labels;
  labels.map_fingerprint = map_fingerprint(*grid);
  labels.map_name = grid->name();
  SearchConfig first_only;  // the expert's first solution, alone on one thread
  first_only.star = false;
  first_only.threads = 1;
  first_only.multi_thread = false;
  const size_t count = options.max_instances > 0
                           ? std::min(index.rows.size(), static_cast<size_t>(options.max_instances))
                           : index.rows.size();
  spdlog::info("lns-log: {} instances, {} s of LNS each, a decision every {} steps, top {}{}",
               count, options.seconds, options.sample_every, options.top_k,
               options.signals ? ", MAGAT*'s signals beside it" : ", without model features");
  for (size_t k = 0; k < count; ++k) {
    const IndexRow& row = index.rows[k];
    const Instance ins = load_instance(grid, index.scen_path(row), row.agents);
    const ExpertRun first = run_expert(ins, first_only, static_cast<int>(options.seed + k), 60'000);
    if (!first.problem.empty())
      throw Error(row.id + ": the expert's first solution is invalid: " + first.problem);
    if (first.search.solution.empty()) {
      spdlog::warn("{}: no first solution in 60 s; skipped", row.id);
      continue;
    }
    const DistTable dist(ins);
    SeedLogOptions o = options;
    o.seed = options.seed + k;
    const int64_t before = labels.decisions();
    log_seed_trials(ins, dist, first.search.solution, o, row.id, &labels);
    if (progress)
      spdlog::info("[{}/{}] {}: {} decisions", k + 1, count, row.id, labels.decisions() - before);
  }
  return labels;
}

}  // namespace lagat
