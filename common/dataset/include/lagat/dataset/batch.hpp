#pragma once
// One training batch in plain buffers (torch-free): the model wraps them with
// torch::from_blob without copying. B configurations, N agents in all (nodes),
// E directed edges; node k of configuration b is agent k - node_offsets[b].
#include <cstdint>
#include <vector>

namespace lagat {

struct Batch {
  int64_t num_configs = 0;            // B
  int64_t num_nodes = 0;              // N = sum of the configurations' agent counts
  int64_t num_edges = 0;              // E
  std::vector<float> node_features;   // N x 4 x (2R+1) x (2R+1), ObservationBuilder layout
  std::vector<int64_t> edge_src;      // E: node index of the sender j (edge_index row 0)
  std::vector<int64_t> edge_dst;      // E: node index of the receiver i (edge_index row 1)
  std::vector<float> edge_features;   // E x 3: (x_j - x_i, y_j - y_i, |dx| + |dy|)
  std::vector<int64_t> labels;        // N: the action taken from t to t+1 (lagat::Action)
  std::vector<int64_t> node_offsets;  // B + 1: first node of each configuration
  std::vector<int64_t> samples;       // B: sample ids (Loader::sample_of gives episode, t)
};

}  // namespace lagat
