#include "lagat/model_spec/model_catalog.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

std::string ModelChoice::choice() const {
  if (given) return "given";
  return fine_tuned ? "fine-tuned" : "pre-trained";
}

bool model_present(const std::string& path, bool eigen) {
  std::error_code ec;
  const fs::path p(path);
  return fs::exists(p, ec) || (eigen && fs::exists(p.parent_path() / "model.h5", ec));
}

std::vector<std::string> default_models_dir_candidates() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("LAGAT_MODELS"); env != nullptr && *env != '\0') {
    out.emplace_back(env);
    return out;  // named: the only place
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path().parent_path() / "share" / "lagat" / "models").string());
#ifdef LAGAT_SOURCE_MODELS_DIR
  out.emplace_back(LAGAT_SOURCE_MODELS_DIR);
#endif
  return out;
}

std::string default_models_dir() {
  const std::vector<std::string> tried = default_models_dir_candidates();
  for (const std::string& d : tried) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) return d;
  }
  if (std::getenv("LAGAT_MODELS") != nullptr && !tried.empty())
    throw Error("LAGAT_MODELS=" + tried.front() + " is not a folder");
  throw Error("no shipped models found (tried " + join(tried, ", ") +
              "); give --models-dir DIR or set LAGAT_MODELS");
}

ModelChoice resolve_model(const std::string& model, const std::string& models_dir, const Grid* grid,
                          const std::string& who) {
  if (!model.empty()) {
    ModelChoice c;
    c.path = model;
    c.given = true;
    return c;
  }
  const std::string dir = models_dir.empty() ? default_models_dir() : models_dir;
  const std::string pretrained = pretrained_model_path(dir);
  const ModelChoice c =
      grid != nullptr ? choose_model(dir, *grid, pretrained) : ModelChoice{pretrained, false, ""};
  if (c.fine_tuned)
    spdlog::info("{}: using {}, fine-tuned on this map ({})", who, c.path, c.target_map);
  else if (grid == nullptr)
    spdlog::info("{}: using the pre-trained {}: the instances are on several maps", who, c.path);
  else
    spdlog::info("{}: using the pre-trained {}: no model in {}/ was fine-tuned on this map", who,
                 c.path, dir);
  return c;
}

std::string target_map_fingerprint(const ModelMetadata& m) {
  if (!m.target_map.is_object()) return "";
  return m.target_map.value("fingerprint", std::string());
}

ModelChoice choose_model(const std::string& models_dir, const Grid& grid,
                         const std::string& pretrained) {
  const std::string want = map_fingerprint(grid);
  for (const std::string& json : files_in_subfolders(models_dir, "model.json")) {
    const fs::path d = fs::path(json).parent_path();
    try {
      const ModelMetadata m = read_model_metadata(json);
      if (target_map_fingerprint(m) != want) continue;
      ModelChoice c;
      c.path = (d / "model.pt").string();
      c.fine_tuned = true;
      c.target_map = m.target_map.value("name", std::string());
      return c;
    } catch (const std::exception& e) {
      spdlog::warn("models: skipping {}: {}", json, e.what());
    }
  }
  return ModelChoice{pretrained, false, ""};
}

}  // namespace lagat
