#include "lagat/guidance/seed_signal_source.hpp"

#include <map>
#include <mutex>

#include "lagat/guidance/model_signals.hpp"
#include "lagat/inference/open_policy.hpp"

namespace lagat {

std::function<std::shared_ptr<SeedSignalBoard>(const Instance&)> model_signal_source(
    const std::string& who) {
  struct Models {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<const ActionModel>> by_map;  // by map fingerprint
  };
  auto models = std::make_shared<Models>();
  return [models, who](const Instance& ins) -> std::shared_ptr<SeedSignalBoard> {
    std::shared_ptr<const ActionModel> model;
    {
      std::lock_guard<std::mutex> lock(models->mutex);
      std::shared_ptr<const ActionModel>& m = models->by_map[map_fingerprint(*ins.grid)];
      if (!m) {
        PolicySource source;
        source.backend = "eigen";
        source.options.threads = 1;
        m = std::make_shared<PolicyActionModel<Policy>>(
            open_policy(source, ins.grid.get(), who + " (seed prior's model features)").policy);
      }
      model = m;
    }
    return std::make_shared<ModelSignalWorker>(ins, std::move(model));
  };
}

}  // namespace lagat
