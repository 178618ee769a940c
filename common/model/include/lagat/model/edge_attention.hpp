#pragma once
// The edge half of a MAGAT* graph-attention layer as one fused, differentiable
// CPU operation (docs/model.md "Training speed"). Written with torch ops, the
// layer forms [E, F] gathers (x_i, Θ_n x_j and W_n x_j for every edge) and
// their gradients: in a dense batch E is 10-30x N, and those tensors, not the
// arithmetic, took most of a training step. Here each edge is a loop iteration
// over rows of the [N, F] inputs and nothing per edge is stored but α and s.
//
// For every destination i over its incoming edges e = (j -> i):
//   s_e = x_i · K_j + q_i · T[c_e],  α = softmax over e of LeakyReLU(s_e),
//   node_part_i = Σ_e α_e V_j,        edge_part_i = Σ_e α_e T[c_e]
// with K = Θ_n x, V = W_n x, q = Θ_eᵀ x and T[c_e] = w_ji, edge e's φ row (a
// row of the φ table, or one row per edge). Both parts are 0 without edges.
#include <torch/types.h>

#include <utility>

namespace lagat {

// The edges of a batch in destination order (position p = 0..E-1), with the
// source and φ row of each, and the positions grouped by source and by φ row
// for the backward pass (counting sorts, once per batch, shared by the layers).
struct EdgeGroups {
  torch::Tensor dst_start;  // int64 [N+1]: i's in-edges are positions dst_start[i]..dst_start[i+1]
  torch::Tensor pos_src, pos_dst, pos_code;  // int64 [E]: source j, destination i, φ row c
  torch::Tensor src_start, by_src;           // [N+1], [E]: j's out-edges by_src[src_start[j]..]
  torch::Tensor code_start, by_code;         // [C+1], [E]: the edges reading row c
};
// src, dst, codes: int64 [E]; lagat::Error when an index is out of range.
EdgeGroups group_edges(const torch::Tensor& src, const torch::Tensor& dst,
                       const torch::Tensor& codes, int64_t num_nodes, int64_t num_codes);

// {node_part [N, F], edge_part [N, De]}, differentiable in x, K, V, q and T.
// x, K, V: float [N, F]; q: float [N, De]; T: float [C, De]; all on the CPU.
// lagat::Error on inconsistent shapes.
std::pair<torch::Tensor, torch::Tensor> edge_attention(
    const torch::Tensor& x, const torch::Tensor& K, const torch::Tensor& V, const torch::Tensor& q,
    const torch::Tensor& T, const EdgeGroups& groups, double leaky_relu_slope);

}  // namespace lagat
