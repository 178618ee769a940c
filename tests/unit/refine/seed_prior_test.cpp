#include "lagat/refine/seed_prior.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/refine/neighborhood.hpp"
#include "lagat/refine/seed_features.hpp"
#include "refine_cases.hpp"

namespace lagat {
namespace {

using Case = test::RefineCase;

Case make_case(uint64_t seed, int agents) { return test::refine_case(seed, 12, 0.15, agents, 3); }

CollisionTable table_of(const Case& c, const Paths& paths) {
  CollisionTable ct(c.ins.grid->num_vertices());
  for (int i = 0; i < c.ins.num_agents(); ++i) ct.enroll(i, paths[i]);
  return ct;
}

TEST(CollisionTable, VisitsCountTheTimesPathsAreAtAVertex) {
  auto grid = test::grid_of({"....", "...."});
  CollisionTable ct(grid->num_vertices());
  const Path a = {0, 1, 1, 2}, b = {4, 5, 5, 6};
  ct.enroll(0, a);
  ct.enroll(1, b);
  EXPECT_EQ(ct.visits(1), 2);
  EXPECT_EQ(ct.visits(5), 2);
  EXPECT_EQ(ct.visits(2), 1);  // resting after the path's end is not a visit
  EXPECT_EQ(ct.visits(3), 0);
  ct.clear(0, a);
  EXPECT_EQ(ct.visits(1), 0);
  EXPECT_EQ(ct.visits(5), 2);
}

// Features computed by hand on a 1 x 5 corridor with a crossing agent.
TEST(SeedFeatures, MatchAHandComputedCase) {
  auto grid = test::grid_of({".....", "..@.."});
  // Agent 0: (0,0) -> (4,0) along row 0, waiting once at (1,0) (delay 1).
  // Agent 1: (0,1) -> (1,1), waits, then (1,0), its goal, after agent 0 has passed.
  Instance ins = test::instance_of(grid, {{0, 0}, {0, 1}}, {{4, 0}, {1, 0}});
  DistTable dist(ins);
  auto at = [&](int x, int y) { return grid->vertex(Cell{x, y}); };
  const VertexId x0 = at(0, 0), x1 = at(1, 0), x2 = at(2, 0), x3 = at(3, 0), x4 = at(4, 0),
                 y0 = at(0, 1), y1 = at(1, 1);
  Paths paths = {{x0, x1, x1, x2, x3, x4}, {y0, y1, y1, y1, x1}};
  CollisionTable ct(grid->num_vertices());
  ct.enroll(0, paths[0]);
  ct.enroll(1, paths[1]);
  const std::vector<int> delay = {1, 2};
  const SeedFeatures f = seed_features(0, paths, delay, dist, ct, 1, 4);
  EXPECT_FLOAT_EQ(f[0], std::log1p(1.0f));         // log_delay
  EXPECT_FLOAT_EQ(f[1], 1.0f / 5.0f);              // delay / (1 + 4)
  EXPECT_FLOAT_EQ(f[2], std::log1p(4.0f));         // log_distance
  EXPECT_FLOAT_EQ(f[3], 1.0f / 5.0f);              // one wait in 5 steps
  EXPECT_FLOAT_EQ(f[4], std::log1p(2.0f / 6.0f));  // agent 1's visit of x1, seen at t = 1, 2
  // Degrees: x0 2, x1 3 (x0, x2, y1), x1, x2 2 (x1, x3; (2,1) blocked), x3 3, x4 2.
  EXPECT_FLOAT_EQ(f[5], (2 + 3 + 3 + 2 + 3 + 2) / 6.0f / 4.0f);
  EXPECT_FLOAT_EQ(f[6], 3.0f / 6.0f);  // x0, x2, x4
  EXPECT_FLOAT_EQ(f[7], 0.25f);        // rank 1 of 4
  EXPECT_FLOAT_EQ(f[8], 0.0f);         // nobody crosses (4,0)
  const SeedFeatures g = seed_features(1, paths, delay, dist, ct, 0, 4);
  EXPECT_FLOAT_EQ(g[8], std::log1p(2.0f));  // agent 0 is at x1 twice
  EXPECT_EQ(seed_feature_names().size(), static_cast<size_t>(kSeedFeatureCount));
  // The model's features: unknown without signals, else the agent's.
  EXPECT_TRUE(std::isnan(f[kModelNllFeature]));
  EXPECT_TRUE(std::isnan(f[kModelWantsMoveFeature]));
  ModelSignals s;
  s.nll = {0.5f, 1.5f};
  s.wants_move = {0.25f, 0.75f};
  SeedFeatures h = g;
  set_model_features(1, &s, &h);
  EXPECT_FLOAT_EQ(h[kModelNllFeature], 1.5f);
  EXPECT_FLOAT_EQ(h[kModelWantsMoveFeature], 0.75f);
  set_model_features(1, nullptr, &h);
  EXPECT_TRUE(std::isnan(h[kModelNllFeature]));
}

TEST(SeedPrior, ProbabilityIsTheLogisticOfTheStandardisedDotProduct) {
  SeedPrior p;
  p.scale.fill(2);
  p.mean.fill(1);
  p.weights[0] = 3;
  p.bias = -1;
  SeedFeatures f{};
  f[0] = 3;  // (3 - 1) / 2 = 1 -> z = 3 - 1 = 2
  EXPECT_NEAR(p.logit(f), 2.0, 1e-12);
  EXPECT_NEAR(p.probability(f), 1 / (1 + std::exp(-2.0)), 1e-12);
  f[0] = -1e4;  // no overflow far out
  EXPECT_GE(p.probability(f), 0.0);
  EXPECT_LT(p.probability(f), 1e-100);
  // An unknown (NaN) feature counts as its training mean; a prior fitted on the plan's
  // features alone ignores the model's.
  p.weights[kModelNllFeature] = 2;
  f[0] = 3;
  f[kModelNllFeature] = std::nanf("");
  EXPECT_NEAR(p.logit(f), 2.0, 1e-12);
  EXPECT_TRUE(p.uses_model());
  f[kModelNllFeature] = 5;  // (5 - 1) / 2 = 2 -> z = 2 + 4
  EXPECT_NEAR(p.logit(f), 6.0, 1e-12);
  p.features = kSeedPlanFeatureCount;
  EXPECT_NEAR(p.logit(f), 2.0, 1e-12);
  EXPECT_FALSE(p.uses_model());
}

// The board hands the refinement's plan to a waiting worker only, and the refinement
// reads the latest signals without waiting.
TEST(SeedSignalBoard, OffersWhenWantedAndPublishes) {
  SeedSignalBoard board;
  EXPECT_EQ(board.latest(), nullptr);
  const Paths a = {{1, 2}, {3}}, b = {{4}, {5}};
  board.offer(a);
  board.offer(b);  // the worker has not taken a yet: dropped
  EXPECT_EQ(board.plans_offered(), 1);
  Paths got;
  ASSERT_TRUE(board.take_plan(&got));
  EXPECT_EQ(got, a);
  board.offer(b);  // busy (taken, not yet published): dropped
  EXPECT_EQ(board.plans_offered(), 1);
  ModelSignals s;
  s.nll = {1, 2};
  s.wants_move = {0, 1};
  board.publish(s);
  ASSERT_NE(board.latest(), nullptr);
  EXPECT_EQ(board.latest()->nll, s.nll);
  EXPECT_EQ(board.latest()->plan, 1);
  EXPECT_TRUE(board.wait_for_signals());
  board.offer(b);
  EXPECT_EQ(board.plans_offered(), 2);
  board.close();
  EXPECT_FALSE(board.take_plan(&got));  // closed: the worker stops
  board.offer(a);
  EXPECT_EQ(board.plans_offered(), 2);
}

TEST(MostDelayed, TakesTheTopKByDelayThenIndex) {
  std::vector<int> out;
  most_delayed({0, 3, 5, 3, 0, 1}, 3, &out);
  EXPECT_EQ(out, (std::vector<int>{2, 1, 3}));
  most_delayed({0, 3, 5, 3, 0, 1}, 10, &out);
  EXPECT_EQ(out, (std::vector<int>{2, 1, 3, 5}));
  most_delayed({0, 0}, 4, &out);
  EXPECT_TRUE(out.empty());
}

// A prior that likes one agent makes the learned rule seed from it far more often than
// the plain Thompson rule does, and the rule is deterministic given the seed.
TEST(GroupSelector, LearnedPriorSteersTheSeedAndIsDeterministic) {
  Case c = make_case(8, 30);
  const Paths paths = to_paths(c.plan);
  CollisionTable ct = table_of(c, paths);
  std::vector<int> d(c.ins.num_agents());
  for (int i = 0; i < c.ins.num_agents(); ++i) d[i] = 1 + i % 3;  // ties: the prior decides
  auto prior = std::make_shared<SeedPrior>();
  prior->scale.fill(1);
  prior->weights[7] = -40;  // strongly prefers delay_rank 0
  prior->strength = 50;
  auto count_first = [&](SeedRule rule, uint64_t seed, std::vector<int>* seeds) {
    GroupRules rules;
    rules.max_size = 4;
    rules.seed_rule = rule;
    rules.seed_top_k = 8;
    rules.prior = prior;
    GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
    std::mt19937_64 rng(seed);
    std::vector<int> group, top;
    most_delayed(d, 8, &top);
    int first = 0;
    for (int t = 0; t < 300; ++t) {
      sel.pick(Neighborhood::kAgentWalk, paths, d, ct, rng, &group);
      seeds->push_back(sel.last_seed());
      first += sel.last_seed() == top.front();
      sel.report(0, 10);
    }
    return first;
  };
  std::vector<int> a, b, plain;
  const int learned_first = count_first(SeedRule::kLearned, 4, &a);
  count_first(SeedRule::kLearned, 4, &b);
  EXPECT_EQ(a, b);
  const int thompson_first = count_first(SeedRule::kThompson, 4, &plain);
  EXPECT_GT(learned_first, thompson_first + 50);
}

// With a prior on the model's features only, the learned rule follows the signals the
// board holds (and offers it the plan), deterministically given the seed.
TEST(GroupSelector, LearnedPriorReadsTheModelSignals) {
  Case c = make_case(8, 30);
  const int n = c.ins.num_agents();
  const Paths paths = to_paths(c.plan);
  CollisionTable ct = table_of(c, paths);
  std::vector<int> d(n, 2);  // all tied: only the signals tell them apart
  std::vector<int> top;
  most_delayed(d, 8, &top);
  auto prior = std::make_shared<SeedPrior>();
  prior->scale.fill(1);
  prior->weights[kModelNllFeature] = 40;  // strongly prefers a high model nll
  prior->strength = 50;
  // How often `agent` seeds 300 groups when the signals single out `favourite`.
  auto seeds_from = [&](int favourite, int agent, std::vector<int>* seeds) {
    auto board = std::make_shared<SeedSignalBoard>();
    ModelSignals s;
    s.nll.assign(n, 0.0f);
    s.wants_move.assign(n, 0.0f);
    s.nll[favourite] = 1;
    board->publish(s);
    GroupRules rules;
    rules.max_size = 4;
    rules.seed_rule = SeedRule::kLearned;
    rules.seed_top_k = 8;
    rules.prior = prior;
    rules.signals = board;
    GroupSelector sel(*c.dist, n, rules);
    std::mt19937_64 rng(6);
    std::vector<int> group;
    int count = 0;
    for (int t = 0; t < 300; ++t) {
      sel.pick(Neighborhood::kAgentWalk, paths, d, ct, rng, &group);
      seeds->push_back(sel.last_seed());
      count += sel.last_seed() == agent;
      sel.report(0, 10);
    }
    EXPECT_EQ(board->plans_offered(), 1);  // offered once; nobody took it
    return count;
  };
  std::vector<int> a, b, other;
  const int favoured = seeds_from(top[5], top[5], &a);
  seeds_from(top[5], top[5], &b);
  EXPECT_EQ(a, b);
  const int not_favoured = seeds_from(top[2], top[5], &other);
  EXPECT_GT(favoured, 70);  // the prior arm is drawn about half the time
  EXPECT_GT(favoured, not_favoured + 50);
}

// try_seeds leaves the plan as it was, reports non-negative gains, and repeats given the
// same random state.
TEST(LnsSession, TrySeedsIsCounterfactual) {
  Case c = make_case(5, 24);
  RefinerConfig cfg;
  cfg.objective = Objective::kSoc;
  LnsSession session(c.ins, *c.dist, c.plan, cfg);
  const Paths before = session.paths();
  const int cost = session.cost();
  std::vector<int> seeds;
  most_delayed(session.delays(), 6, &seeds);
  ASSERT_GE(seeds.size(), 2u);
  std::mt19937_64 rng(3), again(3);
  const StopCondition stop;
  const std::vector<SeedTrial> t1 = session.try_seeds(seeds, 4, rng, stop);
  EXPECT_EQ(session.paths(), before);
  EXPECT_EQ(session.cost(), cost);
  const std::vector<SeedTrial> t2 = session.try_seeds(seeds, 4, again, stop);
  ASSERT_EQ(t1.size(), seeds.size());
  int improved = 0;
  for (size_t k = 0; k < t1.size(); ++k) {
    EXPECT_EQ(t1[k].seed, seeds[k]);
    EXPECT_EQ(t1[k].gain, t2[k].gain);
    EXPECT_GE(t1[k].gain, 0);
    EXPECT_LE(t1[k].group_size, 4);
    improved += t1[k].gain > 0;
  }
  EXPECT_GT(improved, 0);  // a plan delayed by 3 steps at the start: most groups gain
  // The session still steps normally afterwards, and its plan stays valid.
  for (int k = 0; k < 50; ++k) session.step(rng, stop);
  EXPECT_FALSE(find_violation(c.ins, session.solution()).has_value());
}

}  // namespace
}  // namespace lagat
