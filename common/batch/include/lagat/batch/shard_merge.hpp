#pragma once
// Merging the tables of a job array: <stem>.shard-<i>-of-<N>.csv (one per array
// task, each with its .settings) into <stem>.csv, in the order an unsharded run
// writes it (index order, then the variants), with the merged settings beside it.
// Refused, with an error naming the files, when:
// - no shard table is there, tables of several shard counts N are, or a shard is missing;
// - a table has no settings file, or its settings differ from shard 0's in anything
//   but the shard (another index, limits, solvers, model ...);
// - a table's columns are not the stage's;
// - a row's id is not in the index, belongs to another shard, names an unknown
//   variant, or is there twice;
// - a task of the index has no row (its shard did not finish).
// The shard tables stay; merging again gives the same file.
#include <string>
#include <vector>

#include "lagat/batch/batch_runner.hpp"

namespace lagat {

struct ShardMergeResult {
  std::string table_path;  // <out_dir>/<stem>.csv
  int shards = 0;
  size_t rows = 0;
};

// The stage's plan gives stage, index_path, out_dir, table_stem, header and
// variant_column (the variants come from the settings). Throws lagat::Error
// (naming files and lines) on every case above.
ShardMergeResult merge_shard_tables(const BatchPlan& plan);

}  // namespace lagat
