#include "lagat/model/policy.hpp"

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <torch/cuda.h>

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <thread>

#include "lagat/model/model_io.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

torch::Device parse_device(const std::string& name) {
  if (name.rfind("cuda", 0) == 0 && !torch::cuda::is_available())
    throw Error("device \"" + name + "\": this libtorch has no usable CUDA device");
  try {
    return torch::Device(name);
  } catch (const c10::Error&) {
    throw Error("device \"" + name + "\": not a device name (use cpu or cuda[:k])");
  }
}

}  // namespace

struct Policy::Impl {
  torch::Device device{torch::kCPU};
  bool channels_last = false;
  LoadedModel loaded;

  torch::Tensor forward(int n, const float* obs, const CommGraph& g) {
    torch::InferenceMode guard;
    if (n == 0) return torch::empty({0, kNumActions});
    const GraphBatch b =
        graph_batch_of(n, obs, g, loaded.metadata.observation, device, channels_last);
    return loaded.model->forward(b).to(torch::kCPU).contiguous();
  }

  // forward() with the CNN skipped for the agents `cache` holds.
  torch::Tensor forward(int n, const float* obs, const CommGraph& g, EncoderCache& cache) {
    torch::InferenceMode guard;
    if (n == 0) return torch::empty({0, kNumActions});
    const ObsSpec& spec = loaded.metadata.observation;
    const size_t per_agent = static_cast<size_t>(spec.floats_per_agent());
    const int features = loaded.metadata.architecture.node_features;
    cache.set_shape(per_agent, static_cast<size_t>(features));
    // Graph checks and tensors as in forward(); the observations stay on the host.
    const GraphBatch b = graph_batch_of(n, obs, g, spec, torch::kCPU);
    torch::Tensor x = torch::empty({n, features});
    float* xp = x.data_ptr<float>();
    std::vector<int64_t> missing;
    for (int i = 0; i < n; ++i) {
      // Copied now: a later insert() may reuse the slot a hit points into.
      if (const float* hit = cache.find(obs + i * per_agent))
        std::copy(hit, hit + features, xp + static_cast<size_t>(i) * features);
      else
        missing.push_back(i);
    }
    if (!missing.empty()) {
      const torch::Tensor rows = torch::tensor(missing, torch::kLong);
      torch::Tensor batch = b.observations.index_select(0, rows).to(device);
      if (channels_last) batch = batch.contiguous(at::MemoryFormat::ChannelsLast);
      const torch::Tensor encoded = loaded.model->encode(batch).to(torch::kCPU).contiguous();
      const float* ep = encoded.data_ptr<float>();
      for (size_t k = 0; k < missing.size(); ++k) {
        const float* row = ep + k * features;
        std::copy(row, row + features, xp + static_cast<size_t>(missing[k]) * features);
        cache.insert(obs + missing[k] * per_agent, row);
      }
    }
    return loaded.model->forward_encoded(x.to(device), b.to(device)).to(torch::kCPU).contiguous();
  }
};

Policy::Policy(const std::string& weights_path, const ModelExpectation& expected,
               const PolicyOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->device = parse_device(options.device);
  impl_->channels_last = options.channels_last;
  impl_->loaded = load_model(weights_path, expected, impl_->device);
  if (options.channels_last) {
    torch::NoGradGuard no_grad;
    for (auto& p : impl_->loaded.model->parameters())
      if (p.dim() == 4) p.set_data(p.contiguous(at::MemoryFormat::ChannelsLast));
  }
}

Policy::~Policy() = default;
Policy::Policy(Policy&&) noexcept = default;
Policy& Policy::operator=(Policy&&) noexcept = default;

std::vector<ActionProbabilities> Policy::action_probabilities(int n, const float* observations,
                                                              const CommGraph& graph) const {
  return action_rows(impl_->forward(n, observations, graph), /*softmax=*/true);
}

std::vector<ActionProbabilities> Policy::action_probabilities(int n, const float* observations,
                                                              const CommGraph& graph,
                                                              EncoderCache* cache) const {
  if (cache == nullptr) return action_probabilities(n, observations, graph);
  return action_rows(impl_->forward(n, observations, graph, *cache), /*softmax=*/true);
}

std::vector<ActionProbabilities> Policy::logits(int n, const float* observations,
                                                const CommGraph& graph) const {
  return action_rows(impl_->forward(n, observations, graph), /*softmax=*/false);
}

const ModelMetadata& Policy::metadata() const { return impl_->loaded.metadata; }
const ObsSpec& Policy::observation_spec() const { return impl_->loaded.metadata.observation; }
std::string Policy::device() const { return impl_->device.str(); }

void set_torch_threads(int n) {
  if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(n);
  // Debian's libtorch runs its linear layers in the system BLAS; OpenBLAS keeps
  // its own thread pool (one thread per core) that at::set_num_threads does not
  // bound. With the other core busy (an LNS refiner, another job) its threaded
  // sgemm stalled: the graph layers took 100 ms instead of 7 (docs/model.md).
  using SetThreads = void (*)(int);
  if (auto* f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(n);
}

int torch_threads() { return at::get_num_threads(); }

void tune_allocator_for_torch() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum; fixed (no longer adaptive)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // never give the heap top back mid-run
#endif
}

std::string torch_parallel_info() { return at::get_parallel_info(); }

}  // namespace lagat
