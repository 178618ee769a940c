#pragma once
// Space-time occupancy of a set of conflict-free paths: who is at vertex v at
// time t, including agents resting at their goal forever after their path ends.
// The refiner keeps every enrolled path conflict-free, so each (v, t) holds at
// most one agent. Vertex-major rows (one row of times per vertex) keep the
// per-vertex scans of SIPP's safe intervals cache-friendly.
#include <climits>
#include <cstdint>
#include <vector>

#include "lagat/mapf/grid.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

class CollisionTable {
 public:
  static constexpr int kNever = INT_MAX;  // rest_from() of a vertex nobody rests at

  explicit CollisionTable(int num_vertices);

  // Adds agent's path (non-empty); the agent rests at path.back() after it ends.
  // The path must not conflict with the enrolled ones.
  void enroll(int agent, const Path& path);
  // Removes a path enrolled before with enroll(agent, path).
  void clear(int agent, const Path& path);

  // Marks (v, t) taken by nobody in particular (agent_at() == kBlocked), so that a replan
  // must avoid it; false (nothing marked) when (v, t) is taken or t is not below
  // horizon() (SIPP reads no moving agents from there on).
  // Undo with unblock() before the paths that held (v, t) are enrolled again.
  static constexpr int32_t kBlocked = INT32_MAX;
  bool block(VertexId v, int t);
  void unblock(VertexId v, int t);

  // Agent at v at time t (resting ones included), -1 when free, kBlocked at a point
  // block() marked (no agent index: nothing blocked while groups are picked).
  int agent_at(VertexId v, int t) const {
    if (t >= rest_from_[v]) return rest_agent_[v];
    return t < capacity_ ? cells_[static_cast<size_t>(v) * capacity_ + t] : -1;
  }
  bool occupied(VertexId v, int t) const { return agent_at(v, t) >= 0; }
  // Whether moving from -> to during t -> t+1 swaps with an enrolled agent.
  bool swap_conflict(VertexId from, VertexId to, int t) const {
    const int j = agent_at(to, t);
    return j >= 0 && agent_at(from, t + 1) == j;
  }
  // First time from which an agent rests at v forever (kNever if none).
  int rest_from(VertexId v) const { return rest_from_[v]; }
  // Times 0..horizon()-1 may hold moving agents; later only resting ones.
  int horizon() const { return horizon_; }
  // Occupancy row of v for t = 0..horizon()-1 (-1 = free; resting not included).
  const int32_t* row(VertexId v) const {
    return cells_.data() + static_cast<size_t>(v) * capacity_;
  }
  int num_vertices() const { return num_vertices_; }
  // Times at which some enrolled path is at v (resting after its end not included): how
  // busy a cell is over the whole plan.
  int visits(VertexId v) const { return visits_[v]; }
  // Changes whenever anything at v changes, so callers can cache per-vertex data;
  // with id(), which tells tables apart.
  uint32_t version(VertexId v) const { return version_[v]; }
  uint64_t id() const { return id_; }

 private:
  void reserve_times(int length);

  uint64_t id_;
  int num_vertices_;
  int capacity_ = 0;            // times stored per vertex row
  int horizon_ = 0;             // longest enrolled path length
  std::vector<int32_t> cells_;  // [v * capacity_ + t] -> agent or -1
  std::vector<int> rest_from_;
  std::vector<int> rest_agent_;
  std::vector<int> paths_of_length_;  // enrolled path count per path length
  std::vector<uint32_t> version_;
  std::vector<int> visits_;
};

}  // namespace lagat
