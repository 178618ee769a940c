#include "lagat/refine/prioritized.hpp"

#include <algorithm>
#include <numeric>

#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

namespace {

// Paths for agents in `order`, or empty when one of them has none.
Paths plan_in_order(const Instance& ins, const DistTable& dist, const std::vector<int>& order,
                    SippPlanner& sipp, const StopCondition& stop) {
  const int n = ins.num_agents();
  CollisionTable ct(ins.grid->num_vertices());
  Paths paths(n);
  for (int agent : order) {
    SippRequest req;
    req.start = ins.starts[agent];
    req.goal = ins.goals[agent];
    req.cost_to_go = &dist.table(agent);
    paths[agent] = sipp.plan(req, ct, stop);
    if (paths[agent].empty()) return {};
    ct.enroll(agent, paths[agent]);
  }
  return paths;
}

}  // namespace

Solution plan_prioritized(const Instance& ins, const DistTable& dist, std::mt19937_64& rng,
                          int attempts, const StopCondition& stop) {
  const int n = ins.num_agents();
  if (n == 0) return Solution(1);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return dist.get(a, ins.starts[a]) > dist.get(b, ins.starts[b]);
  });
  SippPlanner sipp(*ins.grid);
  for (int attempt = 0; attempt < attempts && !stop.reached(); ++attempt) {
    if (attempt > 0) std::shuffle(order.begin(), order.end(), rng);
    Paths paths = plan_in_order(ins, dist, order, sipp, stop);
    if (!paths.empty()) return to_solution(paths);
  }
  return {};
}

}  // namespace lagat
