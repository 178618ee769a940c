#pragma once
// lacam3's result.txt, field for field: 'key=value' lines in lacam3's order
// (agents, map_file, solver, solved, soc, soc_lb, makespan, makespan_lb,
// sum_of_loss, sum_of_loss_lb, comp_time, seed, then solver statistics such as
// checkpoints, comp_time_initial_solution, cost_initial_solution, ...), then
// 'starts=(x,y),...', 'goals=(x,y),...', 'solution=' and 't:(x,y),(x,y),...,'
// per step. Readable by lacam3's tools and mapf-visualizer.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/solution.hpp"

namespace lagat {

struct ResultFile {
  // key=value lines before starts=, in file order (values verbatim).
  std::vector<std::pair<std::string, std::string>> fields;
  std::vector<Cell> starts, goals;
  std::vector<std::vector<Cell>> solution;  // empty when unsolved or log_short

  // Value of `key`, or nullptr when absent.
  const std::string* find(const std::string& key) const;
  // Integer value of `key`; throws Error naming `origin` when absent or not an integer.
  long long get_int(const std::string& key, const std::string& origin) const;
  // Replaces the value of `key` in place, or appends the field at the end.
  void set(const std::string& key, const std::string& value);
};

// What a solver knows beyond the solution itself.
struct SolveStats {
  std::string solver = "lagat";
  double comp_time_ms = 0;
  int seed = 0;
  // Solver-specific key=value lines after 'seed' (lacam3's Planner::MSG), in order.
  std::vector<std::pair<std::string, std::string>> extra;
};

// Builds the file for `sol` (empty = unsolved) with metrics as lacam3 computes them.
ResultFile make_result(const Instance& ins, const Solution& sol, const SolveStats& stats);
std::string format_result(const ResultFile& r);
// Throws ParseError (file, line) on malformed lines.
ResultFile parse_result(const std::string& text, const std::string& origin);
ResultFile read_result(const std::string& path);
// Atomic write (temp + rename).
void write_result(const std::string& path, const ResultFile& r);

}  // namespace lagat

namespace lagat {

// Verdict of checking a result file against its instance.
struct ResultCheck {
  bool valid = false;
  std::optional<Violation> violation;  // the first violation, if any
  std::string problem;                 // non-empty when invalid: one line saying why
  Metrics metrics;                     // recomputed from the solution when valid
};

// Valid iff the file reports solved=1, holds a solution without violations
// (starts, goals, moves, cells, conflicts), and its soc/makespan/sum_of_loss
// fields, where present, equal the recomputed ones.
ResultCheck check_result(const Instance& ins, const ResultFile& r);

}  // namespace lagat
