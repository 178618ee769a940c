#include "lagat/training/train_step.hpp"

#include <torch/nn/functional/loss.h>

#include <chrono>

namespace lagat {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

BatchTensors to_tensors(Batch& b, const ObsSpec& obs, const torch::Device& device) {
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat);
  const auto i64 = torch::TensorOptions().dtype(torch::kLong);
  const int64_t n = b.num_nodes, e = b.num_edges;
  BatchTensors t;
  t.graph.observations = torch::from_blob(b.node_features.data(),
                                          {n, ObsSpec::kChannels, obs.side(), obs.side()}, f32);
  t.graph.edge_index = torch::stack({torch::from_blob(b.edge_src.data(), {e}, i64),
                                     torch::from_blob(b.edge_dst.data(), {e}, i64)});
  t.graph.edge_features = torch::from_blob(b.edge_features.data(), {e, kEdgeFeatures}, f32);
  t.labels = torch::from_blob(b.labels.data(), {n}, i64);
  t.graph = t.graph.to(device);
  t.labels = t.labels.to(device);
  return t;
}

StepResult training_step(Magat& model, torch::optim::Optimizer& optimizer, Batch& batch,
                         const ObsSpec& obs, const torch::Device& device) {
  namespace F = torch::nn::functional;
  StepResult r;
  auto t0 = Clock::now();
  const BatchTensors t = to_tensors(batch, obs, device);
  optimizer.zero_grad();
  const torch::Tensor logits = model->forward(t.graph);
  const torch::Tensor loss_sum =
      F::cross_entropy(logits, t.labels, F::CrossEntropyFuncOptions().reduction(torch::kSum));
  r.forward_ms = ms_since(t0);
  t0 = Clock::now();
  (loss_sum / static_cast<double>(batch.num_nodes)).backward();
  r.backward_ms = ms_since(t0);
  t0 = Clock::now();
  optimizer.step();
  r.optimizer_ms = ms_since(t0);
  r.loss_sum = loss_sum.detach();
  r.logits = logits.detach();
  r.labels = t.labels;
  return r;
}

}  // namespace lagat
