#include "lagat/refine/sipp.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "lagat/mapf/solution.hpp"
#include "refine_cases.hpp"

namespace lagat {
namespace {

using test::grid_of;

Path plan(const Grid& g, const DistTable& dist, int agent, VertexId start, const CollisionTable& ct,
          int max_cost = INT_MAX, const StopCondition& stop = {}) {
  SippPlanner sipp(g);
  SippRequest req;
  req.start = start;
  req.goal = dist.goals()[agent];
  req.cost_to_go = &dist.table(agent);
  req.max_cost = max_cost;
  return sipp.plan(req, ct, stop);
}

bool goal_visited_by_others(const CollisionTable& ct, VertexId goal) {
  for (int t = 0; t < ct.horizon(); ++t)
    if (ct.occupied(goal, t)) return true;
  return false;
}

void expect_moves_on_grid(const Grid& g, const Path& p) {
  for (size_t t = 1; t < p.size(); ++t)
    EXPECT_TRUE(p[t] == p[t - 1] || g.adjacent(p[t], p[t - 1])) << "jump at " << t;
}

TEST(Sipp, ShortestPathsAroundStaticObstacles) {
  std::mt19937_64 rng(1);
  for (int round = 0; round < 20; ++round) {
    auto grid = test::random_grid(12, 12, 0.25, rng);
    const Instance ins = test::random_instance(grid, 10, rng);
    const DistTable dist(ins);
    CollisionTable ct(grid->num_vertices());
    SippPlanner sipp(*grid);
    for (int i = 0; i < ins.num_agents(); ++i) {
      SippRequest req{ins.starts[i], ins.goals[i], &dist.table(i), INT_MAX};
      const Path p = sipp.plan(req, ct);
      ASSERT_FALSE(p.empty());
      EXPECT_EQ(p.front(), ins.starts[i]);
      EXPECT_EQ(p.back(), ins.goals[i]);
      EXPECT_EQ(path_loss(p), dist.get(i, ins.starts[i]));
      EXPECT_EQ(static_cast<int>(p.size()) - 1, dist.get(i, ins.starts[i]));
      expect_moves_on_grid(*grid, p);
    }
  }
}

// Plus-shaped map: agent 1 crosses the centre left to right at t = 1, so
// agent 0 (top -> bottom) has to wait one step.
TEST(Sipp, WaitsForAGapInMovingTraffic) {
  auto grid = grid_of({"@.@", "...", "@.@"});
  const Instance ins = test::instance_of(grid, {{1, 0}, {0, 1}}, {{1, 2}, {2, 1}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{grid->vertex(0, 1), grid->vertex(1, 1), grid->vertex(2, 1)});
  const Path p = plan(*grid, dist, 0, ins.starts[0], ct);
  const Path expected{grid->vertex(1, 0), grid->vertex(1, 0), grid->vertex(1, 1),
                      grid->vertex(1, 2)};
  EXPECT_EQ(p, expected);
}

// A blocked point is avoided like an agent: agent 0 crosses the centre of the plus at
// t = 1 unless (centre, 1) is blocked; then it waits a step (agent 1 sets the horizon).
TEST(Sipp, AvoidsABlockedPoint) {
  auto grid = grid_of({"@.@", "...", "@.@"});
  const Instance ins = test::instance_of(grid, {{1, 0}, {0, 1}}, {{1, 2}, {0, 1}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{grid->vertex(0, 1), grid->vertex(0, 1), grid->vertex(0, 1)});
  const VertexId centre = grid->vertex(1, 1);
  EXPECT_EQ(plan(*grid, dist, 0, ins.starts[0], ct).size(), 3u);
  ASSERT_TRUE(ct.block(centre, 1));
  const Path p = plan(*grid, dist, 0, ins.starts[0], ct);
  const Path expected{grid->vertex(1, 0), grid->vertex(1, 0), centre, grid->vertex(1, 2)};
  EXPECT_EQ(p, expected);
  ct.unblock(centre, 1);
  EXPECT_EQ(plan(*grid, dist, 0, ins.starts[0], ct).size(), 3u);
}

// 3x2 open map: agent 1 steps from (1,0) to (2,0) and stays; agent 0 goes
// (2,0) -> (1,0). The direct step would swap with agent 1, staying would
// collide, so agent 0 detours through the bottom row (loss 3 instead of 1).
TEST(Sipp, NeverSwapsWithAnEnrolledAgent) {
  auto grid = grid_of({"...", "..."});
  const Instance ins = test::instance_of(grid, {{2, 0}, {1, 0}}, {{1, 0}, {2, 0}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{grid->vertex(1, 0), grid->vertex(2, 0)});
  const Path p = plan(*grid, dist, 0, ins.starts[0], ct);
  const Path expected{grid->vertex(2, 0), grid->vertex(2, 1), grid->vertex(1, 1),
                      grid->vertex(1, 0)};
  EXPECT_EQ(p, expected);
  EXPECT_EQ(test::brute_force_loss(*grid, ct, ins.starts[0], ins.goals[0]), 3);
}

TEST(Sipp, NoPathWhenOnlyASwapWouldDo) {
  auto grid = grid_of({".."});
  const Instance ins = test::instance_of(grid, {{0, 0}, {1, 0}}, {{1, 0}, {0, 0}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{grid->vertex(1, 0), grid->vertex(0, 0)});
  EXPECT_TRUE(plan(*grid, dist, 0, ins.starts[0], ct).empty());
}

// Agent 1 passes through agent 0's goal (the centre) at t = 5. Agent 0 may
// reach the centre early and wait there for free, but must step aside before
// t = 5 and come back afterwards: it cannot rest at its goal before then.
TEST(Sipp, CannotRestAtGoalBeforeOthersHavePassed) {
  auto grid = grid_of({"...", "...", "..."});
  const VertexId top = grid->vertex(1, 0), centre = grid->vertex(1, 1);
  const VertexId left = grid->vertex(0, 1), right = grid->vertex(2, 1);
  const Instance ins = test::instance_of(grid, {{1, 0}, {0, 1}}, {{1, 1}, {2, 1}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{left, left, left, left, left, centre, right});
  const Path p = plan(*grid, dist, 0, top, ct);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.back(), centre);
  EXPECT_GE(static_cast<int>(p.size()) - 1, 6);  // arrives for good only after t = 5
  EXPECT_EQ(path_loss(p), 3);                    // in, out before t = 5, back in
  EXPECT_EQ(test::brute_force_loss(*grid, ct, top, centre), 3);
  const Solution sol = to_solution(Paths{p, Path{left, left, left, left, left, centre, right}});
  EXPECT_FALSE(find_violation(ins, sol)) << find_violation(ins, sol)->describe();
}

TEST(Sipp, RespectsTheLossBoundAndTheStopCondition) {
  auto grid = grid_of({"@.@", "...", "@.@"});
  const Instance ins = test::instance_of(grid, {{1, 0}, {0, 1}}, {{1, 2}, {2, 1}});
  const DistTable dist(ins);
  CollisionTable ct(grid->num_vertices());
  ct.enroll(1, Path{grid->vertex(0, 1), grid->vertex(1, 1), grid->vertex(2, 1)});
  EXPECT_TRUE(plan(*grid, dist, 0, ins.starts[0], ct, 2).empty());
  EXPECT_EQ(path_loss(plan(*grid, dist, 0, ins.starts[0], ct, 3)), 3);
  const Deadline expired(0);
  EXPECT_TRUE(plan(*grid, dist, 0, ins.starts[0], ct, INT_MAX, {&expired, nullptr}).empty());
  std::atomic<bool> stop{true};
  EXPECT_TRUE(plan(*grid, dist, 0, ins.starts[0], ct, INT_MAX, {nullptr, &stop}).empty());
}

// One round of the random-traffic tests: a 7x7 map with 12 agents, agents
// 1..n-1 planned one after the other (loss objective) and enrolled, agent 0
// left to plan; nullptr when the round is skipped (fewer than two agents, or
// one could not be planned).
struct Traffic {
  std::shared_ptr<const Grid> grid;
  Instance ins;
  std::unique_ptr<DistTable> dist;
  std::unique_ptr<CollisionTable> ct;
  std::unique_ptr<SippPlanner> sipp;
  Paths paths;
  SippRequest request(int i) const {
    return {ins.starts[i], ins.goals[i], &dist->table(i), INT_MAX};
  }
};

std::unique_ptr<Traffic> random_traffic(std::mt19937_64& rng) {
  auto t = std::make_unique<Traffic>();
  t->grid = test::random_grid(7, 7, 0.2, rng);
  t->ins = test::random_instance(t->grid, 12, rng);
  if (t->ins.num_agents() < 2) return nullptr;
  t->dist = std::make_unique<DistTable>(t->ins);
  t->ct = std::make_unique<CollisionTable>(t->grid->num_vertices());
  t->sipp = std::make_unique<SippPlanner>(*t->grid);
  t->paths.resize(t->ins.num_agents());
  for (int i = 1; i < t->ins.num_agents(); ++i) {
    t->paths[i] = t->sipp->plan(t->request(i), *t->ct);
    if (t->paths[i].empty() || t->ct->occupied(t->ins.starts[0], 0)) return nullptr;
    t->ct->enroll(i, t->paths[i]);
  }
  return t;
}

// Random dense instances: agents 1..n-1 planned one after the other, then
// agent 0 against all of them. SIPP's loss must equal a brute-force Dijkstra
// over the time-expanded graph (but for rare detours through a goal that others
// pass later), and the joint plan must be valid.
TEST(Sipp, MatchesBruteForceOnRandomTraffic) {
  std::mt19937_64 rng(7);
  int compared = 0, unsolvable = 0, inexact = 0;
  for (int round = 0; round < 1000; ++round) {
    const auto t = random_traffic(rng);
    if (!t) continue;
    const Instance& ins = t->ins;
    const CollisionTable& ct = *t->ct;
    Paths& paths = t->paths;
    const int expected = test::brute_force_loss(*t->grid, ct, ins.starts[0], ins.goals[0]);
    paths[0] = t->sipp->plan(t->request(0), ct);
    if (expected == INT_MAX) {
      EXPECT_TRUE(paths[0].empty()) << "round " << round;
      ++unsolvable;
      continue;
    }
    ASSERT_FALSE(paths[0].empty()) << "round " << round;
    const int loss = path_loss(paths[0]);
    if (goal_visited_by_others(ct, ins.goals[0])) {
      // Free waiting at the goal is only tried with the earliest and the latest
      // departure, which is optimal almost always and never optimistic.
      EXPECT_GE(loss, expected) << "round " << round;
      if (loss != expected) ++inexact;
    } else {
      EXPECT_EQ(loss, expected) << "round " << round;
    }
    const auto v = find_violation(ins, to_solution(paths));
    EXPECT_FALSE(v) << "round " << round << ": " << v->describe();
    ++compared;
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(unsolvable, 0);
  EXPECT_LE(inexact, compared / 50);
}

// With minimise_time SIPP is plain earliest-arrival SIPP: the arrival (the
// agent's SoC term) equals the brute-force earliest arrival, always.
TEST(Sipp, MinimiseTimeGivesTheEarliestArrival) {
  std::mt19937_64 rng(17);
  int compared = 0, unsolvable = 0, differs_from_loss = 0;
  for (int round = 0; round < 600; ++round) {
    const auto t = random_traffic(rng);
    if (!t) continue;
    const Instance& ins = t->ins;
    const CollisionTable& ct = *t->ct;
    Paths& paths = t->paths;
    const int expected = test::brute_force_arrival(*t->grid, ct, ins.starts[0], ins.goals[0]);
    SippRequest req = t->request(0);
    req.minimise_time = true;
    paths[0] = t->sipp->plan(req, ct);
    if (expected == INT_MAX) {
      EXPECT_TRUE(paths[0].empty()) << "round " << round;
      ++unsolvable;
      continue;
    }
    ASSERT_FALSE(paths[0].empty()) << "round " << round;
    EXPECT_EQ(path_arrival(paths[0]), expected) << "round " << round;
    EXPECT_EQ(path_cost(paths[0], Objective::kSoc), expected);
    req.minimise_time = false;
    const Path by_loss = t->sipp->plan(req, ct);
    EXPECT_GE(path_arrival(by_loss), expected) << "round " << round;
    EXPECT_GE(path_loss(paths[0]), path_loss(by_loss)) << "round " << round;
    if (path_arrival(by_loss) != expected) ++differs_from_loss;
    const auto v = find_violation(ins, to_solution(paths));
    EXPECT_FALSE(v) << "round " << round << ": " << v->describe();
    ++compared;
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(unsolvable, 0);
  EXPECT_GT(differs_from_loss, 0);  // the two objectives do pick different paths
}

TEST(Paths, ArrivalIsTheLastStepOffTheEndVertex) {
  EXPECT_EQ(path_arrival(Path{4}), 0);
  EXPECT_EQ(path_arrival(Path{1, 2, 3}), 2);
  EXPECT_EQ(path_arrival(Path{3, 3, 2, 3, 3}), 3);  // at the goal early, leaves, back at t = 3
  EXPECT_EQ(path_loss(Path{3, 3, 2, 3, 3}), 2);
  EXPECT_EQ(path_cost(Path{3, 3, 2, 3}, Objective::kLoss), 2);
  EXPECT_EQ(path_cost(Path{3, 3, 2, 3}, Objective::kSoc), 3);
}

}  // namespace
}  // namespace lagat
