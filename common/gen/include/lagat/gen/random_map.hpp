#pragma once
// Random-obstacle maps (POGEMA toolbox / MAPF-GPT): exactly int(W*H*ratio)
// obstacles on uniformly chosen distinct cells.
#include "lagat/gen/random.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat::gen {

struct RandomMapParams {
  int width = 20;
  int height = 20;
  double obstacle_ratio = 0.2;
};

// Throws lagat::Error on non-positive sizes or a ratio outside [0, 1).
Grid generate_random_map(const RandomMapParams& p, Rng& rng, const std::string& name = "");

struct RandomMapRange {
  int size_min = 17, size_max = 21;
  double ratio_min = 0.1, ratio_max = 0.3;
};

// Draws width, height (independently) and the obstacle ratio, in that order.
RandomMapParams sample_random_map_params(const RandomMapRange& r, Rng& rng);

}  // namespace lagat::gen
