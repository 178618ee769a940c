// loader_bench: agent-observations per second of the training loader (and of the
// bare ObservationBuilder), at 1 and 2 threads. Data: a file (--data) or
// synthetic episodes (lagat/dataset/synthetic.hpp).
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <random>

#include "lagat/dataset/loader.hpp"
#include "lagat/dataset/store.hpp"
#include "lagat/dataset/synthetic.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Wall and process CPU time: on a shared machine the wall figure drops with the
// load while agent-obs per CPU-second does not (it scales with dedicated cores).
struct Timer {
  Clock::time_point wall = Clock::now();
  double cpu = cpu_seconds();
  static double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
  }
  double wall_s() const { return std::chrono::duration<double>(Clock::now() - wall).count(); }
  double cpu_s() const { return cpu_seconds() - cpu; }
};

void report(int threads, const char* what, long long nodes, const Timer& t) {
  std::printf("%-8d %-34s %10lld %14.0f %16.0f\n", threads, what, nodes, nodes / t.wall_s(),
              nodes / t.cpu_s());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"loader_bench: agent-observations per second of the training loader"};
  std::string data_path;
  int episodes = 300, agents = 32, size = 20, steps = 48, batches = 150, batch = 64;
  uint64_t seed = 1;
  app.add_option("--data", data_path, "an HDF5 dataset (default: synthetic episodes)");
  app.add_option("--episodes", episodes, "synthetic episodes")->capture_default_str();
  app.add_option("--agents", agents, "agents per synthetic episode")->capture_default_str();
  app.add_option("--size", size, "synthetic map side")->capture_default_str();
  app.add_option("--steps", steps, "synthetic makespan")->capture_default_str();
  app.add_option("--batch", batch, "configurations per batch")->capture_default_str();
  app.add_option("--batches", batches, "batches timed per row")->capture_default_str();
  app.add_option("--seed", seed, "seed")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto data = std::make_shared<const lagat::TrajectoryData>(
      data_path.empty() ? lagat::synthetic_trajectories(episodes, agents, size, steps, seed)
                        : lagat::read_store(data_path));
  std::printf("data: %zu episodes, %lld configurations, %lld agent-steps%s\n",
              data->episodes.size(), data->num_configurations(), data->num_agent_steps(),
              data_path.empty() ? " (synthetic)" : "");
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("load average: %s\n", load.c_str());
  std::printf("%-8s %-34s %10s %14s %16s\n", "threads", "what", "nodes", "agent-obs/s",
              "agent-obs/CPU-s");
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    lagat::LoaderOptions opt;
    opt.batch_size = batch;
    opt.seed = seed;
    lagat::Loader loader(data, opt);
    lagat::Batch b;
    // cold: the first batches also run the BFS of every agent they meet
    long long nodes = 0;
    Timer cold;
    for (int k = 0; k < batches && loader.next(&b); ++k) nodes += b.num_nodes;
    report(threads, "batch, cold DistTable cache", nodes, cold);
    // warm: every episode's DistTable computed once
    {
      std::vector<int64_t> all(loader.num_samples());
      for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int64_t>(k);
      for (size_t k = 0; k < all.size(); k += batch) {
        std::vector<int64_t> ids(all.begin() + k, all.begin() + std::min(all.size(), k + batch));
        loader.make_batch(ids, &b);
      }
    }
    loader.start_epoch(1);
    nodes = 0;
    Timer warm;
    for (int k = 0; k < batches; ++k) {
      if (!loader.next(&b)) loader.start_epoch(2 + k), loader.next(&b);
      nodes += b.num_nodes;
    }
    report(threads, "batch (obs+graph+labels), warm", nodes, warm);
    // bare observation builder, one thread per configuration block
    {
      const lagat::Episode& e = data->episodes[0];
      const auto& builder = loader.builder(e.map_id);
      auto dist = loader.dist_table(0);
      std::vector<float> out(static_cast<size_t>(e.num_agents()) * opt.obs.floats_per_agent());
      lagat::ObsWorkspace ws;
      const lagat::Config q = e.config(0);
      const int reps = 20000;
      Timer bare;
      for (int r = 0; r < reps; ++r) builder.build(q, *dist, out.data(), &ws);
      if (threads == 1)
        report(1, "ObservationBuilder::build, 1 config",
               static_cast<long long>(reps) * e.num_agents(), bare);
    }
  }
  return 0;
}
