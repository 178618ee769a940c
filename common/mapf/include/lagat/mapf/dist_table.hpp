#pragma once
// Cost-to-go per agent: BFS from the agent's goal over the grid, computed on
// the first query for that agent. Safe to query from several threads: each
// agent's table is built once (std::call_once) and read lock-free afterwards.
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "lagat/mapf/instance.hpp"

namespace lagat {

class DistTable {
 public:
  static constexpr int kUnreachable = 1 << 29;

  DistTable(std::shared_ptr<const Grid> grid, Config goals);
  explicit DistTable(const Instance& ins) : DistTable(ins.grid, ins.goals) {}

  // Shortest-path length from v to agent i's goal (kUnreachable if none).
  int get(int i, VertexId v) const { return table(i)[v]; }
  // The whole row for agent i (indexed by vertex id).
  const std::vector<int>& table(int i) const;
  int num_agents() const { return static_cast<int>(goals_.size()); }
  const Grid& grid() const { return *grid_; }
  const Config& goals() const { return goals_; }

 private:
  struct Row {
    std::once_flag once;
    std::vector<int> dist;
  };
  std::shared_ptr<const Grid> grid_;
  Config goals_;
  std::unique_ptr<Row[]> rows_;
};

// BFS distances from `source` to every vertex (kUnreachable where none).
std::vector<int> bfs_distances(const Grid& g, VertexId source);

}  // namespace lagat
