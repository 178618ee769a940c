#include "lagat/refine/bandit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numeric>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/refine/neighborhood.hpp"
#include "lagat/util/error.hpp"
#include "refine_cases.hpp"

namespace lagat {
namespace {

TEST(ThompsonBandit, BetaDrawsLieInTheUnitIntervalAroundTheMean) {
  std::mt19937_64 rng(5);
  double sum = 0;
  for (int k = 0; k < 4000; ++k) {
    const double d = sample_beta(3, 7, rng);
    ASSERT_GE(d, 0.0);
    ASSERT_LE(d, 1.0);
    sum += d;
  }
  EXPECT_NEAR(sum / 4000, 0.3, 0.02);
}

TEST(ThompsonBandit, LearnsTheArmThatPays) {
  std::mt19937_64 rng(7);
  ThompsonBandit b(4);
  const double pays[] = {0.1, 0.2, 0.8, 0.3};
  std::bernoulli_distribution coin;
  int late_best = 0;
  for (int t = 0; t < 2000; ++t) {
    const int arm = b.pick(rng);
    b.update(arm, std::bernoulli_distribution(pays[arm])(rng) ? 1.0 : 0.0);
    if (t >= 1000 && arm == 2) ++late_best;
  }
  EXPECT_GT(late_best, 850);
  EXPECT_GT(b.mean(2), b.mean(0));
  EXPECT_GT(b.mean(2), b.mean(3));
  (void)coin;
}

TEST(ThompsonBandit, RewardsAreClampedAndResetForgets) {
  ThompsonBandit b(2);
  b.update(0, 5.0);   // counts as 1
  b.update(1, -3.0);  // counts as 0
  EXPECT_DOUBLE_EQ(b.mean(0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(b.mean(1), 1.0 / 3.0);
  b.reset(3);
  EXPECT_EQ(b.arms(), 3);
  EXPECT_DOUBLE_EQ(b.mean(0), 0.5);
}

TEST(ThompsonBandit, PickIsDeterministicGivenTheSeed) {
  ThompsonBandit b(5);
  for (int k = 0; k < 5; ++k) b.update(k, 0.2 * k);
  std::mt19937_64 r1(99), r2(99);
  for (int t = 0; t < 100; ++t) ASSERT_EQ(b.pick(r1), b.pick(r2));
  std::mt19937_64 r3(1);
  for (int t = 0; t < 100; ++t) ASSERT_LT(b.pick(r3, 2), 2);  // limit: the first two arms
}

TEST(RewardScale, DividesByTheLargestGainSoFar) {
  RewardScale s;
  EXPECT_DOUBLE_EQ(s(0), 0);
  EXPECT_DOUBLE_EQ(s(4), 1);
  EXPECT_DOUBLE_EQ(s(2), 0.5);
  EXPECT_DOUBLE_EQ(s(8), 1);
  EXPECT_DOUBLE_EQ(s(4), 0.5);
}

using Case = test::RefineCase;

Case make_case(uint64_t seed, int agents) { return test::refine_case(seed, 12, 0.15, agents, 3); }

std::vector<int> delays(const Case& c, const Paths& paths) {
  std::vector<int> d(c.ins.num_agents());
  for (int i = 0; i < c.ins.num_agents(); ++i)
    d[i] = static_cast<int>(paths[i].size()) - 1 - c.dist->get(i, c.ins.starts[i]);
  return d;
}

// A case's plan as a session holds it: paths, their collision table and the delays.
struct Planned {
  Case c;
  Paths paths;
  CollisionTable ct;
  std::vector<int> d;
  Planned(uint64_t seed, int agents)
      : c(make_case(seed, agents)), paths(to_paths(c.plan)), ct(c.ins.grid->num_vertices()) {
    for (int i = 0; i < c.ins.num_agents(); ++i) ct.enroll(i, paths[i]);
    d = delays(c, paths);
  }
};

TEST(GroupSelector, SizeBanditDrawsPowersOfTwoUpToTheLargestGroup) {
  Planned p(3, 20);
  auto& [c, paths, ct, d] = p;
  GroupRules rules;
  rules.min_size = 2;
  rules.max_size = 12;
  rules.size_rule = GroupSizeRule::kBandit;
  GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
  EXPECT_EQ(sel.size_arms(), (std::vector<int>{2, 4, 8, 12}));
  std::mt19937_64 rng(1);
  std::vector<int> group;
  for (int t = 0; t < 200; ++t) {
    sel.pick(Neighborhood::kRandom, paths, d, ct, rng, &group);
    const auto& arms = sel.size_arms();
    ASSERT_NE(std::find(arms.begin(), arms.end(), sel.last_size()), arms.end());
    ASSERT_EQ(static_cast<int>(group.size()), sel.last_size());
    // Groups of 8 pay, the others do not: the bandit learns it.
    sel.report(sel.last_size() == 8 ? 10 : 0, 100);
  }
  EXPECT_GT(sel.size_bandit(Neighborhood::kRandom).mean(2),
            sel.size_bandit(Neighborhood::kRandom).mean(0));
}

TEST(GroupSelector, ThompsonSeedIsOneOfTheTopKMostDelayed) {
  Planned p(8, 30);
  auto& [c, paths, ct, d] = p;
  for (int i = 0; i < c.ins.num_agents(); ++i) d[i] = i;  // agent i delayed by i
  GroupRules rules;
  rules.max_size = 4;
  rules.seed_rule = SeedRule::kThompson;
  rules.seed_top_k = 5;
  GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
  std::mt19937_64 rng(4);
  std::vector<int> group;
  for (int t = 0; t < 300; ++t) {
    sel.pick(Neighborhood::kAgentWalk, paths, d, ct, rng, &group);
    ASSERT_GE(sel.last_seed(), 25) << "step " << t;  // agents 25..29 are the top 5
    ASSERT_EQ(group.front(), sel.last_seed());
    sel.report(sel.last_seed() == 27 ? 3 : 0, 50);  // only agent 27's groups pay
  }
  EXPECT_GT(sel.seed_success(27), sel.seed_success(29));
  EXPECT_GT(sel.seed_success(27), sel.seed_success(25));
}

TEST(GroupSelector, TabuSeedSweepsTheDelayedAgentsMostDelayedFirst) {
  Planned p(8, 30);
  auto& [c, paths, ct, d] = p;
  std::fill(d.begin(), d.end(), 0);
  for (int i = 20; i < 30; ++i) d[i] = i % 7 + 1;  // ten delayed agents, ties among them
  GroupRules rules;
  rules.min_size = rules.max_size = 4;
  rules.seed_rule = SeedRule::kTabu;
  GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
  std::mt19937_64 rng(4);
  std::vector<int> group;
  // Most delayed first, ties by index: delays 7 (20, 27), 6 (26), 5 (25), 4 (24), 3 (23),
  // 2 (22, 29), 1 (21, 28); then nobody delayed is left: no seed, and the sweep restarts.
  const std::vector<int> sweep = {20, 27, 26, 25, 24, 23, 22, 29, 21, 28, -1, 20, 27};
  for (int expected : sweep) {
    sel.pick(Neighborhood::kAgentWalk, paths, d, ct, rng, &group);
    ASSERT_EQ(sel.last_seed(), expected);
    ASSERT_EQ(static_cast<int>(group.size()), 4);
    if (expected >= 0) {
      ASSERT_EQ(group.front(), expected);
    }
    sel.report(0, 10);
  }
}

// MAPF-LNS's walks: the group starts at the seed, holds distinct agents, and the same
// random state gives the same group.
TEST(GroupSelector, SeedWalksStartAtTheSeedAndRepeatGivenTheSeed) {
  Planned p(6, 40);
  auto& [c, paths, ct, d] = p;
  GroupRules rules;
  rules.min_size = rules.max_size = 6;
  rules.walk_rule = WalkRule::kSeed;
  int walked = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<int> a, b;
    for (std::vector<int>* g : {&a, &b}) {
      GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
      std::mt19937_64 rng(seed);
      sel.pick(Neighborhood::kAgentWalk, paths, d, ct, rng, g);
      if (sel.last_seed() >= 0) {
        ASSERT_EQ(g->front(), sel.last_seed());
        ++walked;
      }
    }
    ASSERT_EQ(a, b) << "seed " << seed;
    ASSERT_EQ(static_cast<int>(a.size()), 6);
    std::vector<int> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
  }
  EXPECT_GT(walked, 0);
}

TEST(GroupSelector, GroupSizesStayWithinTheRange) {
  Planned p(3, 20);
  auto& [c, paths, ct, d] = p;
  for (int lo : {1, 5, 8, 40}) {
    GroupRules rules;
    rules.min_size = lo;
    rules.max_size = 8;
    GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
    std::mt19937_64 rng(9);
    std::vector<int> group;
    std::vector<int> seen(9, 0);
    for (int t = 0; t < 300; ++t) {
      sel.pick(Neighborhood::kAdaptive, paths, d, ct, rng, &group);
      ASSERT_EQ(static_cast<int>(group.size()), sel.last_size());
      ++seen[sel.last_size()];
    }
    const int first = std::min(lo, 8);  // a minimum above the maximum is capped
    for (int s = 1; s <= 8; ++s)
      EXPECT_EQ(seen[s] > 0, s >= first) << "min " << lo << " size " << s;
  }
}

TEST(GroupSelector, BanditHeuristicIsOneOfTheThreeAndIsReported) {
  Planned p(5, 16);
  auto& [c, paths, ct, d] = p;
  GroupRules rules;
  rules.min_size = 1;
  rules.max_size = 6;
  GroupSelector sel(*c.dist, c.ins.num_agents(), rules);
  std::mt19937_64 rng(2);
  std::vector<int> group;
  int map_area = 0;
  for (int t = 0; t < 400; ++t) {
    const Neighborhood used = sel.pick(Neighborhood::kBandit, paths, d, ct, rng, &group);
    ASSERT_TRUE(used == Neighborhood::kRandom || used == Neighborhood::kAgentWalk ||
                used == Neighborhood::kMapArea);
    sel.report(used == Neighborhood::kMapArea ? 5 : 0, 10);
    if (t >= 200 && used == Neighborhood::kMapArea) ++map_area;
  }
  EXPECT_GT(map_area, 150);
}

TEST(GroupSelector, NamesParseBack) {
  for (Neighborhood n : {Neighborhood::kAdaptive, Neighborhood::kBandit, Neighborhood::kRandom,
                         Neighborhood::kAgentWalk, Neighborhood::kMapArea})
    EXPECT_EQ(parse_neighborhood(to_string(n)), n);
  EXPECT_EQ(parse_group_size_rule("bandit"), GroupSizeRule::kBandit);
  EXPECT_EQ(parse_seed_rule("thompson"), SeedRule::kThompson);
  EXPECT_EQ(parse_seed_rule("learned"), SeedRule::kLearned);
  EXPECT_EQ(parse_seed_rule(to_string(SeedRule::kTabu)), SeedRule::kTabu);
  EXPECT_EQ(parse_walk_rule(to_string(WalkRule::kSeed)), WalkRule::kSeed);
  EXPECT_THROW(parse_walk_rule("agents"), Error);
  EXPECT_THROW(parse_seed_rule("best"), Error);
}

// The learning rules inside a session: never invalid nor worse, and the same seed
// gives the same plan (their rewards count SIPP expansions, not time).
TEST(LnsSession, BanditRulesAreValidAndDeterministicGivenTheSeed) {
  for (uint64_t seed : {1, 2, 3}) {
    Case c = make_case(seed, 24);
    RefinerConfig cfg;
    cfg.objective = Objective::kSoc;
    cfg.max_group_size = 8;
    cfg.neighborhood = Neighborhood::kBandit;
    cfg.group_size_rule = GroupSizeRule::kBandit;
    cfg.seed_rule = SeedRule::kThompson;
    cfg.seed_top_k = 6;
    LnsSession a(c.ins, *c.dist, c.plan, cfg), b(c.ins, *c.dist, c.plan, cfg);
    std::mt19937_64 ra(seed), rb(seed);
    int soc = sum_of_costs(c.plan);
    for (int step = 0; step < 150; ++step) {
      a.step(ra, {});
      b.step(rb, {});
      const Solution next = a.solution();
      ASSERT_FALSE(find_violation(c.ins, next)) << "seed " << seed << " step " << step;
      ASSERT_LE(sum_of_costs(next), soc);
      soc = sum_of_costs(next);
      ASSERT_EQ(a.cost(), b.cost()) << "seed " << seed << " step " << step;
    }
    EXPECT_EQ(a.solution(), b.solution());
    EXPECT_LT(soc, sum_of_costs(c.plan));
  }
}

}  // namespace
}  // namespace lagat
