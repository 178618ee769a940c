#include "lagat/training/checkpoint.hpp"

#include <torch/serialize.h>

#include <cmath>
#include <sstream>

#include "lagat/model/model_io.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

using nlohmann::json;

namespace {
// JSON has no NaN: absent values are stored as null.
json real(double v) { return std::isnan(v) ? json(nullptr) : json(v); }
double real_of(const json& j) { return j.is_null() ? NAN : j.get<double>(); }
}  // namespace

json to_json(const EpochRecord& r) {
  return json{{"epoch", r.epoch},
              {"train_loss", real(r.train_loss)},
              {"train_accuracy", real(r.train_accuracy)},
              {"val_loss", real(r.val_loss)},
              {"val_accuracy", real(r.val_accuracy)},
              {"dagger_failed", r.dagger_failed},
              {"dagger_added", r.dagger_added},
              {"lr", r.lr},
              {"samples", r.samples},
              {"seconds", r.seconds}};
}

EpochRecord epoch_record_from_json(const json& j) {
  EpochRecord r;
  r.epoch = j.at("epoch").get<int>();
  r.train_loss = real_of(j.at("train_loss"));
  r.train_accuracy = real_of(j.at("train_accuracy"));
  r.val_loss = real_of(j.at("val_loss"));
  r.val_accuracy = real_of(j.at("val_accuracy"));
  r.dagger_failed = j.at("dagger_failed").get<long long>();
  r.dagger_added = j.at("dagger_added").get<long long>();
  r.lr = j.at("lr").get<double>();
  r.samples = j.at("samples").get<long long>();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

void save_checkpoint(const std::string& path, Magat& model, torch::optim::Optimizer& optimizer,
                     const TrainingState& state) {
  torch::serialize::OutputArchive archive, model_archive, optimizer_archive;
  write_module_state(*model, model_archive);
  optimizer.save(optimizer_archive);
  std::ostringstream rng;
  rng << state.rng;
  json history = json::array();
  for (const auto& r : state.history) history.push_back(to_json(r));
  const json meta = {{"format_version", kCheckpointFormatVersion},
                     {"epoch", state.epoch},
                     {"step", state.step},
                     {"rng", rng.str()},
                     {"dagger_episodes", state.dagger_episodes},
                     {"history", history},
                     {"settings", state.settings}};
  archive.write("model", model_archive);
  archive.write("optimizer", optimizer_archive);
  archive.write("meta", c10::IValue(meta.dump()));
  write_file_atomically(path, [&](std::ostream& out) { archive.save_to(out); });
}

TrainingState load_checkpoint(const std::string& path, Magat& model,
                              torch::optim::Optimizer& optimizer, const torch::Device& device) {
  const std::string bytes = read_file(path);
  torch::serialize::InputArchive archive, model_archive, optimizer_archive;
  c10::IValue meta_value;
  try {
    std::istringstream in(bytes);
    archive.load_from(in, device);
    archive.read("meta", meta_value);
    archive.read("model", model_archive);
    archive.read("optimizer", optimizer_archive);
  } catch (const c10::Error&) {
    throw Error(path + ": not a readable lagat training checkpoint");
  }
  TrainingState s;
  try {
    const json meta = json::parse(meta_value.toStringRef());
    if (meta.at("format_version").get<int>() != kCheckpointFormatVersion)
      throw Error(path + ": checkpoint format version " + meta.at("format_version").dump() +
                  " is not supported");
    s.epoch = meta.at("epoch").get<int>();
    s.step = meta.at("step").get<int64_t>();
    std::istringstream rng(meta.at("rng").get<std::string>());
    rng >> s.rng;
    if (!rng) throw Error(path + ": bad RNG state");
    s.dagger_episodes = meta.value("dagger_episodes", 0LL);
    for (const auto& r : meta.at("history")) s.history.push_back(epoch_record_from_json(r));
    s.settings = meta.at("settings");
  } catch (const json::exception& e) {
    throw Error(path + ": bad checkpoint metadata: " + e.what());
  }
  read_module_state(*model, model_archive, path);
  try {
    optimizer.load(optimizer_archive);
  } catch (const c10::Error&) {
    throw Error(path + ": the optimiser state does not fit this model");
  }
  return s;
}

}  // namespace lagat
