#pragma once
// The expert on one instance: LaCAM* within a time limit (or staged limits), its
// solution validated before anything uses it. expert's single-instance mode, its
// batch (lagat/batch/expert_batch.hpp) and DAgger's expert labels call these.
#include <string>
#include <vector>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/search/search_result.hpp"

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
  double timeout_s = 0;  // the limit that solved it, or the last one tried
  double total_ms = 0;   // all stages together
};

// Tries the limits in order until one solves `ins` (stops early when the search
// proves there is no solution).
StagedRun run_expert_staged(const Instance& ins, const SearchConfig& cfg, int seed,
                            const std::vector<double>& timeouts_s);

}  // namespace lagat
