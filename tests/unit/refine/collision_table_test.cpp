#include "lagat/refine/collision_table.hpp"

#include <gtest/gtest.h>

namespace lagat {
namespace {

TEST(CollisionTable, TracksOccupancyRestingAndHorizon) {
  CollisionTable ct(10);
  EXPECT_EQ(ct.horizon(), 0);
  const Path a{0, 1, 2};
  const Path b{5, 5, 6, 7, 8};
  ct.enroll(0, a);
  ct.enroll(1, b);
  EXPECT_EQ(ct.horizon(), 5);
  EXPECT_EQ(ct.agent_at(0, 0), 0);
  EXPECT_EQ(ct.agent_at(1, 1), 0);
  EXPECT_EQ(ct.agent_at(2, 2), 0);
  EXPECT_EQ(ct.agent_at(2, 1000), 0);  // rests at its goal forever
  EXPECT_EQ(ct.agent_at(2, 1), -1);
  EXPECT_EQ(ct.rest_from(2), 2);
  EXPECT_EQ(ct.rest_from(8), 4);
  EXPECT_EQ(ct.rest_from(3), CollisionTable::kNever);
  EXPECT_EQ(ct.agent_at(5, 1), 1);
  EXPECT_FALSE(ct.occupied(5, 2));
  ct.clear(1, b);
  EXPECT_EQ(ct.horizon(), 3);
  EXPECT_FALSE(ct.occupied(8, 100));
  EXPECT_EQ(ct.rest_from(8), CollisionTable::kNever);
  ct.clear(0, a);
  EXPECT_EQ(ct.horizon(), 0);
  for (int v = 0; v < 10; ++v) EXPECT_FALSE(ct.occupied(v, 0));
}

TEST(CollisionTable, DetectsSwaps) {
  CollisionTable ct(4);
  ct.enroll(0, Path{1, 0});
  EXPECT_TRUE(ct.swap_conflict(0, 1, 0));   // 0->1 while agent 0 goes 1->0
  EXPECT_FALSE(ct.swap_conflict(2, 1, 0));  // a follow-on move is no swap
  EXPECT_FALSE(ct.swap_conflict(0, 1, 1));
}

TEST(CollisionTable, GrowsForLongPaths) {
  CollisionTable ct(3);
  Path p(500, 1);
  p.back() = 2;
  ct.enroll(7, p);
  EXPECT_EQ(ct.agent_at(1, 498), 7);
  EXPECT_EQ(ct.agent_at(2, 499), 7);
  EXPECT_EQ(ct.horizon(), 500);
  ct.clear(7, p);
  EXPECT_FALSE(ct.occupied(1, 498));
}

TEST(CollisionTable, BlocksAFreePointUntilUnblocked) {
  CollisionTable ct(10);
  ct.enroll(0, Path{0, 1, 2, 3});  // rests at 3 from t = 3
  const uint32_t version = ct.version(5);
  EXPECT_TRUE(ct.block(5, 2));
  EXPECT_EQ(ct.agent_at(5, 2), CollisionTable::kBlocked);
  EXPECT_TRUE(ct.occupied(5, 2));
  EXPECT_FALSE(ct.occupied(5, 1));
  EXPECT_NE(ct.version(5), version);  // SIPP's cached intervals of 5 are stale
  EXPECT_FALSE(ct.block(1, 1));       // agent 0 is there
  EXPECT_FALSE(ct.block(3, 3));       // agent 0 rests there
  EXPECT_FALSE(ct.block(6, 4));       // at the horizon: SIPP would not see it
  EXPECT_FALSE(ct.block(6, -1));
  ct.unblock(5, 2);
  EXPECT_FALSE(ct.occupied(5, 2));
  EXPECT_EQ(ct.agent_at(1, 1), 0);
}

}  // namespace
}  // namespace lagat
