#pragma once
// MAGAT*'s communication graph (docs/design.md §6): a directed edge j -> i for every
// ordered pair of distinct agents whose positions are within R_comm, with edge
// feature ω_ji = (dx, dy, |dx|+|dy|), dx = x_j - x_i, dy = y_j - y_i (cells;
// y grows downward), stored unnormalised as floats.
//
// Distance: Euclidean between cell coordinates, inclusive:
// dx*dx + dy*dy <= R_comm*R_comm. MAGAT (Li et al. 2021) and the GNN-MAPF work
// it builds on connect robots by their Euclidean distance against a
// communication radius, so we keep that metric (a Chebyshev square would add
// the corners, e.g. (7,7) at distance 9.9). The graph is symmetric (j->i iff i->j),
// has no self loops, and is ordered by destination i ascending, then source j
// ascending, so the output is deterministic.
//
// Edges are two int64 arrays (src = j, dst = i), the layout of a PyTorch
// Geometric / libtorch edge_index [2, E] row by row, wrapped without copying.
#include <cstdint>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat {

struct CommGraph {
  static constexpr int kEdgeFeatures = 3;
  std::vector<int64_t> src;     // E: sending agent j
  std::vector<int64_t> dst;     // E: receiving agent i
  std::vector<float> features;  // E x 3: (x_j - x_i, y_j - y_i, |dx| + |dy|)

  size_t num_edges() const { return src.size(); }
  void clear() {
    src.clear();
    dst.clear();
    features.clear();
  }
};

// How pairs are found; all give the same edges in the same order. kAuto picks all
// pairs (n per agent) for few agents and a scan of the cells around each agent
// ((2R+1)^2 per agent) for many.
enum class CommGraphMethod { kAuto, kAllPairs, kByCells };

// Appends the edges of configuration q to *g, adding `node_offset` to every agent
// index (to pack several configurations into one batch). Keeps g's capacity.
void append_comm_graph(const Grid& grid, const Config& q, int comm_radius, int64_t node_offset,
                       CommGraph* g, CommGraphMethod method = CommGraphMethod::kAuto);
CommGraph build_comm_graph(const Grid& grid, const Config& q, int comm_radius);

}  // namespace lagat
