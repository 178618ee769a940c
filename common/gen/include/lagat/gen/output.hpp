#pragma once
// Writing a run's files: maps/, scens/, the index and gen_params.txt, atomically;
// instances whose files exist are skipped, so a killed job resumes where it stopped.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lagat/gen/plan.hpp"
#include "lagat/util/shard.hpp"

namespace lagat::gen {

struct RunSummary {
  long long owned = 0;      // instances of this shard
  long long generated = 0;  // written now
  long long skipped = 0;    // already complete on disk
  std::string index_path;
};

using MakeInstance = std::function<Instance(const InstanceSpec&)>;

// Records the parameters that decide the instances' content in DIR/gen_params.txt;
// throws lagat::Error when DIR already holds a run with other parameters.
void check_run_params(const std::string& out_dir, const std::string& params_text);

// Writes `grid` to out_dir/rel (MovingAI) unless an identical file is there; throws
// lagat::Error when a different map already has that name.
void write_shared_map(const std::string& out_dir, const std::string& rel, const Grid& grid);

// Generates and writes the instances of `plan` owned by `shard`, with `jobs` threads
// (0: all cores). Every instance passes check_instance before it is written.
// per_instance_maps: each instance writes its own map (spec.map) before its scen.
// Then writes the shard's index (shard_file_name("index", shard)) with one row per owned instance.
RunSummary write_instances(const std::string& out_dir, const std::vector<InstanceSpec>& plan,
                           const Shard& shard, int jobs, const MakeInstance& make,
                           bool per_instance_maps, bool progress);

}  // namespace lagat::gen
