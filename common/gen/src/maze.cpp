#include "lagat/gen/maze.hpp"

#include <cmath>

#include "lagat/util/error.hpp"

namespace lagat::gen {

namespace {

struct Step {
  int dy = 0, dx = 0;
  bool operator==(const Step& o) const { return dy == o.dy && dx == o.dx; }
};

// The working grid (border included), row-major, 1 = wall.
class WorkGrid {
 public:
  WorkGrid(int rows, int cols)
      : rows_(rows), cols_(cols), cells_(static_cast<size_t>(rows) * cols, 0) {
    for (int x = 0; x < cols; ++x) set(0, x), set(rows - 1, x);
    for (int y = 0; y < rows; ++y) set(y, 0), set(y, cols - 1);
  }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool wall(int y, int x) const { return cells_[static_cast<size_t>(y) * cols_ + x] != 0; }
  void set(int y, int x) { cells_[static_cast<size_t>(y) * cols_ + x] = 1; }

 private:
  int rows_, cols_;
  std::vector<char> cells_;
};

// One growth step from (y, x): the 2-cell moves that stay inside, in POGEMA's order
// (left, right, up, down), weighted go_straight for the last direction, 1-go_straight
// otherwise. The direction is updated even when the chosen cell is a wall.
Step choose_step(const WorkGrid& g, int y, int x, const Step& last, double go_straight, Rng& rng) {
  std::vector<Step> moves;
  if (x > 1) moves.push_back({0, -2});
  if (x < g.cols() - 2) moves.push_back({0, 2});
  if (y > 1) moves.push_back({-2, 0});
  if (y < g.rows() - 2) moves.push_back({2, 0});
  std::vector<double> weights;
  for (const Step& m : moves) weights.push_back(m == last ? go_straight : 1.0 - go_straight);
  double total = 0.0;
  for (double w : weights) total += w;
  if (total <= 0.0) weights.assign(moves.size(), 1.0);  // only the straight move, weight 0
  return moves[weighted_choice(rng, weights)];
}

}  // namespace

Grid generate_maze(const MazeParams& p, Rng& rng, const std::string& name) {
  if (p.width <= 0 || p.height <= 0) throw Error("maze: width and height must be positive");
  if (p.wall_components < 1) throw Error("maze: wall_components must be at least 1");
  if (p.go_straight < 0.0 || p.go_straight > 1.0)
    throw Error("maze: go_straight must lie in [0, 1]");
  if (p.obstacle_density < 0.0) throw Error("maze: obstacle_density must be non-negative");
  WorkGrid g((p.height / 2) * 2 + 3, (p.width / 2) * 2 + 3);
  const long long seeds = static_cast<long long>(std::floor(
      static_cast<double>(g.rows()) * g.cols() * p.obstacle_density / p.wall_components));
  for (long long s = 0; s < seeds; ++s) {
    int x = static_cast<int>(uniform_int(rng, 0, g.cols() / 2 - 1)) * 2;
    int y = static_cast<int>(uniform_int(rng, 0, g.rows() / 2 - 1)) * 2;
    g.set(y, x);
    Step last;
    for (int c = 0; c < p.wall_components; ++c) {
      last = choose_step(g, y, x, last, p.go_straight, rng);
      const int ny = y + last.dy, nx = x + last.dx;
      if (g.wall(ny, nx)) continue;
      g.set(ny, nx);
      g.set(y + last.dy / 2, x + last.dx / 2);
      y = ny, x = nx;
    }
  }
  const int h = g.rows() - 2, w = g.cols() - 2;
  std::vector<bool> free_cells(static_cast<size_t>(h) * w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) free_cells[static_cast<size_t>(y) * w + x] = !g.wall(y + 1, x + 1);
  return Grid(w, h, free_cells, name);
}

MazeParams sample_maze_params(const MazeRange& r, Rng& rng) {
  MazeParams p;
  p.width = static_cast<int>(uniform_int(rng, r.size_min, r.size_max));
  p.height = static_cast<int>(uniform_int(rng, r.size_min, r.size_max));
  p.obstacle_density = uniform_real(rng, r.density_min, r.density_max);
  p.wall_components =
      static_cast<int>(uniform_int(rng, r.wall_components_min, r.wall_components_max));
  p.go_straight = uniform_real(rng, r.go_straight_min, r.go_straight_max);
  return p;
}

}  // namespace lagat::gen
