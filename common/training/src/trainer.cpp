#include "lagat/training/trainer.hpp"

#include <spdlog/spdlog.h>
#include <torch/cuda.h>
#include <torch/nn.h>
#include <torch/optim/adamw.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>

#include "lagat/dataset/loader.hpp"
#include "lagat/dataset/store.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/model/model_io.hpp"
#include "lagat/training/checkpoint.hpp"
#include "lagat/training/dagger.hpp"
#include "lagat/training/magat_action_model.hpp"
#include "lagat/training/train_step.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/progress.hpp"
#include "lagat/util/stop_signal.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace lagat {

namespace {

using Clock = std::chrono::steady_clock;

struct Split {
  std::shared_ptr<const TrajectoryData> train, validation;
};

// Episodes held out for validation: a seeded shuffle, so the split is a function
// of the data and the seed (DAgger episodes, appended later, all go to training).
Split split_episodes(const TrajectoryData& data, double fraction, uint64_t seed) {
  std::vector<size_t> order(data.episodes.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed ^ 0x76616c5f73706c74ULL);
  std::shuffle(order.begin(), order.end(), rng);
  size_t held = static_cast<size_t>(std::lround(fraction * order.size()));
  if (fraction > 0 && held == 0 && order.size() >= 2) held = 1;
  if (held >= order.size()) held = order.size() - 1;
  std::sort(order.begin(), order.begin() + held);
  std::sort(order.begin() + held, order.end());
  auto train = std::make_shared<TrajectoryData>(), val = std::make_shared<TrajectoryData>();
  train->maps = val->maps = data.maps;
  for (size_t k = 0; k < order.size(); ++k)
    (k < held ? val : train)->episodes.push_back(data.episodes[order[k]]);
  return {train, val->episodes.empty() ? nullptr : val};
}

struct EpochTotals {
  double loss_sum = 0;  // summed over agents
  long long correct = 0, samples = 0;
  double loss() const { return samples ? loss_sum / samples : NAN; }
  double accuracy() const { return samples ? static_cast<double>(correct) / samples : NAN; }
  void add(const torch::Tensor& loss_sum_t, const torch::Tensor& logits, const torch::Tensor& y) {
    loss_sum += loss_sum_t.item<double>();
    correct += logits.argmax(1).eq(y).sum().item<int64_t>();
    samples += y.size(0);
  }
};

// Validation runs the model in fp32, as solve does, whatever the training precision.
EpochTotals evaluate(Magat& model, Loader& loader, const ObsSpec& obs, const torch::Device& dev) {
  EpochTotals totals;
  torch::InferenceMode guard;
  model->eval();
  const torch::Dtype training_type = model->compute_type();
  model->set_compute_type(torch::kFloat);
  Batch b;
  loader.start_epoch(0);
  while (loader.next(&b)) {
    if (b.num_nodes == 0) continue;
    const BatchTensors t = to_tensors(b, obs, dev);
    const torch::Tensor logits = model->forward(t.graph);
    namespace F = torch::nn::functional;
    totals.add(
        F::cross_entropy(logits, t.labels, F::CrossEntropyFuncOptions().reduction(torch::kSum)),
        logits, t.labels);
  }
  model->set_compute_type(training_type);
  model->train();
  return totals;
}

void set_lr(torch::optim::Optimizer& opt, double lr) {
  for (auto& group : opt.param_groups())
    static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
}

// finetune: the pre-trained weights of o.init_weights (architecture checked).
void copy_initial_weights(const TrainOptions& o, Magat& model) {
  ModelExpectation expected;
  expected.observation = o.obs;
  expected.check_architecture = true;
  expected.architecture = o.architecture;
  LoadedModel init = load_model(o.init_weights, expected);
  torch::NoGradGuard no_grad;
  auto src = init.model->named_parameters();
  for (auto& p : model->named_parameters()) p.value().copy_(src[p.key()]);
  auto src_buffers = init.model->named_buffers();
  for (auto& b : model->named_buffers()) b.value().copy_(src_buffers[b.key()]);
  spdlog::info("initial weights from {}", o.init_weights);
}

// Settings a resumed run must share with the run that wrote the checkpoint.
json resume_settings(const TrainOptions& o, const std::string& data_path, torch::Dtype type) {
  json s = {{"data", fs::absolute(data_path).lexically_normal().string()},
            {"precision", precision_name(type)},
            {"architecture", to_json(o.architecture)},
            {"observation", to_json(o.obs)},
            {"batch_size", o.batch_size},
            {"lr_max", o.lr_max},
            {"lr_min", o.lr_min},
            {"weight_decay", o.weight_decay},
            {"validation_fraction", o.validation_fraction},
            {"seed", o.seed},
            {"epochs", o.total_epochs()}};
  if (!o.init_weights.empty()) s["init_weights"] = o.init_weights;
  const DaggerOptions d = o.dagger_options();
  if (d.enabled())
    s["dagger"] = {{"index", fs::absolute(d.index_path).lexically_normal().string()},
                   {"every", d.every},
                   {"instances", d.instances},
                   {"step_factor", d.step_factor},
                   {"expert_timeouts_s", d.expert_timeouts_s}};
  return s;
}

void check_resume_settings(const json& saved, const json& now, const std::string& path) {
  for (auto it = saved.begin(); it != saved.end(); ++it)
    if (!now.contains(it.key()))
      throw Error(path + ": the checkpoint was written with " + it.key() + " = " +
                  it.value().dump() + ", this run has none (use the same options, or a new --out)");
  for (auto it = now.begin(); it != now.end(); ++it)
    if (!saved.contains(it.key()) || saved.at(it.key()) != it.value())
      throw Error(path + ": the checkpoint was written with " + it.key() + " = " +
                  (saved.contains(it.key()) ? saved.at(it.key()).dump() : "(none)") +
                  ", this run has " + it.value().dump() +
                  " (use the same options, or a new --out)");
}

// {"fingerprint", "name"} of the one map all of `data`'s episodes are on (a
// fine-tuning set: solve picks the model for that map by it); nullopt otherwise.
std::optional<json> single_map_of(const TrajectoryData& data) {
  if (data.maps.empty()) return std::nullopt;
  const std::string first = map_fingerprint(*data.maps.front().to_grid());
  for (size_t m = 1; m < data.maps.size(); ++m)
    if (map_fingerprint(*data.maps[m].to_grid()) != first) return std::nullopt;
  return json{{"fingerprint", first}, {"name", fs::path(data.maps.front().name).stem().string()}};
}

// The finished model's model.json fields.
ModelMetadata final_metadata(const TrainOptions& o, const TrajectoryData& data, const Split& split,
                             const TrainingState& state, torch::Dtype type) {
  const std::vector<EpochRecord>& history = state.history;
  const DaggerOptions d = o.dagger_options();
  json dagger = "not used (no --index)";
  if (d.enabled()) {
    long long rounds = 0, failed = 0;
    for (const EpochRecord& r : history)
      if (r.dagger_added >= 0) ++rounds, failed += r.dagger_failed;
    dagger = {{"index", d.index_path},
              {"every", d.every},
              {"instances", d.instances},
              {"step_factor", d.step_factor},
              {"expert_timeouts_s", d.expert_timeouts_s},
              {"rounds", rounds},
              {"failed_rollouts", failed},
              {"episodes_added", state.dagger_episodes},
              {"file", "dagger.h5"}};
  }
  ModelMetadata info;
  info.created_by = o.created_by;
  info.training_data = {
      {"files", {o.data_path}},
      {"episodes", data.episodes.size()},
      {"maps", data.maps.size()},
      {"agent_steps", data.num_agent_steps()},
      {"train_episodes", split.train->episodes.size()},
      {"validation_episodes", split.validation ? split.validation->episodes.size() : 0},
      {"dagger", dagger}};
  if (!o.init_weights.empty()) info.training_data["init_weights"] = o.init_weights;
  if (auto target = single_map_of(data)) info.target_map = *target;
  const EpochRecord& last = history.back();
  info.metrics = {{"profile", o.profile},
                  {"epochs", last.epoch},
                  {"batch_size", o.batch_size},
                  {"precision", precision_name(type) + " products, fp32 weights and validation"},
                  {"lr", {{"schedule", "cosine per step"}, {"max", o.lr_max}, {"min", o.lr_min}}},
                  {"optimizer", {{"name", "AdamW"}, {"weight_decay", o.weight_decay}}},
                  {"seed", o.seed},
                  {"train_loss", to_json(last)["train_loss"]},
                  {"train_accuracy", to_json(last)["train_accuracy"]},
                  {"val_loss", to_json(last)["val_loss"]},
                  {"val_accuracy", to_json(last)["val_accuracy"]}};
  return info;
}

// DAgger's episodes live in out_dir/dagger.h5, appended after a round and before
// that epoch's checkpoint, which records how many belong to the run. Rows past
// that count (a run killed between the two) are dropped, so a resumed run
// redoes the epoch and its round from exactly the checkpointed data.
TrajectoryData read_dagger_episodes(const std::string& path, long long belong) {
  if (!fs::exists(path)) {
    if (belong > 0)
      throw Error(path + " is missing: the checkpoint counts " + std::to_string(belong) +
                  " DAgger episodes in it");
    return {};
  }
  TrajectoryData d = read_store(path);
  const long long have = static_cast<long long>(d.episodes.size());
  if (have < belong)
    throw Error(path + " holds " + std::to_string(have) + " episodes, the checkpoint counts " +
                std::to_string(belong));
  if (have > belong) {
    spdlog::warn("{}: dropping {} DAgger episodes written after the last checkpoint", path,
                 have - belong);
    d.episodes.resize(static_cast<size_t>(belong));
    write_store(path, d);
  }
  return d;
}

// A DAgger round with the current weights. On the CPU the rollouts run them in
// the Eigen engine (the logits libtorch gives, to ~1e-6: docs/model.md), one
// rollout per core; on a GPU the module itself, one rollout at a time.
DaggerReport dagger_round(Magat& model, const torch::Device& device,
                          const std::vector<DaggerInstance>& pool, const DaggerOptions& options,
                          std::mt19937_64& rng, TrajectoryData* added) {
  if (device.is_cpu()) {
    const ModelMetadata m = describe_model(model);
    const PolicyActionModel<Policy> current(
        std::make_shared<const Policy>(make_eigen_backend(m, weights_of(model)), m));
    return run_dagger_round(current, pool, options, rng, added);
  }
  DaggerOptions one = options;
  one.jobs = 1;
  const MagatActionModel current(model, device);
  return run_dagger_round(current, pool, one, rng, added);
}

void check_options(const TrainOptions& o) {
  if (o.total_epochs() <= 0) throw Error("--epochs must be positive");
  if (o.batch_size <= 0) throw Error("--batch-size must be positive");
  if (o.validation_fraction < 0 || o.validation_fraction >= 1)
    throw Error("--val-fraction must lie in [0, 1)");
}

// One training run, as steps that read top to bottom in run(): the data and its
// split, the DAgger pool, the model and optimiser, the checkpoint to resume from,
// then per epoch the steps, validation, a DAgger round and the checkpoint.
class Trainer {
 public:
  explicit Trainer(const TrainOptions& o)
      : o_(o),
        total_epochs_(o.total_epochs()),
        model_path_((fs::path(o.out_dir) / "model.pt").string()),
        ckpt_path_((fs::path(o.out_dir) / "checkpoint.pt").string()),
        csv_path_((fs::path(o.out_dir) / "train.csv").string()),
        dagger_path_((fs::path(o.out_dir) / "dagger.h5").string()),
        device_(parse_device(o.device)),
        data_(read_store(o.data_path)),
        dagger_(o.dagger_options()),
        model_(o.architecture, o.obs) {}

