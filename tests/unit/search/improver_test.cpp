#include "lagat/search/improver.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace lagat {
namespace {

TEST(RecursiveShare, IsTheConfiguredRateUntilBothKindsHaveRun) {
  SearchConfig cfg;
  cfg.recursive_rate = 0.2;
  HelperYield y;
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.2);
  y.refine_ms = 500;
  y.refine_gain = 40;
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.2);  // no recursive call yet
}

TEST(RecursiveShare, FollowsTheLossRemovedPerMillisecond) {
  SearchConfig cfg;
  cfg.recursive_rate = 0.2;
  cfg.recursive_rate_max = 0.9;
  HelperYield y;
  y.recursive_ms = 1000;
  y.refine_ms = 1000;
  y.recursive_gain = 299;  // (299 + 1) / 1000 against (99 + 1) / 1000: 3/4
  y.refine_gain = 99;
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.75);
  y.recursive_gain = 1e6;  // recursion removes nearly everything: capped
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.9);
  y.recursive_gain = 0;  // recursion useless: never below lacam3's rate
  y.refine_gain = 1e6;
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.2);
}

TEST(RecursiveShare, FixedWhenAdaptationIsOff) {
  SearchConfig cfg;
  cfg.recursive_rate = 0.3;
  cfg.recursive_adaptive = false;
  HelperYield y{1e6, 100, 0, 100};
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.3);
  EXPECT_FALSE(SearchConfig::vanilla().recursive_adaptive);
}

TEST(RecursiveShare, AMaximumBelowTheRateKeepsTheRate) {
  SearchConfig cfg;
  cfg.recursive_rate = 0.5;
  cfg.recursive_rate_max = 0.1;
  HelperYield y{1e6, 100, 0, 100};
  EXPECT_DOUBLE_EQ(recursive_share(cfg, y), 0.5);
}

// The start race halves its candidates (rounded up) until one is left.
TEST(RaceRoundSizes, HalvesTheCandidatesUntilOneIsLeft) {
  EXPECT_TRUE(race_round_sizes(0).empty());
  EXPECT_TRUE(race_round_sizes(1).empty());
  EXPECT_EQ(race_round_sizes(2), (std::vector<int>{2}));
  EXPECT_EQ(race_round_sizes(4), (std::vector<int>{4, 2}));
  EXPECT_EQ(race_round_sizes(5), (std::vector<int>{5, 3, 2}));
  EXPECT_EQ(race_round_sizes(8), (std::vector<int>{8, 4, 2}));
}

// Fresh plans: at most `at_once` slots held at a time (0: any number); a released slot
// is free again, and a moved-from slot releases nothing.
TEST(FreshPlanSlot, HoldsAtMostAtOnceSlots) {
  std::atomic<int> running{0};
  {
    FreshPlanSlot a(&running, 1);
    EXPECT_TRUE(a.held());
    FreshPlanSlot b(&running, 1);
    EXPECT_FALSE(b.held());
    EXPECT_EQ(running.load(), 1);
    FreshPlanSlot c;
    c = std::move(a);
    EXPECT_TRUE(c.held());
    EXPECT_FALSE(a.held());
    EXPECT_EQ(running.load(), 1);
  }
  EXPECT_EQ(running.load(), 0);
  FreshPlanSlot d(&running, 1);
  EXPECT_TRUE(d.held());
  FreshPlanSlot e(&running, 2);
  EXPECT_TRUE(e.held());
  FreshPlanSlot f(&running, 2);
  EXPECT_FALSE(f.held());
  FreshPlanSlot g(&running, 0), h(&running, 0);
  EXPECT_TRUE(g.held() && h.held());
  EXPECT_EQ(running.load(), 4);
}

}  // namespace
}  // namespace lagat
