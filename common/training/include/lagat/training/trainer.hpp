#pragma once
// The train stage's loop (docs/design.md §6): cross-entropy on the expert's
// actions, AdamW, batches of 64 configurations, cosine lr 1e-3 -> 1e-6 per
// step, a held-out validation split by episode, a checkpoint every epoch
// (model + optimiser + schedule position + RNG + epoch, written atomically),
// exact --resume, train.csv and a progress bar. Torch-free header.
#include <string>
#include <vector>

#include "lagat/training/train_log.hpp"
#include "lagat/training/train_options.hpp"

namespace lagat {

struct TrainSummary {
  bool skipped = false;  // out_dir already held a finished model
  int epochs_done = 0;   // completed epochs in out_dir (all runs)
  int epochs_this_run = 0;
  std::vector<EpochRecord> history;
  std::string model_path;     // out_dir/model.pt once all epochs are done, else empty
  int stopped_by_signal = 0;  // the stop signal (util/stop_signal.hpp) that ended the run early
};

// Throws lagat::Error on bad data, a device that is not available, a checkpoint
// that does not match the options, or an existing checkpoint without resume.
TrainSummary train_policy(const TrainOptions& options);

}  // namespace lagat
