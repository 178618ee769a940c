// solve: LaGAT and baselines on one instance or an index; `solve check` validates
// a lacam3 result.txt against its instance. See docs/solve.md.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "lagat/batch/solve_batch.hpp"
#include "lagat/cli/search_options.hpp"
#include "lagat/cli/stage_flags.hpp"
#include "lagat/cli/vocabulary.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/guidance/solve_runner.hpp"
#include "lagat/inference/open_policy.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/render/result_report.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"
#include "lagat/util/strings.hpp"

namespace {

// What `solve check` and `solve render` read: -m MAP -i SCEN [-N n] RESULT (the
// instance's agents: -N, else the result's agents=).
struct ResultInput {
  std::string map, scen, result;
  int agents = 0;

  void add_options(CLI::App* cmd) {
    cmd->add_option("-m,--map", map, "MovingAI .map file or a built-in layout name")->required();
    cmd->add_option("-i,--scen", scen, "MovingAI .scen file")->required()->check(CLI::ExistingFile);
    lagat::add_num_option(*cmd, agents, "number of agents (default: the file's agents=)");
    lagat::add_old_name(*cmd, "--agents", "-N/--num", agents);
    cmd->add_option("RESULT", result, "lacam3 result.txt")->required()->check(CLI::ExistingFile);
  }
  lagat::CheckedResult load() const {
    return lagat::load_checked_result(map, scen, agents, result);
  }
};

struct Flags {
  lagat::InstanceFlags instance;
  lagat::BatchFlags batch;
  std::string modes = "lagat", label;
  lagat::PolicySource model;  // --model, --models-dir, --backend, --device, --threads, ...
  std::string trace;          // --trace FILE (one lagat instance)
  std::string init_plan;      // --init-plan RESULT (one instance, a search mode)
  std::vector<std::string> search_options;  // the expert's search options given
  lagat::SolveOptions base;                 // every mode's settings but its kind
};

std::vector<lagat::SolveOptions> solvers(const Flags& f) {
  std::vector<lagat::SolveOptions> out;
  for (const auto& part : lagat::split(f.modes, ',')) {
    lagat::SolveOptions o = f.base;
    o.kind = lagat::parse_solver_kind(lagat::trim(part));
    out.push_back(o);
  }
  const bool searched = std::any_of(out.begin(), out.end(), [](const lagat::SolveOptions& o) {
    return o.kind == lagat::SolverKind::kLacamStar || o.kind == lagat::SolverKind::kLagat;
  });
  if (!f.search_options.empty() && !searched)
    throw lagat::Error(f.search_options.front() +
                       " is a search option: it applies to --mode lagat and lacam-star");
  if (!f.label.empty()) {
    if (out.size() != 1)
      throw lagat::Error("--label names one solver; give a single --mode with it");
    out[0].label = f.label;
  }
  return out;
}

bool any_needs_model(const std::vector<lagat::SolveOptions>& s) {
  for (const auto& o : s)
    if (o.needs_model()) return true;
  return false;
}

std::unique_ptr<lagat::ActionModel> action_model(std::shared_ptr<const lagat::Policy> policy) {
  return std::make_unique<lagat::PolicyActionModel<lagat::Policy>>(std::move(policy));
}

void set_model_fields(const lagat::OpenedPolicy& p, lagat::ResultFile* r) {
  r->set("model", p.choice.path);
  r->set("model_choice", p.choice.choice());
}

// --init-plan: the result file's solution, checked against the instance.
std::shared_ptr<const lagat::Solution> read_initial_plan(const std::string& path,
                                                         const lagat::Instance& ins) {
  const lagat::ResultFile file = lagat::read_result(path);
  const lagat::ResultCheck c = lagat::check_result(ins, file);
  if (!c.valid)
    throw lagat::Error("--init-plan " + path + ": not a solution of this instance: " + c.problem);
  return std::make_shared<const lagat::Solution>(lagat::to_solution(*ins.grid, file.solution));
}

int solve_one(const Flags& f, const lagat::SolveOptions& options) {
  const lagat::gen::ResolvedMap map = lagat::gen::resolve_map(f.instance.map);
  lagat::Instance ins = lagat::load_instance(map.grid, f.instance.scen, f.instance.agents);
  ins.map_path = f.instance.map;
  lagat::SolveOptions o = options;
  if (!f.init_plan.empty()) {
    o.initial_plan = read_initial_plan(f.init_plan, ins);
    spdlog::info("solve: warm start from {} (sum_of_loss {})", f.init_plan,
                 lagat::sum_of_loss(*o.initial_plan));
  }
  lagat::OpenedPolicy policy;
  std::unique_ptr<lagat::ActionModel> model;
  if (o.needs_model()) {
    policy = lagat::open_policy(f.model, map.grid.get(), "solve");
    model = action_model(policy.policy);
  }
  spdlog::info("solve: {} with {} agents on {}, limit {} s", o.name(), ins.num_agents(), map.name,
               f.instance.time_limit_s);
  lagat::SearchTrace trace;
  lagat::SolveRun run =
      lagat::run_solver(ins, o, model.get(), f.instance.seed, f.instance.time_limit_s * 1000.0,
                        f.trace.empty() ? nullptr : &trace);
  if (!run.problem.empty()) throw lagat::RunError(run.problem);
  if (!f.trace.empty()) {
    trace.write_csv(f.trace);
    spdlog::info("solve: trace of {} high-level node events in {}", trace.rows().size(), f.trace);
  }
  if (o.needs_model()) set_model_fields(policy, &run.result);
  lagat::write_result(f.instance.out, run.result);
  const auto& s = run.search;
  if (o.needs_model())
    spdlog::info(
        "solve: {} model calls, featurise {:.0f} ms, inference {:.0f} ms, {} of {} agent encodings "
        "from the encoder cache",
        run.guidance.calls, run.guidance.featurise_ms, run.guidance.inference_ms,
        run.guidance.encoder_hits, run.guidance.encoder_hits + run.guidance.encoder_misses);
  if (!s.solved()) {
    spdlog::warn("solve: no solution ({:.0f} ms){}; wrote {}", s.elapsed_ms,
                 s.exhausted ? ", search space exhausted" : "", f.instance.out);
    return lagat::kExitFailed;
  }
  spdlog::info(
      "solve: soc={} (lb {}), first solution at {:.0f} ms (sum_of_loss {}), final sum_of_loss {}; "
      "wrote {}",
      *run.result.find("soc"), *run.result.find("soc_lb"), s.time_initial_ms, s.cost_initial,
      s.cost, f.instance.out);
  return 0;
}

int solve_batch(const Flags& f, const std::vector<lagat::SolveOptions>& s) {
  lagat::SolveBatchOptions o;
  static_cast<lagat::BatchInput&>(o) = f.batch.input();
  o.solvers = s;
  o.time_limit_s = f.instance.time_limit_s;
  if (any_needs_model(s)) {
    // One policy (its weights read once) for every job: a forward pass is const and
    // thread-safe.
    const lagat::OpenedPolicy p = lagat::open_policy(
        f.model,
        f.model.model.empty() ? lagat::single_grid(lagat::read_index(f.batch.index)).get()
                              : nullptr,
        "solve");
    o.model_fields = {{"model", p.choice.path}, {"model_choice", p.choice.choice()}};
    o.make_model = [policy = p.policy] { return action_model(policy); };
  }
  const lagat::BatchSummary r = lagat::run_solve_batch(o);
  spdlog::info("solve: {}", r.describe());
  return r.errors > 0 ? 1 : 0;
}

// `solve check -m MAP -i SCEN [-N n] RESULT`.
struct CheckCommand {
  ResultInput in;
  CLI::App* cmd = nullptr;

