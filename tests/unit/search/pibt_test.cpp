#include "lagat/search/pibt.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "lagat/mapf/solution.hpp"
#include "search_cases.hpp"

namespace lagat {
namespace {

using test::grid_of;
using test::instance_of;

std::vector<int> identity(int n) {
  std::vector<int> o(n);
  std::iota(o.begin(), o.end(), 0);
  return o;
}

TEST(Pibt, StepIsCollisionFreeAndMovesTowardGoals) {
  const Instance ins = test::random_instance(12, 12, 0.05, 20, 3);
  const DistTable dist(ins);
  Pibt pibt(ins, dist, 1, true, nullptr);
  Config from = ins.starts;
  std::vector<float> prio(ins.num_agents());
  for (int i = 0; i < ins.num_agents(); ++i) prio[i] = i * 0.01f;
  for (int t = 0; t < 300 && from != ins.goals; ++t) {
    // PIBT's dynamic priorities: +1 per step away from the goal, reset at it.
    for (int i = 0; i < ins.num_agents(); ++i)
      prio[i] = from[i] != ins.goals[i] ? prio[i] + 1 : prio[i] - int(prio[i]);
    std::vector<int> order = identity(ins.num_agents());
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return prio[a] > prio[b]; });
    Config to(ins.num_agents(), kNoVertex);
    ASSERT_TRUE(pibt.step(from, to, order, {}));
    for (int i = 0; i < ins.num_agents(); ++i) {
      ASSERT_TRUE(to[i] == from[i] || ins.grid->adjacent(from[i], to[i]));
      for (int j = i + 1; j < ins.num_agents(); ++j) {
        ASSERT_NE(to[i], to[j]);
        ASSERT_FALSE(to[i] == from[j] && to[j] == from[i]);
      }
    }
    from = to;
  }
  EXPECT_EQ(from, ins.goals);  // PIBT alone reaches the goals on a sparse map
}

TEST(Pibt, HonoursConstraintsAndRejectsConflictingOnes) {
  const auto g = grid_of({"...", "...", "..."});
  const Instance ins = instance_of(g, {{0, 0}, {2, 0}}, {{2, 2}, {0, 2}});
  const DistTable dist(ins);
  Pibt pibt(ins, dist, 1, true, nullptr);
  Config to(2, kNoVertex);
  to[1] = g->vertex(2, 1);  // agent 1 must go down
  ASSERT_TRUE(pibt.step(ins.starts, to, {0, 1}, {}));
  EXPECT_EQ(to[1], g->vertex(2, 1));
  Config bad = {g->vertex(1, 0), g->vertex(1, 0)};  // both to the same vertex
  EXPECT_FALSE(pibt.step(ins.starts, bad, {0, 1}, {}));
}

// Two agents in a corridor with a pocket must pass each other: the swap
// operation lets PIBT alone do it.
TEST(Pibt, SwapSolvesCorridorWithPocket) {
  const auto g = grid_of({".......", "@@@.@@@"});
  const Instance ins = instance_of(g, {{1, 0}, {5, 0}}, {{5, 0}, {1, 0}});
  const DistTable dist(ins);
  Pibt pibt(ins, dist, 7, true, nullptr);
  Solution sol{ins.starts};
  for (int t = 0; t < 50 && sol.back() != ins.goals; ++t) {
    Config to(2, kNoVertex);
    const int first = dist.get(0, sol.back()[0]) >= dist.get(1, sol.back()[1]) ? 0 : 1;
    ASSERT_TRUE(pibt.step(sol.back(), to, {first, 1 - first}, {}));
    sol.push_back(to);
  }
  ASSERT_EQ(sol.back(), ins.goals);
  EXPECT_FALSE(find_violation(ins, sol));
}

struct StayFirst : Guidance {
  explicit StayFirst(int n) {
    scores.assign(n * kNumActions, 0.0f);
    for (int i = 0; i < n; ++i) scores[i * 5] = 1;
  }
};

TEST(Pibt, GuidanceOrdersCandidatesUnlessUnguided) {
  const auto g = grid_of({"....."});
  const Instance ins = instance_of(g, {{0, 0}}, {{4, 0}});
  const DistTable dist(ins);
  Pibt pibt(ins, dist, 1, false, nullptr);
  StayFirst stay(1);
  Config to(1, kNoVertex);
  ASSERT_TRUE(pibt.step(ins.starts, to, {0}, {&stay, nullptr}));
  EXPECT_EQ(to[0], ins.starts[0]);  // the model says stay
  std::vector<char> unguided{1};
  Config to2(1, kNoVertex);
  ASSERT_TRUE(pibt.step(ins.starts, to2, {0}, {&stay, &unguided}));
  EXPECT_EQ(to2[0], g->vertex(1, 0));  // default: toward the goal
}

}  // namespace
}  // namespace lagat
