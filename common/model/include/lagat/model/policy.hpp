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
#include "lagat/obs/encoder_cache.hpp"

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
  // The same probabilities, encoding through `cache` (one per search, see
  // encoder_cache.hpp): agents whose observation it holds skip the CNN, the
  // others are encoded in one batch and added. The graph layers and decoder run
  // over all agents as always.
  std::vector<ActionProbabilities> action_probabilities(int num_agents, const float* observations,
                                                        const CommGraph& graph,
                                                        EncoderCache* cache) const;
  std::vector<ActionProbabilities> logits(int num_agents, const float* observations,
                                          const CommGraph& graph) const;

  const ModelMetadata& metadata() const;
  const ObsSpec& observation_spec() const;
  std::string device() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// torch's intra-op thread count (Debian's libtorch starts with 1; DESIGN §9),
// and OpenBLAS's, which torch does not set (its sgemm runs the linear layers).
// n <= 0 means std::thread::hardware_concurrency(). Process-wide: call from main().
void set_torch_threads(int n);
int torch_threads();
// glibc's malloc returns large freed blocks to the kernel (mmap above a moving
// threshold, heap trimming), and torch frees and re-allocates its multi-MB
// activations on every forward pass: the page faults made one forward pass 3-10x
// slower at random batch sizes (docs/model.md). This keeps blocks up to 32 MB in
// the heap and never trims it. Process-wide (mallopt); call from main() of every
// stage that runs the model. No-op outside glibc.
void tune_allocator_for_torch();
// at::get_parallel_info(): threads, OpenMP, MKL/oneDNN, for logs and docs.
std::string torch_parallel_info();

}  // namespace lagat
