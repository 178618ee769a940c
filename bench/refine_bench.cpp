// Throughput and effect of the LNS refiner (common/refine): for each agent
// count, a prioritized-planning (SIPP) start, then refinement for a fixed
// time, single-threaded (LnsSession, per neighbourhood). Prints one table row
// per run. (The concurrent helpers are the search's: bench/expert_bench.py.)
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lagat/mapf/result_io.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/refine/prioritized.hpp"
#include "lagat/util/error.hpp"

namespace {

using namespace lagat;

struct Row {
  std::string mode;
  long long iterations = 0;
  double seconds = 0;
  int loss = 0, soc = 0;
  int cost(Objective o) const { return o == Objective::kSoc ? soc : loss; }
};

// initial and final are in the run's objective; loss/lb and soc/lb both show.
void print_row(int n, int lb, double pp_ms, int initial, Objective o, const Row& r) {
  // pp_ms < 0: the start came from a file.
  const int final_cost = r.cost(o);
  const double reduction = initial > lb ? 100.0 * (initial - final_cost) / (initial - lb) : 0.0;
  std::printf("%5d %-16s %8.1f %8d %8d %8d %10lld %10.0f %12.1f%% %8.4f %8.4f\n", n, r.mode.c_str(),
              pp_ms, lb, initial, final_cost, r.iterations, r.iterations / r.seconds, reduction,
              static_cast<double>(r.loss) / lb, static_cast<double>(r.soc) / lb);
  std::fflush(stdout);
}

Row run_session(const Instance& ins, const DistTable& dist, const Solution& init, RefinerConfig cfg,
                double seconds, uint64_t seed) {
  LnsSession session(ins, dist, init, cfg);
  std::mt19937_64 rng(seed);
  const Deadline deadline(seconds * 1000);
  const StopCondition stop{&deadline, nullptr};
  Row r;
  r.mode = std::string("1 thread ") + to_string(cfg.neighborhood);
  while (!deadline.expired()) {
    session.step(rng, stop);
    ++r.iterations;
  }
  r.seconds = deadline.elapsed_ms() / 1000;
  const Solution out = session.solution();
  if (auto v = find_violation(ins, out)) throw Error("refined solution invalid: " + v->describe());
  r.loss = sum_of_loss(out);
  r.soc = sum_of_costs(out);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Benchmark of the LNS refiner: iterations/s and cost (--objective) reduction from a "
      "prioritized-planning start"};
  std::string shared = LAGAT_SHARED_DIR;
  std::string map = shared + "/maps/movingai/random-32-32-10.map";
  std::string scen = shared + "/maps/movingai/random-32-32-10-random-1.scen";
  std::vector<int> agents{100, 200, 300};
  double seconds = 2;
  uint64_t seed = 0;
  int group = 8;  // the table in docs/refine.md and the search's default (lacam3: 30)
  std::vector<std::string> modes{"adaptive", "random"};
  std::string objective_name = "loss";
  std::vector<std::string> starts{
      shared + "/fixtures/lacam3_random-32-32-10_random-1_N100_t1.txt",
      shared + "/fixtures/lacam3_random-32-32-10_random-1_N400_t10.txt"};
  app.add_option("-m,--map", map, "MovingAI map")->capture_default_str();
  app.add_option("-i,--scen", scen, "MovingAI scen")->capture_default_str();
  app.add_option("-N,--agents", agents, "agent counts")->delimiter(',')->capture_default_str();
  app.add_option("-t,--seconds", seconds, "refinement time per run")->capture_default_str();
  app.add_option("-s,--seed", seed, "seed")->capture_default_str();
  app.add_option("--group", group, "max group size")->capture_default_str();
  app.add_option("--objective", objective_name,
                 "what refinement minimises: loss (sum_of_loss) or soc")
      ->check(CLI::IsMember({"loss", "soc"}))
      ->capture_default_str();
  app.add_option("--modes", modes, "neighbourhoods: adaptive, random, agent-walk, map-area")
      ->delimiter(',');
  app.add_option("--start", starts,
                 "lacam3 result.txt files on --map/--scen to refine as well (missing ones skipped)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const Objective objective = parse_objective(objective_name);
    std::printf("%5s %-16s %8s %8s %8s %8s %10s %10s %13s %8s %8s\n", "N", "mode", "pp_ms", "lb",
                "initial", "final", "iters", "iters/s", "gap_closed", "loss/lb", "soc/lb");
    const auto bench = [&](const Instance& ins, const DistTable& dist, const Solution& init,
                           double pp_ms) {
      if (auto v = find_violation(ins, init))
        throw Error("initial solution invalid: " + v->describe());
      const int n = ins.num_agents();
      const int lb = sum_of_costs_lower_bound(ins, dist);
      const int initial = solution_cost(init, objective);
      for (const auto& m : modes) {
        RefinerConfig cfg;
        cfg.max_group_size = group;
        cfg.neighborhood = parse_neighborhood(m);
        cfg.objective = objective;
        print_row(n, lb, pp_ms, initial, objective,
                  run_session(ins, dist, init, cfg, seconds, seed));
      }
    };
    for (int n : agents) {
      const Instance ins = load_instance(map, scen, n);
      const DistTable dist(ins);
      std::mt19937_64 rng(seed);
      const Deadline pp_clock;
      const Solution init = plan_prioritized(ins, dist, rng, 50);
      const double pp_ms = pp_clock.elapsed_ms();
      if (init.empty()) {
        std::printf("%5d prioritized planning failed after 50 orders\n", n);
        continue;
      }
      bench(ins, dist, init, pp_ms);
    }
    for (const auto& file : starts) {
      if (!std::filesystem::exists(file)) continue;
      const ResultFile r = read_result(file);
      const Instance ins = load_instance(map, scen, static_cast<int>(r.get_int("agents", file)));
      const ResultCheck check = check_result(ins, r);
      if (!check.valid) throw Error(file + ": " + check.problem);
      const DistTable dist(ins);
      std::printf("      start: %s\n", file.c_str());
      bench(ins, dist, to_solution(*ins.grid, r.solution), -1);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refine_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
