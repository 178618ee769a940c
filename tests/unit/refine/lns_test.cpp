#include "lagat/refine/lns.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/prioritized.hpp"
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

TEST(LnsSession, StepsAreNeverInvalidNorWorse) {
  std::mt19937_64 rng(11);
  int instances = 0, improved = 0;
  for (int round = 0; round < 120; ++round) {
    Problem p = random_problem(rng, 8, 0.2, 4 + round % 12, round % 3);
    if (p.initial.empty()) continue;
    ++instances;
    ASSERT_FALSE(find_violation(p.ins, p.initial));
    RefinerConfig cfg;
    cfg.max_group_size = 1 + round % 6;
    cfg.neighborhood = static_cast<Neighborhood>(round % 5);
    cfg.group_size_rule = round % 2 ? GroupSizeRule::kBandit : GroupSizeRule::kUniform;
    cfg.seed_rule = static_cast<SeedRule>(round % 4 == 2 ? 3 : round % 3 ? 1 : 0);
    cfg.min_group_size = round % 4 == 3 ? cfg.max_group_size : 1;
    cfg.walk_rule = round % 5 == 4 ? WalkRule::kSeed : WalkRule::kMembers;
    LnsSession session(p.ins, *p.dist, p.initial, cfg);
    int loss = sum_of_loss(p.initial);
    for (int step = 0; step < 15; ++step) {
      session.step(rng, {});
      const Solution next = session.solution();
      const auto v = find_violation(p.ins, next);
      ASSERT_FALSE(v) << "round " << round << " step " << step << ": " << v->describe();
      ASSERT_LE(sum_of_loss(next), loss) << "round " << round << " step " << step;
      loss = sum_of_loss(next);
    }
    if (loss < sum_of_loss(p.initial)) ++improved;
  }
  EXPECT_GT(instances, 60);
  EXPECT_GT(improved, instances / 2);
}

// Annealing's acceptance: plans stay valid, a step is worse by at most its slack
// (some steps are worse at a high temperature), the session's cost is the plan's,
// and the same seed gives the same sequence.
TEST(LnsSession, AnnealingKeepsPlansValidAndIsDeterministic) {
  std::mt19937_64 gen(21);
  int instances = 0, worse_steps = 0;
  for (int round = 0; round < 40; ++round) {
    Problem p = random_problem(gen, 9, 0.15, 6 + round % 8, 1);
    if (p.initial.empty()) continue;
    ++instances;
    RefinerConfig cfg;
    cfg.objective = Objective::kSoc;
    std::vector<int> costs[2];
    for (int run = 0; run < 2; ++run) {
      LnsSession session(p.ins, *p.dist, p.initial, cfg);
      session.set_temperature(3.0);
      std::mt19937_64 rng(100 + round);
      for (int step = 0; step < 30; ++step) {
        const int before = session.cost();
        session.step(rng, {});
        const Solution next = session.solution();
        const auto v = find_violation(p.ins, next);
        ASSERT_FALSE(v) << "round " << round << " step " << step << ": " << v->describe();
        ASSERT_EQ(session.cost(), sum_of_costs(next));
        if (run == 0 && session.cost() > before) ++worse_steps;
        costs[run].push_back(session.cost());
      }
    }
    EXPECT_EQ(costs[0], costs[1]) << "round " << round;
  }
  EXPECT_GT(instances, 20);
  EXPECT_GT(worse_steps, 0);
}

// Several replan orders per step: plans stay valid and never worse, the same seed
// gives the same sequence, and over the same steps the cost ends no higher than
// with one order on most instances.
TEST(LnsSession, SeveralOrdersPerStepAreValidNeverWorseAndDeterministic) {
  std::mt19937_64 gen(33);
  int instances = 0, not_worse = 0;
  for (int round = 0; round < 40; ++round) {
    Problem p = random_problem(gen, 9, 0.15, 8 + round % 8, 2);
    if (p.initial.empty()) continue;
    ++instances;
    int final_cost[2] = {0, 0};
    for (int orders : {1, 3}) {
      RefinerConfig cfg;
      cfg.objective = Objective::kSoc;
      cfg.replan_orders = orders;
      std::vector<int> costs[2];
      for (int run = 0; run < 2; ++run) {
        LnsSession session(p.ins, *p.dist, p.initial, cfg);
        std::mt19937_64 rng(200 + round);
        for (int step = 0; step < 20; ++step) {
          const int before = session.cost();
          session.step(rng, {});
          const Solution next = session.solution();
          const auto v = find_violation(p.ins, next);
          ASSERT_FALSE(v) << "round " << round << " step " << step << ": " << v->describe();
          ASSERT_LE(session.cost(), before);
          ASSERT_EQ(session.cost(), sum_of_costs(next));
          costs[run].push_back(session.cost());
        }
      }
      EXPECT_EQ(costs[0], costs[1]) << "round " << round << " orders " << orders;
      final_cost[orders == 3] = costs[0].back();
    }
    if (final_cost[1] <= final_cost[0]) ++not_worse;
  }
  EXPECT_GT(instances, 20);
  EXPECT_GT(not_worse, instances / 2);
}

