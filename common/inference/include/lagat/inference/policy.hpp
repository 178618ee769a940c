#pragma once
// The learned PIBT preference provider: all agents of one configuration in one
// batched forward pass, returning per-agent action probabilities. The forward
// pass is an InferenceBackend: Eigen on the CPU (the default, torch-free:
// eigen_magat.hpp) or libtorch (CPU or CUDA: load_torch_policy in
// lagat/model/torch_backend.hpp); open_policy.hpp picks and opens one. Torch-free header.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lagat/inference/model_weights.hpp"
#include "lagat/mapf/action.hpp"
#include "lagat/model_spec/model_config.hpp"
#include "lagat/model_spec/model_metadata.hpp"
#include "lagat/obs/comm_graph.hpp"
#include "lagat/obs/encoder_cache.hpp"

namespace lagat {

// One forward pass of MAGAT*, split where Policy's EncoderCache needs it.
class InferenceBackend {
 public:
  virtual ~InferenceBackend() = default;
  virtual std::string name() const = 0;  // "eigen", "torch-cpu", "torch-cuda:0", ...
  virtual int node_features() const = 0;
  // observations: n x floats_per_agent() -> features: n x node_features (the CNN).
  virtual void encode(int n, const float* observations, float* features) const = 0;
  // features: n x node_features, graph over agents 0..n-1 -> logits: n x kNumActions.
  virtual void decode(int n, const float* features, const CommGraph& graph,
                      float* logits) const = 0;
  // encode + decode (a backend may keep the features on its device).
  virtual void forward(int n, const float* observations, const CommGraph& graph,
                       float* logits) const;
};

struct PolicyOptions {
  std::string device = "cpu";  // torch backend: "cpu", "cuda", "cuda:1", ...
  bool channels_last = false;  // torch backend: NHWC convolutions (docs/model.md)
  int threads = 1;             // eigen backend: agent chunks encoded in parallel
};

class Policy {
 public:
  // The Eigen backend: reads model.json and model.h5 of the model at
  // `model_path` (DIR/model.pt, DIR/model.h5 or DIR), checking them against
  // `expected` (lagat::Error on a mismatch or an unreadable file).
  Policy(const std::string& model_path, const ModelExpectation& expected,
         const PolicyOptions& options = {});
  // Any backend for the model `metadata` describes.
  Policy(std::unique_ptr<InferenceBackend> backend, ModelMetadata metadata);
  ~Policy();
  Policy(Policy&&) noexcept;
  Policy& operator=(Policy&&) noexcept;

  // One configuration as the observation builder produces it: `observations`
  // holds num_agents x ObsSpec::floats_per_agent() floats (ObservationBuilder::build),
  // `graph` its communication graph (build_comm_graph). Returns the softmax of
  // the logits, one row per agent; lagat::Error on a malformed input.
  std::vector<ActionScores> action_probabilities(int num_agents, const float* observations,
                                                 const CommGraph& graph) const;
  // The same probabilities, encoding through `cache` (one per search, see
  // encoder_cache.hpp): agents whose observation it holds skip the CNN, the
  // others are encoded in one batch and added. The graph layers and decoder run
  // over all agents as always.
  std::vector<ActionScores> action_probabilities(int num_agents, const float* observations,
                                                 const CommGraph& graph, EncoderCache* cache) const;
  std::vector<ActionScores> logits(int num_agents, const float* observations,
                                   const CommGraph& graph) const;

  const ModelMetadata& metadata() const;
  const ObsSpec& observation_spec() const;
  std::string backend() const;  // InferenceBackend::name()

 private:
  std::vector<float> raw_logits(int n, const float* observations, const CommGraph& graph,
                                EncoderCache* cache) const;
  std::unique_ptr<InferenceBackend> backend_;
  ModelMetadata metadata_;
};

// One row per agent of n x kNumActions logits: the softmax of each row
// (`softmax`, max-shifted) or the logits themselves. Every reading of the model's
// output goes through it (Policy; the trainer's rollouts through magat.hpp).
std::vector<ActionScores> action_rows(const float* logits, int n, bool softmax);

// The Eigen backend for weights already in memory (tests, benchmarks).
std::unique_ptr<InferenceBackend> make_eigen_backend(const ModelMetadata& metadata,
                                                     const ModelWeights& weights, int threads = 1);

}  // namespace lagat
