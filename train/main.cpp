// train: pre-trains MAGAT* on expert trajectories (issue 6, DESIGN §6).
//   train --data data.h5 --out DIR [--profile quick|paper] [--epochs E]
//         [--device cpu|cuda] [--threads T] [--resume] [--index DIR/index.csv]
// Writes DIR/model.pt + model.json when all epochs are done, DIR/checkpoint.pt
// and DIR/train.csv after every epoch.
#include <CLI/CLI.hpp>

#include "lagat/model/policy.hpp"
#include "lagat/training/trainer.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "train: pre-train MAGAT* (cross-entropy on expert actions, AdamW, cosine lr) on a dataset "
      "packed by `dataset pack`; checkpoints every epoch, --resume continues exactly"};
  lagat::TrainOptions o;
  std::string index;
  int threads = 0, verbosity = 1;
  bool no_progress = false;
  app.add_option("--data", o.data_path, "HDF5 dataset (dataset pack)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--index", index,
                 "index.csv of the training instances (for DAgger; DAgger is not implemented yet, "
                 "so this is only checked)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", o.out_dir, "output directory")->required();
  app.add_option("--profile", o.profile, "quick (3 epochs, CPU minutes) or paper (200 epochs)")
      ->check(CLI::IsMember({"quick", "paper"}))
      ->capture_default_str();
  app.add_option("--epochs", o.epochs, "epochs (default: the profile's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--batch-size", o.batch_size, "configurations per batch")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--lr", o.lr_max, "initial learning rate (cosine to --lr-min)")
      ->capture_default_str();
  app.add_option("--lr-min", o.lr_min, "final learning rate")->capture_default_str();
  app.add_option("--weight-decay", o.weight_decay, "AdamW weight decay")->capture_default_str();
  app.add_option("--val-fraction", o.validation_fraction, "episodes held out for validation")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  app.add_option("--device", o.device, "cpu, cuda or cuda:K")->capture_default_str();
  app.add_option("--threads", threads, "torch intra-op threads (0: all cores)")
      ->capture_default_str();
  app.add_flag("--resume", o.resume, "continue from DIR/checkpoint.pt");
  app.add_option("--stop-after", o.stop_after,
                 "run at most this many epochs now, then stop (resume later; for job time limits)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-s,--seed", o.seed, "seed (initial weights, validation split, shuffling)")
      ->capture_default_str();
  app.add_flag("--no-progress", no_progress, "no progress bar");
  app.add_option("-v,--verbose", verbosity, "0 warnings, 1 info, 2 debug")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  lagat::init_logging(verbosity);
  try {
    o.progress = !no_progress;
    lagat::set_torch_threads(threads);
    spdlog::info("torch intra-op threads: {}", lagat::torch_threads());
    if (!index.empty()) spdlog::warn("DAgger is not implemented yet: {} is unused", index);
    const lagat::TrainSummary s = lagat::train_policy(o);
    if (!s.model_path.empty() && !s.skipped)
      spdlog::info("done: {} epochs, model {}", s.epochs_done, s.model_path);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
