#pragma once
// index.csv (docs/formats.md): id,map,scen,agents,seed,kind; paths relative to the
// index's directory. Rows are always written sorted by id, so a sharded run merged
// with merge_index is byte-identical to the unsharded run.
#include <cstdint>
#include <string>
#include <vector>

#include "lagat/util/shard.hpp"

namespace lagat::gen {

struct IndexRow {
  std::string id;
  std::string map;   // relative to the index's directory
  std::string scen;  // relative to the index's directory
  int agents = 0;
  uint64_t seed = 0;
  std::string kind;
};

// "index.csv" for 0/1, else "index.shard-<i>-of-<N>.csv".
std::string index_file_name(const Shard& shard);

// Sorted by id, atomically. Throws lagat::Error on duplicate ids.
void write_index(const std::string& path, std::vector<IndexRow> rows);
// Throws ParseError (file, line) on a malformed table.
std::vector<IndexRow> read_index(const std::string& path);

// Concatenates the rows of `inputs` into `out_path` (sorted by id; map/scen paths
// rewritten relative to out_path's directory). Throws on duplicate ids. Returns the
// number of rows.
size_t merge_index(const std::vector<std::string>& inputs, const std::string& out_path);
// The shard indexes of `dir` (index.shard-*-of-N.csv); throws lagat::Error naming the
// missing shards when 0..N-1 are not all there, or when none are.
std::vector<std::string> shard_index_files(const std::string& dir);

}  // namespace lagat::gen
