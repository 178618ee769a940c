#pragma once
// Maze-like maps as the POGEMA toolbox generates them (adapted there from PRIMAL2):
// a working grid ((h/2)*2+3) x ((w/2)*2+3) with a wall border; int(H*W*density //
// wall_components) wall seeds on random even cells, each grown by up to
// wall_components 2-cell steps (go straight with weight go_straight, turn with weight
// 1-go_straight; a step only into a free cell, filling it and the midpoint); the
// border is cropped, so both sides are odd.
#include "lagat/gen/random.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat::gen {

struct MazeParams {
  int width = 21;                 // requested; the map is (width/2)*2+1 wide
  int height = 21;                // requested; the map is (height/2)*2+1 high
  double obstacle_density = 0.3;  // POGEMA's "obstacle_density" (seed count factor)
  int wall_components = 6;        // steps per wall seed
  double go_straight = 0.8;       // weight of continuing in the last direction
};

// Throws lagat::Error on non-positive sizes, wall_components < 1, or weights outside [0, 1].
Grid generate_maze(const MazeParams& p, Rng& rng, const std::string& name = "");

// The ranges pre-training draws maze parameters from (docs/design.md §3). The maze obstacle
// density range is calibrated so that generated mazes land in ratio_min..ratio_max;
// mazes outside that band are redrawn (see sample_maze).
struct MazeRange {
  int size_min = 17, size_max = 21;
  double density_min = 0.30, density_max = 1.00;
  int wall_components_min = 4, wall_components_max = 8;
  double go_straight_min = 0.75, go_straight_max = 0.85;
  double ratio_min = 0.24, ratio_max = 0.41;  // accepted obstacle ratios
};

// Draws width, height, density, wall_components, go_straight (in that order) from `r`.
MazeParams sample_maze_params(const MazeRange& r, Rng& rng);

}  // namespace lagat::gen
