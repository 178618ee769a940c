#pragma once
// Job-array sharding: "--shard i/N", or SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT
// when the flag is absent. Item k belongs to shard (k mod N).
#include <string>

namespace lagat {

struct Shard {
  int index = 0;
  int count = 1;
  bool owns(long long item) const { return item % count == index; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "i/N" (0 <= i < N); an empty string falls back to the SLURM variables
// (SLURM_ARRAY_TASK_ID minus SLURM_ARRAY_TASK_MIN when set), else 0/1.
Shard parse_shard(const std::string& spec);

}  // namespace lagat
