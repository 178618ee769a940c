#pragma once
// The learned PIBT preference provider: all agents of one configuration in one
// batched forward pass (inference mode, CPU or CUDA), returning per-agent action
// probabilities. Torch-free header (pimpl), so search code need not include torch.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lagat/model/model_config.hpp"
#include "lagat/model/model_metadata.hpp"
#include "lagat/obs/comm_graph.hpp"

namespace lagat {

using ActionProbabilities = std::array<float, kNumActions>;  // stay, up, down, left, right

struct PolicyOptions {
  std::string device = "cpu";  // "cpu", "cuda", "cuda:1", ...
  bool channels_last = false;  // NHWC convolutions (a CPU speed lever; see docs/model.md)
};

class Policy {
 public:
  // Loads model.pt + model.json, checking them against `expected` (lagat::Error
  // on a mismatch, an unreadable file or an unavailable device).
  Policy(const std::string& weights_path, const ModelExpectation& expected,
         const PolicyOptions& options = {});
  ~Policy();
  Policy(Policy&&) noexcept;
  Policy& operator=(Policy&&) noexcept;

  // One configuration as the observation builder produces it: `observations`
  // holds num_agents x ObsSpec::floats_per_agent() floats (ObservationBuilder::build),
  // `graph` its communication graph (build_comm_graph). Returns the softmax of
  // the logits, one row per agent; lagat::Error on a malformed input.
  std::vector<ActionProbabilities> action_probabilities(int num_agents, const float* observations,
                                                        const CommGraph& graph) const;
  std::vector<ActionProbabilities> logits(int num_agents, const float* observations,
                                          const CommGraph& graph) const;

  const ModelMetadata& metadata() const;
  const ObsSpec& observation_spec() const;
  std::string device() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// torch's intra-op thread count (Debian's libtorch starts with 1; DESIGN §9).
// n <= 0 means std::thread::hardware_concurrency(). Process-wide: call from main().
void set_torch_threads(int n);
int torch_threads();
// at::get_parallel_info(): threads, OpenMP, MKL/oneDNN, for logs and docs.
std::string torch_parallel_info();

}  // namespace lagat
