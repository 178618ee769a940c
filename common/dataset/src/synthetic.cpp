#include "lagat/dataset/synthetic.hpp"

#include <algorithm>
#include <random>
#include <string>

namespace lagat {

TrajectoryData synthetic_trajectories(int episodes, int agents, int size, int steps,
                                      uint64_t seed) {
  std::mt19937_64 rng(seed);
  TrajectoryData d;
  for (int e = 0; e < episodes; ++e) {
    StoredMap m;
    m.name = "bench-" + std::to_string(e) + ".map";
    m.width = m.height = size;
    m.blocked.resize(size * size);
    for (auto& c : m.blocked) c = rng() % 100 < 20 ? 1 : 0;
    auto g = m.to_grid();
    std::vector<VertexId> vs(g->num_vertices());
    for (int v = 0; v < g->num_vertices(); ++v) vs[v] = v;
    std::shuffle(vs.begin(), vs.end(), rng);
    Episode ep;
    ep.instance_id = "bench-" + std::to_string(e);
    ep.map_id = static_cast<int>(d.maps.size());
    for (int i = 0; i < agents; ++i) ep.goals.push_back(static_cast<int16_t>(vs[agents + i]));
    Config q(vs.begin(), vs.begin() + agents);
    for (int t = 0; t <= steps; ++t) {
      for (auto v : q) ep.positions.push_back(static_cast<int16_t>(v));
      for (auto& v : q) {
        const auto& nb = g->neighbors(v);
        const size_t k = rng() % (nb.size() + 1);
        if (k < nb.size()) v = nb[k];
      }
    }
    d.maps.push_back(std::move(m));
    d.episodes.push_back(std::move(ep));
  }
  return d;
}

}  // namespace lagat
