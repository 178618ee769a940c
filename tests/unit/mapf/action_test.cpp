#include "lagat/mapf/action.hpp"

#include <gtest/gtest.h>

#include "lagat/util/error.hpp"

namespace lagat {
namespace {

TEST(Action, OrderMatchesGridNeighbours) {
  Grid g(3, 3, std::vector<bool>(9, true));
  const VertexId c = g.vertex(1, 1);
  const auto& nb = g.neighbors(c);  // up, down, left, right
  ASSERT_EQ(nb.size(), 4u);
  for (int a = 1; a < kNumActions; ++a) {
    EXPECT_EQ(apply_action(g, c, static_cast<Action>(a)), nb[a - 1]);
    EXPECT_EQ(static_cast<int>(action_between(g, c, nb[a - 1])), a);
  }
  EXPECT_EQ(apply_action(g, c, Action::kUp), g.vertex(1, 0));
  EXPECT_EQ(apply_action(g, c, Action::kDown), g.vertex(1, 2));
  EXPECT_EQ(apply_action(g, c, Action::kLeft), g.vertex(0, 1));
  EXPECT_EQ(apply_action(g, c, Action::kRight), g.vertex(2, 1));
  EXPECT_EQ(apply_action(g, g.vertex(0, 0), Action::kUp), kNoVertex);
  EXPECT_STREQ(to_string(Action::kLeft), "left");
}

TEST(Action, LabelsFromConsecutiveConfigurations) {
  // .....
  // ..@..
  // .....
  std::vector<bool> f(15, true);
  f[1 * 5 + 2] = false;
  Grid g(5, 3, f);
  const Config from = {g.vertex(0, 0), g.vertex(1, 1), g.vertex(4, 2), g.vertex(3, 1),
                       g.vertex(2, 2)};
  const Config to = {g.vertex(0, 0), g.vertex(1, 0), g.vertex(3, 2), g.vertex(4, 1),
                     g.vertex(2, 2)};
  std::vector<int64_t> labels(5);
  action_labels(g, from, to, labels.data());
  EXPECT_EQ(labels, (std::vector<int64_t>{0, 1, 3, 4, 0}));
  const Config down = {g.vertex(0, 1), g.vertex(1, 2), g.vertex(4, 2), g.vertex(3, 1),
                       g.vertex(2, 2)};
  action_labels(g, from, down, labels.data());
  EXPECT_EQ(labels, (std::vector<int64_t>{2, 2, 0, 0, 0}));
  const Config jump = {g.vertex(2, 0), g.vertex(1, 1), g.vertex(4, 2), g.vertex(3, 1),
                       g.vertex(2, 2)};
  EXPECT_THROW(action_labels(g, from, jump, labels.data()), Error);
  EXPECT_THROW(action_labels(g, from, Config{g.vertex(0, 0)}, labels.data()), Error);
}

}  // namespace
}  // namespace lagat
