#pragma once
// The model being trained as a lagat::ActionModel, for DAgger's CS-PIBT
// rollouts inside the training loop: the same input path as solve's Policy
// (graph_batch_of), softmax over the logits, inference mode. The caller puts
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
    std::vector<ActionScores> out(static_cast<size_t>(n));
    if (n == 0) return out;
    torch::InferenceMode guard;
    const GraphBatch b =
        graph_batch_of(n, observations, graph, model_->observation_spec(), device_);
    const torch::Tensor p = torch::softmax(model_->forward(b), 1).to(torch::kCPU).contiguous();
    const float* data = p.data_ptr<float>();
    for (int i = 0; i < n; ++i)
      std::copy(data + i * kNumActions, data + (i + 1) * kNumActions, out[i].begin());
    return out;
  }

 private:
  mutable Magat model_;
  torch::Device device_;
};

}  // namespace lagat
