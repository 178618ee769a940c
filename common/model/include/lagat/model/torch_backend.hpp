#pragma once
// libtorch as an inference backend of lagat::Policy (CPU or CUDA), the process
// settings torch needs, and the model.h5 converter. Torch-free header.
#include <memory>
#include <string>

#include "lagat/inference/open_policy.hpp"
#include "lagat/inference/policy.hpp"

namespace lagat {

// A Policy whose forward passes run in libtorch on `options.device` (model.pt
// + model.json at `model_path`, checked against `expected`).
Policy load_torch_policy(const std::string& model_path, const ModelExpectation& expected,
                         const PolicyOptions& options = {});

// The "torch" backend of open_policy/load_policy (lagat/inference/open_policy.hpp), as
// the plugin liblagat_torch.so hands it over: sets torch's threads to
// options.threads, tunes the allocator (tune_allocator_for_torch), then
// load_torch_policy.
PolicyLoader torch_policy_loader();

// Writes DIR/model.h5 (the weights for the Eigen backend and any HDF5 reader)
// from DIR/model.pt + model.json; returns its path. Atomic.
std::string export_model_weights(const std::string& model_pt);

// torch's intra-op thread count (Debian's libtorch starts with 1; docs/model.md),
// and OpenBLAS's, which torch does not set (its sgemm runs the linear layers).
// n <= 0 means std::thread::hardware_concurrency(). Process-wide: call from main().
void set_torch_threads(int n);
int torch_threads();
// glibc's malloc returns large freed blocks to the kernel (mmap above a moving
// threshold, heap trimming), and torch frees and re-allocates its multi-MB
// activations on every forward pass: the page faults made one forward pass 3-10x
// slower at random batch sizes, a training step 1.5-3.6x (docs/model.md). This
// keeps every block in the heap (no mmap) and never trims it. Process-wide
// (mallopt); call from main() of every stage that runs the torch model. No-op
// outside glibc.
void tune_allocator_for_torch();
// at::get_parallel_info(): threads, OpenMP, MKL/oneDNN, for logs and docs.
std::string torch_parallel_info();

}  // namespace lagat
