// train: pre-trains MAGAT* on expert trajectories (docs/design.md §6).
//   train --data data.h5 --index DIR/index.csv --out DIR [--profile quick|paper] [--epochs E]
//         [--device cpu|cuda] [--threads T] [--resume]
// With --index, DAgger rounds roll the current model out on training instances
// and add the expert's trajectories from where it fails (DIR/dagger.h5).
// Writes DIR/model.pt + model.h5 + model.json when all epochs are done,
// DIR/checkpoint.pt and DIR/train.csv after every epoch.
//   train export-h5 --model DIR/model.pt   writes DIR/model.h5 for an existing model
#include <c10/util/Exception.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>

#include "lagat/cli/vocabulary.hpp"
#include "lagat/model/torch_backend.hpp"
#include "lagat/selector/seed_fit.hpp"
#include "lagat/selector/seed_prior_file.hpp"
#include "lagat/training/train_cli.hpp"
#include "lagat/training/trainer.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

namespace {

// `train export-h5`: model.h5 (the Eigen backend's weights) for a model saved
// before train wrote it, or copied without it.
int export_h5(int argc, char** argv) {
  CLI::App app{
      "train export-h5: write DIR/model.h5 (the weights solve's Eigen backend reads; h5py reads "
      "it too) from DIR/model.pt and model.json",
      "train export-h5"};
  std::string model;
  app.add_option("--model", model, "model.pt (model.json beside it)")
      ->required()
      ->check(CLI::ExistingFile);
  return lagat::run_main(app, argc, argv, [&] {
    try {
      std::printf("wrote %s\n", lagat::export_model_weights(model).c_str());
    } catch (const c10::Error& e) {  // libtorch's own message, without its C++ backtrace
      throw lagat::Error(e.what_without_backtrace());
    }
    return 0;
  });
}

// `train selector`: the learned seed prior of the LNS refinement (torch-free: logistic
// regression on `dataset lns-log`'s labels).
int train_selector(int argc, char** argv) {
  CLI::App app{
      "train selector: fit the LNS refinement's learned seed prior (logistic regression on "
      "the counterfactual labels of `dataset lns-log`) and write selector.json, which expert "
      "and solve use on that map (put it in models/<map>/, beside the map's MAGAT* model)",
      "train selector"};
  std::vector<std::string> labels_paths;
  std::string out;
  lagat::SeedFitOptions o;
  int verbosity = 1;
  app.add_option("--labels", labels_paths, "seed_labels.h5 of `dataset lns-log` (repeatable)")
      ->required()
      ->check(CLI::ExistingFile);
  lagat::add_output_file(app, out, "selector.json to write")->required();
  app.add_option_function<std::string>(
         "--target", [&o](const std::string& v) { o.target = lagat::parse_seed_fit_target(v); },
         "what ranks the candidates: gain (a regression of the gain, calibrated on success) "
         "or success (a logistic regression of success)")
      ->check(CLI::IsMember({"gain", "success"}))
      ->default_str("gain");
  app.add_option("--l2", o.l2, "L2 penalty on the standardised weights")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--holdout", o.holdout, "share of the instances held out to measure the fit")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  app.add_option("--strength", o.strength,
                 "pseudo-counts the prior lends each candidate's posterior")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("!--no-model-features", o.model_features,
               "fit on the plan's features alone, not MAGAT*'s (which labels made with "
               "`dataset lns-log --no-model-features` lack anyway)");
  lagat::add_verbose_option(app, verbosity);
  return lagat::run_main(app, argc, argv, [&] {
    lagat::init_logging(verbosity);
    lagat::SeedLabels labels;
    for (const std::string& p : labels_paths) labels.append(lagat::read_seed_labels(p));
    lagat::SeedFitReport report;
    const lagat::SeedPrior prior = lagat::fit_seed_prior(labels, o, &report);
    if (o.model_features && report.features < lagat::kSeedFeatureCount)
      spdlog::info("the labels have no model features: fitted on the plan's alone");
    nlohmann::json training = {{"labels", labels_paths},
                               {"map", labels.map_name},
                               {"instances", labels.instances.size()},
                               {"decisions", labels.decisions()},
                               {"signal_model", labels.signal_model},
                               {"target", lagat::to_string(o.target)},
                               {"l2", o.l2},
                               {"holdout", o.holdout},
                               {"metrics", report.to_json()}};
    lagat::save_seed_prior(out, prior, training);
    spdlog::info(
        "wrote {}: {} features, {} training rows (improved {:.1f}%), held out {} rows: log loss "
        "{:.4f} (base rate {:.4f}), AUC {:.3f}; gain per held-out decision: prior's first "
        "{:.2f}, most delayed {:.2f}, random {:.2f}, best {:.2f}",
        out, report.features, report.train_rows, 100 * report.base_rate, report.test_rows,
        report.test_log_loss, report.test_log_loss_base, report.test_auc, report.gain_prior_first,
        report.gain_most_delayed, report.gain_random, report.gain_oracle);
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "export-h5") == 0) return export_h5(argc - 1, argv + 1);
  if (argc > 1 && std::strcmp(argv[1], "selector") == 0) return train_selector(argc - 1, argv + 1);
  CLI::App app{
      "train: pre-train MAGAT* (cross-entropy on expert actions, AdamW, cosine lr, DAgger with "
      "--index) on a dataset packed by `dataset pack`; checkpoints every epoch, --resume continues "
      "exactly.\n`train export-h5 --model DIR/model.pt` writes model.h5 for an existing model.\n"
      "`train selector --labels L.h5 -o models/<map>/selector.json` fits the LNS refinement's "
      "learned seed prior.\n"
      "Exit status: 0 done (or --stop-after reached), 1 failed, 2 bad input, 75 stopped by "
      "SIGTERM/SIGINT (the last epoch's checkpoint is kept: rerun with --resume).",
      "train"};
  lagat::TrainOptions o;
  lagat::TrainCliExtras x;
  lagat::add_training_options(app, o, x,
                              "index.csv of the training instances: turns DAgger on (the instances "
                              "the dataset was packed from)");
  app.add_option("--profile", o.profile,
                 "quick (3 epochs, DAgger 100 instances after epoch 2; CPU minutes) or paper (200 "
                 "epochs, DAgger 500 every 4)")
      ->check(CLI::IsMember({"quick", "paper"}))
      ->capture_default_str();
  app.add_option("--epochs", o.epochs, "epochs (default: the profile's)")->check(lagat::positive());
  lagat::add_architecture_options(app, o.architecture);
  return lagat::run_main(app, argc, argv, [&] {
    lagat::init_logging(x.verbosity);
    try {
      o.progress = !x.no_progress;
      o.architecture.validate(o.obs);  // a clear error before any data is read
      spdlog::info("architecture: {}", o.architecture.describe());
      lagat::set_torch_threads(x.threads);
      lagat::tune_allocator_for_torch();
      spdlog::info("torch intra-op threads: {}", lagat::torch_threads());
      if (o.dagger.index_path.empty())
        spdlog::warn("no --index: training without DAgger (expert data only)");
      lagat::install_stop_handlers();  // SIGTERM: keep the checkpoint, exit 75 (resume later)
      const lagat::TrainSummary s = lagat::train_policy(o);
      if (!s.model_path.empty() && !s.skipped)
        spdlog::info("done: {} epochs, model {}", s.epochs_done, s.model_path);
      return lagat::exit_status(s);
    } catch (const c10::Error& e) {  // libtorch's own message, without its C++ backtrace
      throw lagat::RunError(e.what_without_backtrace());
    }
  });
}
