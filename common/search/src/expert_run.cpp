#include "lagat/search/expert_run.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "lagat/mapf/solution.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/util/strings.hpp"

namespace lagat {

ExpertRun run_expert(const Instance& ins, const SearchConfig& cfg, int seed, double time_limit_ms,
                     const std::string& solver) {
  const Deadline deadline(time_limit_ms);
  ExpertRun out;
  // search.elapsed_ms: until the search returned its answer (freeing a large
  // search graph afterwards is not counted).
  out.search = solve_lacam(ins, cfg, static_cast<uint64_t>(seed), deadline);
  if (out.search.solved()) {
    if (auto v = find_violation(ins, out.search.solution)) {
      out.problem = "search returned an invalid solution: " + v->describe();
      out.search.solution.clear();
    }
  }
  out.result = make_result(ins, out.search.solution, solve_stats(out.search, solver, seed));
  return out;
}

StagedRun run_expert_staged(const Instance& ins, const SearchConfig& cfg, int seed,
                            const std::vector<double>& timeouts_s) {
  StagedRun staged;
  for (double limit : timeouts_s) {
    staged.run = run_expert(ins, cfg, seed, limit * 1000.0);
    staged.timeout_s = limit;
    staged.total_ms += staged.run.search.elapsed_ms;
    if (staged.run.search.solved() || staged.run.search.exhausted || !staged.run.problem.empty()) {
      // The stage that produced the answer, in the file itself: a batch killed
      // between writing it and its table row rebuilds the row from it.
      staged.run.result.set("timeout_s", format_number(limit));
      staged.run.result.set("staged_time_ms", format_number(std::round(staged.total_ms)));
      break;
    }
    spdlog::debug("expert: no solution within {} s, retrying with the next limit", limit);
  }
  return staged;
}

}  // namespace lagat
