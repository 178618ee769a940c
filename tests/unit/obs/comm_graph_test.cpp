#include "lagat/obs/comm_graph.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace lagat {
namespace {

std::shared_ptr<const Grid> empty_grid(int w, int h) {
  return std::make_shared<Grid>(w, h, std::vector<bool>(w * h, true));
}

// (src, dst) -> features
std::map<std::pair<int64_t, int64_t>, std::vector<float>> edges_of(const CommGraph& g) {
  std::map<std::pair<int64_t, int64_t>, std::vector<float>> m;
  for (size_t e = 0; e < g.num_edges(); ++e)
    m[{g.src[e], g.dst[e]}] = {g.features[3 * e], g.features[3 * e + 1], g.features[3 * e + 2]};
  return m;
}

TEST(CommGraph, RadiusBoundaryIsEuclideanInclusive) {
  auto g = empty_grid(30, 30);
  // agent 0 at (10,10); others at squared distances 49, 50, 41, 50, 49, 98
  const Config q = {g->vertex(10, 10), g->vertex(17, 10), g->vertex(17, 11), g->vertex(14, 15),
                    g->vertex(15, 15), g->vertex(10, 3),  g->vertex(3, 3)};
  const CommGraph cg = build_comm_graph(*g, q, 7);
  const auto e = edges_of(cg);
  EXPECT_TRUE(e.count({1, 0}));   // (7,0): exactly on the radius
  EXPECT_FALSE(e.count({2, 0}));  // (7,1): 7.07
  EXPECT_TRUE(e.count({3, 0}));   // (4,5): 6.40
  EXPECT_FALSE(e.count({4, 0}));  // (5,5): 7.07
  EXPECT_TRUE(e.count({5, 0}));   // (0,-7)
  EXPECT_FALSE(e.count({6, 0}));  // (-7,-7): inside a Chebyshev square, not the disc
  for (size_t k = 0; k < q.size(); ++k)
    EXPECT_FALSE(e.count({int64_t(k), int64_t(k)})) << "self loop";
  // features: dx = x_j - x_i, dy = y_j - y_i, |dx|+|dy|
  EXPECT_EQ(e.at({3, 0}), (std::vector<float>{4, 5, 9}));
  EXPECT_EQ(e.at({0, 3}), (std::vector<float>{-4, -5, 9}));
  EXPECT_EQ(e.at({5, 0}), (std::vector<float>{0, -7, 7}));
  // symmetric
  for (const auto& [k, f] : e) EXPECT_TRUE(e.count({k.second, k.first}));
}

TEST(CommGraph, OrderedByDestinationThenSource) {
  auto g = empty_grid(10, 10);
  const Config q = {g->vertex(0, 0), g->vertex(1, 0), g->vertex(2, 0)};
  const CommGraph cg = build_comm_graph(*g, q, 7);
  EXPECT_EQ(cg.dst, (std::vector<int64_t>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(cg.src, (std::vector<int64_t>{1, 2, 0, 2, 0, 1}));
  CommGraph two;
  append_comm_graph(*g, q, 7, 0, &two);
  append_comm_graph(*g, q, 1, 3, &two);  // radius 1: neighbours only, nodes 3..5
  EXPECT_EQ(two.num_edges(), 6u + 4u);
  EXPECT_EQ(std::vector<int64_t>(two.src.begin() + 6, two.src.end()),
            (std::vector<int64_t>{4, 3, 5, 4}));
  EXPECT_EQ(std::vector<int64_t>(two.dst.begin() + 6, two.dst.end()),
            (std::vector<int64_t>{3, 4, 4, 5}));
}

TEST(CommGraph, CellScanEqualsAllPairs) {
  std::mt19937_64 rng(3);
  auto g = empty_grid(64, 64);
  for (int n : {2, 50, 400, 1500}) {
    std::vector<VertexId> vs(g->num_vertices());
    for (int v = 0; v < g->num_vertices(); ++v) vs[v] = v;
    std::shuffle(vs.begin(), vs.end(), rng);
    const Config q(vs.begin(), vs.begin() + n);
    for (int radius : {0, 1, 7}) {
      CommGraph a, b, c;
      append_comm_graph(*g, q, radius, 5, &a, CommGraphMethod::kAllPairs);
      append_comm_graph(*g, q, radius, 5, &b, CommGraphMethod::kByCells);
      append_comm_graph(*g, q, radius, 5, &c);
      EXPECT_EQ(a.src, b.src) << n;
      EXPECT_EQ(a.dst, b.dst) << n;
      EXPECT_EQ(a.features, b.features) << n;
      EXPECT_EQ(a.src, c.src) << n;
      if (radius == 0) {
        EXPECT_EQ(a.num_edges(), 0u);
      }
    }
  }
}

}  // namespace
}  // namespace lagat
