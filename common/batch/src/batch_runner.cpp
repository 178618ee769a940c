#include "lagat/batch/batch_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/job_pool.hpp"
#include "lagat/util/progress.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

std::string BatchSummary::describe() const {
  return std::to_string(tasks) + " tasks: " + std::to_string(solved) + " solved, " +
         std::to_string(skipped) + " skipped (done before), " + std::to_string(unsolved) +
         " unsolved, " + std::to_string(errors) + " errors";
}

BatchRunner::BatchRunner(BatchPlan plan)
    : plan_(std::move(plan)), last_flush_(std::chrono::steady_clock::now()) {
  if (plan_.variants.empty()) throw Error(plan_.stage + ": nothing to run (no variants)");
  if (plan_.variant_column >= static_cast<int>(plan_.header.size()) ||
      (plan_.variants.size() > 1 && plan_.variant_column < 0))
    throw Error(plan_.stage + ": several variants need a variant column");
  load_tasks();
  load_previous();
  settings_ = {{"stage", plan_.stage},
               {"index", index_fingerprint(index_)},
               {"index_rows", std::to_string(index_.rows.size())},
               {"shard", plan_.shard.str()}};
  if (plan_.variant_column >= 0) settings_.emplace_back("variants", join(plan_.variants, ","));
  settings_.insert(settings_.end(), plan_.settings.begin(), plan_.settings.end());
}

// Warns when the table so far was written with other settings (its rows stay where
// the stage accepts them on resume), then records this run's. Runs of other solvers
// into the same folder are expected (their solvers, options and model differ).
void BatchRunner::write_settings_file() const {
  const std::string path = settings_path(table_path());
  if (fs::exists(path)) {
    try {
      const BatchSettings before = read_settings(path);
      for (const auto& [key, value] : settings_) {
        if (key == "variants" || key.rfind("solver.", 0) == 0 || key.rfind("model", 0) == 0)
          continue;
        const std::string* old = find_setting(before, key);
        if (old && *old != value)
          spdlog::warn(
              "{}: {} was written with {} = '{}', this run has '{}'; rows of the earlier "
              "run are kept where their results still check",
              plan_.stage, table_path(), key, *old, value);
      }
    } catch (const Error& e) {
      spdlog::warn("{}: replacing unreadable {}: {}", plan_.stage, path, e.what());
    }
  }
  write_settings(path, settings_);
}

std::string BatchRunner::table_path() const {
  return (fs::path(plan_.out_dir) / shard_file_name(plan_.table_stem, plan_.shard)).string();
}

void BatchRunner::load_tasks() {
  index_ = read_index(plan_.index_path);
  for (size_t r = 0; r < index_.rows.size(); ++r) {
    if (!plan_.shard.owns(static_cast<long long>(r))) continue;
    const IndexRow& row = index_.rows[r];
    for (size_t v = 0; v < plan_.variants.size(); ++v) {
      BatchTask t;
      t.row = &row;
      t.map_path = index_.map_path(row);
      t.scen_path = index_.scen_path(row);
      t.variant = v;
      t.key = plan_.variant_column >= 0 ? row.id + "\t" + plan_.variants[v] : row.id;
      tasks_.push_back(std::move(t));
    }
  }
}

std::string BatchRunner::row_key(const TableRow& row) const {
  if (plan_.variant_column < 0) return row.empty() ? "" : row[0];
  return row[0] + "\t" + row[static_cast<size_t>(plan_.variant_column)];
}

void BatchRunner::load_previous() {
  std::vector<fs::path> tables;
  if (plan_.previous_from_all_tables) {
    Shard s;
    if (fs::is_directory(plan_.out_dir))
      for (const auto& e : fs::directory_iterator(plan_.out_dir)) {
        const std::string name = e.path().filename().string();
        if (name == plan_.table_stem + ".csv" || parse_shard_file_name(name, plan_.table_stem, &s))
          tables.push_back(e.path());
      }
    std::sort(tables.begin(), tables.end());
  } else if (fs::exists(table_path())) {
    tables.push_back(table_path());
  }
  std::set<std::string> task_keys;
  for (const BatchTask& t : tasks_) task_keys.insert(t.key);
  for (const fs::path& p : tables) {
    try {
      const CsvTable t = read_csv(p.string());
      const bool own = p == fs::path(table_path());
      for (size_t r = 0; r < t.rows.size(); ++r) {
        TableRow row;
        for (const auto& c : plan_.header) row.push_back(t.has_column(c) ? t.at(r, c) : "");
        const std::string key = row_key(row);
        // Rows of its own table that are not this run's (e.g. another solver's) stay in it.
        if (own && !task_keys.count(key)) kept_.push_back(row);
        previous_[key] = std::move(row);
      }
    } catch (const Error& e) {
      spdlog::warn("{}: ignoring unreadable {}: {}", plan_.stage, p.string(), e.what());
    }
  }
}

Instance BatchRunner::load_instance(const BatchTask& task) {
  Instance ins = lagat::load_instance(grids_.get(task.map_path), task.scen_path, task.row->agents);
  ins.map_path = task.map_path;
  return ins;
}

const TableRow* BatchRunner::previous(const BatchTask& task) const {
  auto it = previous_.find(task.key);
  return it == previous_.end() ? nullptr : &it->second;
}

void BatchRunner::record(const BatchTask& task, TableRow row) {
  if (row.size() != plan_.header.size())
    throw Error(plan_.stage + ": a table row of " + std::to_string(row.size()) + " fields for " +
                std::to_string(plan_.header.size()) + " columns");
  {
    std::lock_guard<std::mutex> lock(mu_);
    rows_[task.key] = std::move(row);
  }
  flush(false);
}

void BatchRunner::flush(bool force) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_flush_ < std::chrono::seconds(5)) return;
  last_flush_ = now;
  write_file_atomically(table_path(), [&](std::ostream& out) {
    out << csv_line(plan_.header) << "\n";
    for (const BatchTask& t : tasks_) {
      auto it = rows_.find(t.key);
      if (it != rows_.end()) out << csv_line(it->second) << "\n";
    }
    for (const TableRow& row : kept_) out << csv_line(row) << "\n";
  });
}

BatchSummary BatchRunner::run(const std::function<Worker()>& make_worker) {
  ensure_directory(plan_.out_dir);
  remove_stale_temporaries(plan_.out_dir, /*recursive=*/true);
  write_settings_file();
  BatchSummary summary;
  summary.tasks = static_cast<int>(tasks_.size());
  std::mutex count_mu;
  ProgressBar bar(plan_.stage, static_cast<long long>(tasks_.size()), plan_.progress);
  run_job_pool(tasks_.size(), plan_.jobs, [&] {
    return [&, worker = make_worker()](size_t k) {
      const BatchTask& task = tasks_[k];
      int BatchSummary::*count = &BatchSummary::errors;
      try {
        const TaskOutcome o = worker(task);
        count = o == TaskOutcome::kSkipped  ? &BatchSummary::skipped
                : o == TaskOutcome::kSolved ? &BatchSummary::solved
                                            : &BatchSummary::unsolved;
      } catch (const std::exception& e) {
        std::string what = task.row->id;
        if (plan_.variant_column >= 0) what += " (" + plan_.variants[task.variant] + ")";
        spdlog::error("{}: {}: {}", plan_.stage, what, e.what());
      }
      {
        std::lock_guard<std::mutex> lock(count_mu);
        ++(summary.*count);
      }
      bar.tick();
    };
  });
  bar.finish();
  flush(true);
  return summary;
}

}  // namespace lagat