  TrainSummary run() {
    load_data();
    build_model();
    if (!restore()) return summary_;
    start_loaders();
    model_->train();
    while (state_.epoch < total_epochs_ &&
           (o_.stop_after <= 0 || summary_.epochs_this_run < o_.stop_after) && !stop_requested())
      run_epoch(state_.epoch + 1);
    finish();
    return summary_;
  }

 private:
  void load_data() {
    if (data_.num_configurations() == 0) throw Error(o_.data_path + ": no training samples");
    split_ = split_episodes(data_, o_.validation_fraction, o_.seed);
    lo_.batch_size = o_.batch_size;
    lo_.seed = o_.seed;
    lo_.obs = o_.obs;
    LoaderOptions val_lo = lo_;
    val_lo.shuffle = false;
    if (split_.validation) val_loader_ = std::make_unique<Loader>(split_.validation, val_lo);
    if (!dagger_.enabled()) return;
    dagger_instances_ = dagger_pool(dagger_.index_path, *split_.train);
    if (dagger_instances_.empty())
      throw Error(dagger_.index_path + ": none of its instances has an expert episode in the " +
                  "training split of " + o_.data_path + " (DAgger needs the same instances)");
    spdlog::info("DAgger: {} instances after every {} epochs, drawn from {} training instances",
                 dagger_.instances, dagger_.every, dagger_instances_.size());
  }

