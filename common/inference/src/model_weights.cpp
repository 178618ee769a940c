#include "lagat/inference/model_weights.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <random>

#include "lagat/h5/h5_file.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace fs = std::filesystem;

namespace {

// Debian's HDF5 is the serial build: one thread in the library at a time.
std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

int64_t numel(const std::vector<int64_t>& shape) {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string shape_str(const std::vector<int64_t>& s) {
  std::string out = "[";
  for (size_t k = 0; k < s.size(); ++k) out += (k ? "," : "") + std::to_string(s[k]);
  return out + "]";
}

// What must agree between model.json and the model.json text stored in model.h5.
void check_same_model(const nlohmann::json& stored, const ModelMetadata& m,
                      const std::string& path) {
  const nlohmann::json want = to_json(m);
  for (const char* key : {"architecture", "observation", "action_order", "parameter_count"})
    if (!stored.contains(key) || stored.at(key) != want.at(key))
      throw Error(path + ": written for another model (its " + key +
                  " differs from model.json's); rewrite it with `train export-h5`");
  for (const char* key : {"metrics", "training_data"})
    if (stored.value(key, nlohmann::json::object()) != want.at(key))
      throw Error(
          path + ": holds other weights than model.json describes (its " + key +
          " differ: left from an earlier training run?); rewrite it with `train export-h5`");
}

}  // namespace

void ModelWeights::add(const std::string& name, std::vector<int64_t> shape,
                       std::vector<float> values) {
  if (tensors_.count(name)) throw Error("weights: tensor \"" + name + "\" added twice");
  if (numel(shape) != static_cast<int64_t>(values.size()))
    throw Error("weights: tensor \"" + name + "\" of shape " + shape_str(shape) + " has " +
                std::to_string(values.size()) + " values");
  tensors_[name] = WeightTensor{std::move(shape), std::move(values)};
}

const WeightTensor& ModelWeights::get(const std::string& name,
                                      const std::vector<int64_t>& shape) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) throw Error("weights: tensor \"" + name + "\" is missing");
  if (it->second.shape != shape)
    throw Error("weights: tensor \"" + name + "\" has shape " + shape_str(it->second.shape) +
                " but the architecture needs " + shape_str(shape));
  return it->second;
}

std::string weights_path_for(const std::string& model_path) {
  return model_file_for(model_path, ".h5");
}

void write_model_weights(const std::string& path, const ModelMetadata& m, const ModelWeights& w) {
  const std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_through_temporary(path, [&](const std::string& tmp) {
    h5::File f = h5::File::create(tmp);
    f.write_attr_string("format", kWeightsFormat);
    f.write_attr_i64s("format_version", {kWeightsFormatVersion});
    f.write_attr_string("model_json", to_json(m).dump());
    for (const ParameterShape& p : m.parameters) {
      const WeightTensor& t = w.get(p.name, p.shape);
      const std::vector<hsize_t> dims(p.shape.begin(), p.shape.end());
      f.write_array(p.name, h5::Type::kF32, dims, t.values.data());
    }
    f.close();
  });
}

ModelWeights read_model_weights(const std::string& path, const ModelMetadata& m) {
  if (!fs::exists(path))
    throw Error(path +
                ": not found (the Eigen backend reads the weights from model.h5: write it "
                "with `train export-h5 --model <model.pt>`, or use --backend torch)");
  const std::lock_guard<std::mutex> lock(hdf5_mutex());
  // Shipped model.h5 files of earlier versions are in the older HDF5 format.
  h5::File f = h5::File::open(path, /*writable=*/false, /*legacy=*/true);
  if (!f.has_attr("format") || f.read_attr_string("format") != kWeightsFormat)
    throw Error(path + ": not a lagat model weights file (no format=\"" +
                std::string(kWeightsFormat) + "\" attribute)");
  const std::vector<long long> version = f.read_attr_i64s("format_version");
  if (version.size() != 1 || version[0] < 1 || version[0] > kWeightsFormatVersion)
    throw Error(path + ": weights format version " +
                (version.empty() ? std::string("?") : std::to_string(version[0])) +
                " is not supported (this build reads up to " +
                std::to_string(kWeightsFormatVersion) + ")");
  nlohmann::json stored;
  try {
    stored = nlohmann::json::parse(f.read_attr_string("model_json"));
  } catch (const nlohmann::json::exception&) {
    throw Error(path + ": its model_json attribute is not valid JSON");
  }
  check_same_model(stored, m, path);
  ModelWeights w;
  for (const ParameterShape& p : m.parameters) {
    if (!f.has_dataset(p.name))
      throw Error(path + ": tensor \"" + p.name + "\" is missing (architecture mismatch?)");
    const std::vector<hsize_t> dims = f.dims(p.name);
    const std::vector<int64_t> shape(dims.begin(), dims.end());
    if (shape != p.shape)
      throw Error(path + ": tensor \"" + p.name + "\" has shape " + shape_str(shape) +
                  " but the architecture needs " + shape_str(p.shape));
    std::vector<float> values(static_cast<size_t>(numel(shape)));
    f.read_array(p.name, h5::Type::kF32, values.data());
    for (float v : values)
      if (!std::isfinite(v)) throw Error(path + ": tensor \"" + p.name + "\" holds NaN or inf");
    w.add(p.name, shape, std::move(values));
  }
  const std::vector<std::string> names = f.dataset_names();
  if (names.size() != m.parameters.size())
    for (const std::string& n : names)
      if (!w.contains(n))
        throw Error(path + ": dataset \"" + n + "\" is not a parameter of this architecture");
  return w;
}

ModelWeights random_model_weights(const ModelMetadata& m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  ModelWeights w;
  double bound = 1;
  for (const ParameterShape& p : m.parameters) {
    // A bias follows its weight and shares its bound (fan_in of the weight).
    const bool is_bias = p.name.size() > 5 && p.name.compare(p.name.size() - 5, 5, ".bias") == 0;
    if (!is_bias && !p.shape.empty())
      bound = 1.0 / std::sqrt(static_cast<double>(numel(p.shape) / p.shape[0]));
    std::uniform_real_distribution<float> u(static_cast<float>(-bound), static_cast<float>(bound));
    std::vector<float> values(static_cast<size_t>(numel(p.shape)));
    for (float& v : values) v = u(rng);
    w.add(p.name, p.shape, std::move(values));
  }
  return w;
}

ModelMetadata metadata_for(const ModelConfig& config, const ObsSpec& obs) {
  ModelMetadata m;
  m.architecture = config;
  m.observation = obs;
  m.parameters = magat_parameter_shapes(config, obs);
  m.parameter_count = parameter_count(m.parameters);
  return m;
}

}  // namespace lagat
