#include "lagat/search/search_result.hpp"

#include <cmath>
#include <sstream>

#include "lagat/util/enum_names.hpp"

namespace lagat {

namespace {
constexpr EnumName<FirstSolutionFrom> kFirstSolutionFromNames[] = {
    {FirstSolutionFrom::kNone, "none"},
    {FirstSolutionFrom::kSearch, "search"},
    {FirstSolutionFrom::kRival, "unguided"},
    {FirstSolutionFrom::kInitial, "initial"}};
}  // namespace

const char* to_string(FirstSolutionFrom from) { return enum_name(from, kFirstSolutionFromNames); }

void SearchResult::record_first_solution(FirstSolutionFrom from, double ms, int first_cost,
                                         long long nodes_now) {
  first_from = from;
  time_initial_ms = ms;
  cost_initial = first_cost;
  iterations_initial = iterations;
  guided_nodes_initial = guided_nodes;
  high_level_nodes_initial = nodes_now;
}

namespace {
// lacam3's checkpoint list: "c1,c2,...," (a comma after each value).
std::string checkpoint_list(const std::vector<int>& values) {
  std::string out;
  for (int c : values) out += std::to_string(c) + ",";
  return out;
}
}  // namespace

std::vector<std::pair<std::string, std::string>> result_extra_fields(const SearchResult& r) {
  std::ostringstream t;
  t << std::round(r.time_initial_ms);
  std::vector<std::pair<std::string, std::string>> out = {
      {"checkpoints", checkpoint_list(r.checkpoints)},
      {"comp_time_initial_solution", r.time_initial_ms < 0 ? "-1" : t.str()},
      {"cost_initial_solution", std::to_string(r.cost_initial)},
      {"search_iteration", std::to_string(r.iterations)},
      {"num_high_level_node", std::to_string(r.high_level_nodes)},
      {"num_low_level_node", std::to_string(r.low_level_nodes)},
      {"search_iteration_initial", std::to_string(r.iterations_initial)},
      {"num_high_level_node_initial", std::to_string(r.high_level_nodes_initial)},
      {"refine_steps", std::to_string(r.refine_steps)},
      {"recursive_calls", std::to_string(r.recursive_calls)},
      {"refine_conflicts", std::to_string(r.refine_conflicts)},
      {"refine_restarts", std::to_string(r.refine_restarts)},
      {"graph_restarts", std::to_string(r.graph_restarts)}};
  if (!r.checkpoints_soc.empty())  // after lacam3's fields and ours
    out.emplace_back("checkpoints_soc", checkpoint_list(r.checkpoints_soc));
  if (!r.selector.empty()) out.emplace_back("selector", r.selector);
  if (!r.selector_signals.empty()) out.emplace_back("selector_signals", r.selector_signals);
  return out;
}

SolveStats solve_stats(const SearchResult& r, const std::string& solver, int seed) {
  SolveStats s;
  s.solver = solver;
  s.comp_time_ms = r.elapsed_ms;
  s.seed = seed;
  s.extra = result_extra_fields(r);
  return s;
}

}  // namespace lagat
