#pragma once
// The model being trained as a lagat::ActionModel, for DAgger's CS-PIBT
// rollouts inside the training loop: the same input path as solve's Policy
// (graph_batch_of), the same reading of the logits (action_rows), inference mode. The caller puts
// the module in eval() mode for the rollouts and back in train() afterwards.
#include <torch/nn.h>

#include "lagat/guidance/action_model.hpp"
#include "lagat/model/magat.hpp"

namespace lagat {

class MagatActionModel : public ActionModel {
 public:
  MagatActionModel(Magat model, torch::Device device) : model_(std::move(model)), device_(device) {}
  const ObsSpec& observation_spec() const override { return model_->observation_spec(); }
  std::vector<ActionScores> action_probabilities(int n, const float* observations,
                                                 const CommGraph& graph) const override {
    if (n == 0) return {};
    torch::InferenceMode guard;
    const GraphBatch b =
        graph_batch_of(n, observations, graph, model_->observation_spec(), device_);
    return action_rows(model_->forward(b), /*softmax=*/true);
  }

 private:
  mutable Magat model_;
  torch::Device device_;
};

}  // namespace lagat
