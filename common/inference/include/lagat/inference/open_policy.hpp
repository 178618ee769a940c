#pragma once
// Opening MAGAT* for a solver: which model (the one named, else the shipped one
// fine-tuned on the map, else the pre-trained default: model_catalog.hpp), which
// inference backend (Eigen here; another, e.g. libtorch's, once its library
// registered it), and that backend's settings. Torch-free header.
#include <functional>
#include <memory>
#include <string>

#include "lagat/inference/policy.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/model_spec/model_catalog.hpp"

namespace lagat {

struct PolicySource {
  std::string model;       // DIR/model.pt or DIR; "": the catalog's choice for the map
  std::string models_dir;  // where the shipped models are; "": default_models_dir()
  std::string backend;     // "eigen", "torch"; "": torch when options.device is not the CPU
  PolicyOptions options;   // device, channels_last, threads (0: one per core)
};

struct OpenedPolicy {
  std::shared_ptr<const Policy> policy;
  ModelChoice choice;  // the model file and why it was taken (result.txt's model_choice)
};

// The model `source` names, or the one chosen for `grid` (nullptr: instances on
// several maps, so the pre-trained default), loaded on its backend. Logs the
// choice and the backend under `who`. lagat::Error for a missing model, an unknown
// backend, a backend this build lacks, or a device the backend cannot use.
OpenedPolicy open_policy(const PolicySource& source, const Grid* grid, const std::string& who);

// The model at `path` on `backend` ("" as in PolicySource), without the catalog.
std::shared_ptr<const Policy> load_policy(const std::string& path, const std::string& backend,
                                          const PolicyOptions& options);

// A backend other than Eigen, provided by the library that implements it
// (libtorch: lagat_model's torch_policy_loader(), which solve gets from the plugin
// liblagat_torch.so, loaded on first use). `load` reads the model at
// `path` (DIR or DIR/model.pt) and may set up process-wide state first.
using PolicyLoader = std::function<Policy(const std::string& path, const PolicyOptions& options)>;
void register_policy_backend(const std::string& name, PolicyLoader load);
bool policy_backend_available(const std::string& name);

}  // namespace lagat
