#include "lagat/search/scatter_collisions.hpp"

#include <algorithm>

namespace lagat {

ScatterCollisions::ScatterCollisions(int num_vertices) : body_(num_vertices), last_(num_vertices) {}

int ScatterCollisions::cost(VertexId from, VertexId to, int t) const {
  const auto& at_to = body_[to];
  const auto& at_from = body_[from];
  int c = 0;
  if (t + 1 < static_cast<int>(at_to.size())) c += static_cast<int>(at_to[t + 1].size());
  // Swap: somebody at `to` at time t who is at `from` at t + 1.
  if (t + 1 < static_cast<int>(at_from.size()) && t < static_cast<int>(at_to.size()))
    for (int j : at_from[t + 1])
      c += static_cast<int>(std::count(at_to[t].begin(), at_to[t].end(), j));
  // Paths that already rest at `to`.
  for (int arrival : last_[to])
    if (t + 1 > arrival) ++c;
  return c;
}

int ScatterCollisions::goal_collisions_after(VertexId v, int t) const {
  int c = 0;
  for (size_t s = t + 1; s < body_[v].size(); ++s) c += static_cast<int>(body_[v][s].size());
  return c;
}

void ScatterCollisions::add(int agent, const ScatterPath& path) {
  if (path.empty()) return;
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t <= last; ++t) {
    if (t > 0) collisions_ += cost(path[t - 1], path[t], t - 1);
    auto& cells = body_[path[t]];
    if (static_cast<int>(cells.size()) <= t) cells.resize(t + 1);
    cells[t].push_back(agent);
  }
  last_[path.back()].push_back(last);
  collisions_ += goal_collisions_after(path.back(), last);
}

void ScatterCollisions::remove(int agent, const ScatterPath& path) {
  if (path.empty()) return;
  const int last = static_cast<int>(path.size()) - 1;
  for (int t = 0; t <= last; ++t) {
    auto& here = body_[path[t]][t];
    auto it = std::find(here.begin(), here.end(), agent);
    if (it != here.end()) here.erase(it);
    if (t > 0) collisions_ -= cost(path[t - 1], path[t], t - 1);
  }
  auto& ends = last_[path.back()];
  auto it = std::find(ends.begin(), ends.end(), last);
  if (it != ends.end()) ends.erase(it);
  collisions_ -= goal_collisions_after(path.back(), last);
}

}  // namespace lagat