  void add(CLI::App& app) {
    cmd = app.add_subcommand("check",
                             "exit 0 iff RESULT is a valid solution of the instance; exit 1 with "
                             "the first violation otherwise");
    in.add_options(cmd);
  }

  int run() const {
    const lagat::CheckedResult r = in.load();
    std::printf("%s\n", lagat::check_line(r).c_str());
    return r.check.valid ? 0 : lagat::kExitFailed;
  }
};

// `solve render`: an animated SVG of a valid solution (lagat/render/svg.hpp).
struct RenderCommand {
  ResultInput in;
  std::string out = "solution.svg", trace;
  double seconds_per_step = 0.3;
  CLI::App* cmd = nullptr;

  void add(CLI::App& app) {
    cmd = app.add_subcommand("render",
                             "write RESULT (a valid solution of the instance) as an animated SVG "
                             "that opens in any browser offline");
    in.add_options(cmd);
    cmd->add_option("-o,--output", out, "SVG file")->capture_default_str();
    cmd->add_option("--step-seconds", seconds_per_step, "animation seconds per timestep")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 60.0));
    cmd->add_option("--trace", trace,
                    "a solve --trace file: outline the agents deadlock detection released from "
                    "guidance")
        ->check(CLI::ExistingFile);
  }

  int run() const {
    const lagat::CheckedResult r = in.load();
    lagat::SvgOptions o;
    o.seconds_per_step = seconds_per_step;
    o.marked_label = "released from guidance by deadlock detection";
    const std::set<int> released = trace.empty() ? std::set<int>{} : lagat::released_agents(trace);
    lagat::write_file_atomically(
        out, lagat::render_checked_result(r, o, trace.empty() ? nullptr : &released));
    std::printf("wrote %s: %d agents, %zu timesteps\n", out.c_str(), r.instance.num_agents(),
                r.file.solution.size());
    return 0;
  }
};

