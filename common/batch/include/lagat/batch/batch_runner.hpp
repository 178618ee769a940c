#pragma once
// The batch mode of the stages that run every instance of an index.csv (expert,
// solve): the instances of this shard (times the variants: solve's solvers) as
// tasks, `jobs` of them at once, a summary table with one row per task (rewritten
// atomically in task order at most every 5 s and at the end), the rows of earlier
// runs for resuming, a progress bar and the counts. What a task does, how its row
// reads and when an earlier result counts as done belong to the stage
// (expert_batch.hpp, solve_batch.hpp). Rows of the table that belong to no task
// of this run (another solver's, an earlier index's) are kept after this run's.
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "lagat/batch/batch_settings.hpp"
#include "lagat/mapf/grid_cache.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/util/shard.hpp"

namespace lagat {

// What every batch stage takes from its command line (--index, --out, --jobs,
// --shard, --no-progress); the stages' options extend it.
struct BatchInput {
  std::string index_path;  // index.csv (lagat/mapf/instance_index.hpp)
  std::string out_dir;
  int jobs = 1;  // tasks run at once
  Shard shard;
  bool progress = true;
};

struct BatchPlan : BatchInput {
  BatchPlan() = default;
  BatchPlan(std::string stage_name, std::string stem, std::vector<std::string> columns,
            const BatchInput& input)
      : BatchInput(input),
        stage(std::move(stage_name)),
        table_stem(std::move(stem)),
        header(std::move(columns)) {}

  std::string stage;       // "expert", "solve": log lines and the progress bar
  std::string table_stem;  // the summary table: <stem>.csv, or <stem>.shard-i-of-N.csv
  std::vector<std::string> header;
  // Tasks per index row, in this order (solve: the solver names); one unnamed by default.
  std::vector<std::string> variants{""};
  // The header column that holds the variant's name (needed with several): rows are then
  // told apart by (id, variant), so one solver's row never stands for another's.
  int variant_column = -1;
  // Earlier rows come from the tables of every shard count (expert: a later unsharded
  // run skips what the array tasks did), not only this shard's own table (solve).
  bool previous_from_all_tables = false;
  // What decides the stage's results (expert: limits, search), written with the runner's
  // own (stage, index, index_rows, shard, variants) to the table's .settings file.
  BatchSettings settings;
};

struct BatchTask {
  const IndexRow* row = nullptr;
  std::string map_path, scen_path;  // resolved against the index's directory
  size_t variant = 0;
  std::string key;  // the row's id, plus "\t" + the variant's name with a variant column
};

using TableRow = std::vector<std::string>;

enum class TaskOutcome { kSkipped, kSolved, kUnsolved };

struct BatchSummary {
  int tasks = 0;                 // tasks of this shard
  int skipped = 0;               // done by an earlier run
  int solved = 0;                // solved in this run
  int unsolved = 0;              // not solved in this run
  int errors = 0;                // could not be loaded or failed (logged)
  std::string describe() const;  // "N tasks: s solved, k skipped (done before), ..."
};

class BatchRunner {
 public:
  // Reads the index (throws lagat::ParseError on a bad one) and the earlier rows.
  explicit BatchRunner(BatchPlan plan);

  const BatchPlan& plan() const { return plan_; }
  const std::vector<BatchTask>& tasks() const { return tasks_; }
  std::string table_path() const;
  // The task's instance (maps loaded once per file and shared).
  Instance load_instance(const BatchTask& task);
  // The row an earlier run wrote for this task, or nullptr.
  const TableRow* previous(const BatchTask& task) const;
  // Thread-safe; the table is rewritten when 5 s passed since the last write.
  void record(const BatchTask& task, TableRow row);

  // One function per worker thread (make_worker is called once per worker, so a
  // worker can own state such as a model); it does one task and says how it went.
  // An exception from it is logged and counted as an error; the others go on.
  using Worker = std::function<TaskOutcome(const BatchTask&)>;
  BatchSummary run(const std::function<Worker()>& make_worker);

 private:
  void load_tasks();
  void load_previous();
  void write_settings_file() const;
  void flush(bool force);
  std::string row_key(const TableRow& row) const;

  BatchPlan plan_;
  InstanceIndex index_;
  std::vector<BatchTask> tasks_;
  BatchSettings settings_;  // everything the table's .settings file records
  std::map<std::string, TableRow> previous_;
  std::vector<TableRow> kept_;  // rows of its own table that are not this run's tasks
  std::mutex mu_;
  std::map<std::string, TableRow> rows_;
  std::chrono::steady_clock::time_point last_flush_;
  GridCache grids_;
};

}  // namespace lagat
