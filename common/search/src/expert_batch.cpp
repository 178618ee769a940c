#include "lagat/search/expert_batch.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "lagat/mapf/grid_cache.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/job_pool.hpp"
#include "lagat/util/progress.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

namespace fs = std::filesystem;

ExpertRun run_expert(const Instance& ins, const SearchConfig& cfg, int seed, double time_limit_ms,
                     const std::string& solver) {
  const Deadline deadline(time_limit_ms);
  ExpertRun out;
  // search.elapsed_ms: until the search returned its answer (freeing a large
  // search graph afterwards is not counted).
  out.search = solve_lacam(ins, cfg, static_cast<uint64_t>(seed), deadline);
  if (out.search.solved()) {
    if (auto v = find_violation(ins, out.search.solution)) {
      out.problem = "search returned an invalid solution: " + v->describe();
      out.search.solution.clear();
    }
  }
  out.result = make_result(ins, out.search.solution, solve_stats(out.search, solver, seed));
  return out;
}

StagedRun run_expert_staged(const Instance& ins, const SearchConfig& cfg, int seed,
                            const std::vector<double>& timeouts_s) {
  StagedRun staged;
  for (double limit : timeouts_s) {
    staged.run = run_expert(ins, cfg, seed, limit * 1000.0);
    staged.timeout_s = limit;
    staged.total_ms += staged.run.search.elapsed_ms;
    if (staged.run.search.solved() || staged.run.search.exhausted || !staged.run.problem.empty())
      break;
    spdlog::debug("expert: no solution within {} s, retrying with the next limit", limit);
  }
  return staged;
}

std::string expert_table_name(const Shard& shard) {
  if (shard.count <= 1) return "expert.csv";
  return "expert.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
         ".csv";
}

namespace {

const std::vector<std::string> kHeader = {"id",     "solved",   "timeout_s",   "soc",
                                          "soc_lb", "makespan", "sum_of_loss", "time_ms"};

std::string fmt_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::vector<std::string> make_row(const std::string& id, bool solved, double timeout_s,
                                  const Metrics& m, double time_ms) {
  return {id,
          solved ? "1" : "0",
          fmt_number(timeout_s),
          std::to_string(solved ? m.soc : 0),
          std::to_string(m.soc_lb),
          std::to_string(solved ? m.makespan : 0),
          std::to_string(solved ? m.sum_of_loss : 0),
          fmt_number(std::round(time_ms))};
}

// Rows of earlier runs (this table and any shard tables), by id.
std::map<std::string, std::vector<std::string>> previous_rows(const std::string& out_dir) {
  std::map<std::string, std::vector<std::string>> rows;
  if (!fs::is_directory(out_dir)) return rows;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (!(name == "expert.csv" || (starts_with(name, "expert.shard-") && name.size() > 4 &&
                                   name.substr(name.size() - 4) == ".csv")))
      continue;
    try {
      const CsvTable t = read_csv(e.path().string());
      for (size_t r = 0; r < t.rows.size(); ++r) {
        std::vector<std::string> row;
        for (const auto& c : kHeader) row.push_back(t.has_column(c) ? t.at(r, c) : "0");
        rows[row[0]] = row;
      }
    } catch (const Error& err) {
      spdlog::warn("expert: ignoring unreadable {}: {}", e.path().string(), err.what());
    }
  }
  return rows;
}

struct Job {
  size_t row;  // index.csv row
  std::string id, map, scen;
  int agents, seed;
};

class Batch {
 public:
  explicit Batch(const BatchOptions& opts) : opts_(opts) {}
  BatchSummary run();

 private:
  void load_jobs();
  void work(size_t k, ProgressBar* bar);
  void solve_job(const Job& job);
  bool try_resume(const Job& job, const Instance& ins);
  void record(const Job& job, std::vector<std::string> row);
  void flush(bool force);

  const BatchOptions& opts_;
  std::string base_dir_, table_path_;
  std::vector<Job> jobs_;
  std::vector<std::string> order_;  // ids in index order
  std::map<std::string, std::vector<std::string>> previous_;
  std::mutex mu_;
  std::map<std::string, std::vector<std::string>> rows_;
  GridCache grids_;
  std::chrono::steady_clock::time_point last_flush_ = std::chrono::steady_clock::now();
  BatchSummary summary_;
};

void Batch::load_jobs() {
  const CsvTable index = read_csv(opts_.index_path);
  for (const char* c : {"id", "map", "scen", "agents"}) index.column(c);  // throws when absent
  base_dir_ = fs::path(opts_.index_path).parent_path().string();
  if (base_dir_.empty()) base_dir_ = ".";
  for (size_t r = 0; r < index.rows.size(); ++r) {
    const std::string id = index.at(r, "id");
    if (id.empty() || id.find('/') != std::string::npos)
      throw ParseError(opts_.index_path, index.row_lines[r], "bad instance id '" + id + "'");
    if (!opts_.shard.owns(static_cast<long long>(r))) continue;
    Job j;
    j.row = r;
    j.id = id;
    j.map = (fs::path(base_dir_) / index.at(r, "map")).string();
    j.scen = (fs::path(base_dir_) / index.at(r, "scen")).string();
    j.agents = static_cast<int>(index.int_at(r, "agents"));
    j.seed = index.has_column("seed") ? static_cast<int>(index.int_at(r, "seed")) : 0;
    jobs_.push_back(j);
    order_.push_back(id);
  }
}

