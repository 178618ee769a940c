#include "lagat/batch/solve_batch.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "lagat/guidance/solve_runner.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kHeader = {"id",
                                          "map",
                                          "agents",
                                          "solver",
                                          "solved",
                                          "soc",
                                          "soc_lb",
                                          "makespan",
                                          "sum_of_loss",
                                          "first_ms",
                                          "first_sum_of_loss",
                                          "final_ms",
                                          "time_limit_s"};
enum Column { kSolver = 3, kSolved = 4, kTimeLimit = 12 };

double field(const ResultFile& r, const char* key) {
  const std::string* v = r.find(key);
  return v ? parse_double(*v).value_or(-1) : -1;
}

class SolveBatch {
 public:
  SolveBatch(const SolveBatchOptions& o, BatchRunner* runner) : o_(o), runner_(*runner) {}
  TaskOutcome solve(const BatchTask& task, std::unique_ptr<ActionModel>* model);

 private:
  bool try_resume(const BatchTask& task, const Instance& ins);
  TableRow row(const BatchTask& task, bool solved, const Metrics& m, double first_ms,
               double first_loss, double final_ms) const;
  std::string result_path(const BatchTask& task) const {
    return o_.out_dir + "/results/" + o_.solvers[task.variant].name() + "/" + task.row->id + ".txt";
  }

  const SolveBatchOptions& o_;
  BatchRunner& runner_;
};

TableRow SolveBatch::row(const BatchTask& task, bool solved, const Metrics& m, double first_ms,
                         double first_loss, double final_ms) const {
  return {task.row->id,
          fs::path(task.row->map).stem().string(),
          std::to_string(task.row->agents),
          o_.solvers[task.variant].name(),
          solved ? "1" : "0",
          std::to_string(solved ? m.soc : 0),
          std::to_string(m.soc_lb),
          std::to_string(solved ? m.makespan : 0),
          std::to_string(solved ? m.sum_of_loss : 0),
          format_number(solved ? std::round(first_ms) : -1),
          format_number(solved ? first_loss : -1),
          format_number(std::round(final_ms)),
          format_number(o_.time_limit_s)};
}

// A valid result file, or a failure within a limit at least as long before: done.
bool SolveBatch::try_resume(const BatchTask& task, const Instance& ins) {
  const std::string path = result_path(task);
  if (fs::exists(path)) {
    try {
      const ResultFile r = read_result(path);
      const ResultCheck c = check_result(ins, r);
      if (c.valid) {
        runner_.record(task, row(task, true, c.metrics, field(r, "comp_time_initial_solution"),
                                 field(r, "cost_initial_solution"), field(r, "comp_time")));
        return true;
      }
      spdlog::warn("solve: {} is not a valid solution ({}), solving again", path, c.problem);
    } catch (const Error& e) {
      spdlog::warn("solve: {} unreadable ({}), solving again", path, e.what());
    }
    return false;
  }
  const TableRow* prev = runner_.previous(task);
  if (prev && (*prev)[kSolved] == "0" &&
      parse_double((*prev)[kTimeLimit]).value_or(0) >= o_.time_limit_s) {
    runner_.record(task, *prev);
    return true;
  }
  return false;
}

TaskOutcome SolveBatch::solve(const BatchTask& task, std::unique_ptr<ActionModel>* model) {
  const SolveOptions& so = o_.solvers[task.variant];
  const Instance ins = runner_.load_instance(task);
  if (try_resume(task, ins)) return TaskOutcome::kSkipped;
  if (so.needs_model() && *model == nullptr) {
    if (!o_.make_model) throw Error("solver " + so.name() + " needs a model (--model)");
    *model = o_.make_model();
  }
  SolveRun run =
      run_solver(ins, so, model->get(), static_cast<int>(task.row->seed), o_.time_limit_s * 1000.0);
  if (!run.problem.empty()) throw Error(run.problem);
  if (so.needs_model())
    for (const auto& [key, value] : o_.model_fields) run.result.set(key, value);
  const bool solved = run.search.solved();
  if (solved) write_result(result_path(task), run.result);
  const Metrics m = compute_metrics(ins, solved ? run.search.solution : Solution{ins.starts});
  runner_.record(task, row(task, solved, m, run.search.time_initial_ms, run.search.cost_initial,
                           run.search.elapsed_ms));
  return solved ? TaskOutcome::kSolved : TaskOutcome::kUnsolved;
}

}  // namespace

BatchSummary run_solve_batch(const SolveBatchOptions& o) {
  if (o.solvers.empty()) throw Error("solve: no solver given");
  BatchPlan plan("solve", "results", kHeader, o);
  plan.variants.clear();
  for (const auto& s : o.solvers) plan.variants.push_back(s.name());
  plan.variant_column = kSolver;
  plan.settings = {{"time_limit_s", format_number(o.time_limit_s)}};
  for (const auto& s : o.solvers) plan.settings.emplace_back("solver." + s.name(), describe(s));
  plan.settings.insert(plan.settings.end(), o.model_fields.begin(), o.model_fields.end());
  BatchRunner runner(plan);
  for (const auto& s : o.solvers) ensure_directory(o.out_dir + "/results/" + s.name());
  spdlog::info("solve: {} runs ({} solvers) in shard {} of {}, {} s each", runner.tasks().size(),
               o.solvers.size(), o.shard.str(), o.index_path, o.time_limit_s);
  SolveBatch batch(o, &runner);
  return runner.run([&] {
    // each worker loads its own model on first use
    auto model = std::make_shared<std::unique_ptr<ActionModel>>();
    return [&batch, model](const BatchTask& t) { return batch.solve(t, model.get()); };
  });
}

ShardMergeResult merge_solve_tables(const std::string& index_path, const std::string& out_dir) {
  BatchInput in;
  in.index_path = index_path;
  in.out_dir = out_dir;
  BatchPlan plan("solve", "results", kHeader, in);
  plan.variant_column = kSolver;
  return merge_shard_tables(plan);
}

}  // namespace lagat
