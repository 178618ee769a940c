#include "lagat/refine/shared_incumbent.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "lagat/mapf/solution.hpp"
#include "refine_cases.hpp"

namespace lagat {
namespace {

TEST(PathsCompatible, FindsVertexSwapAndGoalConflicts) {
  EXPECT_TRUE(paths_compatible({0, 1, 2}, {5, 6, 7}));
  EXPECT_FALSE(paths_compatible({0, 1, 2}, {3, 1, 4}));     // both at 1 at t = 1
  EXPECT_FALSE(paths_compatible({0, 1}, {1, 0}));           // swap along (0, 1)
  EXPECT_FALSE(paths_compatible({2}, {0, 1, 2, 3}));        // passes a resting agent's goal
  EXPECT_FALSE(paths_compatible({0, 1, 2, 3}, {5, 4, 3}));  // rests where the other arrives later
  EXPECT_TRUE(paths_compatible({0, 1, 2, 3}, {5, 4}));
}

using Case = test::RefineCase;

Case make_case(uint64_t seed, int agents) { return test::refine_case(seed, 10, 0.1, agents, 4); }

RefinerConfig soc_config() {
  RefinerConfig cfg;
  cfg.objective = Objective::kSoc;
  cfg.max_group_size = 4;
  return cfg;
}

// Two sessions step from the same version in turn: a commit that conflicts with the
// other's is refused and undone, and the shared plan stays valid and never worse.
TEST(SharedIncumbent, RefusesConflictingCommitsAndStaysValid) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    Case c = make_case(seed, 30);
    SharedIncumbent shared(c.plan, Objective::kSoc);
    LnsSession a(c.ins, *c.dist, c.plan, soc_config()), b(c.ins, *c.dist, c.plan, soc_config());
    uint64_t seen_a = 0, seen_b = 0;
    std::mt19937_64 ra(seed), rb(seed + 100);
    int cost = shared.cost();
    for (int round = 0; round < 150; ++round) {
      shared.sync(&a, &seen_a);
      shared.sync(&b, &seen_b);
      const bool step_a = a.step(ra, {}).accepted, step_b = b.step(rb, {}).accepted;
      if (step_a) shared.commit(&a, seen_a);
      if (step_b) shared.commit(&b, seen_b);  // made on the version before a's commit
      const Solution now = shared.solution();
      const auto v = find_violation(c.ins, now);
      ASSERT_FALSE(v) << "seed " << seed << " round " << round << ": " << v->describe();
      ASSERT_EQ(sum_of_costs(now), shared.cost());
      ASSERT_LE(shared.cost(), cost);
      cost = shared.cost();
    }
    EXPECT_LT(cost, sum_of_costs(c.plan));
    EXPECT_GT(shared.commits(), 0);
    // A synced session holds the shared plan exactly.
    shared.sync(&a, &seen_a);
    EXPECT_EQ(a.solution(), shared.solution());
    EXPECT_EQ(a.cost(), shared.cost());
  }
}

TEST(SharedIncumbent, TwoThreadsRefineOnePlan) {
  Case c = make_case(9, 40);
  SharedIncumbent shared(c.plan, Objective::kSoc);
  auto worker = [&](uint64_t seed) {
    LnsSession s(c.ins, *c.dist, shared.solution(), soc_config());
    uint64_t seen = 0;
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 400; ++k) {
      shared.sync(&s, &seen);
      if (s.step(rng, {}).accepted) shared.commit(&s, seen);
    }
  };
  std::thread t1(worker, 1), t2(worker, 2);
  t1.join();
  t2.join();
  const Solution out = shared.solution();
  ASSERT_FALSE(find_violation(c.ins, out));
  EXPECT_EQ(sum_of_costs(out), shared.cost());
  EXPECT_LT(shared.cost(), sum_of_costs(c.plan));
}

}  // namespace
}  // namespace lagat
