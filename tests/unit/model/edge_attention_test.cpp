// The fused CPU graph-attention kernel (edge_attention.hpp) against the layer
// written in torch ops (GraphAttentionImpl's CUDA path): the same outputs and the
// same gradients for x, the φ rows and every weight, on graphs with duplicate
// edges, self-free nodes without edges, and φ rows shared by many edges.
#include "lagat/model/edge_attention.hpp"

#include <gtest/gtest.h>
#include <torch/nn.h>

#include <random>

#include "lagat/model/magat.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

struct RandomEdges {
  torch::Tensor src, dst, codes;
};

// e edges among n nodes (nodes >= n - isolated receive and send nothing), reading
// c φ rows.
RandomEdges random_edges(int n, int e, int c, int isolated, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<int64_t> src, dst, codes;
  for (int k = 0; k < e; ++k) {
    src.push_back(static_cast<int64_t>(rng() % (n - isolated)));
    dst.push_back(static_cast<int64_t>(rng() % (n - isolated)));
    codes.push_back(static_cast<int64_t>(rng() % c));
  }
  return {torch::tensor(src), torch::tensor(dst), torch::tensor(codes)};
}

double max_relative_difference(const torch::Tensor& a, const torch::Tensor& b) {
  return ((a - b).abs().max() / b.abs().max().clamp_min(1e-6)).item<double>();
}

TEST(EdgeAttention, EqualsTheTorchLayerForwardAndBackward) {
  const int n = 60, f = 24, de = 8, c = 30;
  for (const auto& [edges, isolated] :
       std::vector<std::pair<int, int>>{{400, 5}, {40, 20}, {0, 0}}) {
    torch::manual_seed(edges);
    GraphAttention layer(f, de, 0.2f);
    init_parameters(*layer, 7 + edges);
    const RandomEdges g = random_edges(n, edges, c, isolated, 11 + edges);
    const torch::Tensor x0 = torch::randn({n, f}), table0 = torch::randn({c, de});

    auto run = [&](bool fused) {
      layer->zero_grad();
      const torch::Tensor x = x0.clone().requires_grad_(), table = table0.clone().requires_grad_();
      torch::Tensor out;
      if (fused)
        out = layer->forward(x, table, group_edges(g.src, g.dst, g.codes, n, c), torch::kFloat);
      else
        out = layer->forward(x, torch::stack({g.src, g.dst}), table.index_select(0, g.codes));
      // A loss that weighs every output differently.
      (out * torch::linspace(-1, 2, n * f).reshape({n, f})).sum().backward();
      std::vector<torch::Tensor> r = {out.detach(), x.grad(), table.grad()};
      for (const auto& p : layer->named_parameters()) r.push_back(p.value().grad().clone());
      return r;
    };
    const std::vector<torch::Tensor> fused = run(true), reference = run(false);
    ASSERT_EQ(fused.size(), reference.size());
    const char* names[] = {"output", "dx", "dtable"};
    for (size_t k = 0; k < fused.size(); ++k) {
      if (edges == 0 && k == 2) {  // no edge reads the table
        EXPECT_EQ(fused[k].abs().max().item<float>(), 0.0f);
        continue;
      }
      EXPECT_LE(max_relative_difference(fused[k], reference[k]), 1e-5)
          << edges << " edges, " << (k < 3 ? names[k] : "a weight's gradient");
    }
  }
}

TEST(EdgeAttention, GroupsEdgesByDestinationSourceAndRow) {
  const torch::Tensor src = torch::tensor({2, 0, 2, 1}), dst = torch::tensor({1, 1, 0, 2}),
                      codes = torch::tensor({3, 0, 3, 1});
  const EdgeGroups g = group_edges(src, dst, codes, 3, 4);
  EXPECT_TRUE(torch::equal(g.dst_start, torch::tensor({0, 1, 3, 4})));
  EXPECT_TRUE(torch::equal(g.pos_dst, torch::tensor({0, 1, 1, 2})));
  EXPECT_TRUE(torch::equal(g.pos_src, torch::tensor({2, 2, 0, 1})));  // stable within a node
  EXPECT_TRUE(torch::equal(g.pos_code, torch::tensor({3, 3, 0, 1})));
  EXPECT_TRUE(torch::equal(g.src_start, torch::tensor({0, 1, 2, 4})));
  EXPECT_TRUE(torch::equal(g.code_start, torch::tensor({0, 1, 2, 2, 4})));
}

TEST(EdgeAttention, RejectsInconsistentInput) {
  const torch::Tensor src = torch::tensor({0, 1}), dst = torch::tensor({1, 0});
  EXPECT_THROW(group_edges(src, torch::tensor({1, 2}), torch::tensor({0, 0}), 2, 1), Error);
  EXPECT_THROW(group_edges(src, dst, torch::tensor({0, 1}), 2, 1), Error);
  EXPECT_THROW(group_edges(src, dst, torch::tensor({0}), 2, 1), Error);
  const EdgeGroups g = group_edges(src, dst, torch::tensor({0, 0}), 2, 1);
  const torch::Tensor x = torch::randn({2, 4}), q = torch::randn({2, 3}), t = torch::randn({1, 3});
  EXPECT_NO_THROW(edge_attention(x, x, x, q, t, g, 0.2));
  EXPECT_THROW(edge_attention(x, torch::randn({3, 4}), x, q, t, g, 0.2), Error);
  EXPECT_THROW(edge_attention(x, x, x, q, torch::randn({2, 3}), g, 0.2), Error);  // C differs
  EXPECT_THROW(edge_attention(x.to(torch::kDouble), x, x, q, t, g, 0.2), Error);
}

}  // namespace
}  // namespace lagat
