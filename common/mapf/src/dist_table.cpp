#include "lagat/mapf/dist_table.hpp"

namespace lagat {

std::vector<int> bfs_distances(const Grid& g, VertexId source) {
  std::vector<int> dist(g.num_vertices(), DistTable::kUnreachable);
  std::vector<VertexId> queue;
  queue.reserve(g.num_vertices());
  dist[source] = 0;
  queue.push_back(source);
  for (size_t head = 0; head < queue.size(); ++head) {
    const VertexId v = queue[head];
    for (VertexId u : g.neighbors(v))
      if (dist[u] == DistTable::kUnreachable) {
        dist[u] = dist[v] + 1;
        queue.push_back(u);
      }
  }
  return dist;
}

DistTable::DistTable(std::shared_ptr<const Grid> grid, Config goals)
    : grid_(std::move(grid)), goals_(std::move(goals)), rows_(new Row[goals_.size()]) {}

const std::vector<int>& DistTable::table(int i) const {
  Row& row = rows_[i];
  std::call_once(row.once, [&] { row.dist = bfs_distances(*grid_, goals_[i]); });
  return row.dist;
}

}  // namespace lagat
