#pragma once
// One optimiser step on a loader batch, as the train stage runs it (and
// model_bench --train times it): the batch's buffers as tensors (no copy on the
// CPU), forward, cross-entropy summed over the batch's agents / N, backward,
// the optimiser's step. Includes torch: for the trainer and the benchmark only.
#include <torch/optim/optimizer.h>

#include "lagat/dataset/batch.hpp"
#include "lagat/model/magat.hpp"

namespace lagat {

// The loader's buffers as tensors on `device` (from_blob: no copy on the CPU;
// valid while `batch` lives and is not refilled).
struct BatchTensors {
  GraphBatch graph;
  torch::Tensor labels;
};
BatchTensors to_tensors(Batch& batch, const ObsSpec& obs, const torch::Device& device);

struct StepResult {
  torch::Tensor loss_sum;  // summed over the batch's agents (detached)
  torch::Tensor logits;    // [N, 5] (detached)
  torch::Tensor labels;    // [N]
  double forward_ms = 0, backward_ms = 0, optimizer_ms = 0;
};

// zero_grad, forward, (loss_sum / N).backward(), step. The caller sets the
// learning rate.
StepResult training_step(Magat& model, torch::optim::Optimizer& optimizer, Batch& batch,
                         const ObsSpec& obs, const torch::Device& device);

}  // namespace lagat
