#pragma once
// Small maps, random instances and a brute-force space-time planner shared by
// the refiner tests.
#include <algorithm>
#include <climits>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/refine/collision_table.hpp"
#include "lagat/refine/paths.hpp"
#include "lagat/refine/prioritized.hpp"

namespace lagat::test {

// Rows of '.' (free) and '@' (blocked).
inline std::shared_ptr<const Grid> grid_of(const std::vector<std::string>& rows) {
  std::vector<bool> free_cells;
  for (const auto& r : rows)
    for (char c : r) free_cells.push_back(c == '.');
  return std::make_shared<Grid>(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()),
                                free_cells, "test");
}

// width x height map with each cell blocked with probability `obstacles`.
inline std::shared_ptr<const Grid> random_grid(int width, int height, double obstacles,
                                               std::mt19937_64& rng) {
  std::bernoulli_distribution blocked(obstacles);
  std::vector<bool> free_cells(width * height);
  for (auto&& c : free_cells) c = !blocked(rng);
  return std::make_shared<Grid>(width, height, free_cells, "random");
}

// n agents with distinct starts and goals, each goal in its start's component
// (fewer when the map is too small).
inline Instance random_instance(std::shared_ptr<const Grid> grid, int n, std::mt19937_64& rng) {
  Instance ins;
  ins.grid = grid;
  const int nv = grid->num_vertices();
  std::vector<int> starts(nv), goals(nv);
  for (int v = 0; v < nv; ++v) starts[v] = goals[v] = v;
  std::shuffle(starts.begin(), starts.end(), rng);
  std::shuffle(goals.begin(), goals.end(), rng);
  std::vector<bool> goal_used(nv, false);
  for (int s : starts) {
    if (ins.num_agents() >= n) break;
    for (int g : goals)
      if (!goal_used[g] && grid->components()[g] == grid->components()[s]) {
        goal_used[g] = true;
        ins.starts.push_back(s);
        ins.goals.push_back(g);
        break;
      }
  }
  return ins;
}

inline Instance instance_of(std::shared_ptr<const Grid> grid, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals) {
  Instance ins;
  ins.grid = grid;
  for (const Cell& c : starts) ins.starts.push_back(grid->vertex(c));
  for (const Cell& c : goals) ins.goals.push_back(grid->vertex(c));
  return ins;
}

// Minimum path loss from start to goal against `ct` by Dijkstra over the whole
// time-expanded graph (no safe intervals): the reference SIPP must match.
// INT_MAX when there is no path.
inline int brute_force_loss(const Grid& g, const CollisionTable& ct, VertexId start,
                            VertexId goal) {
  const int nv = g.num_vertices();
  const int t_max = ct.horizon() + nv + 2;
  if (ct.occupied(start, 0)) return INT_MAX;
  int goal_free_from = 0;  // first time after which nobody enrolled uses the goal
  if (ct.rest_from(goal) != CollisionTable::kNever) return INT_MAX;
  for (int t = 0; t < ct.horizon(); ++t)
    if (ct.occupied(goal, t)) goal_free_from = t + 1;
  std::vector<int> best(static_cast<size_t>(nv) * (t_max + 1), INT_MAX);
  using Item = std::pair<int, long long>;  // loss, t * nv + v
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  best[start] = 0;
  open.push({0, start});
  while (!open.empty()) {
    const auto [loss, key] = open.top();
    open.pop();
    const int t = static_cast<int>(key / nv);
    const VertexId v = static_cast<VertexId>(key % nv);
    if (loss > best[key]) continue;
    if (v == goal && t >= goal_free_from) return loss;
    if (t == t_max) continue;
    std::vector<VertexId> next = g.neighbors(v);
    next.push_back(v);
    for (VertexId u : next) {
      if (ct.occupied(u, t + 1) || ct.swap_conflict(v, u, t)) continue;
      const int cost = loss + ((v == goal && u == goal) ? 0 : 1);
      const long long k = static_cast<long long>(t + 1) * nv + u;
      if (cost < best[k]) {
        best[k] = cost;
        open.push({cost, k});
      }
    }
  }
  return INT_MAX;
}

// Earliest time the agent can be at `goal` for good (its SoC term) by
// breadth-first search over the time-expanded graph; INT_MAX when it cannot.
inline int brute_force_arrival(const Grid& g, const CollisionTable& ct, VertexId start,
                               VertexId goal) {
  const int nv = g.num_vertices();
  const int t_max = ct.horizon() + nv + 2;
  if (ct.occupied(start, 0) || ct.rest_from(goal) != CollisionTable::kNever) return INT_MAX;
  int goal_free_from = 0;
  for (int t = 0; t < ct.horizon(); ++t)
    if (ct.occupied(goal, t)) goal_free_from = t + 1;
  std::vector<char> now(nv, 0), next(nv, 0);
  now[start] = 1;
  for (int t = 0; t <= t_max; ++t) {
    if (now[goal] && t >= goal_free_from) return t;
    std::fill(next.begin(), next.end(), 0);
    for (VertexId v = 0; v < nv; ++v) {
      if (!now[v]) continue;
      std::vector<VertexId> moves = g.neighbors(v);
      moves.push_back(v);
      for (VertexId u : moves)
        if (!ct.occupied(u, t + 1) && !ct.swap_conflict(v, u, t)) next[u] = 1;
    }
    now.swap(next);
  }
  return INT_MAX;
}

// A valid but wasteful solution: everybody waits `wait` steps at the start first.
inline Solution delayed(const Solution& sol, int wait) {
  Solution out(wait, sol.front());
  out.insert(out.end(), sol.begin(), sol.end());
  return out;
}

// A random size x size instance with a valid, wasteful plan: prioritized planning's,
// delayed by `wait` steps (map seeds are drawn until prioritized planning succeeds).
struct RefineCase {
  Instance ins;
  std::unique_ptr<DistTable> dist;
  Solution plan;
};

inline RefineCase refine_case(uint64_t seed, int size, double obstacles, int agents, int wait) {
  std::mt19937_64 rng(seed);
  for (;;) {
    RefineCase c;
    c.ins = random_instance(random_grid(size, size, obstacles, rng), agents, rng);
    c.dist = std::make_unique<DistTable>(c.ins);
    const Solution pp = plan_prioritized(c.ins, *c.dist, rng, 5);
    if (pp.empty()) continue;
    c.plan = delayed(pp, wait);
    return c;
  }
}

}  // namespace lagat::test