bool Batch::try_resume(const Job& job, const Instance& ins) {
  const std::string path = opts_.out_dir + "/solutions/" + job.id + ".txt";
  const auto prev = previous_.find(job.id);
  if (fs::exists(path)) {
    try {
      const ResultFile r = read_result(path);
      const ResultCheck check = check_result(ins, r);
      if (check.valid) {
        const double timeout =
            prev != previous_.end() ? parse_double(prev->second[2]).value_or(0) : 0;
        const std::string* t = r.find("comp_time");
        record(job, make_row(job.id, true, timeout, check.metrics,
                             t ? parse_double(*t).value_or(0) : 0));
        return true;
      }
      spdlog::warn("expert: {} is not a valid solution ({}), solving again", path, check.problem);
    } catch (const Error& e) {
      spdlog::warn("expert: {} unreadable ({}), solving again", path, e.what());
    }
    return false;
  }
  // Failed before at the last limit: do not spend it again.
  if (prev != previous_.end() && prev->second[1] == "0" && !opts_.timeouts_s.empty() &&
      parse_double(prev->second[2]).value_or(0) >= opts_.timeouts_s.back()) {
    record(job, prev->second);
    return true;
  }
  return false;
}

void Batch::solve_job(const Job& job) {
  Instance ins;
  try {
    ins = load_instance(grids_.get(job.map), job.scen, job.agents);
    ins.map_path = job.map;
  } catch (const Error& e) {
    spdlog::error("expert: {}: {}", job.id, e.what());
    std::lock_guard<std::mutex> lock(mu_);
    ++summary_.errors;
    return;
  }
  if (try_resume(job, ins)) {
    std::lock_guard<std::mutex> lock(mu_);
    ++summary_.skipped;
    return;
  }
  const StagedRun staged = run_expert_staged(ins, opts_.search, job.seed, opts_.timeouts_s);
  const ExpertRun& run = staged.run;
  if (!run.problem.empty()) {
    spdlog::error("expert: {}: {}", job.id, run.problem);
    std::lock_guard<std::mutex> lock(mu_);
    ++summary_.errors;
    return;
  }
  Metrics m = compute_metrics(
      ins, run.search.solution.empty() ? Solution{ins.starts} : run.search.solution);
  if (run.search.solved()) {
    write_result(opts_.out_dir + "/solutions/" + job.id + ".txt", run.result);
  } else {
    spdlog::info("expert: {}: {}", job.id,
                 run.search.exhausted ? "no solution exists" : "no solution within the last limit");
  }
  record(job, make_row(job.id, run.search.solved(), staged.timeout_s, m, staged.total_ms));
  std::lock_guard<std::mutex> lock(mu_);
  ++(run.search.solved() ? summary_.solved : summary_.unsolved);
}

void Batch::record(const Job& job, std::vector<std::string> row) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    rows_[job.id] = std::move(row);
  }
  flush(false);
}

void Batch::flush(bool force) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_flush_ < std::chrono::seconds(5)) return;
  last_flush_ = now;
  write_file_atomically(table_path_, [&](std::ostream& out) {
    out << csv_line(kHeader) << "\n";
    for (const auto& id : order_) {
      auto it = rows_.find(id);
      if (it != rows_.end()) out << csv_line(it->second) << "\n";
    }
  });
}

void Batch::work(size_t k, ProgressBar* bar) {
  try {
    solve_job(jobs_[k]);
  } catch (const std::exception& e) {
    spdlog::error("expert: {}: {}", jobs_[k].id, e.what());
    std::lock_guard<std::mutex> lock(mu_);
    ++summary_.errors;
  }
  bar->tick();
}

BatchSummary Batch::run() {
  if (opts_.timeouts_s.empty()) throw Error("expert: --timeouts is empty");
  load_jobs();
  ensure_directory(opts_.out_dir + "/solutions");
  table_path_ = opts_.out_dir + "/" + expert_table_name(opts_.shard);
  previous_ = previous_rows(opts_.out_dir);
  summary_.owned = static_cast<int>(jobs_.size());
  spdlog::info("expert: {} instances in shard {} of {}", jobs_.size(), opts_.shard.str(),
               opts_.index_path);
  ProgressBar bar("expert", static_cast<long long>(jobs_.size()), opts_.progress);
  run_job_pool(jobs_.size(), opts_.jobs, [&] { return [this, &bar](size_t k) { work(k, &bar); }; });
  bar.finish();
  flush(true);
  return summary_;
}

}  // namespace

BatchSummary run_expert_batch(const BatchOptions& opts) { return Batch(opts).run(); }

}  // namespace lagat
