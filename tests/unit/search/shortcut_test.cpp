#include "lagat/search/shortcut.hpp"

#include <gtest/gtest.h>

#include "lagat/mapf/solution.hpp"
#include "search_cases.hpp"

namespace lagat {
namespace {

TEST(Shortcut, DropsDetoursAndKeepsValidity) {
  const auto g = test::grid_of({"....", "...."});
  const Instance ins = test::instance_of(g, {{0, 0}, {3, 1}}, {{1, 0}, {3, 0}});
  // Agent 0 wanders right and back before stepping to its goal; agent 1 waits.
  const auto v = [&](int x, int y) { return g->vertex(x, y); };
  const Solution wandering = {{v(0, 0), v(3, 1)},
                              {v(0, 1), v(3, 1)},
                              {v(0, 0), v(3, 1)},
                              {v(1, 0), v(3, 1)},
                              {v(1, 0), v(3, 0)}};
  ASSERT_FALSE(find_violation(ins, wandering));
  const Solution s = shortcut(*g, wandering, 8);
  EXPECT_FALSE(find_violation(ins, s));
  EXPECT_LT(s.size(), wandering.size());
  EXPECT_LE(sum_of_loss(s), sum_of_loss(wandering));
}

TEST(Shortcut, NeverCreatesSwapsOrJumps) {
  const auto g = test::grid_of({"..."});
  std::vector<int> occ;
  const auto v = [&](int x) { return g->vertex(x, 0); };
  EXPECT_FALSE(is_one_step(*g, {v(0), v(1)}, {v(1), v(0)}, &occ));  // swap
  EXPECT_FALSE(is_one_step(*g, {v(0)}, {v(2)}, &occ));              // jump
  EXPECT_TRUE(is_one_step(*g, {v(0), v(1)}, {v(1), v(2)}, &occ));   // follow
}

}  // namespace
}  // namespace lagat