  void build_model() {
    init_parameters(*model_, o_.seed);
    if (!o_.init_weights.empty()) copy_initial_weights(o_, model_);
    model_->to(device_);
    compute_type_ = parse_precision(o_.precision, device_);
    model_->set_compute_type(compute_type_);
    optimizer_ = std::make_unique<torch::optim::AdamW>(
        model_->parameters(), torch::optim::AdamWOptions(o_.lr_max).weight_decay(o_.weight_decay));
    state_.rng.seed(o_.seed);
    state_.settings = resume_settings(o_, o_.data_path, compute_type_);
  }

  // Resumes from the checkpoint; false when the run is complete (nothing to do).
  bool restore() {
    if (fs::exists(ckpt_path_)) {
      if (!o_.resume && fs::exists(model_path_) &&
          read_model_metadata(metadata_path_for(model_path_)).metrics.value("epochs", 0) >=
              total_epochs_) {
        spdlog::info("{} is complete: nothing to do", model_path_);
        summary_.skipped = true;
        summary_.model_path = model_path_;
        summary_.epochs_done = total_epochs_;
        return false;
      }
      if (!o_.resume)
        throw Error(ckpt_path_ + " exists: pass --resume to continue it, or choose a new --out");
      state_ = load_checkpoint(ckpt_path_, model_, *optimizer_, device_);
      check_resume_settings(state_.settings, resume_settings(o_, o_.data_path, compute_type_),
                            ckpt_path_);
      spdlog::info("resuming {} after epoch {} (step {})", ckpt_path_, state_.epoch, state_.step);
    } else if (o_.resume) {
      spdlog::info("no checkpoint in {}: starting from scratch", o_.out_dir);
    }
    remove_stale_temporaries(o_.out_dir);
    if (state_.epoch >= total_epochs_ && fs::exists(model_path_)) {
      spdlog::info("{} is complete ({} epochs): nothing to do", model_path_, state_.epoch);
      summary_.skipped = true;
      summary_.epochs_done = state_.epoch;
      summary_.history = state_.history;
      summary_.model_path = model_path_;
      return false;
    }
    return true;
  }

