#include "lagat/search/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <queue>
#include <set>

#include "lagat/mapf/solution.hpp"
#include "lagat/search/search_flags.hpp"
#include "lagat/util/error.hpp"
#include "search_cases.hpp"

namespace lagat {
namespace {

using test::grid_of;
using test::instance_of;

SearchConfig quick(bool star) {
  SearchConfig c;
  c.star = star;
  c.refiner = false;
  c.multi_thread = false;
  return c;
}

// Optimal sum_of_loss by Dijkstra over the joint configuration space (tiny instances only).
int optimal_loss(const Instance& ins) {
  const Grid& g = *ins.grid;
  const int n = ins.num_agents();
  std::map<Config, int> best;
  using Item = std::pair<int, Config>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  open.push({0, ins.starts});
  best[ins.starts] = 0;
  while (!open.empty()) {
    auto [d, q] = open.top();
    open.pop();
    if (d > best[q]) continue;
    if (q == ins.goals) return d;
    // Enumerate all joint moves.
    std::vector<std::vector<VertexId>> moves(n);
    for (int i = 0; i < n; ++i) {
      moves[i] = g.neighbors(q[i]);
      moves[i].push_back(q[i]);
    }
    std::vector<size_t> k(n, 0);
    while (true) {
      Config r(n);
      for (int i = 0; i < n; ++i) r[i] = moves[i][k[i]];
      bool ok = true;
      for (int i = 0; i < n && ok; ++i)
        for (int j = i + 1; j < n && ok; ++j) ok = r[i] != r[j] && !(r[i] == q[j] && r[j] == q[i]);
      if (ok) {
        int c = 0;
        for (int i = 0; i < n; ++i) c += q[i] != ins.goals[i] || r[i] != ins.goals[i];
        auto it = best.find(r);
        if (it == best.end() || d + c < it->second) {
          best[r] = d + c;
          open.push({d + c, r});
        }
      }
      int i = 0;
      while (i < n && ++k[i] == moves[i].size()) k[i++] = 0;
      if (i == n) break;
    }
  }
  return -1;
}

TEST(Planner, SolvesRandomInstancesValidly) {
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const Instance ins = test::random_instance(16, 16, 0.2, 40, seed);
    const auto r = solve_lacam(ins, quick(false), seed, Deadline(5000));
    ASSERT_TRUE(r.solved()) << "seed " << seed;
    EXPECT_FALSE(find_violation(ins, r.solution)) << "seed " << seed;
    EXPECT_EQ(r.cost, sum_of_loss(r.solution));
    EXPECT_GE(r.time_initial_ms, 0);
    EXPECT_EQ(r.cost_initial, r.cost);
  }
}

TEST(Planner, AllEnhancementsGiveValidSolutions) {
  const Instance ins = test::random_instance(20, 20, 0.2, 80, 11);
  SearchConfig cfg;                  // lacam3 defaults: MC, scatter, helpers, reinsertion
  cfg.objective = Objective::kLoss;  // lacam3's
  const auto r = solve_lacam(ins, cfg, 5, Deadline(1500));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_LE(r.cost, r.cost_initial);  // anytime: never worse than the first solution
  EXPECT_EQ(r.cost, sum_of_loss(r.solution));
  EXPECT_FALSE(r.checkpoints.empty());
}

// The SoC objective (the default): helpers refine the sum of costs and the
// answer is the lowest-SoC solution seen, so it beats the first solution's SoC
// (vanilla LaCAM's plan, the same first solution as the anytime search's with
// these switches) and its reported cost is still its sum_of_loss.
TEST(Planner, SocObjectiveLowersTheSumOfCosts) {
  const Instance ins = test::random_instance(16, 16, 0.15, 70, 8);
  SearchConfig first = quick(false);
  first.scatter = false;
  first.pibt_num = 1;
  const auto r0 = solve_lacam(ins, first, 2, Deadline(5000));
  ASSERT_TRUE(r0.solved());
  SearchConfig cfg = first;
  cfg.star = cfg.refiner = cfg.multi_thread = true;
  cfg.refiner_num = 1;
  ASSERT_EQ(cfg.objective, Objective::kSoc);
  const auto r = solve_lacam(ins, cfg, 2, Deadline(1000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_EQ(r.cost, sum_of_loss(r.solution));
  EXPECT_GT(r.refine_steps, 0);
  EXPECT_LT(sum_of_costs(r.solution), sum_of_costs(r0.solution));
}

// The refinement's other rules (annealing, several orders, independent helpers,
// restarts from fresh plans, adopting others' plans only after a stall, the start race):
// valid answers, LNS steps made, the SoC profile kept, and the restart rule restarts (not
// when its fresh plan's budget is too short for any plan, and then each helper tries only
// once); the race draws fresh plans.
TEST(Planner, RefinementRulesGiveValidAnswers) {
  const Instance ins = test::random_instance(16, 16, 0.15, 60, 9);
  for (int rule = 0; rule < 8; ++rule) {
    SearchConfig cfg;
    cfg.threads = 2;
    cfg.anytime = AnytimeMode::kRefine;
    cfg.refiner_temperature = rule == 0 ? 1.0 : 0.0;
    cfg.refiner_orders = rule == 1 ? 3 : 1;
    cfg.refiner_independent = rule == 2;
    cfg.refiner_restart_ms = rule == 3 || rule == 5 ? 50 : 0;
    // rule 3: a budget that a fresh plan of this instance meets in a sanitizer build too
    // (the default, 2% of the limit, is 12 ms here, and one failed try ends the restarts)
    if (rule == 3) cfg.refiner_restart_budget_ms = 200;
    if (rule == 5) cfg.refiner_restart_budget_ms = 0;
    cfg.refiner_adopt_after_ms = rule == 4 ? 100 : 0;
    cfg.refiner_race_starts = 0;  // each rule alone: no race but in rules 6 and 7
    if (rule == 6 || rule == 7) {
      cfg.refiner_race_starts = 4;
      cfg.refiner_race_share = 0.5;
      cfg.refiner_restart_budget_ms = 60;
      cfg.refiner_fresh_plans_at_once = rule == 6 ? 1 : 0;  // one helper's at a time, or any
    }
    const auto r = solve_lacam(ins, cfg, 4, Deadline(600));
    ASSERT_TRUE(r.solved()) << rule;
    EXPECT_FALSE(find_violation(ins, r.solution)) << rule;
    EXPECT_GT(r.refine_steps, 0) << rule;
    EXPECT_EQ(r.checkpoints_soc.size(), r.checkpoints.size()) << rule;
    if (rule == 3) {
      EXPECT_GT(r.recursive_calls, 0);  // it restarted at least once
      EXPECT_GT(r.refine_restarts, 0);
      EXPECT_LE(r.refine_restarts, r.recursive_calls);
    }
    if (rule == 6 || rule == 7) {
      EXPECT_GT(r.recursive_calls, 0);  // the race's fresh plans
    }
    if (rule == 5) {
      EXPECT_GT(r.recursive_calls, 0);            // it tried, with no time for a plan
      EXPECT_LE(r.recursive_calls, cfg.threads);  // once per helper
      EXPECT_EQ(r.refine_restarts, 0);
    }
  }
}

// AnytimeMode::kRefine (and a one-thread run, which implies it): after the first solution the
// graph stops growing and the helpers' LNS lowers the SoC; with two helpers they share
// one plan (SharedIncumbent) or each refine a copy, and every answer is valid.
TEST(Planner, RefineOnlyStopsTheGraphAndRefines) {
  const Instance ins = test::random_instance(16, 16, 0.15, 70, 8);
  struct Mode {
    int threads, helpers;
    bool refine_only, share;
  };
  for (const Mode m : {Mode{1, 0, false, true}, Mode{2, 1, true, true}, Mode{3, 2, true, true},
                       Mode{3, 2, true, false}}) {
    SearchConfig cfg;
    cfg.threads = m.threads;
    cfg.refiner_num = m.helpers;
    cfg.anytime = m.refine_only ? AnytimeMode::kRefine : AnytimeMode::kSearch;
    cfg.refiner_share = m.share;
    cfg.soc_polish_share = 1;
    cfg.refiner_group_size = 8;
    const auto r = solve_lacam(ins, cfg, 2, Deadline(800));
    ASSERT_TRUE(r.solved()) << m.threads;
    EXPECT_FALSE(find_violation(ins, r.solution)) << m.threads;
    EXPECT_EQ(r.high_level_nodes, r.high_level_nodes_initial) << m.threads;  // no expansion
    EXPECT_GT(r.refine_steps, 0) << m.threads;
    EXPECT_EQ(r.cost, sum_of_loss(r.solution));
    EXPECT_FALSE(r.exhausted);
    if (!m.share) {
      EXPECT_EQ(r.refine_conflicts, 0);
    }
  }
}

TEST(Planner, AutoAnytimeSearchesOnCrowdedInstancesAndRefinesElsewhere) {
  const Instance sparse = test::random_instance(16, 16, 0.1, 20, 1);
  const Instance crowded = test::random_instance(12, 12, 0.1, 100, 1);  // > 0.6 of free cells
  SearchConfig cfg;
  cfg.threads = 2;
  EXPECT_EQ(resolved_anytime(cfg, sparse), AnytimeMode::kRefine);
  EXPECT_EQ(resolved_anytime(cfg, crowded), AnytimeMode::kSearch);
  cfg.anytime = AnytimeMode::kRefine;
  EXPECT_EQ(resolved_anytime(cfg, crowded), AnytimeMode::kRefine);
  cfg.anytime = AnytimeMode::kSearch;
  EXPECT_EQ(resolved_anytime(cfg, sparse), AnytimeMode::kSearch);
  cfg.threads = 1;  // one thread: nothing can search beside the refinement
  EXPECT_EQ(resolved_anytime(cfg, sparse), AnytimeMode::kRefine);
  EXPECT_EQ(parse_anytime_mode(to_string(AnytimeMode::kSearch)), AnytimeMode::kSearch);
  EXPECT_THROW(parse_anytime_mode("lns"), Error);
}

// --refiner-perturb -1, --refiner-restart-ms -1 and --refiner-race-starts -1 (the
// defaults): every LNS step perturbed, restarts after 2 s without gain and a race of
// four starts when the helpers refine alone (the race only with two or more of them),
// none of them when the graph search runs beside; a value given stays.
TEST(Planner, AutoPerturbAndRestartFollowTheAnytimeMode) {
  const Instance sparse = test::random_instance(16, 16, 0.1, 20, 1);
  const Instance crowded = test::random_instance(12, 12, 0.1, 100, 1);
  const DistTable sparse_dist(sparse), crowded_dist(crowded);
  SearchConfig cfg;
  cfg.threads = 2;
  ASSERT_LT(cfg.refiner_perturb, 0);
  ASSERT_LT(cfg.refiner_restart_ms, 0);
  const SearchConfig refine = Planner(sparse, sparse_dist, cfg, 0).config();
  const SearchConfig search = Planner(crowded, crowded_dist, cfg, 0).config();
  EXPECT_EQ(refine.refiner_perturb, 1);
  EXPECT_EQ(refine.refiner_restart_ms, 2000);
  EXPECT_EQ(search.refiner_perturb, 0);
  EXPECT_EQ(search.refiner_restart_ms, 0);
  EXPECT_EQ(refine.refiner_race_starts, 4);
  EXPECT_EQ(search.refiner_race_starts, 0);
  SearchConfig one = cfg;
  one.threads = 1;  // one helper: refine mode, no race
  const SearchConfig one_helper = Planner(sparse, sparse_dist, one, 0).config();
  EXPECT_EQ(one_helper.anytime, AnytimeMode::kRefine);
  EXPECT_EQ(one_helper.refiner_race_starts, 0);
  cfg.refiner_perturb = 0.5;
  cfg.refiner_restart_ms = 500;
  cfg.refiner_race_starts = 3;
  const SearchConfig given = Planner(crowded, crowded_dist, cfg, 0).config();
  EXPECT_EQ(given.refiner_perturb, 0.5);
  EXPECT_EQ(given.refiner_restart_ms, 500);
  EXPECT_EQ(given.refiner_race_starts, 3);
}

TEST(Planner, RecursiveHelpersWithEitherGenerationGiveValidSolutions) {
  const Instance ins = test::random_instance(12, 12, 0.1, 70, 4);  // crowded
  for (int recursive_pibt_num : {1, 0}) {
    SearchConfig cfg;
    cfg.objective = Objective::kLoss;  // the cost check below is lacam3's (loss)
    cfg.refiner_num = 1;
    cfg.recursive_rate = 1;  // helper time goes to recursive calls only
    cfg.recursive_time_limit_ms = 200;
    cfg.recursive_pibt_num = recursive_pibt_num;
    const auto r = solve_lacam(ins, cfg, 3, Deadline(1200));
    ASSERT_TRUE(r.solved()) << recursive_pibt_num;
    EXPECT_FALSE(find_violation(ins, r.solution));
    EXPECT_LE(r.cost, r.cost_initial);
    EXPECT_EQ(r.cost, sum_of_loss(r.solution));
    if (!r.exhausted) {
      EXPECT_GT(r.recursive_calls, 0) << recursive_pibt_num;
    }
  }
}

TEST(Planner, AutoPibtNumIsPlainPibtOnCrowdedInstancesAndNarrowMaps) {
  const Instance sparse = test::random_instance(12, 12, 0.1, 30, 1);
  const Instance crowded = test::random_instance(8, 8, 0.1, 45, 1);
  SearchConfig cfg;
  ASSERT_EQ(cfg.pibt_num, 0);
  ASSERT_LT(sparse.num_agents(), 0.6 * sparse.grid->num_vertices());
  ASSERT_GE(crowded.num_agents(), 0.6 * crowded.grid->num_vertices());
  EXPECT_EQ(resolved_pibt_num(cfg, sparse), 10);
  EXPECT_EQ(resolved_pibt_num(cfg, crowded), 1);
  cfg.crowded_density = 0.1;
  EXPECT_EQ(resolved_pibt_num(cfg, sparse), 1);
  cfg.pibt_num = 4;  // an explicit count is kept
  EXPECT_EQ(resolved_pibt_num(cfg, crowded), 4);
  const auto r = solve_lacam(crowded, SearchConfig{}, 2, Deadline(1000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(crowded, r.solution));
  ASSERT_LT(sparse.grid->corridor_share(), 0.5);

  // A comb of one-cell corridors: few agents, but most cells have <= 2 free neighbours.
  const auto comb = test::grid_of(
      {".........", ".@.@.@.@.", ".@.@.@.@.", ".@.@.@.@.", ".........", ".@.@.@.@.", "........."});
  ASSERT_GE(comb->corridor_share(), 0.5);
  const Instance narrow =
      test::instance_of(comb, {{0, 0}, {8, 6}, {4, 2}}, {{8, 6}, {0, 0}, {6, 5}});
  SearchConfig auto_cfg;
  ASSERT_LT(narrow.num_agents(), auto_cfg.crowded_density * comb->num_vertices());
  EXPECT_EQ(resolved_pibt_num(auto_cfg, narrow), 1);
  auto_cfg.narrow_share = 1.01;  // never narrow
  EXPECT_EQ(resolved_pibt_num(auto_cfg, narrow), 10);
  const auto rn = solve_lacam(narrow, SearchConfig{}, 2, Deadline(1000));
  ASSERT_TRUE(rn.solved());
  EXPECT_FALSE(find_violation(narrow, rn.solution));
}

TEST(Planner, VanillaLacamIsValid) {
  const Instance ins = test::random_instance(16, 16, 0.25, 60, 2);
  const auto r = solve_lacam(ins, SearchConfig::vanilla(), 1, Deadline(5000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
}

TEST(Planner, ReportsUnsolvableInstances) {
  // Two agents swapping in a dead-end corridor: no solution exists.
  const auto g = grid_of({"....."});
  const Instance ins = instance_of(g, {{0, 0}, {4, 0}}, {{4, 0}, {0, 0}});
  for (bool star : {false, true}) {
    SearchConfig cfg = quick(star);
    const auto r = solve_lacam(ins, cfg, 0, Deadline(10000));
    EXPECT_FALSE(r.solved());
    EXPECT_TRUE(r.exhausted) << "the complete search must exhaust the space";
  }
  // Same with every enhancement on.
  const auto r = solve_lacam(ins, SearchConfig(), 0, Deadline(10000));
  EXPECT_FALSE(r.solved());
  EXPECT_TRUE(r.exhausted);
}

TEST(Planner, SolvesCorridorSwapCases) {
  struct Case {
    std::vector<std::string> rows;
    std::vector<Cell> starts, goals;
  };
  const std::vector<Case> cases = {
      {{".......", "@@@.@@@"}, {{0, 0}, {6, 0}}, {{6, 0}, {0, 0}}},  // pocket in the middle
      {{"......", "@@@@.@"}, {{0, 0}, {5, 0}}, {{5, 0}, {0, 0}}},    // pocket near the end
      {{"........", "@.@@@@.@"},
       {{0, 0}, {2, 0}, {7, 0}},
       {{7, 0}, {5, 0}, {0, 0}}},                                          // three agents
      {{"@.@", "...", "@.@", "@.@"}, {{1, 0}, {1, 3}}, {{1, 3}, {1, 0}}},  // cross junction
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const Instance ins = instance_of(grid_of(cases[k].rows), cases[k].starts, cases[k].goals);
    for (bool swap : {true, false}) {
      SearchConfig cfg = quick(false);
      cfg.swap = swap;
      const auto r = solve_lacam(ins, cfg, 3, Deadline(10000));
      ASSERT_TRUE(r.solved()) << "case " << k << " swap " << swap;
      EXPECT_FALSE(find_violation(ins, r.solution)) << "case " << k;
    }
  }
}

TEST(Planner, LacamStarReachesTheOptimumOnTinyInstances) {
  const auto g = grid_of({"...", ".@.", "..."});
  const std::vector<std::pair<std::vector<Cell>, std::vector<Cell>>> cases = {
      {{{0, 0}, {2, 0}, {2, 2}}, {{2, 2}, {0, 2}, {0, 0}}},
      {{{0, 0}, {1, 0}, {2, 0}}, {{2, 0}, {0, 0}, {1, 0}}},
      {{{0, 0}, {1, 0}}, {{1, 0}, {2, 0}}},
  };
  for (const auto& [s, t] : cases) {
    const Instance ins = instance_of(g, s, t);
    const auto r = solve_lacam(ins, quick(true), 1, Deadline(20000));
    ASSERT_TRUE(r.solved());
    EXPECT_TRUE(r.exhausted);
    EXPECT_EQ(r.cost, optimal_loss(ins));
    EXPECT_EQ(sum_of_loss(r.solution), r.cost);
  }
}

TEST(Planner, SameSeedSameSolutionWithoutMultithreading) {
  const Instance ins = test::random_instance(16, 16, 0.2, 50, 4);
  for (int pibt_num : {1, 10}) {
    SearchConfig cfg = quick(false);
    cfg.pibt_num = pibt_num;
    const auto a = solve_lacam(ins, cfg, 42, Deadline(10000));
    const auto b = solve_lacam(ins, cfg, 42, Deadline(10000));
    ASSERT_TRUE(a.solved());
    EXPECT_EQ(a.solution, b.solution);
    EXPECT_EQ(a.high_level_nodes, b.high_level_nodes);
    // Monte-Carlo samples have their own random streams: threads do not change the result.
    cfg.multi_thread = true;
    cfg.refiner = false;
    const auto c = solve_lacam(ins, cfg, 42, Deadline(10000));
    EXPECT_EQ(a.solution, c.solution);
  }
  // Anytime search that exhausts its space is deterministic too.
  const auto g = grid_of({"...", ".@.", "..."});
  const Instance tiny = instance_of(g, {{0, 0}, {2, 0}, {2, 2}}, {{2, 2}, {0, 2}, {0, 0}});
  const auto a = solve_lacam(tiny, quick(true), 9, Deadline(20000));
  const auto b = solve_lacam(tiny, quick(true), 9, Deadline(20000));
  EXPECT_EQ(a.solution, b.solution);
  EXPECT_EQ(a.iterations, b.iterations);
}

// The graph's memory budget (graph_memory_mb): before the first solution the graph
// grows as it must (the same first solution as without a budget); after it the top
// search restarts from its best plan (never worse, valid), and a recursive call stops
// at the budget with the solution it has.
TEST(Planner, GraphMemoryBudgetRestartsTheTopGraphAndStopsRecursiveCalls) {
  const Instance ins = test::random_instance(16, 16, 0.2, 40, 2);
  SearchConfig unbounded = quick(true);
  unbounded.objective = Objective::kLoss;
  unbounded.graph_memory_mb = 0;
  SearchConfig cfg = unbounded;
  const int budget = 200;  // nodes
  cfg.graph_memory_mb = budget * graph_node_bytes(ins.num_agents()) / 1e6;
  const auto a = solve_lacam(ins, cfg, 7, Deadline(600));
  const auto b = solve_lacam(ins, unbounded, 7, Deadline(600));
  ASSERT_TRUE(a.solved());
  EXPECT_FALSE(find_violation(ins, a.solution));
  EXPECT_EQ(a.cost, sum_of_loss(a.solution));
  EXPECT_LE(a.cost, a.cost_initial);
  EXPECT_GT(a.graph_restarts, 0);
  EXPECT_EQ(b.graph_restarts, 0);
  EXPECT_EQ(a.cost_initial, b.cost_initial);
  EXPECT_EQ(a.iterations_initial, b.iterations_initial);
  EXPECT_EQ(a.high_level_nodes_initial, b.high_level_nodes_initial);

  SearchConfig recursive = cfg;
  recursive.depth = 1;
  const auto c = solve_lacam(ins, recursive, 7, Deadline(20000));
  ASSERT_TRUE(c.solved());
  EXPECT_FALSE(find_violation(ins, c.solution));
  EXPECT_EQ(c.graph_restarts, 0);
  EXPECT_FALSE(c.exhausted);
  EXPECT_LE(c.high_level_nodes, std::max<long long>(budget, c.high_level_nodes_initial) + 1);
  EXPECT_LT(c.elapsed_ms, 20000);
}

TEST(Planner, AutoGraphMemoryBudgetFollowsTheTimeLimit) {
  SearchConfig cfg;
  EXPECT_EQ(cfg.graph_memory_mb, -1);  // auto by default
  EXPECT_DOUBLE_EQ(resolved_graph_memory_mb(cfg, 1000), 16);
  EXPECT_DOUBLE_EQ(resolved_graph_memory_mb(cfg, 10000), 20);
  EXPECT_DOUBLE_EQ(resolved_graph_memory_mb(cfg, 60000), 120);
  cfg.graph_memory_mb = 0;  // none
  EXPECT_DOUBLE_EQ(resolved_graph_memory_mb(cfg, 60000), 0);
  cfg.graph_memory_mb = 8;
  EXPECT_DOUBLE_EQ(resolved_graph_memory_mb(cfg, 60000), 8);
}

TEST(Planner, StartsFromAnArbitraryConfiguration) {
  const Instance ins = test::random_instance(16, 16, 0.2, 30, 8);
  const auto first = solve_lacam(ins, quick(false), 1, Deadline(5000));
  ASSERT_TRUE(first.solved());
  ASSERT_GT(first.solution.size(), 3u);
  Instance mid = ins;
  mid.starts = first.solution[first.solution.size() / 2];
  const DistTable dist(ins);  // same goals: the table is shared
  Planner planner(mid, dist, quick(false), 2);
  const auto r = planner.solve(Deadline(5000));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.solution.front(), mid.starts);
  EXPECT_FALSE(find_violation(mid, r.solution));
}

TEST(Planner, ImmediateDeadlineReturnsUnsolvedNotExhausted) {
  const Instance ins = test::random_instance(16, 16, 0.2, 30, 8);
  const auto r = solve_lacam(ins, SearchConfig(), 1, Deadline(0));
  EXPECT_FALSE(r.solved());
  EXPECT_FALSE(r.exhausted);
}

// A warm start: the given plan is the first solution, at once, and the anytime search
// (here with its LNS helpers) only improves on it.
TEST(Planner, InitialSolutionIsTheFirstAndOnlyImproved) {
  const Instance ins = test::random_instance(12, 12, 0.1, 20, 4);
  const SearchResult vanilla = solve_lacam(ins, SearchConfig::vanilla(), 2, Deadline(5000));
  ASSERT_TRUE(vanilla.solved());
  const int given = sum_of_loss(vanilla.solution);
  for (const bool star : {false, true}) {
    SearchConfig c;
    c.star = star;
    const DistTable dist(ins);
    Planner p(ins, dist, c, 7);
    p.set_initial_solution(vanilla.solution);
    const SearchResult r = p.solve(Deadline(star ? 300 : 5000));
    ASSERT_TRUE(r.solved()) << star;
    EXPECT_FALSE(find_violation(ins, r.solution)) << star;
    EXPECT_EQ(r.first_from, FirstSolutionFrom::kInitial);
    EXPECT_EQ(r.iterations_initial, 0);
    EXPECT_LE(r.cost_initial, given);  // merging may rewire it shorter, never longer
    EXPECT_LE(r.cost, r.cost_initial);
    if (!star) {
      EXPECT_EQ(r.iterations, 0);
    }
  }
}

TEST(Planner, InitialSolutionMustReachTheGoals) {
  const Instance ins = test::random_instance(10, 10, 0.1, 8, 6);
  const SearchResult vanilla = solve_lacam(ins, SearchConfig::vanilla(), 2, Deadline(5000));
  ASSERT_TRUE(vanilla.solved());
  ASSERT_GT(vanilla.solution.size(), 2u);
  Solution cut = vanilla.solution;
  cut.pop_back();
  const DistTable dist(ins);
  Planner p(ins, dist, quick(true), 1);
  p.set_initial_solution(cut);
  EXPECT_THROW(p.solve(Deadline(1000)), Error);
}

TEST(Planner, ResultFieldsFollowLacam3) {
  const Instance ins = test::random_instance(12, 12, 0.1, 10, 1);
  const auto r = solve_lacam(ins, quick(false), 1, Deadline(5000));
  const auto extra = result_extra_fields(r);
  std::vector<std::string> keys;
  for (const auto& kv : extra) keys.push_back(kv.first);
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "checkpoints", "comp_time_initial_solution", "cost_initial_solution",
                      "search_iteration", "num_high_level_node", "num_low_level_node",
                      "search_iteration_initial", "num_high_level_node_initial", "refine_steps",
                      "recursive_calls", "refine_conflicts", "refine_restarts", "graph_restarts",
                      "checkpoints_soc"}));
  EXPECT_EQ(extra[2].second, std::to_string(r.cost_initial));
  // The SoC profile: one value per checkpoint, as lacam3's loss profile.
  const std::string& soc = extra.back().second;
  EXPECT_EQ(static_cast<size_t>(std::count(soc.begin(), soc.end(), ',')), r.checkpoints.size());
  // The counts at the first solution: some search happened, and not more than in all.
  EXPECT_GT(r.iterations_initial, 0);
  EXPECT_LE(r.iterations_initial, r.iterations);
  EXPECT_GT(r.high_level_nodes_initial, 1);
  EXPECT_LE(r.high_level_nodes_initial, r.high_level_nodes);
}

}  // namespace
}  // namespace lagat

namespace lagat {
namespace {

TEST(Planner, ShortcutsNeverHurtAndKeepValidity) {
  for (uint64_t seed = 0; seed < 4; ++seed) {
    const Instance ins = test::random_instance(12, 12, 0.3, 60, seed);
    SearchConfig off = quick(false);
    off.shortcut = false;
    SearchConfig on = quick(false);
    const auto a = solve_lacam(ins, off, seed, Deadline(10000));
    const auto b = solve_lacam(ins, on, seed, Deadline(10000));
    ASSERT_TRUE(a.solved() && b.solved());
    EXPECT_FALSE(find_violation(ins, b.solution));
    EXPECT_LE(b.cost, a.cost);  // same search, then shortcuts merged in
  }
}

}  // namespace
}  // namespace lagat
