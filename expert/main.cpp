// expert: lacam3-class anytime LaCAM* on one instance (lacam3's flags) or over
// an index.csv with staged time limits (batch mode). See docs/search.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lagat/batch/expert_batch.hpp"
#include "lagat/cli/stage_flags.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/search/expert_run.hpp"
#include "lagat/search/search_flags.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"
#include "lagat/util/strings.hpp"

namespace {

struct Flags {
  lagat::InstanceFlags instance;
  lagat::BatchFlags batch;
  std::string timeouts = "1,5,15,60";
  lagat::SearchFlags search;
  std::vector<std::pair<CLI::Option*, std::string>> search_options;  // option, SearchConfig field
};

// A numeric search option bound to SearchConfig field `field` (lagat/search/search_flags.hpp).
template <class T>
CLI::Option* add_search_option(CLI::App& app, Flags& f, const std::string& name, T& value,
                               const std::string& field, const std::string& help) {
  CLI::Option* o = app.add_option(name, value, help)->capture_default_str();
  f.search_options.emplace_back(o, field);
  return o;
}

void add_search_flags(CLI::App& app, Flags& f) {
  auto& s = f.search;
  auto& c = s.values;
  app.add_flag("--no-all", s.no_all,
               "vanilla LaCAM: every option below off (options given still apply)");
  app.add_flag("--no-star", s.no_star, "stop at the first solution (no anytime LaCAM*)");
  app.add_flag("--no-swap", s.no_swap, "no swap operation in PIBT");
  app.add_flag("--no-multi-thread", s.no_multi_thread, "single thread (also disables refinement)");
  add_search_option(app, f, "--pibt-num", c.pibt_num, "pibt_num",
                    "PIBT samples per expansion (Monte-Carlo generation); 0: 10, or 1 when the "
                    "agents fill at least --crowded-density of the free cells or the map is "
                    "narrow (--narrow-share)")
      ->check(CLI::Range(0, 1000));
  add_search_option(app, f, "--crowded-density", c.crowded_density, "crowded_density",
                    "--pibt-num 0: agents per free cell from which plain PIBT is used")
      ->check(CLI::Range(0.0, 1e9));
  add_search_option(app, f, "--narrow-share", c.narrow_share, "narrow_share",
                    "--pibt-num 0: share of free cells with at most 2 free neighbours from "
                    "which plain PIBT is used (above 1: never)")
      ->check(CLI::Range(0.0, 1e9));
  app.add_flag("--no-scatter", s.no_scatter, "no space-utilisation optimisation");
  add_search_option(app, f, "--scatter-margin", c.scatter_margin, "scatter_margin",
                    "SUO path length margin");
  app.add_flag("--no-refiner", s.no_refiner, "no LNS refinement / recursive LaCAM* helpers");
  add_search_option(app, f, "--refiner-num", c.refiner_num, "refiner_num",
                    "helper threads (0: spare hardware threads)")
      ->check(lagat::nonnegative());
  add_search_option(app, f, "--refiner-group-size", c.refiner_group_size, "refiner_group_size",
                    "LNS: most agents replanned in one step")
      ->check(lagat::positive());
  add_search_option(app, f, "--refiner-sipp-max-nodes", c.refiner_sipp_max_nodes,
                    "refiner_sipp_max_nodes", "LNS: SIPP label budget per agent")
      ->check(lagat::positive());
  auto* objective =
      app.add_option_function<std::string>(
             "--objective", [&c](const std::string& v) { c.objective = lagat::parse_objective(v); },
             "what picks the answer: soc (sum of costs; the helpers end with SoC refinement) or "
             "loss (lacam3's sum_of_loss); the search itself always minimises loss")
          ->check(CLI::IsMember({"soc", "loss"}))
          ->default_str(lagat::to_string(c.objective));
  f.search_options.emplace_back(objective, "objective");
  add_search_option(app, f, "--soc-polish-share", c.soc_polish_share, "soc_polish_share",
                    "with --objective soc: share of the time limit (at its end) the helpers spend "
                    "on SoC refinement")
      ->check(CLI::Range(0.0, 1.0));
  add_search_option(app, f, "--recursive-rate", c.recursive_rate, "recursive_rate",
                    "share of helper jobs that are recursive LaCAM*")
      ->check(CLI::Range(0.0, 1.0));
  add_search_option(app, f, "--recursive-pibt-num", c.recursive_pibt_num, "recursive_pibt_num",
                    "PIBT samples in recursive calls (0: --pibt-num)")
      ->check(CLI::Range(0, 1000));
  app.add_flag(
      "--no-recursive-adaptive", s.no_recursive_adaptive,
      "keep the recursive share at --recursive-rate (no adaptation to what each job removes)");
  add_search_option(app, f, "--recursive-rate-max", c.recursive_rate_max, "recursive_rate_max",
                    "adaptive recursive share: highest")
      ->check(CLI::Range(0.0, 1.0));
  add_search_option(app, f, "--recursive-time-limit", c.recursive_time_limit_ms,
                    "recursive_time_limit_ms", "ms per recursive call");
  add_search_option(app, f, "--recursive-time-share", c.recursive_time_share,
                    "recursive_time_share",
                    "a recursive call gets at most this share of the time limit")
      ->check(CLI::Range(0.0, 1.0));
  add_search_option(app, f, "--random-insert-prob1", c.random_insert_prob1, "random_insert_prob1",
                    "push the start node on re-discovery")
      ->check(CLI::Range(0.0, 1.0));
  add_search_option(app, f, "--random-insert-prob2", c.random_insert_prob2, "random_insert_prob2",
                    "expand a random node after a solution")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--random-insert-init-node", s.random_insert_init_node,
               "reinsert the start node instead");
  add_search_option(app, f, "--checkpoints-duration", c.checkpoints_duration_ms,
                    "checkpoints_duration_ms", "ms between cost checkpoints");
}

