#include "lagat/guidance/seed_signal_source.hpp"

#include <filesystem>
#include <map>
#include <mutex>

#include "lagat/guidance/model_signals.hpp"
#include "lagat/inference/open_policy.hpp"

namespace fs = std::filesystem;

namespace lagat {

std::string model_beside_prior(const std::string& prior_path) {
  if (prior_path.empty()) return "";
  const fs::path dir = fs::path(prior_path).parent_path();
  std::error_code ec;
  for (const fs::path& d : {dir, dir / "model"})
    if (fs::exists(d / "model.json", ec)) return d.string();
  return "";
}

SeedSignalSource model_signal_source(const std::string& who, const std::string& model) {
  struct Opened {
    std::shared_ptr<const ActionModel> model;
    std::string path;  // ModelChoice::path
  };
  struct Models {
    std::mutex mutex;
    // by the model's folder, or by map fingerprint for the catalog's choice
    std::map<std::string, Opened> opened;
  };
  auto models = std::make_shared<Models>();
  return [models, who, model](const Instance& ins,
                              const SeedPrior* prior) -> std::shared_ptr<SeedSignalBoard> {
    PolicySource source;
    source.backend = "eigen";
    source.options.threads = 1;
    source.model = !model.empty() ? model : prior ? model_beside_prior(prior->source) : "";
    const std::string key =
        !source.model.empty() ? "model " + source.model : "map " + map_fingerprint(*ins.grid);
    Opened m;
    {
      std::lock_guard<std::mutex> lock(models->mutex);
      Opened& slot = models->opened[key];
      if (!slot.model) {
        OpenedPolicy p =
            open_policy(source, ins.grid.get(), who + " (seed prior's model features)");
        slot.model = std::make_shared<PolicyActionModel<Policy>>(p.policy);
        slot.path = p.choice.path;
      }
      m = slot;
    }
    return std::make_shared<ModelSignalWorker>(ins, std::move(m.model), m.path);
  };
}

}  // namespace lagat
