#pragma once
// SearchConfig::refiner_seed_signals_source for the command-line stages: a
// ModelSignalWorker per instance, running on the Eigen backend with one thread (opened
// once per model) the MAGAT* the prior's labels were made with:
// - `model` when given (dataset lns-log --model);
// - else the model beside the prior's selector.json (models/<map>/ holds both; a
//   pipeline's OUT/<map>/ holds model/), the folder itself or its model/ subfolder;
// - else the catalog's choice for the map, as `solve --mode lagat` picks it (the model
//   fine-tuned on the map, else the pre-trained default).
#include <functional>
#include <memory>

#include "lagat/mapf/instance.hpp"
#include "lagat/refine/seed_prior.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

// `who` names the stage in the log line saying which model was taken. `prior` may be
// nullptr (labels: no prior yet).
using SeedSignalSource =
    std::function<std::shared_ptr<SeedSignalBoard>(const Instance&, const SeedPrior* prior)>;
SeedSignalSource model_signal_source(const std::string& who, const std::string& model = "");

// The model folder beside a prior's file (see above); "" when there is none.
std::string model_beside_prior(const std::string& prior_path);

}  // namespace lagat
