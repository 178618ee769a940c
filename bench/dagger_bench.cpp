// dagger_bench: one DAgger round's time, side by side in one run: the rollouts as
// train ran them before (the torch module, one rollout at a time) and as it runs
// them now on the CPU (the same weights in the Eigen engine, one rollout per
// job), then the expert calls (one at a time, both). Same instances, same rng.
//   dagger_bench --data data.h5 --index DIR/index.csv --model DIR/model.pt
//                [--instances 50] [--jobs 1,2] [--timeouts 1]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <random>

#include "lagat/dataset/store.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/model/model_io.hpp"
#include "lagat/model/torch_backend.hpp"
#include "lagat/training/dagger.hpp"
#include "lagat/training/magat_action_model.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dagger_bench: a DAgger round's time, torch rollouts vs Eigen rollouts on J jobs"};
  std::string data, index, model_path;
  int instances = 50;
  std::vector<int> jobs = {1, 2};
  std::vector<double> timeouts = {1};
  app.add_option("--data", data, "dataset (dataset pack) of the index's instances")->required();
  app.add_option("--index", index, "index.csv the dataset was packed from")->required();
  app.add_option("--model", model_path, "model.pt (model.json and model.h5 beside it)")->required();
  app.add_option("--instances", instances, "instances per round")->check(CLI::PositiveNumber);
  app.add_option("--jobs", jobs, "Eigen rollout jobs to time")->delimiter(',');
  app.add_option("--timeouts", timeouts, "expert limits (s)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  try {
    lagat::tune_allocator_for_torch();
    lagat::set_torch_threads(2);  // as train runs (all cores)
    const lagat::TrajectoryData d = lagat::read_store(data);
    const auto pool = lagat::dagger_pool(index, d);
    lagat::LoadedModel loaded = lagat::load_model(model_path, lagat::ModelExpectation{});
    const lagat::ModelMetadata m = loaded.metadata;
    lagat::DaggerOptions o;
    o.instances = instances;
    o.expert_timeouts_s = timeouts;
    o.progress = false;
    auto report = [](const char* what, int j, const lagat::DaggerReport& r) {
      std::printf("| %s | %d | %d | %d | %.1f | %.1f | %.1f |\n", what, j, r.sampled, r.failed,
                  r.rollout_seconds, r.seconds - r.rollout_seconds, r.seconds);
    };
    std::printf("%zu instances in the pool, %d per round, expert limits %g s\n\n", pool.size(),
                instances, timeouts.back());
    std::printf("| rollouts | jobs | sampled | failed | rollouts s | expert s | round s |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    {
      loaded.model->eval();
      const lagat::MagatActionModel torch_model(loaded.model, torch::kCPU);
      lagat::DaggerOptions one = o;
      one.jobs = 1;
      std::mt19937_64 rng(1);
      lagat::TrajectoryData added;
      report("torch (before)", 1, lagat::run_dagger_round(torch_model, pool, one, rng, &added));
    }
    const lagat::PolicyActionModel<lagat::Policy> eigen(std::make_shared<const lagat::Policy>(
        lagat::make_eigen_backend(m, lagat::weights_of(loaded.model)), m));
    for (int j : jobs) {
      lagat::DaggerOptions oj = o;
      oj.jobs = j;
      std::mt19937_64 rng(1);
      lagat::TrajectoryData added;
      report("eigen", j, lagat::run_dagger_round(eigen, pool, oj, rng, &added));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dagger_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
