#pragma once
// Counterfactual labels for the learned seed prior: at sampled steps of an LNS run (the
// search's refinement settings), every one of the top-K most delayed agents is tried as
// agent-walk's seed (LnsSession::try_seeds) and what its group's replan would have
// removed is recorded beside the agent's SeedFeatures. Stored in HDF5 (h5py reads it),
// written to a temporary file and renamed, as the trajectory store.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/refine/seed_features.hpp"
#include "lagat/refine/seed_prior.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

struct SeedLabels {
  std::string map_fingerprint, map_name;
  // One row per trial; the rows of one decision are consecutive, in delay order.
  std::vector<SeedFeatures> features;
  std::vector<int32_t> gain;       // cost (SoC) the seed's group removed; 0: none
  std::vector<uint8_t> replanned;  // the group's replan fit in its old cost
  std::vector<int64_t> decision;   // which decision (sampled step) the row belongs to
  std::vector<int32_t> instance;   // index into `instances`
  std::vector<std::string> instances;
  std::string signal_model;  // the model behind the model features ("": none, NaN)
  int64_t rows() const { return static_cast<int64_t>(gain.size()); }
  int64_t decisions() const { return decision.empty() ? 0 : decision.back() + 1; }
  // Adds `other`'s rows (same map: throws otherwise), renumbering its decisions.
  void append(const SeedLabels& other);
};

struct SeedLogOptions {
  double seconds = 5;       // LNS time per instance
  long long max_steps = 0;  // LNS steps per instance at most (0: no limit; tests)
  int sample_every = 10;    // a decision every this many steps
  int top_k = 32;           // candidates per decision (the seed bandit's top-K)
  int max_group_size = 8;   // groups 1..this (the search's)
  uint64_t seed = 0;
  int max_instances = 0;  // collect_seed_labels: the index's first this many (0: all)
  // MAGAT* beside the LNS for the model features (SearchConfig::refiner_seed_signals_source;
  // the dataset stage's model_signal_source): the first decision waits for the signals of
  // the first plan, later ones read the latest, as in the refinement. Unset: the model
  // features are NaN.
  std::function<std::shared_ptr<SeedSignalBoard>(const Instance&, const SeedPrior*)> signals;
};

// Refines `first` (a valid solution of `ins`) and appends its decisions to `out` as
// instance `instance_id` (out->map_* must be set by the caller). Deterministic given
// options.seed when max_steps bounds the run before the clock does (the model features
// then too when the signals are the first plan's only).
void log_seed_trials(const Instance& ins, const DistTable& dist, const Solution& first,
                     const SeedLogOptions& options, const std::string& instance_id,
                     SeedLabels* out);

void write_seed_labels(const std::string& path, const SeedLabels& labels);
// Refuses files of another format or version, other features, or columns of unequal
// length, naming the file.
SeedLabels read_seed_labels(const std::string& path);

}  // namespace lagat

namespace lagat {

struct InstanceIndex;

// log_seed_trials over every instance of `index` (all on one map: throws otherwise),
// each refined from the expert's first solution (unguided LaCAM, one thread, no
// anytime part; validated), instance k with seed options.seed + k. Logs what it will do,
// and its progress per instance when `progress`.
SeedLabels collect_seed_labels(const InstanceIndex& index, const SeedLogOptions& options,
                               bool progress);

}  // namespace lagat
