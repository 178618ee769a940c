// expert: lacam3-class anytime LaCAM* on one instance (lacam3's flags) or over
// an index.csv with staged time limits (batch mode). See docs/search.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <string>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/search/expert_batch.hpp"
#include "lagat/search/improver.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"
#include "lagat/util/strings.hpp"

namespace {

struct Flags {
  std::string map, scen, out = "result.txt", index, out_dir, timeouts = "1,5,15,60", shard;
  int agents = 0, seed = 0, verbose = 1, jobs = 1;
  double time_limit_s = 3;
  bool no_all = false, no_star = false, no_swap = false, no_multi_thread = false,
       no_scatter = false, no_refiner = false, no_recursive_adaptive = false,
       random_insert_init_node = false, no_progress = false;
  lagat::SearchConfig cfg;
};

void add_search_flags(CLI::App& app, Flags& f) {
  auto& c = f.cfg;
  app.add_flag("--no-all", f.no_all, "vanilla LaCAM: turn every option below off");
  app.add_flag("--no-star", f.no_star, "stop at the first solution (no anytime LaCAM*)");
  app.add_flag("--no-swap", f.no_swap, "no swap operation in PIBT");
  app.add_flag("--no-multi-thread", f.no_multi_thread, "single thread (also disables refinement)");
  app.add_option("--pibt-num", c.pibt_num,
                 "PIBT samples per expansion (Monte-Carlo generation); 0: 10, or 1 when the agents "
                 "fill at least --crowded-density of the free cells")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--crowded-density", c.crowded_density,
                 "--pibt-num 0: agents per free cell from which plain PIBT is used")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e9));
  app.add_flag("--no-scatter", f.no_scatter, "no space-utilisation optimisation");
  app.add_option("--scatter-margin", c.scatter_margin, "SUO path length margin")
      ->capture_default_str();
  app.add_flag("--no-refiner", f.no_refiner, "no LNS refinement / recursive LaCAM* helpers");
  app.add_option("--refiner-num", c.refiner_num, "helper threads (0: spare hardware threads)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--refiner-group-size", c.refiner_group_size,
                 "LNS: most agents replanned in one step")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--refiner-sipp-max-nodes", c.refiner_sipp_max_nodes,
                 "LNS: SIPP label budget per agent")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option_function<std::string>(
         "--objective", [&c](const std::string& s) { c.objective = lagat::parse_objective(s); },
         "what picks the answer: soc (sum of costs; the helpers end with SoC refinement) or "
         "loss (lacam3's sum_of_loss); the search itself always minimises loss")
      ->check(CLI::IsMember({"soc", "loss"}))
      ->default_str(lagat::to_string(c.objective));
  app.add_option("--soc-polish-share", c.soc_polish_share,
                 "with --objective soc: share of the time limit (at its end) the helpers spend on "
                 "SoC refinement")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--recursive-rate", c.recursive_rate,
                 "share of helper jobs that are recursive LaCAM*")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--recursive-pibt-num", c.recursive_pibt_num,
                 "PIBT samples in recursive calls (0: --pibt-num)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_flag(
      "--no-recursive-adaptive", f.no_recursive_adaptive,
      "keep the recursive share at --recursive-rate (no adaptation to what each job removes)");
  app.add_option("--recursive-rate-max", c.recursive_rate_max, "adaptive recursive share: highest")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--recursive-time-limit", c.recursive_time_limit_ms, "ms per recursive call")
      ->capture_default_str();
  app.add_option("--recursive-time-share", c.recursive_time_share,
                 "a recursive call gets at most this share of the time limit")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--random-insert-prob1", c.random_insert_prob1,
                 "push the start node on re-discovery")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--random-insert-prob2", c.random_insert_prob2,
                 "expand a random node after a solution")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--random-insert-init-node", f.random_insert_init_node,
               "reinsert the start node instead");
  app.add_option("--checkpoints-duration", c.checkpoints_duration_ms, "ms between cost checkpoints")
      ->capture_default_str();
}

lagat::SearchConfig search_config(const Flags& f) {
  lagat::SearchConfig c = f.cfg;
  if (f.no_all) {
    const auto v = lagat::SearchConfig::vanilla();
    c.star = v.star, c.swap = v.swap, c.multi_thread = v.multi_thread, c.scatter = v.scatter;
    c.refiner = v.refiner, c.recursive_rate = v.recursive_rate, c.random_insert_prob1 = 0;
    c.random_insert_prob2 = 0;
  }
  if (f.no_star) c.star = false;
  if (f.no_swap) c.swap = false;
  if (f.no_multi_thread) c.multi_thread = false;
  if (f.no_scatter) c.scatter = false;
  if (f.no_refiner) c.refiner = false;
  if (f.no_recursive_adaptive) c.recursive_adaptive = false;
  if (f.random_insert_init_node) c.random_insert_init_node = true;
  return c;
}

