#pragma once
// Which shipped model to use on a map: a model fine-tuned on that map when one
// exists (model.json's target_map.fingerprint equals the map's
// map_fingerprint, whatever the file is called), else the pre-trained default.
// Torch-free: reads model.json files only.
#include <string>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/model/model_metadata.hpp"

namespace lagat {

// The fingerprint of the one map a model was trained on ("" when it was trained on
// several, or before model.json recorded it).
std::string target_map_fingerprint(const ModelMetadata& m);

// The shipped pre-trained model solve takes when none was fine-tuned on the map:
// models/<kPretrainedModel>/ (docs/model.md, "A longer pre-training run").
inline constexpr const char* kPretrainedModel = "magat-2k";

// models_dir/<kPretrainedModel>/model.pt: choose_model's fallback and solve's --help.
inline std::string pretrained_model_path(const std::string& models_dir) {
  return models_dir + "/" + kPretrainedModel + "/model.pt";
}

struct ModelChoice {
  std::string path;         // DIR/model.pt
  bool fine_tuned = false;  // trained on this very map
  std::string target_map;   // its target map's name in model.json ("" if none)
};

// Scans models_dir/*/model.json (sorted by directory name) for a model trained on
// `grid`; otherwise `pretrained`. An unreadable model.json is skipped with a warning.
ModelChoice choose_model(const std::string& models_dir, const Grid& grid,
                         const std::string& pretrained);

}  // namespace lagat