void add_instance_flags(CLI::App& app, Flags& f) {
  lagat::add_instance_flags(app, f.instance, "time limit in seconds (per run)",
                            "random seed (batch: the index's seed column)");
  app.add_option("--mode", f.modes, "lagat, lacam, lacam-star or cspibt (batch: a comma list)")
      ->capture_default_str();
}

void add_model_flags(CLI::App& app, Flags& f) {
  app.add_option("--model", f.model.model,
                 "model for lagat and cspibt: DIR/model.pt or DIR (model.json beside it; the eigen "
                 "backend reads model.h5, torch model.pt). Default: the model in --models-dir "
                 "fine-tuned on the input map (matched by its cells), else " +
                     lagat::pretrained_model_path("MODELS_DIR"));
  app.add_option("--models-dir", f.model.models_dir,
                 "where the shipped models are (each DIR/model.json). Default: $LAGAT_MODELS, "
                 "else beside this binary (PREFIX/share/lagat/models installed, the source "
                 "tree's models/ in a build tree)");
  app.add_option("--backend", f.model.backend,
                 "model inference: eigen (CPU, torch-free) or torch (libtorch; CPU or --device "
                 "cuda). Default: eigen, torch with --device cuda")
      ->check(CLI::IsMember({"eigen", "torch"}));
  app.add_option("--device", f.model.options.device, "torch backend: cpu or cuda[:K]")
      ->capture_default_str();
  app.add_option("--threads", f.model.options.threads,
                 "model inference threads (eigen: agent chunks; torch: intra-op; 0: all cores; 1 "
                 "leaves the other core to the search's helpers)")
      ->capture_default_str()
      ->check(lagat::nonnegative());
  app.add_option("--channels-last", f.model.options.channels_last,
                 "torch backend: NHWC convolutions (faster on CPU, docs/model.md)")
      ->capture_default_str();
  app.add_option("--encoder-cache", f.base.encoder_cache,
                 "lagat, cspibt: agents' CNN encodings kept per search, reused when an agent's "
                 "observation recurs (exact; 0: off)")
      ->capture_default_str()
      ->check(lagat::nonnegative());
}

void add_solver_flags(CLI::App& app, Flags& f) {
  lagat::SolveOptions& o = f.base;
  app.add_flag("!--no-dd", o.deadlock_detection, "lagat: no deadlock detection");
  // (the expert's other search options: lagat::SearchOptionFlags, added in main)
  app.add_option("--trace", f.trace,
                 "lagat, one instance: write a CSV per guided node and deadlock release (agents "
                 "guided/unguided, the model's top-move probabilities, depth; docs/solve.md)");
  app.add_option("--init-plan", f.init_plan,
                 "one instance, lagat/lacam/lacam-star: a warm start: RESULT (a result.txt with a "
                 "valid solution of this instance) is the first solution, refined from the start")
      ->check(CLI::ExistingFile);
  app.add_flag("!--no-fallback", o.fallback,
               "lagat: no unguided LaCAM racing the guided search to the first solution (the "
               "paper's Algorithm 2 alone; slow with a weak model, docs/solve.md)");
  app.add_option("--dd-depth", o.dd_depth, "lagat: deadlock detection depth (ancestors)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--temperature", o.temperature,
                 "lagat with --pibt-num > 1 (Monte-Carlo successors: the first in the model's "
                 "order, the others drawn from its probabilities): candidate orders drawn from "
                 "p^(1/T)")
      ->capture_default_str()
      ->check(lagat::positive());
  app.add_option("--gate", o.gate,
                 "lagat: confidence gating: agents whose most probable move is below this "
                 "probability use cost-to-go at that node (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag(
      "!--no-rival-scatter", o.rival_scatter,
      "lagat: the unguided rival without space-utilisation hints (vanilla LaCAM plus swap)");
  app.add_option("--guide-share", o.guide_share,
                 "lagat: share of the time limit in which new nodes get a model call; later "
                 "nodes are expanded with cost-to-go (1: always guided)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--guide-recursive", o.guide_recursive,
               "lagat: the helpers' recursive LaCAM* calls are guided by the model too (with "
               "deadlock detection); off: unguided, as lacam3's");
  app.add_option("--max-steps", o.max_steps, "cspibt: step limit")
      ->capture_default_str()
      ->check(lagat::positive());
  app.add_option("--label", f.label,
                 "solver name in outputs (e.g. lagat-no-finetune for another model)");
}

