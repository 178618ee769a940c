#pragma once
// expert's batch mode: every instance of an index.csv with staged time limits,
// on the generic batch runner (resume, shards, instances in parallel). Writes
// out_dir/solutions/<id>.txt (lacam3 format, validated first) for every solved
// instance and the summary table expert.csv (expert.shard-I-of-N.csv when sharded):
//   id,solved,timeout_s,soc,soc_lb,makespan,sum_of_loss,time_ms
// Resume: an instance whose solution file validates is skipped, as is one an
// earlier run (any shard's table) recorded as unsolved at the last limit.
#include <string>
#include <vector>

#include "lagat/batch/batch_runner.hpp"
#include "lagat/batch/shard_merge.hpp"
#include "lagat/search/expert_run.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/util/shard.hpp"

namespace lagat {

struct ExpertBatchOptions : BatchInput {  // jobs: instances solved at once
  std::vector<double> timeouts_s{1, 5, 15, 60};
  SearchConfig search;
};

// Throws lagat::Error on a bad index.csv or empty timeouts.
BatchSummary run_expert_batch(const ExpertBatchOptions& opts);

// `expert merge`: out_dir/expert.shard-<i>-of-<N>.csv into out_dir/expert.csv
// (shard_merge.hpp: refuses missing or duplicated shards and mixed settings).
ShardMergeResult merge_expert_tables(const std::string& index_path, const std::string& out_dir);

}  // namespace lagat
