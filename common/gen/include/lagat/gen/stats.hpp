#pragma once
// `gen_instances stats DIR`: what an instance directory holds, so it can be compared
// with MAPF-GPT's ranges (mazes 0.24..0.41, random 0.1..0.5 obstacle ratio).
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace lagat::gen {

struct InstanceStats {
  static constexpr double kBin = 0.02;  // obstacle-ratio histogram bin width
  long long instances = 0;
  long long invalid = 0;              // failed to load or failed the instance checks
  std::vector<std::string> problems;  // the first few of those, with file and reason
  std::map<std::string, long long> by_kind;
  std::map<std::pair<int, int>, long long> by_size;  // (width, height)
  std::map<int, long long> by_agents;
  std::map<std::string, std::vector<long long>> ratio_hist;  // kind -> bins of kBin
  std::map<std::string, double> ratio_min, ratio_max, ratio_sum;
};

// Reads DIR/index.csv (or the given index file) and every map and scen it names.
InstanceStats compute_stats(const std::string& dir_or_index);
std::string format_stats(const InstanceStats& s);

}  // namespace lagat::gen