// Steps that first block a point of a member's old path: plans stay valid and never
// worse, nothing stays blocked, the same seed gives the same sequence, and every
// accepted step with a blocked point changes the plan (an unchanged replan cannot
// come back).
TEST(LnsSession, PerturbedStepsAreValidNeverWorseAndDeterministic) {
  std::mt19937_64 gen(41);
  int instances = 0, perturbed = 0, lowered = 0;
  for (int round = 0; round < 30; ++round) {
    Problem p = random_problem(gen, 9, 0.15, 8 + round % 8, 2);
    if (p.initial.empty()) continue;
    ++instances;
    RefinerConfig cfg;
    cfg.objective = Objective::kSoc;
    cfg.perturb_share = 1;
    std::vector<int> costs[2];
    for (int run = 0; run < 2; ++run) {
      LnsSession session(p.ins, *p.dist, p.initial, cfg);
      std::mt19937_64 rng(300 + round);
      for (int step = 0; step < 30; ++step) {
        const int before = session.cost();
        const Solution old_plan = session.solution();
        const LnsStepResult r = session.step(rng, {});
        const Solution next = session.solution();
        const auto v = find_violation(p.ins, next);
        ASSERT_FALSE(v) << "round " << round << " step " << step << ": " << v->describe();
        ASSERT_LE(session.cost(), before);
        ASSERT_EQ(session.cost(), sum_of_costs(next));
        if (run == 0 && r.accepted && r.perturbed) {
          ++perturbed;
          EXPECT_NE(next, old_plan) << "round " << round << " step " << step;
        }
        if (run == 0 && session.cost() < before) ++lowered;
        costs[run].push_back(session.cost());
      }
      const CollisionTable& ct = session.collision_table();
      for (int vtx = 0; vtx < ct.num_vertices(); ++vtx)
        for (int t = 0; t < ct.horizon(); ++t)
          ASSERT_NE(ct.agent_at(vtx, t), CollisionTable::kBlocked);
    }
    EXPECT_EQ(costs[0], costs[1]) << "round " << round;
  }
  EXPECT_GT(instances, 15);
  EXPECT_GT(perturbed, 0);
  EXPECT_GT(lowered, 0);
}

// Steps `gated` (a session with a rule that acts after a stall) beside `plain` (the same
// without it) from the same random state: until `after` of gated's steps in a row lowered
// nothing both must take exactly the same steps (no random draw spent on the rule).
// check(result, stalled) sees each of gated's steps; *stall_came says whether a stall came.
// Fatal failures end it (the caller checks HasFatalFailure()).
template <class Check>
void step_beside_until_stall(const Problem& p, const RefinerConfig& plain_cfg,
                             const RefinerConfig& gated_cfg, int after, std::uint64_t seed,
                             bool* stall_came, Check check) {
  LnsSession a(p.ins, *p.dist, p.initial, plain_cfg), b(p.ins, *p.dist, p.initial, gated_cfg);
  std::mt19937_64 rng_a(seed), rng_b(seed);
  int since_gain = 0;
  bool diverged = false;
  for (int step = 0; step < 40; ++step) {
    const bool stalled = since_gain >= after;
    const int before = b.cost();
    check(b.step(rng_b, {}), stalled);
    diverged = diverged || stalled;
    if (!diverged) {
      a.step(rng_a, {});
      ASSERT_EQ(a.solution(), b.solution()) << "step " << step;
    }
    ASSERT_FALSE(find_violation(p.ins, b.solution())) << "step " << step;
    since_gain = b.cost() < before ? 0 : since_gain + 1;
  }
  *stall_came = diverged;
}

// Perturbation after a stall: a session perturbs only once perturb_after of its steps
// in a row lowered nothing, and until then it takes exactly the steps of a session that
// never perturbs.
TEST(LnsSession, PerturbsOnlyAfterAStall) {
  std::mt19937_64 gen(43);
  const int after = 4;
  int instances = 0, perturbed = 0, stalls = 0;
  for (int round = 0; round < 30; ++round) {
    Problem p = random_problem(gen, 9, 0.15, 8 + round % 8, 2);
    if (p.initial.empty()) continue;
    ++instances;
    RefinerConfig plain;
    plain.objective = Objective::kSoc;
    RefinerConfig gated = plain;
    gated.perturb_share = 1;
    gated.perturb_after = after;
    SCOPED_TRACE("round " + std::to_string(round));
    bool stall_came = false;
    step_beside_until_stall(p, plain, gated, after, 500 + round, &stall_came,
                            [&](const LnsStepResult& r, bool stalled) {
                              EXPECT_TRUE(stalled || !r.perturbed);
                              if (r.perturbed) ++perturbed;
                            });
    if (HasFatalFailure()) return;
    stalls += stall_came;
  }
  EXPECT_GT(instances, 15);
  EXPECT_GT(stalls, 0);
  EXPECT_GT(perturbed, 0);
}

