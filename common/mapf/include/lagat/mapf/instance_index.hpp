#pragma once
// index.csv (docs/formats.md): the list of instances every stage reads and
// gen_instances writes, one row per instance:
//   id,map,scen,agents,seed,kind
// map and scen are relative to the index's directory (or absolute). One reader
// with one set of rules for every stage:
// - the columns id, map, scen and agents are required; seed (default 0) and kind
//   (default "") are optional;
// - an id is non-empty, has no '/' or '\' (it names files) and is unique;
// - agents is an integer >= 1; seed an integer >= 0.
// A row that breaks a rule throws lagat::ParseError naming the file and line.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/shard.hpp"

namespace lagat {

struct IndexRow {
  std::string id;
  std::string map;   // as written: relative to the index's directory, or absolute
  std::string scen;  // likewise
  int agents = 0;
  uint64_t seed = 0;
  std::string kind;
  int line = 0;  // 1-based line in the file it was read from (0 when built in memory)
};

struct InstanceIndex {
  std::string path;            // the file read
  std::string dir;             // its directory ("." when the path has none)
  std::vector<IndexRow> rows;  // in file order

  std::string map_path(const IndexRow& r) const;   // r.map resolved against dir
  std::string scen_path(const IndexRow& r) const;  // r.scen resolved against dir
};

InstanceIndex read_index(const std::string& path);
// The same rules on a table already read (its path names it in errors).
InstanceIndex index_from_table(const CsvTable& table);

// Sorted by id, written atomically (so a sharded run merged with merge_index is
// byte-identical to the unsharded run). Throws lagat::Error on a duplicate id.
void write_index(const std::string& path, std::vector<IndexRow> rows);

// The one map (by map_fingerprint: the same cells) every instance of `index` is on,
// or nullptr when they are on several (e.g. to pick the model fine-tuned on it).
std::shared_ptr<const Grid> single_grid(const InstanceIndex& index);

// 16 hex digits over the rows' id, map, scen, agents and seed (what a batch table's
// settings record, so tables of different indexes are never merged).
std::string index_fingerprint(const InstanceIndex& index);

// A table of a sharded stage: "<stem>.csv" for 0/1, else "<stem>.shard-<i>-of-<N>.csv"
// (index, expert, results), so that job-array tasks never write the same file.
std::string shard_file_name(const std::string& stem, const Shard& shard);
// The inverse: true and (i, N) when `name` is "<stem>.shard-<i>-of-<N>.csv".
bool parse_shard_file_name(const std::string& name, const std::string& stem, Shard* shard);
// The complete set DIR/<stem>.shard-<i>-of-<N>.csv, i = 0..N-1 (what a job array
// wrote; gen_instances merge-index, expert merge and solve merge join it). Throws
// lagat::Error when DIR cannot be listed, holds no such file, holds files of several
// shard counts N, or misses a shard (naming them).
std::vector<std::string> shard_file_set(const std::string& dir, const std::string& stem);

}  // namespace lagat
