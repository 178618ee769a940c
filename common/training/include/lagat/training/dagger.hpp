#pragma once
// Dataset aggregation (DAgger, docs/design.md §6): every few epochs, sample training
// instances, roll the current model out with CS-PIBT (step limit = a multiple of
// the expert's makespan on that instance); where the rollout does not reach the
// goals, run the expert (staged timeouts) from the rollout's last configuration
// and keep that trajectory as a new episode (source "dagger"). Torch-free: the
// model comes in as a lagat::ActionModel.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lagat/dataset/trajectory_data.hpp"
#include "lagat/guidance/action_model.hpp"

namespace lagat {

struct DaggerOptions {
  std::string index_path;  // index.csv of the training instances; empty: no DAgger
  int every = 4;           // a round after every `every` epochs (not after the last one)
  int instances = 500;     // training instances sampled per round
  double step_factor = 2;  // rollout step limit = ceil(step_factor * expert makespan)
  std::vector<double> expert_timeouts_s{1, 5, 15, 60};  // staged limits from the last config
  int jobs = 0;  // rollouts at once (0: one per hardware thread); the expert runs one at a time
  bool progress = true;

  bool enabled() const { return !index_path.empty() && every > 0 && instances > 0; }
  // every, instances and expert_timeouts_s unset (0, 0, empty): the training
  // profile's values apply (TrainOptions::dagger_options()).
  static DaggerOptions profile_defaults() {
    DaggerOptions d;
    d.every = d.instances = 0;
    d.expert_timeouts_s.clear();
    return d;
  }
};

// A training instance DAgger may sample: an index.csv row with an expert
// episode in the training split (whose makespan sets the rollout's step limit).
struct DaggerInstance {
  std::string id, kind;
  std::string map_path, scen_path;  // resolved against the index's directory
  int agents = 0;
  uint64_t seed = 0;
  int expert_makespan = 0;
};

// The rows of `index_path` that have an expert episode in `train` (by
// instance id), sorted by id. Throws lagat::Error / ParseError on a bad index.
std::vector<DaggerInstance> dagger_pool(const std::string& index_path, const TrajectoryData& train);

struct DaggerReport {
  int sampled = 0;
  int failed = 0;           // rollouts that did not reach every goal
  int added = 0;            // episodes the expert produced from the failures
  int expert_unsolved = 0;  // failures the expert did not solve within the last limit
  int errors = 0;           // instances that could not be loaded (logged, skipped)
  long long added_agent_steps = 0;
  double rollout_seconds = 0;  // the rollouts alone (parallel over DaggerOptions::jobs)
  double seconds = 0;          // the whole round
};

// One round: samples min(options.instances, pool.size()) instances without
// replacement from `rng`, rolls `model` out on each (options.jobs rollouts at
// once: `model` must be thread-safe) and appends the expert's episodes (maps
// deduplicated by name and cells) to *added, in the sampled order.
DaggerReport run_dagger_round(const ActionModel& model, const std::vector<DaggerInstance>& pool,
                              const DaggerOptions& options, std::mt19937_64& rng,
                              TrajectoryData* added);

}  // namespace lagat
