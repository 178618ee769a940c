#include "lagat/refine/refiner.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/refine/prioritized.hpp"
#include "lagat/util/error.hpp"
#include "refine_cases.hpp"

namespace lagat {
namespace {

struct Problem {
  Instance ins;
  std::unique_ptr<DistTable> dist;
  Solution initial;  // valid, deliberately wasteful
};

// A random instance with a prioritized-planning solution made worse by
// waiting `wait` steps at the start; nullopt-like (empty initial) when PP failed.
Problem random_problem(std::mt19937_64& rng, int size, double obstacles, int agents, int wait) {
  Problem p;
  p.ins = test::random_instance(test::random_grid(size, size, obstacles, rng), agents, rng);
  p.dist = std::make_unique<DistTable>(p.ins);
  const Solution pp = plan_prioritized(p.ins, *p.dist, rng, 5);
  if (!pp.empty()) p.initial = test::delayed(pp, wait);
  return p;
}

TEST(RefineOnce, NeverInvalidNorWorse) {
  std::mt19937_64 rng(11);
  int instances = 0, improved = 0;
  for (int round = 0; round < 120; ++round) {
    Problem p = random_problem(rng, 8, 0.2, 4 + round % 12, round % 3);
    if (p.initial.empty()) continue;
    ++instances;
    ASSERT_FALSE(find_violation(p.ins, p.initial));
    RefinerConfig cfg;
    cfg.max_group_size = 1 + round % 6;
    cfg.neighborhood = static_cast<Neighborhood>(round % 4);
    Solution sol = p.initial;
    for (int step = 0; step < 15; ++step) {
      const Solution next = refine_once(p.ins, *p.dist, sol, rng, Deadline(), cfg);
      const auto v = find_violation(p.ins, next);
      ASSERT_FALSE(v) << "round " << round << " step " << step << ": " << v->describe();
      ASSERT_LE(sum_of_loss(next), sum_of_loss(sol)) << "round " << round << " step " << step;
      sol = next;
    }
    if (sum_of_loss(sol) < sum_of_loss(p.initial)) ++improved;
  }
  EXPECT_GT(instances, 60);
  EXPECT_GT(improved, instances / 2);
}

TEST(RefineOnce, ReturnsTheInputWhenTheDeadlineHasPassed) {
  std::mt19937_64 rng(3);
  Problem p = random_problem(rng, 8, 0.1, 8, 2);
  ASSERT_FALSE(p.initial.empty());
  EXPECT_EQ(refine_once(p.ins, *p.dist, p.initial, rng, Deadline(0), RefinerConfig{}), p.initial);
}

TEST(RefineOnce, HandlesAgentsAlreadyAtTheirGoals) {
  auto grid = test::grid_of({"...", "..."});
  const Instance ins = test::instance_of(grid, {{0, 0}, {2, 1}}, {{0, 0}, {2, 1}});
  const DistTable dist(ins);
  const Solution idle = test::delayed(Solution{ins.starts}, 3);  // 4 configurations, loss 0
  std::mt19937_64 rng(1);
  const Solution out = refine_once(ins, dist, idle, rng, Deadline(), RefinerConfig{});
  EXPECT_FALSE(find_violation(ins, out));
  EXPECT_EQ(sum_of_loss(out), 0);
}

TEST(RefineUntil, RemovesNeedlessWaitsDeterministically) {
  std::mt19937_64 rng(5);
  Problem p = random_problem(rng, 12, 0.15, 30, 4);
  ASSERT_FALSE(p.initial.empty());
  RefinerConfig cfg;
  cfg.max_group_size = 8;
  const Solution a = refine_until(p.ins, *p.dist, p.initial, Deadline(), cfg, 42, 300);
  const Solution b = refine_until(p.ins, *p.dist, p.initial, Deadline(), cfg, 42, 300);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(find_violation(p.ins, a));
  const int lb = sum_of_costs_lower_bound(p.ins, *p.dist);
  EXPECT_LT(sum_of_loss(a), sum_of_loss(p.initial));
  // 4 * 30 = 120 steps of pure waiting were added; most must be gone.
  EXPECT_LT(sum_of_loss(a) - lb, sum_of_loss(p.initial) - lb - 80);
  const Solution c = refine_until(p.ins, *p.dist, p.initial, Deadline(), cfg, 43, 300);
  EXPECT_FALSE(find_violation(p.ins, c));
}

TEST(LnsSession, StepsKeepTheLossConsistentWithTheSolution) {
  std::mt19937_64 rng(9);
  Problem p = random_problem(rng, 10, 0.1, 16, 2);
  ASSERT_FALSE(p.initial.empty());
  LnsSession session(p.ins, *p.dist, p.initial, RefinerConfig{});
  EXPECT_EQ(session.cost(), sum_of_loss(p.initial));
  for (int k = 0; k < 200; ++k) {
    const LnsStepResult r = session.step(rng, {});
    ASSERT_LE(r.cost_after, r.cost_before);
    ASSERT_EQ(session.cost(), r.cost_after);
  }
  const Solution sol = session.solution();
  EXPECT_FALSE(find_violation(p.ins, sol));
  EXPECT_EQ(sum_of_loss(sol), session.cost());
  session.reset(p.initial);
  EXPECT_EQ(session.cost(), sum_of_loss(p.initial));
  EXPECT_EQ(session.solution(), to_solution(to_paths(p.initial)));
}

// With the SoC objective the session's cost is the solution's sum of costs, and
// no step raises it (its sum_of_loss may rise).
TEST(LnsSession, SocObjectiveNeverRaisesTheSumOfCosts) {
  std::mt19937_64 rng(13);
  int improved = 0;
  for (int round = 0; round < 10; ++round) {
    Problem p = random_problem(rng, 10, 0.15, 20, 2);
    if (p.initial.empty()) continue;
    RefinerConfig cfg;
    cfg.objective = Objective::kSoc;
    cfg.neighborhood = static_cast<Neighborhood>(round % 4);
    LnsSession session(p.ins, *p.dist, p.initial, cfg);
    EXPECT_EQ(session.cost(), sum_of_costs(p.initial));
    for (int k = 0; k < 100; ++k) {
      const LnsStepResult r = session.step(rng, {});
      ASSERT_LE(r.cost_after, r.cost_before) << "round " << round;
      ASSERT_EQ(session.cost(), r.cost_after);
    }
    const Solution sol = session.solution();
    const auto v = find_violation(p.ins, sol);
    ASSERT_FALSE(v) << v->describe();
    EXPECT_EQ(sum_of_costs(sol), session.cost());
    if (session.cost() < sum_of_costs(p.initial)) ++improved;
  }
  EXPECT_GE(improved, 5);
}

TEST(LnsSession, SippNodeBudgetBoundsEachReplan) {
  std::mt19937_64 rng(21);
  Problem p = random_problem(rng, 10, 0.1, 16, 3);
  ASSERT_FALSE(p.initial.empty());
  RefinerConfig starved;
  starved.sipp_max_nodes = 1;  // no search gets past its start label
  LnsSession a(p.ins, *p.dist, p.initial, starved);
  for (int k = 0; k < 50; ++k) EXPECT_FALSE(a.step(rng, {}).accepted);
  EXPECT_EQ(a.cost(), sum_of_loss(p.initial));
  LnsSession b(p.ins, *p.dist, p.initial, RefinerConfig{});  // default budget
  for (int k = 0; k < 50; ++k) b.step(rng, {});
  EXPECT_LT(b.cost(), sum_of_loss(p.initial));
}

TEST(IterativeRefiner, ImprovesABadSolutionAndStopsAtTheDeadline) {
  std::mt19937_64 rng(21);
  Problem p = random_problem(rng, 16, 0.15, 60, 5);
  ASSERT_FALSE(p.initial.empty());
  RefinerConfig cfg;
  cfg.num_refiners = 2;
  IterativeRefiner refiner(p.ins, *p.dist, cfg, 1);
  EXPECT_EQ(refiner.best_cost(), INT_MAX);
  EXPECT_TRUE(refiner.best().empty());
  EXPECT_THROW(refiner.start(Deadline(1000)), Error);  // nothing offered yet
  refiner.offer(p.initial);
  EXPECT_EQ(refiner.best_cost(), sum_of_loss(p.initial));
  const Deadline deadline(300);
  refiner.start(deadline);
  EXPECT_THROW(refiner.start(deadline), Error);
  // The threads end by themselves once the deadline passes.
  for (int k = 0; k < 2000 && refiner.running(); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(refiner.running());
  EXPECT_TRUE(deadline.expired());
  const long long iterations = refiner.iterations();
  EXPECT_GT(iterations, 0);
  const Solution best = refiner.best();
  EXPECT_FALSE(find_violation(p.ins, best));
  EXPECT_EQ(sum_of_loss(best), refiner.best_cost());
  EXPECT_LT(refiner.best_cost(), sum_of_loss(p.initial));
  refiner.stop();
  refiner.stop();  // idempotent
  EXPECT_EQ(refiner.iterations(), iterations);
}

TEST(IterativeRefiner, KeepsTheBestOfferAndRejectsInvalidOnes) {
  std::mt19937_64 rng(4);
  Problem p = random_problem(rng, 10, 0.1, 12, 3);
  ASSERT_FALSE(p.initial.empty());
  IterativeRefiner refiner(p.ins, *p.dist, RefinerConfig{}, 7);
  refiner.offer(p.initial);
  const Solution worse = test::delayed(p.initial, 2);
  refiner.offer(worse);
  EXPECT_EQ(refiner.best(), p.initial);
  Solution broken = p.initial;  // everybody jumps to its goal at t = 1: cheap but invalid
  for (size_t t = 1; t < broken.size(); ++t) broken[t] = broken.back();
  ASSERT_LT(sum_of_loss(broken), sum_of_loss(p.initial));
  EXPECT_THROW(refiner.offer(broken), Error);
  EXPECT_EQ(refiner.best(), p.initial);
  const Solution better =
      refine_until(p.ins, *p.dist, p.initial, Deadline(), RefinerConfig{}, 1, 100);
  ASSERT_LT(sum_of_loss(better), sum_of_loss(p.initial));
  refiner.offer(better);
  EXPECT_EQ(refiner.best(), better);
}

TEST(IterativeRefiner, StopJoinsBeforeTheDeadline) {
  std::mt19937_64 rng(8);
  Problem p = random_problem(rng, 16, 0.15, 60, 5);
  ASSERT_FALSE(p.initial.empty());
  RefinerConfig cfg;
  cfg.num_refiners = 3;
  IterativeRefiner refiner(p.ins, *p.dist, cfg, 2);
  refiner.offer(p.initial);
  refiner.start(Deadline(60'000));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  refiner.stop();
  EXPECT_FALSE(refiner.running());
  EXPECT_FALSE(find_violation(p.ins, refiner.best()));
  // Restartable after a stop.
  refiner.start(Deadline(20));
  refiner.stop();
  EXPECT_FALSE(find_violation(p.ins, refiner.best()));
}

}  // namespace
}  // namespace lagat