// Larger groups after a stall: until stall_steps of its steps in a row lowered nothing a
// session takes exactly the steps of one without the rule; from then on, until a step
// lowers the cost, its groups have max_group_size..stall_group_size agents.
TEST(LnsSession, WidensGroupsOnlyAfterAStall) {
  std::mt19937_64 gen(47);
  const int after = 3, narrow = 2, wide = 6;
  int instances = 0, widened = 0;
  for (int round = 0; round < 30; ++round) {
    Problem p = random_problem(gen, 9, 0.15, 8 + round % 8, 2);
    if (p.initial.empty()) continue;
    ++instances;
    RefinerConfig plain;
    plain.objective = Objective::kSoc;
    plain.max_group_size = narrow;
    RefinerConfig staged = plain;
    staged.stall_group_size = wide;
    staged.stall_steps = after;
    SCOPED_TRACE("round " + std::to_string(round));
    bool stall_came = false;
    step_beside_until_stall(p, plain, staged, after, 700 + round, &stall_came,
                            [&](const LnsStepResult& r, bool stalled) {
                              if (!stalled) {
                                EXPECT_LE(r.group_size, narrow);
                                return;
                              }
                              EXPECT_GE(r.group_size, narrow);
                              EXPECT_LE(r.group_size, wide);
                              if (r.group_size > narrow) ++widened;
                            });
    if (HasFatalFailure()) return;
  }
  EXPECT_GT(instances, 15);
  EXPECT_GT(widened, 0);
}

TEST(LnsSession, AStepAfterTheDeadlineChangesNothing) {
  std::mt19937_64 rng(3);
  Problem p = random_problem(rng, 8, 0.1, 8, 2);
  ASSERT_FALSE(p.initial.empty());
  LnsSession session(p.ins, *p.dist, p.initial, RefinerConfig{});
  const Deadline passed(0);
  EXPECT_FALSE(session.step(rng, StopCondition{&passed, nullptr}).accepted);
  EXPECT_EQ(session.solution(), to_solution(to_paths(p.initial)));
}

TEST(LnsSession, HandlesAgentsAlreadyAtTheirGoals) {
  auto grid = test::grid_of({"...", "..."});
  const Instance ins = test::instance_of(grid, {{0, 0}, {2, 1}}, {{0, 0}, {2, 1}});
  const DistTable dist(ins);
  const Solution idle = test::delayed(Solution{ins.starts}, 3);  // 4 configurations, loss 0
  std::mt19937_64 rng(1);
  LnsSession session(ins, dist, idle, RefinerConfig{});
  session.step(rng, {});
  EXPECT_FALSE(find_violation(ins, session.solution()));
  EXPECT_EQ(session.cost(), 0);
}

// Deterministic given the seed; removes most needless waits.
TEST(LnsSession, RemovesNeedlessWaitsDeterministically) {
  std::mt19937_64 rng(5);
  Problem p = random_problem(rng, 12, 0.15, 30, 4);
  ASSERT_FALSE(p.initial.empty());
  RefinerConfig cfg;
  cfg.max_group_size = 8;
  const auto refine = [&](uint64_t seed) {
    LnsSession session(p.ins, *p.dist, p.initial, cfg);
    std::mt19937_64 r(seed);
    for (int k = 0; k < 300; ++k) session.step(r, {});
    return session.solution();
  };
  const Solution a = refine(42), b = refine(42);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(find_violation(p.ins, a));
  const int lb = sum_of_costs_lower_bound(p.ins, *p.dist);
  EXPECT_LT(sum_of_loss(a), sum_of_loss(p.initial));
  // 4 * 30 = 120 steps of pure waiting were added; most must be gone.
  EXPECT_LT(sum_of_loss(a) - lb, sum_of_loss(p.initial) - lb - 80);
  EXPECT_FALSE(find_violation(p.ins, refine(43)));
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
    cfg.neighborhood = static_cast<Neighborhood>(round % 5);
    cfg.group_size_rule = round % 2 ? GroupSizeRule::kBandit : GroupSizeRule::kUniform;
    cfg.seed_rule = round % 3 ? SeedRule::kThompson : SeedRule::kTournament;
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

}  // namespace
}  // namespace lagat
