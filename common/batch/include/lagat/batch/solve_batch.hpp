#pragma once
// solve's batch mode: every instance of an index.csv with every requested
// solver, on the generic batch runner. Writes out_dir/results/<solver>/<id>.txt
// (lacam3 format, validated) and out_dir/results.csv (results.shard-I-of-N.csv
// when sharded), one row per instance and solver:
//   id,map,agents,solver,solved,soc,soc_lb,makespan,sum_of_loss,first_ms,
//   first_sum_of_loss,final_ms,time_limit_s
// first_ms / first_sum_of_loss: time and sum_of_loss of the first solution;
// final_ms: the solver's whole run. Re-runs skip pairs already done (a valid
// result file, or a row that failed within the same time limit).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lagat/batch/batch_runner.hpp"
#include "lagat/batch/shard_merge.hpp"
#include "lagat/guidance/action_model.hpp"
#include "lagat/guidance/solve_mode.hpp"
#include "lagat/util/shard.hpp"

namespace lagat {

struct SolveBatchOptions : BatchInput {  // jobs: runs at once (each worker has its own model)
  std::vector<SolveOptions> solvers;
  double time_limit_s = 30;
  // Called once per worker thread when a solver needs a model (nullptr: none given).
  std::function<std::unique_ptr<ActionModel>()> make_model;
  // Written into the result file of every run that uses the model (e.g. which model).
  std::vector<std::pair<std::string, std::string>> model_fields;
};

// Throws lagat::Error on a bad index.csv or when no solver is given.
BatchSummary run_solve_batch(const SolveBatchOptions& opts);

// `solve merge`: out_dir/results.shard-<i>-of-<N>.csv into out_dir/results.csv
// (shard_merge.hpp), rows in the order an unsharded run writes them.
ShardMergeResult merge_solve_tables(const std::string& index_path, const std::string& out_dir);

}  // namespace lagat
