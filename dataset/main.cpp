// dataset: the HDF5 trajectory store (docs/dataset.md).
//   dataset pack --index DIR/index.csv --solutions DIR -o data.h5
//   dataset merge A.h5 B.h5 -o C.h5
//   dataset inspect data.h5
//   dataset lns-log --index DIR/index.csv -o seed_labels.h5
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lagat/cli/vocabulary.hpp"
#include "lagat/dataset/inspect.hpp"
#include "lagat/dataset/pack.hpp"
#include "lagat/dataset/store.hpp"
#include "lagat/guidance/seed_signal_source.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/selector/seed_labels.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

namespace fs = std::filesystem;

namespace {

struct PackArgs {
  std::vector<std::string> index, solutions;
  std::string out, rejected;
  bool append = false, force = false, progress = true;
};

int run_pack(const PackArgs& a) {
  if (a.index.size() != a.solutions.size())
    throw lagat::Error("pack: give one --solutions DIR per --index CSV (got " +
                       std::to_string(a.index.size()) + " and " +
                       std::to_string(a.solutions.size()) + ")");
  if (fs::exists(a.out) && !a.append && !a.force) {
    spdlog::info("{} exists: nothing to do (--append adds to it, --force rebuilds it)", a.out);
    return 0;
  }
  std::vector<lagat::PackSource> sources;
  for (size_t k = 0; k < a.index.size(); ++k) sources.push_back({a.index[k], a.solutions[k]});
  lagat::PackReport report;
  const lagat::TrajectoryData data = lagat::collect_episodes(sources, &report, a.progress);
  for (const auto& r : report.rejected) spdlog::warn("rejected {}: {}", r.id, r.reason);
  const std::string rejected = a.rejected.empty() ? a.out + ".rejected.csv" : a.rejected;
  if (!report.rejected.empty())
    lagat::write_file_atomically(rejected, lagat::rejections_csv(report));
  spdlog::info(
      "{} instances: {} packed, {} rejected{}, {} unsolved by the expert, {} without a solution "
      "file",
      report.instances, report.packed, report.rejected.size(),
      report.rejected.empty() ? "" : " (listed in " + rejected + ")", report.unsolved,
      report.missing);
  if (report.packed == 0) {
    spdlog::error("no valid solution to pack");
    return lagat::kExitFailed;
  }
  if (a.append && fs::exists(a.out)) {
    lagat::append_store(a.out, data);
    spdlog::info("appended {} episodes ({} agent-steps) to {}", data.episodes.size(),
                 data.num_agent_steps(), a.out);
  } else {
    lagat::write_store(a.out, data);
    spdlog::info("wrote {}: {} maps, {} episodes, {} agent-steps", a.out, data.maps.size(),
                 data.episodes.size(), data.num_agent_steps());
  }
  return 0;
}

struct LnsLogArgs {
  std::string index, out;
  lagat::SeedLogOptions options;
  std::string model;  // MAGAT* for the model features ("": the catalog's choice for the map)
  bool force = false, progress = true, model_features = true;
};

int run_lns_log(const LnsLogArgs& a) {
  if (fs::exists(a.out) && !a.force) {
    spdlog::info("{} exists: nothing to do (--force rebuilds it)", a.out);
    return 0;
  }
  lagat::SeedLogOptions options = a.options;
  if (a.model_features) options.signals = lagat::model_signal_source("lns-log", a.model);
  const lagat::SeedLabels labels =
      lagat::collect_seed_labels(lagat::read_index(a.index), options, a.progress);
  if (labels.rows() == 0) {
    spdlog::error("no decisions logged (no instance had two delayed agents)");
    return lagat::kExitFailed;
  }
  lagat::write_seed_labels(a.out, labels);
  int64_t improved = 0;
  for (int32_t g : labels.gain) improved += g > 0;
  spdlog::info("wrote {}: {} decisions, {} trials, {:.1f}% of them improved the plan", a.out,
               labels.decisions(), labels.rows(), 100.0 * improved / labels.rows());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "dataset: pack expert solutions into one HDF5 file, merge files, inspect them "
      "(docs/dataset.md).\nExit status: 0 done (pack: at least one episode packed), 1 nothing "
      "to pack / failed, 2 bad input.",
      "dataset"};
  app.require_subcommand(1);
  app.fallthrough();  // -v also after the subcommand
  int verbosity = 1;
  lagat::add_verbose_option(app, verbosity);

