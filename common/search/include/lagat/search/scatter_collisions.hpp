#pragma once
// Space-time occupancy of a set of (possibly colliding) single-agent paths,
// counting vertex, edge (swap) and goal collisions as lacam3's collision table
// does. Used by the space-utilisation optimisation (scatter).
#include <vector>

#include "lagat/mapf/grid.hpp"

namespace lagat {

using ScatterPath = std::vector<VertexId>;  // vertex at t = 0..size-1, then rests at the end

class ScatterCollisions {
 public:
  explicit ScatterCollisions(int num_vertices);

  // Collisions caused by moving from `from` (time t) to `to` (time t + 1).
  int cost(VertexId from, VertexId to, int t) const;
  void add(int agent, const ScatterPath& path);
  void remove(int agent, const ScatterPath& path);
  long long collisions() const { return collisions_; }

 private:
  int goal_collisions_after(VertexId v, int t) const;
  std::vector<std::vector<std::vector<int>>> body_;  // vertex -> time -> agents
  std::vector<std::vector<int>> last_;  // vertex -> arrival times of paths ending there
  long long collisions_ = 0;
};

}  // namespace lagat
