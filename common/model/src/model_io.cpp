#include "lagat/model/model_io.hpp"

#include <torch/serialize.h>

#include <sstream>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

std::string shape_str(c10::IntArrayRef s) {
  std::string out = "[";
  for (size_t k = 0; k < s.size(); ++k) out += (k ? "," : "") + std::to_string(s[k]);
  return out + "]";
}

}  // namespace

ModelMetadata describe_model(Magat& model) {
  ModelMetadata m;
  m.architecture = model->config();
  m.observation = model->observation_spec();
  m.parameter_count = count_parameters(*model);
  for (const auto& p : model->named_parameters())
    m.parameters.push_back({p.key(), p.value().sizes().vec()});
  return m;
}

ModelWeights weights_of(Magat& model) {
  ModelWeights w;
  for (const auto& p : model->named_parameters()) {
    const torch::Tensor t = p.value().detach().to(torch::kCPU, torch::kFloat).contiguous();
    w.add(p.key(), t.sizes().vec(),
          std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel()));
  }
  return w;
}

void write_module_state(torch::nn::Module& module, torch::serialize::OutputArchive& archive) {
  for (const auto& p : module.named_parameters()) archive.write(p.key(), p.value().detach().cpu());
  for (const auto& b : module.named_buffers())
    archive.write(b.key(), b.value().cpu(), /*is_buffer=*/true);
}

void read_module_state(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                       const std::string& source) {
  torch::NoGradGuard no_grad;
  auto read_into = [&](const std::string& name, torch::Tensor& target, bool is_buffer) {
    torch::Tensor t;
    if (!archive.try_read(name, t, is_buffer))
      throw Error(source + ": tensor \"" + name + "\" is missing (architecture mismatch?)");
    if (t.sizes() != target.sizes())
      throw Error(source + ": tensor \"" + name + "\" has shape " + shape_str(t.sizes()) +
                  " but the architecture needs " + shape_str(target.sizes()));
    if (t.scalar_type() != target.scalar_type())
      throw Error(source + ": tensor \"" + name + "\" has the wrong dtype");
    target.copy_(t);
  };
  for (auto& p : module.named_parameters()) read_into(p.key(), p.value(), false);
  for (auto& b : module.named_buffers()) read_into(b.key(), b.value(), true);
}

void save_model(Magat& model, const std::string& weights_path, const ModelMetadata& info) {
  ModelMetadata m = describe_model(model);
  m.created_by = info.created_by;
  m.training_data = info.training_data;
  m.metrics = info.metrics;
  m.target_map = info.target_map;  // the one map it was trained on (solve picks by it)
  torch::serialize::OutputArchive archive;
  write_module_state(*model, archive);
  write_file_atomically(weights_path, [&](std::ostream& out) { archive.save_to(out); });
  write_model_weights(weights_path_for(weights_path), m, weights_of(model));
  write_model_metadata(metadata_path_for(weights_path), m);
}

LoadedModel load_model(const std::string& weights_path, const ModelExpectation& expected,
                       const torch::Device& device) {
  LoadedModel loaded;
  // The checks the Eigen backend makes too: spec, format, parameter_count.
  loaded.metadata = read_checked_metadata(weights_path, expected);
  loaded.model = Magat(loaded.metadata.architecture, loaded.metadata.observation);
  const std::string bytes = read_file(weights_path);
  torch::serialize::InputArchive archive;
  try {
    std::istringstream in(bytes);
    archive.load_from(in);
  } catch (const c10::Error& e) {
    throw Error(weights_path + ": not a readable torch archive");
  }
  read_module_state(*loaded.model, archive, weights_path);
  loaded.model->to(device);
  loaded.model->eval();
  return loaded;
}

}  // namespace lagat