int solve_one(const Flags& f, const lagat::SearchConfig& cfg) {
  const lagat::Instance ins = lagat::load_instance(f.map, f.scen, f.agents);
  spdlog::info("expert: {} agents on {}, limit {} s{}", ins.num_agents(), lagat::basename(f.map),
               f.time_limit_s, lagat::refiner_available() ? "" : " (LNS refiner not built)");
  const lagat::ExpertRun run = lagat::run_expert(ins, cfg, f.seed, f.time_limit_s * 1000.0);
  if (!run.problem.empty()) throw lagat::Error(run.problem);
  lagat::write_result(f.out, run.result);
  const auto& s = run.search;
  if (!s.solved()) {
    spdlog::warn("expert: {} ({:.0f} ms); wrote {}",
                 s.exhausted ? "no solution exists (search space exhausted)"
                             : "no solution within the limit",
                 s.elapsed_ms, f.out);
    return 3;
  }
  spdlog::info("expert: soc={} (lb {}), first solution at {:.0f} ms, {}; wrote {}",
               *run.result.find("soc"), *run.result.find("soc_lb"), s.time_initial_ms,
               s.exhausted ? "optimal (search space exhausted)" : "anytime", f.out);
  return 0;
}

int solve_batch(const Flags& f, const lagat::SearchConfig& cfg) {
  lagat::BatchOptions o;
  o.index_path = f.index;
  o.out_dir = f.out_dir;
  o.jobs = f.jobs;
  o.shard = lagat::parse_shard(f.shard);
  o.search = cfg;
  o.progress = !f.no_progress;
  o.timeouts_s.clear();
  for (const auto& part : lagat::split(f.timeouts, ',')) {
    const auto v = lagat::parse_double(lagat::trim(part));
    if (!v || *v < 0) throw lagat::Error("--timeouts: '" + part + "' is not a number of seconds");
    o.timeouts_s.push_back(*v);
  }
  const lagat::BatchSummary s = lagat::run_expert_batch(o);
  spdlog::info("expert: {} instances: {} solved, {} skipped (done before), {} unsolved, {} errors",
               s.owned, s.solved, s.skipped, s.unsolved, s.errors);
  return s.errors > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "expert: lacam3-class anytime LaCAM* (PIBT with swap, Monte-Carlo configuration generation,\n"
      "space-utilisation optimisation, LNS refinement, recursive LaCAM*, random reinsertion).\n"
      "One instance:  expert -m MAP -i SCEN -N n -t SEC -o result.txt [-s seed]\n"
      "Batch:         expert --index DIR/index.csv --out DIR [--timeouts 1,5,15,60] [--jobs J] "
      "[--shard i/N]\n"
      "Exit status: 0 solved / batch complete, 3 single instance unsolved, 1 errors."};
  Flags f;
  app.add_option("-m,--map", f.map, "MovingAI .map file");
  app.add_option("-i,--scen", f.scen, "MovingAI .scen file");
  app.add_option("-N,--num", f.agents, "number of agents (first N of the scen)")
      ->check(CLI::PositiveNumber);
  app.add_option("-t,--time_limit_sec", f.time_limit_s, "time limit in seconds")
      ->capture_default_str();
  app.add_option("-o,--output", f.out, "result file (lacam3 format)")->capture_default_str();
  app.add_option("-s,--seed", f.seed, "random seed")->capture_default_str();
  app.add_option("-v,--verbose", f.verbose, "0 warnings, 1 info, 2 debug")->capture_default_str();
  app.add_option("--index", f.index, "batch: index.csv of the instances");
  app.add_option("--out", f.out_dir, "batch: output directory (solutions/, expert.csv)");
  app.add_option("--timeouts", f.timeouts, "batch: staged time limits in seconds")
      ->capture_default_str();
  app.add_option("--jobs", f.jobs, "batch: instances solved at once")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--shard", f.shard,
                 "batch: i/N, this job's share (default: SLURM array variables)");
  app.add_flag("--no-progress", f.no_progress, "batch: no progress bar");
  add_search_flags(app, f);
  CLI11_PARSE(app, argc, argv);
  lagat::init_logging(f.verbose);
  try {
    const lagat::SearchConfig cfg = search_config(f);
    if (!f.index.empty()) {
      if (f.out_dir.empty()) throw lagat::Error("--index needs --out DIR");
      return solve_batch(f, cfg);
    }
    if (f.map.empty() || f.scen.empty() || f.agents <= 0)
      throw lagat::Error(
          "give -m MAP -i SCEN -N n (one instance) or --index FILE --out DIR (batch); see --help");
    return solve_one(f, cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "expert: %s\n", e.what());
    return 1;
  }
}
