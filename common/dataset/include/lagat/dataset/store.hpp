#pragma once
// The HDF5 trajectory store (schema: docs/dataset.md). Every array is a 1-D
// chunked, extendible dataset; the root attribute `committed` (int64[5]) says
// how many rows of each kind belong to the file. It is written last, after the
// rows themselves are flushed, so an append that is killed half-way leaves the
// previous contents intact: readers ignore rows beyond the committed counts and
// the next append overwrites them.
#include <array>
#include <functional>
#include <string>

#include "lagat/dataset/trajectory_data.hpp"

namespace lagat {

// 2: HDF5 1.8 format (checksummed metadata), fixed-length strings. Files of
// format 1 (variable-length strings) are refused: repack them (dataset pack).
constexpr int kStoreFormatVersion = 2;

// committed[k]: rows of each kind that are part of the file.
enum StoreCount : int { kMaps = 0, kMapCells = 1, kEpisodes = 2, kAgentSlots = 3, kPositions = 4 };
using StoreCounts = std::array<long long, 5>;

struct StoreInfo {
  int format_version = 0;
  std::string created_by;
  std::string source_commit;
  StoreCounts committed{};
  StoreCounts allocated{};  // dataset extents; > committed after an interrupted append
  long long file_bytes = 0;
};

// The version string written as created_by and the build's git commit ("unknown" outside git).
std::string store_created_by();
std::string source_commit();

// Reads the committed contents. Throws lagat::Error naming the file on a missing
// or foreign file, a newer format version, or inconsistent offsets.
TrajectoryData read_store(const std::string& path);
StoreInfo read_store_info(const std::string& path);

// A new file holding `data`, written to a temporary and renamed onto `path`.
void write_store(const std::string& path, const TrajectoryData& data);
// Creates an empty store at `path` when there is no file there.
void create_store_if_absent(const std::string& path);

struct AppendOptions {
  // Called after the new rows are written and flushed, just before the commit
  // (a fault-injection point: tests kill the process here).
  std::function<void()> before_commit;
};

// Appends the maps and episodes of `add` in place (no rewrite). Maps already in
// the file (same name and cells) are reused, so episodes' map ids are remapped.
// Every episode is checked with find_violation against its map (starts = row 0,
// goals = its goals) and the whole append is refused with lagat::Error naming
// the episode when one is invalid.
void append_store(const std::string& path, const TrajectoryData& add,
                  const AppendOptions& options = {});

// Concatenates the committed contents of `inputs` into a new file `out` (maps deduplicated).
void merge_stores(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace lagat
