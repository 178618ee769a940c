#pragma once
// MAGAT*'s per-agent observation (docs/design.md §6), shared by train, DAgger and solve.
//
// For agent i at configuration Q, a float tensor [4][2R+1][2R+1] centred on
// Q[i]; row index dy+R for row offset dy = -R..R (y grows downward), column
// index dx+R for column offset dx = -R..R. All agents of Q are written
// back to back: out[((i * 4 + c) * S + (dy + R)) * S + (dx + R)], S = 2R+1.
//   c=0 obstacles: 1 where the cell is blocked or outside the map.
//   c=1 other agents: 1 where another agent j != i stands.
//   c=2 goal direction: a single 1 at the goal cell when max(|gx-x|,|gy-y|) <= R,
//       else at the FOV border cell along the ray to the goal: with m =
//       max(|gx-x|,|gy-y|), (round(R*(gx-x)/m), round(R*(gy-y)/m)), rounding
//       halves away from zero (integer arithmetic, so exact and portable).
//   c=3 cost-to-go: (dist(v,g_i) - dist(Q[i],g_i)) / (2R) for free cells v
//       (from the agent's DistTable row; not clipped), 0 on blocked/outside
//       cells and on free cells from which g_i is unreachable.
#include <memory>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/obs/obs_spec.hpp"

namespace lagat {

// Per-thread scratch for ObservationBuilder: the agents' positions on a padded
// grid. Reused across calls (no allocation per agent or per configuration once
// it has grown to the largest map seen).
struct ObsWorkspace {
  std::vector<int32_t> occupant;  // padded cell -> agent index, -1 when empty
};

class ObservationBuilder {
 public:
  explicit ObservationBuilder(std::shared_ptr<const Grid> grid, ObsSpec spec = {});

  const ObsSpec& spec() const { return spec_; }
  const Grid& grid() const { return *grid_; }

  // Observations of all agents of q, q.size() * spec().floats_per_agent() floats
  // at `out`. dist must hold the goals of the same agents (DistTable rows are
  // computed on first use, thread-safely). ws: this thread's scratch.
  void build(const Config& q, const DistTable& dist, float* out, ObsWorkspace* ws) const;
  // Convenience: resizes *out and uses a temporary workspace.
  void build(const Config& q, const DistTable& dist, std::vector<float>* out) const;

  // The FOV cell (dx, dy), each in -R..R, that marks `goal` for an agent at `at`.
  Cell goal_marker(Cell at, Cell goal) const;

 private:
  int padded_index(int x, int y) const {
    return (y + spec_.fov_radius) * padded_width_ + x + spec_.fov_radius;
  }
  void build_agent(int i, const Config& q, const DistTable& dist, const int32_t* occupant,
                   float* out) const;

  std::shared_ptr<const Grid> grid_;
  ObsSpec spec_;
  int padded_width_ = 0, padded_height_ = 0;
  std::vector<VertexId> padded_vertex_;  // padded cell -> vertex id or kNoVertex
  std::vector<float> padded_obstacle_;   // padded cell -> channel 0 value
};

}  // namespace lagat