  // The training split plus the DAgger episodes the checkpoint counts.
  void start_loaders() {
    train_data_ = split_.train;
    if (dagger_.enabled() && state_.dagger_episodes > 0) {
      auto with = std::make_shared<TrajectoryData>(*split_.train);
      append_data(with.get(), read_dagger_episodes(dagger_path_, state_.dagger_episodes));
      train_data_ = with;
    } else if (dagger_.enabled() && fs::exists(dagger_path_)) {
      read_dagger_episodes(dagger_path_, 0);  // rows of a run killed before its first checkpoint
    }
    train_loader_ = std::make_unique<Loader>(train_data_, lo_);
    spdlog::info(
        "training MAGAT* ({} parameters) on {}: {} train / {} validation episodes, {} "
        "batches of {} configurations per epoch, epochs {}..{}, device {}, {} products",
        count_parameters(*model_), o_.data_path, train_data_->episodes.size(),
        split_.validation ? split_.validation->episodes.size() : 0,
        train_loader_->batches_per_epoch(), o_.batch_size, state_.epoch + 1, total_epochs_,
        device_.str(), precision_name(compute_type_));
  }

  // A stop signal in the epoch's steps abandons the epoch (its checkpoint is not
  // written); one during validation or the DAgger round lets the epoch finish.
  void run_epoch(int epoch) {
    EpochRecord r = train_steps(epoch);
    if (stop_requested()) return;
    validate(&r);
    if (dagger_.enabled() && epoch % dagger_.every == 0 && epoch < total_epochs_)
      dagger_after(epoch, &r);
    state_.epoch = epoch;
    state_.history.push_back(r);
    ensure_directory(o_.out_dir);
    save_checkpoint(ckpt_path_, model_, *optimizer_, state_);
    write_train_csv(csv_path_, state_.history);
    ++summary_.epochs_this_run;
    spdlog::info(
        "epoch {}/{}: loss {:.4f} acc {:.2f}% | val loss {:.4f} acc {:.2f}% | lr {:.3g} | "
        "{:.0f} samples/s",
        epoch, total_epochs_, r.train_loss, 100 * r.train_accuracy, r.val_loss,
        100 * r.val_accuracy, r.lr, r.samples / std::max(r.seconds, 1e-9));
    if (o_.after_checkpoint) o_.after_checkpoint(epoch);
  }