  PackArgs pack;
  auto* p = app.add_subcommand("pack", "validate expert solutions and store them as episodes");
  p->add_option("--index", pack.index, "index.csv of the instances (repeatable)")
      ->required()
      ->check(CLI::ExistingFile);
  p->add_option("--solutions", pack.solutions,
                "expert output dir with solutions/ and expert.csv (one per --index)")
      ->required()
      ->check(CLI::ExistingDirectory);
  lagat::add_required_output_file(*p, pack.out, "the HDF5 file to write", "--out");
  p->add_flag("--append", pack.append,
              "append to --output in place if it exists (crash-safe, no rewrite)");
  p->add_flag("--force", pack.force, "rebuild --output even if it exists");
  p->add_option("--rejected", pack.rejected,
                "where to list rejected solutions (default <out>.rejected.csv)");
  p->add_flag("!--no-progress", pack.progress, "no progress bar");

  std::vector<std::string> merge_in;
  std::string merge_out;
  bool merge_force = false;
  auto* m =
      app.add_subcommand("merge", "concatenate dataset files (maps deduplicated) into a new one");
  m->add_option("inputs", merge_in, "input files")
      ->required()
      ->expected(1, -1)
      ->check(CLI::ExistingFile);
  lagat::add_required_output_file(*m, merge_out, "the merged file", "--out");
  m->add_flag("--force", merge_force, "overwrite --output if it exists");

  std::string inspect_path;
  int max_maps = 20;
  auto* i = app.add_subcommand("inspect", "print counts, agent-steps, sizes and per-map summaries");
  i->add_option("file", inspect_path, "the HDF5 file")->required()->check(CLI::ExistingFile);
  i->add_option("--maps", max_maps, "rows in the per-map table")->capture_default_str();

  LnsLogArgs lns;
  auto* l = app.add_subcommand(
      "lns-log",
      "counterfactual labels for the learned seed prior (train selector): refine each "
      "instance's first solution by LNS and, every --sample-every steps, replan the group "
      "each of the --top-k most delayed agents would seed; writes features and gains to HDF5");
  l->add_option("--index", lns.index, "index.csv of the instances (all on one map)")
      ->required()
      ->check(CLI::ExistingFile);
  lagat::add_output_file(*l, lns.out, "the HDF5 file to write")->required();
  l->add_option("--seconds", lns.options.seconds, "LNS time per instance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  l->add_option("--sample-every", lns.options.sample_every, "LNS steps per decision")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  l->add_option("--top-k", lns.options.top_k, "candidate seeds per decision")
      ->check(CLI::Range(2, 1 << 20))
      ->capture_default_str();
  l->add_option("--group-size", lns.options.max_group_size, "groups 1..this (the search's)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  lagat::add_seed_option(*l, lns.options.seed, "random seed (instance k uses seed + k)");
  l->add_option("--instances", lns.options.max_instances,
                "only the index's first this many instances (0: all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  l->add_option("--model", lns.model,
                "MAGAT* (DIR or DIR/model.pt) for the model features (default: the map's "
                "fine-tuned model if shipped, else the pre-trained default)")
      ->check(CLI::ExistingPath);
  l->add_flag("!--no-model-features", lns.model_features,
              "leave the model features NaN: no MAGAT* beside the LNS (by default the "
              "map's model, as solve --mode lagat picks it, runs on a second thread)");
  l->add_flag("--force", lns.force, "rebuild --out if it exists");
  l->add_flag("!--no-progress", lns.progress, "no per-instance progress");

  return lagat::run_main(app, argc, argv, [&] {
    lagat::init_logging(verbosity);
    if (*p) return run_pack(pack);
    if (*l) return run_lns_log(lns);
    if (*m) {
      if (fs::exists(merge_out) && !merge_force) {
        spdlog::info("{} exists: nothing to do (--force overwrites it)", merge_out);
        return 0;
      }
      lagat::merge_stores(merge_in, merge_out);
      spdlog::info("wrote {}", merge_out);
      return 0;
    }
    std::cout << lagat::inspect_store(inspect_path, max_maps);
    return 0;
  });
}
