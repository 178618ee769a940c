#include "lagat/obs/comm_graph.hpp"

#include <algorithm>
#include <cstdlib>

#include "lagat/util/error.hpp"

namespace lagat {

namespace {

void add_edge(int64_t j, int64_t i, int dx, int dy, int64_t offset, CommGraph* g) {
  g->src.push_back(j + offset);
  g->dst.push_back(i + offset);
  g->features.push_back(static_cast<float>(dx));
  g->features.push_back(static_cast<float>(dy));
  g->features.push_back(static_cast<float>(std::abs(dx) + std::abs(dy)));
}

// All ordered pairs: O(n^2), cheapest for the agent counts of training data.
void all_pairs(const Grid& grid, const Config& q, int radius, int64_t offset, CommGraph* g) {
  const int n = static_cast<int>(q.size());
  const int r2 = radius * radius;
  std::vector<Cell> cells(n);
  for (int i = 0; i < n; ++i) cells[i] = grid.cell(q[i]);
  const size_t most = g->src.size() + static_cast<size_t>(n) * (n - 1);
  g->src.reserve(most);
  g->dst.reserve(most);
  g->features.reserve(most * 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int dx = cells[j].x - cells[i].x, dy = cells[j].y - cells[i].y;
      if (j != i && dx * dx + dy * dy <= r2) add_edge(j, i, dx, dy, offset, g);
    }
}

// Bucketed by cell: O(n * (2R+1)^2), for many agents. Same output order.
void by_cells(const Grid& grid, const Config& q, int radius, int64_t offset, CommGraph* g) {
  const int n = static_cast<int>(q.size());
  const int w = grid.width(), h = grid.height(), r2 = radius * radius;
  std::vector<int32_t> occupant(static_cast<size_t>(w) * h, -1);
  for (int i = 0; i < n; ++i) occupant[grid.y(q[i]) * w + grid.x(q[i])] = i;
  std::vector<int32_t> near;
  for (int i = 0; i < n; ++i) {
    const Cell c = grid.cell(q[i]);
    near.clear();
    for (int y = std::max(0, c.y - radius); y <= std::min(h - 1, c.y + radius); ++y)
      for (int x = std::max(0, c.x - radius); x <= std::min(w - 1, c.x + radius); ++x) {
        const int j = occupant[y * w + x];
        const int dx = x - c.x, dy = y - c.y;
        if (j >= 0 && j != i && dx * dx + dy * dy <= r2) near.push_back(j);
      }
    std::sort(near.begin(), near.end());
    for (int j : near) add_edge(j, i, grid.x(q[j]) - c.x, grid.y(q[j]) - c.y, offset, g);
  }
}

}  // namespace

void append_comm_graph(const Grid& grid, const Config& q, int comm_radius, int64_t node_offset,
                       CommGraph* g, CommGraphMethod method) {
  if (comm_radius < 0) throw Error("communication radius must be >= 0");
  const int64_t n = static_cast<int64_t>(q.size());
  const int64_t scan = static_cast<int64_t>(2 * comm_radius + 1) * (2 * comm_radius + 1);
  if (method == CommGraphMethod::kAllPairs || (method == CommGraphMethod::kAuto && n <= scan))
    all_pairs(grid, q, comm_radius, node_offset, g);
  else
    by_cells(grid, q, comm_radius, node_offset, g);
}

CommGraph build_comm_graph(const Grid& grid, const Config& q, int comm_radius) {
  CommGraph g;
  append_comm_graph(grid, q, comm_radius, 0, &g);
  return g;
}

}  // namespace lagat
