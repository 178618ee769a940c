#include "lagat/mapf/dist_table.hpp"

#include <thread>

#include "test_util.hpp"

namespace lagat {
namespace {

std::shared_ptr<const Grid> grid_of(const std::string& body, int w, int h) {
  return std::make_shared<const Grid>(parse_movingai_map("type octile\nheight " +
                                                             std::to_string(h) + "\nwidth " +
                                                             std::to_string(w) + "\nmap\n" + body,
                                                         "t.map"));
}

TEST(DistTable, BfsAroundWalls) {
  // S at (0,0) must go around the wall to reach (2,0): 0,0 -> 0,1 -> 0,2 -> 1,2 -> 2,2 -> 2,1 ->
  // 2,0
  auto g = grid_of(".@.\n.@.\n...\n", 3, 3);
  DistTable d(g, {g->vertex(2, 0)});
  EXPECT_EQ(d.get(0, g->vertex(2, 0)), 0);
  EXPECT_EQ(d.get(0, g->vertex(2, 2)), 2);
  EXPECT_EQ(d.get(0, g->vertex(0, 0)), 6);
}

TEST(DistTable, UnreachableIsMarked) {
  auto g = grid_of(".@.\n", 3, 1);
  DistTable d(g, {g->vertex(0, 0)});
  EXPECT_EQ(d.get(0, g->vertex(2, 0)), DistTable::kUnreachable);
}

TEST(DistTable, ConcurrentQueriesAgree) {
  std::string body;
  for (int y = 0; y < 40; ++y) body += std::string(40, '.') + "\n";
  auto g = grid_of(body, 40, 40);
  Config goals;
  for (int i = 0; i < 64; ++i) goals.push_back(g->vertex(i % 40, (i * 7) % 40));
  DistTable shared(g, goals);
  std::vector<std::thread> threads;
  std::vector<long long> sums(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 64; ++i)
        for (VertexId v = 0; v < g->num_vertices(); v += 13) sums[t] += shared.get(i, v);
    });
  for (auto& th : threads) th.join();
  long long expected = 0;
  for (int i = 0; i < 64; ++i)
    for (VertexId v = 0; v < g->num_vertices(); v += 13)
      expected += g->manhattan(v, goals[i]);  // open grid
  for (long long s : sums) EXPECT_EQ(s, expected);
}

}  // namespace
}  // namespace lagat
