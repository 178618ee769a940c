#pragma once
// The expert stage: LaCAM* on one instance (validated before anything is
// written) and over an index.csv with staged time limits, resume, shards and
// instances in parallel.
#include <string>
#include <vector>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/search/search_result.hpp"
#include "lagat/util/shard.hpp"

namespace lagat {

struct ExpertRun {
  SearchResult search;  // search.solution is empty unless it passed find_violation
  ResultFile result;    // lacam3 result.txt contents (solved=0 when unsolved)
  std::string problem;  // non-empty when the search returned an invalid solution (a bug)
};

// Solves `ins` within `time_limit_ms`, validates the solution and builds the
// result file ("solver" = `solver`).
ExpertRun run_expert(const Instance& ins, const SearchConfig& cfg, int seed, double time_limit_ms,
                     const std::string& solver = "lagat-expert");

struct StagedRun {
  ExpertRun run;
  double timeout_s = 0;     // the limit that solved it, or the last one tried
  double total_ms = 0;      // all stages together
};

// Tries the limits in order until one solves `ins` (stops early when the search
// proves there is no solution).
StagedRun run_expert_staged(const Instance& ins, const SearchConfig& cfg, int seed,
                            const std::vector<double>& timeouts_s);

struct BatchOptions {
  std::string index_path;
  std::string out_dir;
  std::vector<double> timeouts_s{1, 5, 15, 60};
  int jobs = 1;  // instances solved at once
  Shard shard;
  SearchConfig search;
  bool progress = true;
};

struct BatchSummary {
  int owned = 0;        // instances of this shard
  int skipped = 0;      // already done by an earlier run (solved, or failed at the last limit)
  int solved = 0;       // solved in this run
  int unsolved = 0;     // not solved within the last limit (or proven unsolvable)
  int errors = 0;       // could not be loaded, or an invalid solution (logged)
};

// The summary table's name in out_dir: expert.csv, or expert.shard-I-of-N.csv
// when sharded (N > 1), so that concurrent job-array tasks never share a file.
std::string expert_table_name(const Shard& shard);

// Writes out_dir/solutions/<id>.txt for every solved instance and the summary
// table (id,solved,timeout_s,soc,soc_lb,makespan,sum_of_loss,time_ms), rewritten
// atomically as work completes. Throws lagat::Error on a bad index.csv.
BatchSummary run_expert_batch(const BatchOptions& opts);

}  // namespace lagat
