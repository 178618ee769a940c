#pragma once
// Space-utilisation optimisation (lacam3's "scatter"): before the search, plan
// one near-shortest path per agent (at most dist + margin long) that collides
// as little as possible with the others', re-planning in random orders while the
// collision count drops. PIBT then tries each agent's next vertex on that path
// first, which spreads agents over the map.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/search/scatter_collisions.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

class Scatter {
 public:
  Scatter(const Instance& ins, const DistTable& dist, int cost_margin, uint64_t seed);
  // Runs until no improvement or `deadline`.
  void build(const Deadline& deadline);

  // The suggested next vertex of `agent` at `v`, or kNoVertex.
  VertexId next(int agent, VertexId v) const {
    const auto& m = next_[agent];
    const auto it = std::lower_bound(m.begin(), m.end(), std::make_pair(v, kNoVertex));
    return it != m.end() && it->first == v ? it->second : kNoVertex;
  }
  long long collisions() const { return collisions_; }
  const std::vector<ScatterPath>& paths() const { return paths_; }

 private:
  ScatterPath plan_agent(int i, const ScatterCollisions& table, const Deadline& deadline);
  const Instance& ins_;
  const DistTable& dist_;
  int margin_;
  uint64_t seed_;
  std::vector<ScatterPath> paths_;
  std::vector<std::vector<std::pair<VertexId, VertexId>>> next_;  // per agent, sorted (v, next)
  long long collisions_ = 0;
  std::vector<VertexId> parent_;  // A* scratch, kNoVertex = not closed
  std::vector<char> closed_;
};

}  // namespace lagat
