#include "lagat/gen/random_map.hpp"

#include <numeric>

#include "lagat/util/error.hpp"

namespace lagat::gen {

Grid generate_random_map(const RandomMapParams& p, Rng& rng, const std::string& name) {
  if (p.width <= 0 || p.height <= 0) throw Error("random map: width and height must be positive");
  if (!(p.obstacle_ratio >= 0.0 && p.obstacle_ratio < 1.0))
    throw Error("random map: obstacle ratio must lie in [0, 1)");
  const int cells = p.width * p.height;
  const int obstacles = static_cast<int>(static_cast<double>(cells) * p.obstacle_ratio);
  // Partial Fisher-Yates: the first `obstacles` cells of a random permutation.
  std::vector<int> order(cells);
  std::iota(order.begin(), order.end(), 0);
  std::vector<bool> free_cells(cells, true);
  for (int i = 0; i < obstacles; ++i) {
    const int j = static_cast<int>(uniform_int(rng, i, cells - 1));
    std::swap(order[i], order[j]);
    free_cells[order[i]] = false;
  }
  return Grid(p.width, p.height, free_cells, name);
}

RandomMapParams sample_random_map_params(const RandomMapRange& r, Rng& rng) {
  RandomMapParams p;
  p.width = static_cast<int>(uniform_int(rng, r.size_min, r.size_max));
  p.height = static_cast<int>(uniform_int(rng, r.size_min, r.size_max));
  p.obstacle_ratio = uniform_real(rng, r.ratio_min, r.ratio_max);
  return p;
}

}  // namespace lagat::gen
