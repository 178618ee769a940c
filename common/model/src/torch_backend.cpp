#include "lagat/model/torch_backend.hpp"

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <torch/cuda.h>

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <thread>

#include "lagat/inference/model_weights.hpp"
#include "lagat/model/model_io.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

void copy_out(const torch::Tensor& t, float* out) {
  const torch::Tensor host = t.to(torch::kCPU, torch::kFloat).contiguous();
  std::copy_n(host.data_ptr<float>(), host.numel(), out);
}

class TorchBackend : public InferenceBackend {
 public:
  TorchBackend(LoadedModel loaded, torch::Device device, bool channels_last)
      : loaded_(std::move(loaded)), device_(device), channels_last_(channels_last) {
    if (channels_last_) {
      torch::NoGradGuard no_grad;
      for (auto& p : loaded_.model->parameters())
        if (p.dim() == 4) p.set_data(p.contiguous(at::MemoryFormat::ChannelsLast));
    }
  }
  std::string name() const override { return "torch-" + device_.str(); }
  int node_features() const override { return loaded_.metadata.architecture.node_features; }

  void encode(int n, const float* obs, float* features) const override {
    torch::InferenceMode guard;
    const ObsSpec& spec = loaded_.metadata.observation;
    torch::Tensor batch =
        torch::from_blob(const_cast<float*>(obs), {n, ObsSpec::kChannels, spec.side(), spec.side()})
            .to(device_);
    if (channels_last_) batch = batch.contiguous(at::MemoryFormat::ChannelsLast);
    copy_out(loaded_.model->encode(batch), features);
  }

  void decode(int n, const float* features, const CommGraph& g, float* logits) const override {
    torch::InferenceMode guard;
    const GraphBatch b = graph_only_batch_of(n, g, device_);
    const torch::Tensor x =
        torch::from_blob(const_cast<float*>(features), {n, node_features()}).to(device_);
    copy_out(loaded_.model->forward_encoded(x, b), logits);
  }

  void forward(int n, const float* obs, const CommGraph& g, float* logits) const override {
    torch::InferenceMode guard;
    const GraphBatch b =
        graph_batch_of(n, obs, g, loaded_.metadata.observation, device_, channels_last_);
    copy_out(loaded_.model->forward(b), logits);
  }

 private:
  mutable LoadedModel
      loaded_;  // torch modules have no const forward; inference does not change them
  torch::Device device_;
  bool channels_last_;
};

}  // namespace

torch::Device parse_device(const std::string& name) {
  if (name.rfind("cuda", 0) == 0 && !torch::cuda::is_available())
    throw Error("device \"" + name + "\": this libtorch has no usable CUDA device");
  try {
    return torch::Device(name);
  } catch (const c10::Error&) {
    throw Error("device \"" + name + "\": not a device name (use cpu or cuda[:k])");
  }
}

torch::Dtype parse_precision(const std::string& name, const torch::Device& device) {
  if (name == "fp32") return torch::kFloat;
  if (name != "bf16" && name != "auto")
    throw Error("precision \"" + name + "\": use auto, bf16 or fp32");
#if defined(__x86_64__) && defined(__GNUC__)
  const bool bf16_dot = __builtin_cpu_supports("avx512bf16");
  const bool avx512 = __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
                      __builtin_cpu_supports("avx512dq");
#else
  const bool bf16_dot = false, avx512 = false;
#endif
  if (name == "auto") return device.is_cpu() && bf16_dot ? torch::kBFloat16 : torch::kFloat;
  if (!device.is_cpu())
    throw Error("precision bf16: the bf16 training path is CPU-only (use fp32 on " + device.str() +
                ")");
  if (!avx512)
    throw Error(
        "precision bf16: this CPU lacks AVX-512 BW/VL/DQ, which oneDNN's bf16 kernels "
        "need (use fp32)");
  return torch::kBFloat16;
}

std::string precision_name(torch::Dtype type) { return type == torch::kBFloat16 ? "bf16" : "fp32"; }

Policy load_torch_policy(const std::string& model_path, const ModelExpectation& expected,
                         const PolicyOptions& options) {
  const torch::Device device = parse_device(options.device);
  // DIR means DIR/model.pt, as the Eigen backend reads DIR/model.h5.
  LoadedModel loaded = load_model(model_file_for(model_path, ".pt"), expected, device);
  ModelMetadata metadata = loaded.metadata;
  return Policy(std::make_unique<TorchBackend>(std::move(loaded), device, options.channels_last),
                std::move(metadata));
}

PolicyLoader torch_policy_loader() {
  return [](const std::string& path, const PolicyOptions& options) {
    set_torch_threads(options.threads);
    tune_allocator_for_torch();
    return load_torch_policy(path, ModelExpectation{}, options);
  };
}

std::string export_model_weights(const std::string& model_pt) {
  ModelExpectation any;  // the model's own spec: a converter accepts every model
  any.observation = read_model_metadata(metadata_path_for(model_pt)).observation;
  LoadedModel loaded = load_model(model_pt, any);
  const std::string path = weights_path_for(model_pt);
  write_model_weights(path, loaded.metadata, weights_of(loaded.model));
  return path;
}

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
  // No mmap at all: a training batch's activations are 30-100 MB each, above
  // glibc's largest mmap threshold (32 MB), and were mmap'ed fresh (and faulted
  // in page by page) on every allocation (docs/model.md "Training speed").
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // never give the heap top back mid-run
#endif
}

std::string torch_parallel_info() { return at::get_parallel_info(); }

}  // namespace lagat
