#include "lagat/render/result_report.hpp"

#include <cstdio>

#include "lagat/gen/layouts.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

CheckedResult load_checked_result(const std::string& map, const std::string& scen, int agents,
                                  const std::string& result) {
  CheckedResult r;
  r.path = result;
  r.file = read_result(result);
  const int n = agents > 0 ? agents : static_cast<int>(r.file.get_int("agents", result));
  const gen::ResolvedMap m = gen::resolve_map(map);
  r.map_name = m.name;
  r.instance = load_instance(m.grid, scen, n);
  r.check = check_result(r.instance, r.file);
  return r;
}

std::string check_line(const CheckedResult& r) {
  const ResultCheck& c = r.check;
  if (!c.valid) return "invalid: " + r.path + ": " + c.problem;
  char line[256];
  std::snprintf(
      line, sizeof line,
      "valid: agents=%d soc=%d soc_lb=%d soc/lb=%.3f makespan=%d makespan_lb=%d sum_of_loss=%d",
      r.instance.num_agents(), c.metrics.soc, c.metrics.soc_lb,
      c.metrics.soc_lb > 0 ? static_cast<double>(c.metrics.soc) / c.metrics.soc_lb : 1.0,
      c.metrics.makespan, c.metrics.makespan_lb, c.metrics.sum_of_loss);
  return line;
}

std::string solution_title(const Instance& ins, const ResultCheck& check) {
  return std::to_string(ins.num_agents()) + " agents, soc " + std::to_string(check.metrics.soc) +
         " (lb " + std::to_string(check.metrics.soc_lb) + ")";
}

std::string render_checked_solution(const Instance& ins, const ResultCheck& check,
                                    const std::vector<std::vector<Cell>>& steps, SvgOptions options,
                                    const std::set<int>* marked) {
  if (!check.valid) throw Error("not a valid solution: " + check.problem);
  const int n = ins.num_agents();
  if (marked != nullptr) {
    options.marked.assign(static_cast<size_t>(n), false);
    for (const int a : *marked)
      if (a >= 0 && a < n) options.marked[static_cast<size_t>(a)] = true;
  }
  return render_solution_svg(*ins.grid, cells_of(*ins.grid, ins.goals), steps, options);
}

std::string render_checked_result(const CheckedResult& r, SvgOptions options,
                                  const std::set<int>* marked) {
  if (!r.check.valid) throw Error(r.path + ": not a valid solution: " + r.check.problem);
  const std::string* solver = r.file.find("solver");
  options.title =
      r.map_name + ", " + solution_title(r.instance, r.check) + (solver ? ", " + *solver : "");
  return render_checked_solution(r.instance, r.check, r.file.solution, options, marked);
}

}  // namespace lagat
