#include "lagat/mapf/solution.hpp"

#include "cases.hpp"
#include "lagat/mapf/result_io.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

class Ring : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::string map = dir.file("ring.map", test::kRingMap);
  Instance instance_of(const test::Case& c) {
    return load_instance(map, dir.file(c.name + ".scen", test::scen_of(c)), 0);
  }
};

TEST_F(Ring, EachViolationKindIsCaughtAtItsStepAndAgent) {
  for (const auto& c : test::ring_cases()) {
    const Instance ins = instance_of(c);
    const auto v = find_violation(ins, c.solution);
    if (c.valid) {
      EXPECT_FALSE(v.has_value()) << c.name << ": " << v->describe();
      continue;
    }
    ASSERT_TRUE(v.has_value()) << c.name;
    EXPECT_EQ(v->kind, c.kind) << c.name << ": " << v->describe();
    EXPECT_EQ(v->step, c.step) << c.name;
    EXPECT_EQ(v->agent, c.agent) << c.name;
  }
}

TEST_F(Ring, VertexIdSolutionsAreCheckedToo) {
  const auto cases = test::ring_cases();
  const Instance ins = instance_of(cases[0]);
  Solution sol = to_solution(*ins.grid, cases[0].solution);
  EXPECT_FALSE(find_violation(ins, sol));
  EXPECT_EQ(find_violation(ins, Solution{})->kind, ViolationKind::kEmpty);
  sol[1][0] = 99;  // not a vertex
  EXPECT_EQ(find_violation(ins, sol)->kind, ViolationKind::kBlockedCell);
}

TEST_F(Ring, MetricsFollowLacam3) {
  // agent 0 waits one step at its start, then moves 2 steps; agent 1 reaches its goal at t=1,
  // leaves it at t=2 and comes back at t=3.
  using C = std::vector<Cell>;
  test::Case c{"m",
               {{0, 0}, {2, 1}},
               {{2, 0}, {2, 2}},
               {C{{0, 0}, {2, 1}}, C{{0, 0}, {2, 2}}, C{{1, 0}, {1, 2}}, C{{2, 0}, {2, 2}}},
               true,
               ViolationKind::kEmpty,
               0,
               0};
  const Instance ins = instance_of(c);
  const Solution sol = to_solution(*ins.grid, c.solution);
  ASSERT_FALSE(find_violation(ins, sol));
  const Metrics m = compute_metrics(ins, sol);
  EXPECT_EQ(m.makespan, 3);
  EXPECT_EQ(m.soc, 3 + 3);
  EXPECT_EQ(m.sum_of_loss, 3 + 3);  // leaving the goal at t=2 makes agent 1 lose t=1..3
  EXPECT_EQ(m.soc_lb, 2 + 1);
  EXPECT_EQ(m.makespan_lb, 2);
  EXPECT_EQ(m.sum_of_loss_lb, m.soc_lb);
  EXPECT_EQ(path_cost(sol, 0), 3);
  EXPECT_EQ(path_cost(sol, 1), 3);
}

TEST_F(Ring, SumOfLossSkipsRestingSteps) {
  // agent 1 starts on its goal and stays: cost 0, loss 0. agent 0 arrives at t=1 and rests.
  using C = std::vector<Cell>;
  test::Case c{"l",
               {{0, 0}, {2, 2}},
               {{1, 0}, {2, 2}},
               {C{{0, 0}, {2, 2}}, C{{1, 0}, {2, 2}}, C{{1, 0}, {2, 2}}},
               true,
               ViolationKind::kEmpty,
               0,
               0};
  const Instance ins = instance_of(c);
  const Metrics m = compute_metrics(ins, to_solution(*ins.grid, c.solution));
  EXPECT_EQ(m.soc, 1);
  EXPECT_EQ(m.sum_of_loss, 1);
  EXPECT_EQ(m.makespan, 2);
}

TEST_F(Ring, SolutionCostFollowsTheObjective) {
  // agent 0 reaches its goal at t = 1, steps off at t = 2 and is back at t = 3: loss 3, SoC 3;
  // agent 1 rests from t = 0: loss 0, SoC 0. Then both wait: neither counts.
  using C = std::vector<Cell>;
  test::Case c{"o",
               {{0, 0}, {2, 2}},
               {{1, 0}, {2, 2}},
               {C{{0, 0}, {2, 2}}, C{{1, 0}, {2, 2}}, C{{0, 0}, {2, 2}}, C{{1, 0}, {2, 2}},
                C{{1, 0}, {2, 2}}},
               true,
               ViolationKind::kEmpty,
               0,
               0};
  const Instance ins = instance_of(c);
  const Solution sol = to_solution(*ins.grid, c.solution);
  EXPECT_EQ(solution_cost(sol, Objective::kLoss), sum_of_loss(sol));
  EXPECT_EQ(solution_cost(sol, Objective::kSoc), sum_of_costs(sol));
  EXPECT_EQ(sum_of_costs(sol), 3);
  EXPECT_EQ(parse_objective("soc"), Objective::kSoc);
  EXPECT_EQ(parse_objective(to_string(Objective::kLoss)), Objective::kLoss);
  EXPECT_THROW(parse_objective("makespan"), Error);
}

TEST(Metrics, MatchTheLacam3Fixtures) {
  LAGAT_REQUIRE_SHARED();
  const std::string maps = test::shared_dir() + "/maps/movingai/";
  for (const char* name : {"lacam3_random-32-32-10_random-1_N100_t1.txt",
                           "lacam3_random-32-32-10_random-1_N400_t10.txt"}) {
    const ResultFile r = read_result(test::shared_dir() + "/fixtures/" + name);
    const int n = static_cast<int>(r.get_int("agents", name));
    const Instance ins =
        load_instance(maps + "random-32-32-10.map", maps + "random-32-32-10-random-1.scen", n);
    ASSERT_FALSE(find_violation(ins, r.solution)) << name;
    const Metrics m = compute_metrics(ins, to_solution(*ins.grid, r.solution));
    EXPECT_EQ(m.soc, r.get_int("soc", name)) << name;
    EXPECT_EQ(m.soc_lb, r.get_int("soc_lb", name)) << name;
    EXPECT_EQ(m.makespan, r.get_int("makespan", name)) << name;
    EXPECT_EQ(m.makespan_lb, r.get_int("makespan_lb", name)) << name;
    EXPECT_EQ(m.sum_of_loss, r.get_int("sum_of_loss", name)) << name;
    EXPECT_EQ(m.sum_of_loss_lb, r.get_int("sum_of_loss_lb", name)) << name;
  }
}

}  // namespace
}  // namespace lagat
