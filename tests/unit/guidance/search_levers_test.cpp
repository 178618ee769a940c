// LaGAT's search levers (docs/solve.md, "Search levers"): Monte-Carlo successors
// drawn from the model, confidence gating, space-utilisation hints and the
// deadline split, each as the solve runner applies it.
#include <gtest/gtest.h>

#include "guidance_cases.hpp"
#include "lagat/guidance/guided_preference.hpp"
#include "lagat/guidance/solve_runner.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/hnode.hpp"
#include "lagat/search/pibt.hpp"
#include "lagat/search/search_flags.hpp"

namespace lagat {
namespace {

using test::FixedModel;

// How often one agent in the middle of an open 5x5 map stays, over `draws` PIBT
// steps with guidance "stay 0.6, up 0.4" and the given sampling temperature.
double stay_share(double temperature, int draws) {
  Instance ins;
  ins.grid = test::grid_of({".....", ".....", ".....", ".....", "....."});
  ins.starts = test::config_of(*ins.grid, {{2, 2}});
  ins.goals = test::config_of(*ins.grid, {{4, 4}});
  const DistTable dist(ins);
  Guidance g;
  g.scores = {0.6f, 0.4f, 0.0f, 0.0f, 0.0f};
  Pibt pibt(ins, dist, 7, true, nullptr);
  pibt.set_sample_temperature(temperature);
  int stays = 0;
  for (int k = 0; k < draws; ++k) {
    Config to(1, kNoVertex);
    EXPECT_TRUE(pibt.step(ins.starts, to, {0}, StepPreference{&g, nullptr}));
    stays += to[0] == ins.starts[0];
  }
  return static_cast<double>(stays) / draws;
}

TEST(MonteCarloSuccessors, SortedOrderFollowsTheModelExactly) {
  EXPECT_DOUBLE_EQ(stay_share(0, 200), 1.0);
}

TEST(MonteCarloSuccessors, SampledOrderFollowsTheModelsProbabilities) {
  // p(stay) = 0.6 at T = 1; sharper at T = 0.25 (0.6^4 / (0.6^4 + 0.4^4) = 0.84); moves
  // the model gives 0 are never drawn first.
  const double t1 = stay_share(1.0, 2000);
  EXPECT_GT(t1, 0.55);
  EXPECT_LT(t1, 0.65);
  const double sharp = stay_share(0.25, 2000);
  EXPECT_GT(sharp, 0.80);
  EXPECT_LT(sharp, 0.88);
}

// 20 agents at the root of a search, and a model unsure about every one of them.
class ConfidenceGate : public ::testing::Test {
 protected:
  const Instance ins = test::random_instance(12, 12, 0.1, 20, 1);
  const DistTable dist{ins};
  std::mt19937_64 rng{1};
  HNode root{ins.starts, nullptr, 0, 0, dist, rng};
  FixedModel unsure{{0.3f, 0.2f, 0.2f, 0.2f, 0.1f}};
  GuidedPreference pref{unsure, ins, dist};
};

TEST_F(ConfidenceGate, DefersAgentsWhoseTopMoveIsUnlikely) {
  pref.set_confidence_gate(0.25);
  EXPECT_FALSE(pref.guide(root)->defers(0));  // top 0.3 >= 0.25: guided
  pref.set_confidence_gate(0.35);
  const auto g = pref.guide(root);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(g->defers(i));
  EXPECT_EQ(pref.stats().agents_deferred, 20);
  StepPreference step{g.get(), nullptr};
  EXPECT_FALSE(step.guided(0));
}

TEST_F(ConfidenceGate, TheTraceCountsDeferredAgentsAsUnguided) {
  SearchTrace trace;
  pref.set_trace(&trace);
  pref.set_confidence_gate(0.35);
  pref.guide(root);
  ASSERT_EQ(trace.rows().size(), 1u);
  EXPECT_EQ(trace.rows()[0].guided, 0);
  EXPECT_EQ(trace.rows()[0].unguided, 20);
}

TEST(ConfidenceGateSolve, AModelAlwaysUnsureStillSolves) {
  const Instance ins = test::random_instance(12, 12, 0.1, 20, 4);
  FixedModel unsure({0.3f, 0.2f, 0.2f, 0.2f, 0.1f});
  SolveOptions o;
  o.gate = 0.5;
  const SolveRun run = run_solver(ins, o, &unsure, 0, 800);
  ASSERT_TRUE(run.problem.empty()) << run.problem;
  ASSERT_TRUE(run.search.solved());
  EXPECT_FALSE(find_violation(ins, run.search.solution));
  EXPECT_EQ(*run.result.find("solver"), "lagat-gate0.5");
  EXPECT_EQ(std::stoll(*run.result.find("agents_deferred")), 20 * unsure.calls);
}

TEST(DeadlineSplit, NoModelCallsPastTheGuidedShare) {
  const Instance ins = test::random_instance(12, 12, 0.1, 20, 5);
  test::StayModel model;
  SolveOptions o;
  o.guide_share = 0;
  // No unguided rival: on a loaded machine it could find the first solution before the
  // search expanded a node, and the refinement expands none.
  o.fallback = false;
  const SolveRun run = run_solver(ins, o, &model, 0, 800);
  ASSERT_TRUE(run.search.solved());
  EXPECT_FALSE(find_violation(ins, run.search.solution));
  EXPECT_EQ(model.calls, 0);
  EXPECT_GT(std::stoll(*run.result.find("nodes_unguided")), 0);
  EXPECT_EQ(*run.result.find("solver"), "lagat-no-fallback-guided0");
}

TEST(SearchLevers, MonteCarloAndScatterSolveAndValidate) {
  const Instance ins = test::random_instance(14, 14, 0.1, 30, 6);
  test::CostToGoModel model;
  SolveOptions o;
  o.search.pibt_num = 4;
  o.temperature = 0.5;
  o.search.scatter = false;
  o.rival_scatter = false;
  const SolveRun run = run_solver(ins, o, &model, 2, 800);
  ASSERT_TRUE(run.problem.empty()) << run.problem;
  ASSERT_TRUE(run.search.solved());
  EXPECT_FALSE(find_violation(ins, run.search.solution));
  EXPECT_EQ(*run.result.find("solver"), "lagat-mc4-t0.5-no-scatter-no-rival-scatter");
  EXPECT_FALSE(search_config_for(o).rival_scatter);
  EXPECT_FALSE(search_config_for(o).scatter);
}

TEST(SearchLevers, NamesAndSearchConfig) {
  SolveOptions o;
  o.search.pibt_num = 8;
  o.gate = 0.3;
  o.guide_share = 0.2;
  EXPECT_EQ(o.name(), "lagat-mc8-gate0.3-guided0.2");
  const SearchConfig c = search_config_for(o);
  EXPECT_EQ(c.pibt_num, 8);
  EXPECT_DOUBLE_EQ(c.guided_sample_temperature, 1.0);
  EXPECT_TRUE(c.scatter && c.rival_scatter);  // the defaults
  o.search.pibt_num = 0;                      // auto: the model's own order (one PIBT run)
  o.temperature = 0.5;                        // no samples to draw: the temperature does not apply
  EXPECT_DOUBLE_EQ(search_config_for(o).guided_sample_temperature, 0);
  EXPECT_EQ(search_config_for(o).pibt_num, 1);
  EXPECT_EQ(o.name(), "lagat-gate0.3-guided0.2");
}

// solve --mode lacam-star and lagat with the expert's search options: the search they ask
// for, a name that says how it differs from the mode's defaults, and the settings
// recording it.
TEST(SearchLevers, LacamStarAndLagatTakeTheExpertsSearchOptions) {
  SolveOptions o;
  o.kind = SolverKind::kLacamStar;
  EXPECT_TRUE(search_config_for(o) == SearchConfig{});
  EXPECT_EQ(o.name(), "lacam-star");
  EXPECT_EQ(describe(o).find("search="), std::string::npos);
  o.search.pibt_num = 10;
  o.search.swap = false;
  o.search.scatter = false;  // --no-scatter: the same switch for lagat and lacam-star
  o.search.objective = Objective::kLoss;
  const SearchConfig c = search_config_for(o);
  EXPECT_EQ(c.pibt_num, 10);
  EXPECT_FALSE(c.swap || c.scatter);
  EXPECT_TRUE(c.refiner);
  EXPECT_EQ(c.objective, Objective::kLoss);
  EXPECT_EQ(o.name(), "lacam-star-loss-no-swap-no-scatter-pibt-num10");
  EXPECT_NE(describe(o).find(" search=[swap=0 scatter=0 pibt_num=10]"), std::string::npos)
      << describe(o);
  o.search.refiner = false;
  EXPECT_FALSE(search_config_for(o).refiner);
  // lagat runs the same settings with the model; refiner, pibt_num and scatter keep
  // lagat's own suffixes, the others are named as for lacam-star.
  o.kind = SolverKind::kLagat;
  o.search = SearchConfig{};
  EXPECT_EQ(search_config_for(o).pibt_num, 1);
  EXPECT_EQ(o.name(), "lagat");
  EXPECT_EQ(describe(o).find("search="), std::string::npos);
  o.search.refiner = false;
  o.search.pibt_num = 4;
  o.search.refiner_group_size = 16;
  o.search.swap = false;
  const SearchConfig g = search_config_for(o);
  EXPECT_FALSE(g.refiner || g.swap);
  EXPECT_EQ(g.pibt_num, 4);
  EXPECT_EQ(g.refiner_group_size, 16);
  EXPECT_TRUE(g.unguided_rival && g.rival_scatter);
  EXPECT_EQ(o.name(), "lagat-no-swap-refiner-group-size16-no-lns-mc4");
  EXPECT_NE(describe(o).find(" lns=0 fallback=1 samples=4 "), std::string::npos) << describe(o);
  EXPECT_NE(describe(o).find(" search=[swap=0 refiner_group_size=16]"), std::string::npos)
      << describe(o);
}

}  // namespace
}  // namespace lagat
