#pragma once
// What one LaCAM(*) run reports, and its lacam3 result.txt statistics.
#include <string>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/result_io.hpp"

namespace lagat {

// Where a search's first solution came from: its own search, the unguided rival
// (cfg.unguided_rival), or the plan given to Planner::set_initial_solution.
enum class FirstSolutionFrom { kNone, kSearch, kRival, kInitial };
// "none", "search", "unguided" (the rival), "initial".
const char* to_string(FirstSolutionFrom from);

struct SearchResult {
  Solution solution;  // empty when none was found
  bool solved() const { return !solution.empty(); }
  bool exhausted = false;  // OPEN ran empty: optimal if solved, else no solution exists
  int cost = -1;           // sum_of_loss of `solution` (what LaCAM* minimises)
  double elapsed_ms = 0;
  double time_initial_ms = -1;  // first solution (-1: none)
  int cost_initial = -1;
  std::vector<int> checkpoints;  // best cost every checkpoints_duration_ms (-1: none yet)
  // With the SoC objective: the answer's sum of costs at the same times (the anytime
  // profile; lacam3's checkpoints track the loss, which SoC refinement may raise).
  std::vector<int> checkpoints_soc;
  long long iterations = 0;
  long long high_level_nodes = 0;
  long long low_level_nodes = 0;
  long long iterations_initial = -1;        // iterations up to the first solution
  long long high_level_nodes_initial = -1;  // nodes in the search graph at the first solution
  std::string selector;          // the learned seed prior's file when the refinement used one
  std::string selector_signals;  // "magat:MODEL" when MAGAT* ran beside it for the prior's features
  long long refine_steps = 0;    // LNS steps run by the helpers
  long long recursive_calls = 0;        // recursive LaCAM* calls run by the helpers
  long long refine_conflicts = 0;       // helpers' LNS steps refused by the shared incumbent
  long long refine_restarts = 0;        // helpers' trajectories begun again from a fresh plan
  long long graph_restarts = 0;         // fresh graphs after the memory budget (graph_memory_mb)
  long long improvements_applied = 0;   // helper solutions merged into the search graph
  long long guided_nodes = 0;           // nodes the PreferenceProvider guided (model calls)
  long long guided_nodes_initial = -1;  // ... up to the first solution
  FirstSolutionFrom first_from = FirstSolutionFrom::kNone;
  // With cfg.unguided_rival: the rival's own iterations and nodes (it stops at the
  // first solution either finds).
  long long rival_iterations = 0;
  long long rival_nodes = 0;
  long long rival_nodes_merged = 0;  // nodes its solution added to this search's graph

  // The first solution, from `from`, found after `ms` at cost `first_cost`: records
  // it and the counters up to it (iterations and guided nodes as they stand,
  // `nodes_now` nodes in the search graph). Every solver's first solution goes
  // through here.
  void record_first_solution(FirstSolutionFrom from, double ms, int first_cost,
                             long long nodes_now);
};

// lacam3's statistics lines (checkpoints, comp_time_initial_solution,
// cost_initial_solution, search_iteration, num_high_level_node, num_low_level_node),
// the counts at the first solution, and the helpers' LNS steps and recursive calls.
std::vector<std::pair<std::string, std::string>> result_extra_fields(const SearchResult& r);
SolveStats solve_stats(const SearchResult& r, const std::string& solver, int seed);

}  // namespace lagat
