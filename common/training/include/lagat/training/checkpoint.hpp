#pragma once
// A training checkpoint: one torch archive (out_dir/checkpoint.pt) holding the
// model's tensors, the AdamW state, the schedule position (optimiser steps),
// the trainer's RNG, the epoch, the train.csv history and the settings that a
// resumed run must share. Written atomically (temp + rename) after every epoch.
#include <torch/nn.h>
#include <torch/optim/optimizer.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "lagat/model/magat.hpp"
#include "lagat/training/train_log.hpp"

namespace lagat {

constexpr int kCheckpointFormatVersion = 1;

struct TrainingState {
  int epoch = 0;                  // completed epochs
  int64_t step = 0;               // optimiser steps taken (the cosine schedule's position)
  std::mt19937_64 rng;            // the trainer's stream (DAgger instance sampling)
  long long dagger_episodes = 0;  // episodes of out_dir/dagger.h5 that belong to this state
  std::vector<EpochRecord> history;
  nlohmann::json settings;  // what must match on resume (data, architecture, batch, seed, ...)
};

void save_checkpoint(const std::string& path, Magat& model, torch::optim::Optimizer& optimizer,
                     const TrainingState& state);
// Restores model and optimiser in place; lagat::Error naming `path` when the
// file is unreadable or its tensors do not fit the model.
TrainingState load_checkpoint(const std::string& path, Magat& model,
                              torch::optim::Optimizer& optimizer, const torch::Device& device);

nlohmann::json to_json(const EpochRecord& r);
EpochRecord epoch_record_from_json(const nlohmann::json& j);

}  // namespace lagat
