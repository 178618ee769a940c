#include "lagat/refine/paths.hpp"

#include <algorithm>

#include "lagat/mapf/solution.hpp"

namespace lagat {

Paths to_paths(const Solution& sol) {
  if (sol.empty()) return {};
  const int n = static_cast<int>(sol.front().size());
  Paths paths(n);
  for (int i = 0; i < n; ++i) {
    const int arrival = std::max(path_cost(sol, i), 0);
    paths[i].resize(arrival + 1);
    for (int t = 0; t <= arrival; ++t) paths[i][t] = sol[t][i];
  }
  return paths;
}

Solution to_solution(const Paths& paths) {
  size_t length = 1;
  for (const Path& p : paths) length = std::max(length, p.size());
  Solution sol(length, Config(paths.size()));
  for (size_t i = 0; i < paths.size(); ++i) {
    const Path& p = paths[i];
    for (size_t t = 0; t < length; ++t) sol[t][i] = p[std::min(t, p.size() - 1)];
  }
  return sol;
}

int path_loss(const Path& path) {
  if (path.empty()) return 0;
  const VertexId goal = path.back();
  int loss = 0;
  for (size_t t = 1; t < path.size(); ++t)
    if (path[t - 1] != goal || path[t] != goal) ++loss;
  return loss;
}

int path_arrival(const Path& path) {
  for (size_t t = path.size(); t-- > 0;)
    if (path[t] != path.back()) return static_cast<int>(t) + 1;
  return 0;
}

}  // namespace lagat
