// solve: LaGAT and baselines on one instance or an index; `solve check` validates
// a lacam3 result.txt against its instance.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/util/error.hpp"

namespace {

int run_check(const std::string& map, const std::string& scen, int n, const std::string& result_path) {
  const lagat::ResultFile r = lagat::read_result(result_path);
  if (n <= 0) n = static_cast<int>(r.get_int("agents", result_path));
  const lagat::Instance ins = lagat::load_instance(map, scen, n);
  const lagat::ResultCheck c = lagat::check_result(ins, r);
  if (!c.valid) {
    std::printf("invalid: %s: %s\n", result_path.c_str(), c.problem.c_str());
    return 1;
  }
  std::printf("valid: agents=%d soc=%d soc_lb=%d soc/lb=%.3f makespan=%d makespan_lb=%d sum_of_loss=%d\n",
              ins.num_agents(), c.metrics.soc, c.metrics.soc_lb,
              c.metrics.soc_lb > 0 ? static_cast<double>(c.metrics.soc) / c.metrics.soc_lb : 1.0,
              c.metrics.makespan, c.metrics.makespan_lb, c.metrics.sum_of_loss);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"solve: plan collision-free paths (LaGAT and baselines); 'solve check' validates a result"};
  app.require_subcommand(0, 1);
  std::string map, scen, result;
  int n = 0;
  auto* check = app.add_subcommand("check", "exit 0 iff RESULT is a valid solution of the instance; exit 1 with the first violation otherwise");
  check->add_option("-m,--map", map, "MovingAI .map file")->required()->check(CLI::ExistingFile);
  check->add_option("-i,--scen", scen, "MovingAI .scen file")->required()->check(CLI::ExistingFile);
  check->add_option("-N,--agents", n, "number of agents (default: the file's agents=)");
  check->add_option("RESULT", result, "lacam3 result.txt")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    if (*check) return run_check(map, scen, n, result);
    std::fprintf(stderr, "solve: solving is not implemented yet; only 'solve check' is (see --help)\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solve: error: %s\n", e.what());
    return 2;
  }
}
