#pragma once
// SearchConfig::refiner_seed_signals_source for the command-line stages: MAGAT* for the
// instance's map (the catalog's choice, as `solve --mode lagat` picks it: the model
// fine-tuned on the map, else the pre-trained default), opened once per map on the
// Eigen backend with one thread, run by a ModelSignalWorker per instance.
#include <functional>
#include <memory>

#include "lagat/mapf/instance.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

// `who` names the stage in the log line saying which model was taken.
std::function<std::shared_ptr<SeedSignalBoard>(const Instance&)> model_signal_source(
    const std::string& who);

}  // namespace lagat