  // One pass over the training data. The schedule runs over epochs: batch b of
  // epoch e sits at (e - 1 + b / steps) / epochs.
  EpochRecord train_steps(int epoch) {
    const auto t0 = Clock::now();
    EpochTotals totals;
    const int64_t steps_per_epoch = train_loader_->batches_per_epoch();  // grows with DAgger
    ProgressBar bar("epoch " + std::to_string(epoch) + "/" + std::to_string(total_epochs_),
                    steps_per_epoch, o_.progress);
    train_loader_->start_epoch(epoch);
    double lr = o_.lr_max;
    int64_t b = 0;
    while (!stop_requested() && train_loader_->next(&batch_)) {
      const int64_t position = (epoch - 1) * steps_per_epoch + b++;
      if (batch_.num_nodes == 0) continue;
      lr = cosine_lr(position, steps_per_epoch * total_epochs_, o_.lr_max, o_.lr_min);
      set_lr(*optimizer_, lr);
      const StepResult step = training_step(model_, *optimizer_, batch_, o_.obs, device_);
      ++state_.step;
      totals.add(step.loss_sum, step.logits, step.labels);
      const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
      char status[128];
      std::snprintf(status, sizeof status, "loss %.4f acc %.1f%% %.0f samples/s", totals.loss(),
                    100 * totals.accuracy(), totals.samples / std::max(secs, 1e-9));
      bar.set_status(status);
      bar.tick();
    }
    bar.finish();
    EpochRecord r;
    r.epoch = epoch;
    r.train_loss = totals.loss();
    r.train_accuracy = totals.accuracy();
    r.samples = totals.samples;
    r.lr = lr;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }

  void validate(EpochRecord* r) {
    if (!val_loader_) {
      r->val_loss = r->val_accuracy = NAN;
      return;
    }
    const EpochTotals v = evaluate(model_, *val_loader_, o_.obs, device_);
    r->val_loss = v.loss();
    r->val_accuracy = v.accuracy();
  }

  // Rolls the current model out; the expert episodes of failed rollouts are appended
  // to dagger.h5 (before the checkpoint that counts them) and to the training data.
  void dagger_after(int epoch, EpochRecord* r) {
    model_->eval();
    TrajectoryData add;
    const DaggerReport d =
        dagger_round(model_, device_, dagger_instances_, dagger_, state_.rng, &add);
    model_->train();
    if (!add.episodes.empty()) {
      ensure_directory(o_.out_dir);
      create_store_if_absent(dagger_path_);
      append_store(dagger_path_, add);
      state_.dagger_episodes += static_cast<long long>(add.episodes.size());
      auto with = std::make_shared<TrajectoryData>(*train_data_);
      append_data(with.get(), std::move(add));
      train_data_ = with;
      train_loader_ = std::make_unique<Loader>(train_data_, lo_);
    }
    r->dagger_failed = d.failed;
    r->dagger_added = d.added;
    spdlog::info(
        "DAgger after epoch {}: {} of {} rollouts failed, {} expert episodes added ({} "
        "agent-steps; expert unsolved {}, errors {}) in {:.1f} s (rollouts {:.1f} s); {} DAgger "
        "episodes in {}",
        epoch, d.failed, d.sampled, d.added, d.added_agent_steps, d.expert_unsolved, d.errors,
        d.seconds, d.rollout_seconds, state_.dagger_episodes, dagger_path_);
  }

  void finish() {
    summary_.epochs_done = state_.epoch;
    summary_.history = state_.history;
    if (stop_requested()) {
      summary_.stopped_by_signal = stop_signal();
      spdlog::warn("stopped by signal {} in epoch {} (its steps are not kept); {}", stop_signal(),
                   state_.epoch + 1,
                   state_.epoch == 0 ? std::string("no epoch was finished: a rerun starts over")
                                     : ckpt_path_ + " (epoch " + std::to_string(state_.epoch) +
                                           ") is kept: continue with --resume");
      return;
    }
    if (state_.epoch < total_epochs_) {
      spdlog::info("stopped after epoch {} of {}: continue with --resume", state_.epoch,
                   total_epochs_);
      return;
    }
    save_model(model_, model_path_, final_metadata(o_, data_, split_, state_, compute_type_));
    summary_.model_path = model_path_;
    spdlog::info("wrote {} and {}", model_path_, metadata_path_for(model_path_));
  }

  const TrainOptions& o_;
  const int total_epochs_;
  const std::string model_path_, ckpt_path_, csv_path_, dagger_path_;
  const torch::Device device_;
  const TrajectoryData data_;
  const DaggerOptions dagger_;
  Split split_;
  LoaderOptions lo_;
  std::unique_ptr<Loader> val_loader_, train_loader_;
  std::shared_ptr<const TrajectoryData> train_data_;
  std::vector<DaggerInstance> dagger_instances_;
  Magat model_;
  torch::Dtype compute_type_ = torch::kFloat32;
  std::unique_ptr<torch::optim::AdamW> optimizer_;
  TrainingState state_;
  TrainSummary summary_;
  Batch batch_;
};

}  // namespace

TrainSummary train_policy(const TrainOptions& o) {
  check_options(o);
  return Trainer(o).run();
}

}  // namespace lagat
