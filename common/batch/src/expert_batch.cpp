#include "lagat/batch/expert_batch.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "lagat/batch/shard_merge.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/search_flags.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kHeader = {"id",     "solved",   "timeout_s",   "soc",
                                          "soc_lb", "makespan", "sum_of_loss", "time_ms"};
enum Column { kId, kSolved, kTimeout };

TableRow make_row(const std::string& id, bool solved, double timeout_s, const Metrics& m,
                  double time_ms) {
  return {id,
          solved ? "1" : "0",
          format_number(timeout_s),
          std::to_string(solved ? m.soc : 0),
          std::to_string(m.soc_lb),
          std::to_string(solved ? m.makespan : 0),
          std::to_string(solved ? m.sum_of_loss : 0),
          format_number(std::round(time_ms))};
}

class ExpertBatch {
 public:
  ExpertBatch(const ExpertBatchOptions& o, BatchRunner* runner) : o_(o), runner_(*runner) {}
  TaskOutcome solve(const BatchTask& task);

 private:
  bool try_resume(const BatchTask& task, const Instance& ins);
  std::string solution_path(const BatchTask& task) const {
    return o_.out_dir + "/solutions/" + task.row->id + ".txt";
  }

  const ExpertBatchOptions& o_;
  BatchRunner& runner_;
};

// A valid solution file, or a failure at the last limit before: done.
bool ExpertBatch::try_resume(const BatchTask& task, const Instance& ins) {
  const std::string path = solution_path(task);
  const TableRow* prev = runner_.previous(task);
  if (fs::exists(path)) {
    try {
      const ResultFile r = read_result(path);
      const ResultCheck check = check_result(ins, r);
      if (check.valid) {
        // The stage and time from the file (written with it), else the table's row.
        const std::string* file_timeout = r.find("timeout_s");
        const std::string* file_ms = r.find("staged_time_ms");
        const std::string* comp = r.find("comp_time");
        double timeout = prev ? parse_double((*prev)[kTimeout]).value_or(0) : 0;
        if (file_timeout) timeout = parse_double(*file_timeout).value_or(timeout);
        const std::string* ms = file_ms ? file_ms : comp;
        runner_.record(task, make_row(task.row->id, true, timeout, check.metrics,
                                      ms ? parse_double(*ms).value_or(0) : 0));
        return true;
      }
      spdlog::warn("expert: {} is not a valid solution ({}), solving again", path, check.problem);
    } catch (const Error& e) {
      spdlog::warn("expert: {} unreadable ({}), solving again", path, e.what());
    }
    return false;
  }
  if (prev && (*prev)[kSolved] == "0" &&
      parse_double((*prev)[kTimeout]).value_or(0) >= o_.timeouts_s.back()) {
    runner_.record(task, *prev);
    return true;
  }
  return false;
}

TaskOutcome ExpertBatch::solve(const BatchTask& task) {
  const Instance ins = runner_.load_instance(task);
  if (try_resume(task, ins)) return TaskOutcome::kSkipped;
  const StagedRun staged =
      run_expert_staged(ins, o_.search, static_cast<int>(task.row->seed), o_.timeouts_s);
  const ExpertRun& run = staged.run;
  if (!run.problem.empty()) throw Error(run.problem);
  const bool solved = run.search.solved();
  if (solved) {
    write_result(solution_path(task), run.result);
  } else {
    spdlog::info("expert: {}: {}", task.row->id,
                 run.search.exhausted ? "no solution exists" : "no solution within the last limit");
  }
  const Metrics m = compute_metrics(ins, solved ? run.search.solution : Solution{ins.starts});
  runner_.record(task, make_row(task.row->id, solved, staged.timeout_s, m, staged.total_ms));
  return solved ? TaskOutcome::kSolved : TaskOutcome::kUnsolved;
}

}  // namespace

BatchSummary run_expert_batch(const ExpertBatchOptions& o) {
  if (o.timeouts_s.empty()) throw Error("expert: --timeouts is empty");
  BatchPlan plan("expert", "expert", kHeader, o);
  plan.previous_from_all_tables = true;
  std::vector<std::string> limits;
  for (double t : o.timeouts_s) limits.push_back(format_number(t));
  plan.settings = {{"timeouts", join(limits, ",")}, {"search", describe(o.search)}};
  BatchRunner runner(plan);
  ensure_directory(o.out_dir + "/solutions");
  spdlog::info("expert: {} instances in shard {} of {}", runner.tasks().size(), o.shard.str(),
               o.index_path);
  ExpertBatch batch(o, &runner);
  return runner.run([&] { return [&](const BatchTask& t) { return batch.solve(t); }; });
}

ShardMergeResult merge_expert_tables(const std::string& index_path, const std::string& out_dir) {
  BatchInput in;
  in.index_path = index_path;
  in.out_dir = out_dir;
  return merge_shard_tables(BatchPlan("expert", "expert", kHeader, in));
}

}  // namespace lagat