lagat::SearchConfig search_config(Flags& f) {
  for (const auto& [option, field] : f.search_options)
    if (option->count() > 0) f.search.given.insert(field);
  return lagat::to_search_config(f.search);
}

int solve_one(const lagat::InstanceFlags& f, const lagat::SearchConfig& cfg) {
  const lagat::gen::ResolvedMap map = lagat::gen::resolve_map(f.map);
  lagat::Instance ins = lagat::load_instance(map.grid, f.scen, f.agents);
  ins.map_path = f.map;
  spdlog::info("expert: {} agents on {}, limit {} s", ins.num_agents(), map.name, f.time_limit_s);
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
  lagat::ExpertBatchOptions o;
  static_cast<lagat::BatchInput&>(o) = f.batch.input();
  o.search = cfg;
  o.timeouts_s.clear();
  for (const auto& part : lagat::split(f.timeouts, ',')) {
    const auto v = lagat::parse_double(lagat::trim(part));
    if (!v || *v <= 0)
      throw lagat::Error("--timeouts: '" + part + "' is not a positive number of seconds");
    o.timeouts_s.push_back(*v);
  }
  const lagat::BatchSummary s = lagat::run_expert_batch(o);
  spdlog::info("expert: {}", s.describe());
  return s.errors > 0 ? 1 : 0;
}

int merge_tables(const lagat::MergeFlags& f) {
  const lagat::ShardMergeResult r = lagat::merge_expert_tables(f.index, f.out_dir);
  spdlog::info("expert merge: {}: {} rows from {} shards", r.table_path, r.rows, r.shards);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "expert: lacam3-class anytime LaCAM* (PIBT with swap, Monte-Carlo configuration generation,\n"
      "space-utilisation optimisation, LNS refinement, recursive LaCAM*, random reinsertion).\n"
      "One instance:  expert -m MAP -i SCEN -N n -t SEC -o result.txt [-s seed]\n"
      "Batch:         expert --index DIR/index.csv --out DIR [--timeouts 1,5,15,60] [--jobs J] "
      "[--shard i/N]\n"
      "Merge shards:  expert merge --index DIR/index.csv --out DIR\n"
      "Exit status: 0 solved / batch complete, 3 single instance unsolved, 1 errors."};
  Flags f;
  f.instance.time_limit_s = 3;
  lagat::add_instance_flags(app, f.instance, "time limit in seconds", "random seed");
  lagat::add_batch_flags(app, f.batch, "batch: output directory (solutions/, expert.csv)");
  app.add_option("--timeouts", f.timeouts, "batch: staged time limits in seconds")
      ->capture_default_str();
  add_search_flags(app, f);
  lagat::MergeFlags merge;
  lagat::add_merge_command(app, merge, "expert");
  CLI11_PARSE(app, argc, argv);
  lagat::init_logging(f.instance.verbose);
  try {
    if (merge.given()) return merge_tables(merge);
    const lagat::SearchConfig cfg = search_config(f);
    if (f.batch.given()) return solve_batch(f, cfg);
    if (!f.instance.complete())
      throw lagat::Error(
          "give -m MAP -i SCEN -N n (one instance) or --index FILE --out DIR (batch); see --help");
    return solve_one(f.instance, cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "expert: %s\n", e.what());
    return 1;
  }
}
