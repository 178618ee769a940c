#pragma once
// What `solve check` and `solve render` (and the Python module) report about a
// result file: the instance it answers, whether it is a valid solution of it
// (check_result), the one-line verdict, and its picture. Torch-free.
#include <set>
#include <string>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/render/svg.hpp"

namespace lagat {

struct CheckedResult {
  std::string path;      // the result file
  std::string map_name;  // the map's name (a built-in layout's, or the file's stem)
  ResultFile file;
  Instance instance;
  ResultCheck check;
};

// Reads the result file `result` and the instance it answers: `map` (a MovingAI
// .map file or a built-in layout name), `scen`, and `agents` agents (<= 0: the
// result's agents= field); checks it. lagat::Error on unreadable input; an invalid
// solution is not an error (check.valid is false).
CheckedResult load_checked_result(const std::string& map, const std::string& scen, int agents,
                                  const std::string& result);

// "valid: agents=.. soc=.. soc_lb=.. soc/lb=.. makespan=.. makespan_lb=.. sum_of_loss=.."
// or "invalid: RESULT: the first violation".
std::string check_line(const CheckedResult& r);

// "N agents, soc S (lb L)": a picture's default title.
std::string solution_title(const Instance& ins, const ResultCheck& check);

// The animated SVG of a valid solution `steps` of `ins` (lagat::Error when `check`
// says it is not valid). With `marked` (e.g. the agents deadlock detection released,
// from a solve trace), those agents get a dashed outline and the legend names
// options.marked_label.
std::string render_checked_solution(const Instance& ins, const ResultCheck& check,
                                    const std::vector<std::vector<Cell>>& steps, SvgOptions options,
                                    const std::set<int>* marked = nullptr);

// The picture of a checked result file, titled "MAP, N agents, soc S (lb L), SOLVER".
std::string render_checked_result(const CheckedResult& r, SvgOptions options,
                                  const std::set<int>* marked = nullptr);

}  // namespace lagat
