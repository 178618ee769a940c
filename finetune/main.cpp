// finetune: continues training a pre-trained MAGAT* on a target map's data
// (DESIGN §6/§7; the paper: 1K target instances, 32/48/64/80 agents, 52 epochs).
//   finetune --init model.pt --data target.h5 --out DIR [--epochs 52] [--index DIR/index.csv]
// The loop, checkpoints, --resume, train.csv and model.pt + model.json are the
// train stage's (lagat::train_policy); only the start differs: the weights of
// --init, whose architecture and observation spec the new model keeps.
#include <CLI/CLI.hpp>

#include "lagat/model/model_metadata.hpp"
#include "lagat/model/policy.hpp"
#include "lagat/training/trainer.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "finetune: continue training a pre-trained MAGAT* (model.pt + model.json) on one target map's "
      "dataset (dataset pack); same loop, checkpoints and --resume as train"};
  lagat::TrainOptions o;
  o.profile = "paper";
  o.epochs = 52;
  o.created_by = "lagat finetune";
  std::string index;
  int threads = 0, verbosity = 1;
  bool no_progress = false;
  app.add_option("--init", o.init_weights, "pre-trained model.pt (model.json beside it)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--data", o.data_path, "HDF5 dataset of the target map (dataset pack)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--index", index, "index.csv of the target instances (for DAgger)")->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "output directory")->required();
  app.add_option("--epochs", o.epochs, "epochs (the paper's 52)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--batch-size", o.batch_size, "configurations per batch")->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--lr", o.lr_max, "initial learning rate (cosine to --lr-min)")->capture_default_str();
  app.add_option("--lr-min", o.lr_min, "final learning rate")->capture_default_str();
  app.add_option("--weight-decay", o.weight_decay, "AdamW weight decay")->capture_default_str();
  app.add_option("--val-fraction", o.validation_fraction, "episodes held out for validation")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  app.add_option("--device", o.device, "cpu, cuda or cuda:K")->capture_default_str();
  app.add_option("--threads", threads, "torch intra-op threads (0: all cores)")->capture_default_str();
  app.add_flag("--resume", o.resume, "continue from DIR/checkpoint.pt");
  app.add_option("--stop-after", o.stop_after, "run at most this many epochs now, then stop")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-s,--seed", o.seed, "seed (validation split, shuffling)")->capture_default_str();
  app.add_flag("--no-progress", no_progress, "no progress bar");
  app.add_option("-v,--verbose", verbosity, "0 warnings, 1 info, 2 debug")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  lagat::init_logging(verbosity);
  try {
    o.progress = !no_progress;
    // The fine-tuned model keeps the pre-trained model's architecture and features.
    const lagat::ModelMetadata init = lagat::read_model_metadata(lagat::metadata_path_for(o.init_weights));
    o.architecture = init.architecture;
    o.obs = init.observation;
    lagat::set_torch_threads(threads);
    if (!index.empty()) spdlog::warn("DAgger is not available in the training library yet: {} is unused", index);
    const lagat::TrainSummary s = lagat::train_policy(o);
    if (!s.model_path.empty() && !s.skipped)
      spdlog::info("done: {} epochs from {}, model {}", s.epochs_done, o.init_weights, s.model_path);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