int run(const Flags& f) {
  const std::vector<lagat::SolveOptions> s = solvers(f);
  if (!f.trace.empty() &&
      (f.batch.given() || s.size() != 1 || s[0].kind != lagat::SolverKind::kLagat))
    throw lagat::Error("--trace records one lagat run: give -m -i -N and --mode lagat");
  if (!f.init_plan.empty() &&
      (f.batch.given() || s.size() != 1 || s[0].kind == lagat::SolverKind::kCsPibt))
    throw lagat::Error(
        "--init-plan warm-starts one search: give -m -i -N and --mode lagat, lacam or lacam-star");
  if (f.batch.given()) return solve_batch(f, s);
  if (!f.instance.complete())
    throw lagat::Error(
        "give -m MAP -i SCEN -N n (one instance), --index FILE --out DIR (batch) or check; see "
        "--help");
  if (s.size() != 1) throw lagat::Error("one instance takes one --mode");
  return solve_one(f, s[0]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "solve: plan collision-free paths with LaGAT (LaCAM* guided by MAGAT*) or a baseline.\n"
      "One instance: solve -m MAP -i SCEN -N n -t SEC -o result.txt [--mode "
      "lagat|lacam|lacam-star|cspibt]\n"
      "              [--model DIR] [-s seed] [--no-dd] [--dd-depth d] [--no-fallback] [--gate p]\n"
      "              [--temperature T] [--no-rival-scatter] [--guide-share s] "
      "[--guide-recursive]\n"
      "              [--init-plan RESULT]\n"
      "              and the expert's search options, for lagat and lacam-star (--no-refiner,\n"
      "              --pibt-num n, --no-scatter, --objective, --refiner-group-size k, ...)\n"
      "Batch:        solve --index DIR/index.csv --out DIR --mode lagat,lacam-star,... [--jobs J] "
      "[--shard i/N]\n"
      "Check:        solve check -m MAP -i SCEN -N n RESULT\n"
      "Render:       solve render -m MAP -i SCEN -N n RESULT -o solution.svg\n"
      "Merge shards: solve merge --index DIR/index.csv --out DIR\n"
      "Exit status: 0 solved / batch complete / valid, 1 unsolved / some runs failed / invalid, "
      "2 bad input.",
      "solve"};
  app.require_subcommand(0, 1);
  CheckCommand check;
  check.add(app);
  RenderCommand render;
  render.add(app);
  Flags f;
  f.model.options.channels_last = true;  // NHWC convolutions: faster on CPU (docs/model.md)
  add_instance_flags(app, f);
  add_model_flags(app, f);
  add_solver_flags(app, f);
  lagat::SearchOptionFlags search;
  search.add(app, "Search (lagat, lacam-star; as expert's, docs/search.md)");
  search.add_old_names(app);
  lagat::add_batch_flags(app, f.batch, "batch: output folder (results/, results.csv)");
  lagat::MergeFlags merge;
  lagat::add_merge_command(app, merge, "results");
  return lagat::run_main(app, argc, argv, [&] {
    if (*check.cmd) return check.run();
    if (*render.cmd) return render.run();
    lagat::init_logging(f.instance.verbose);
    if (merge.given()) {
      const lagat::ShardMergeResult r = lagat::merge_solve_tables(merge.index, merge.out_dir);
      spdlog::info("solve merge: {}: {} rows from {} shards", r.table_path, r.rows, r.shards);
      return 0;
    }
    f.base.search = search.config();
    f.search_options = search.given_names();
    return run(f);
  });
}
