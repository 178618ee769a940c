#include "lagat/inference/open_policy.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

#include "lagat/util/error.hpp"

namespace lagat {

namespace {

struct BackendRegistry {
  std::mutex mu;
  std::map<std::string, PolicyLoader> loaders;
};

BackendRegistry& registry() {
  static BackendRegistry r;
  return r;
}

PolicyLoader registered_loader(const std::string& name) {
  BackendRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  auto it = r.loaders.find(name);
  return it == r.loaders.end() ? PolicyLoader{} : it->second;
}

std::string backend_for(const std::string& backend, const PolicyOptions& o) {
  if (!backend.empty()) return backend;
  return o.device == "cpu" ? "eigen" : "torch";  // a GPU is libtorch's
}

}  // namespace

void register_policy_backend(const std::string& name, PolicyLoader load) {
  BackendRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mu);
  r.loaders[name] = std::move(load);
}

bool policy_backend_available(const std::string& name) {
  return name == "eigen" || static_cast<bool>(registered_loader(name));
}

std::shared_ptr<const Policy> load_policy(const std::string& path, const std::string& backend,
                                          const PolicyOptions& options) {
  const std::string name = backend_for(backend, options);
  PolicyOptions o = options;
  if (o.threads <= 0)
    o.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (name != "eigen" && name != "torch")
    throw Error("backend " + name + ": unknown (eigen or torch)");
  if (!model_present(path, name == "eigen"))
    throw Error("model " + path + " not found (give --model DIR/model.pt; see docs/solve.md)");
  if (name == "eigen") {
    if (o.device != "cpu")
      throw Error("device " + o.device + " needs the torch backend (the Eigen backend is CPU)");
    return std::make_shared<const Policy>(path, ModelExpectation{}, o);
  }
  const PolicyLoader load = registered_loader(name);
  if (!load)
    throw Error("backend " + name + ": this build has no libtorch (use the eigen backend)");
  return std::make_shared<const Policy>(load(path, o));
}

OpenedPolicy open_policy(const PolicySource& source, const Grid* grid, const std::string& who) {
  OpenedPolicy out;
  out.choice = resolve_model(source.model, source.models_dir, grid, who);
  out.policy = load_policy(out.choice.path, source.backend, source.options);
  return out;
}

}  // namespace lagat
