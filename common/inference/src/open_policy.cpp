#include "lagat/inference/open_policy.hpp"

#include <dlfcn.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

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

// The plugin that provides `name` ("torch": liblagat_torch.so, common/model),
// beside the running binary as the build tree and an install lay it out
// (BIN/../lib/lagat/), or $LAGAT_PLUGIN_DIR. Registers its loader; "" when done,
// else why not.
std::string load_backend_plugin(const std::string& name) {
  if (name != "torch") return "no plugin provides it";
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("LAGAT_PLUGIN_DIR"); env != nullptr && *env != '\0')
    dirs.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "lib" / "lagat");
  std::string why = "liblagat_torch.so not found";
  for (const auto& d : dirs) {
    const std::filesystem::path so = d / "liblagat_torch.so";
    if (!std::filesystem::exists(so, ec)) continue;
    void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) {
      why = so.string() + ": " + dlerror();
      continue;
    }
    using Entry = void* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(h, "lagat_torch_policy_loader_v1"));
    if (entry == nullptr) {
      why = so.string() + ": no lagat_torch_policy_loader_v1";
      continue;
    }
    std::unique_ptr<PolicyLoader> loader(static_cast<PolicyLoader*>(entry()));
    register_policy_backend(name, std::move(*loader));  // the plugin stays loaded
    return "";
  }
  return why;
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
  return name == "eigen" || static_cast<bool>(registered_loader(name)) ||
         load_backend_plugin(name).empty();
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
  PolicyLoader load = registered_loader(name);
  if (!load) {
    const std::string why = load_backend_plugin(name);
    load = registered_loader(name);
    if (!load)
      throw Error("backend " + name + ": this build has no libtorch (" + why +
                  "; use the eigen backend)");
  }
  return std::make_shared<const Policy>(load(path, o));
}

OpenedPolicy open_policy(const PolicySource& source, const Grid* grid, const std::string& who) {
  OpenedPolicy out;
  out.choice = resolve_model(source.model, source.models_dir, grid, who);
  out.policy = load_policy(out.choice.path, source.backend, source.options);
  spdlog::info("{}: model {} ({} backend)", who, out.choice.path, out.policy->backend());
  return out;
}

}  // namespace lagat
