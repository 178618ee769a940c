#include "lagat/refine/prioritized.hpp"

#include <algorithm>
#include <numeric>

#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

namespace {

// Paths for agents in `order`, or empty when one of them has none. With
// `reserve_starts`, agents not planned yet block their start vertex (as if they
// stayed there forever), so that earlier agents do not trap them.
Paths plan_in_order(const Instance& ins, const DistTable& dist, const std::vector<int>& order,
                    bool reserve_starts, SippPlanner& sipp, const StopCondition& stop) {
  const int n = ins.num_agents();
  CollisionTable ct(ins.grid->num_vertices());
  Paths paths(n);
  if (reserve_starts)
    for (int agent : order) ct.enroll(agent, Path{ins.starts[agent]});
  for (int agent : order) {
    if (reserve_starts) ct.clear(agent, Path{ins.starts[agent]});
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
    if (attempt > 1) std::shuffle(order.begin(), order.end(), rng);
    Paths paths = plan_in_order(ins, dist, order, attempt % 2 == 0, sipp, stop);
    if (!paths.empty()) return to_solution(paths);
  }
  return {};
}

}  // namespace lagat
