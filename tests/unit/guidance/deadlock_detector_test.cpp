// Algorithm 2 (docs/design.md §7): each of the three conditions, the unguided set, the
// constraint reset and the reinsertion (reopen), the depth limit.
#include "lagat/guidance/deadlock_detector.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "guidance_cases.hpp"
#include "lagat/search/hnode.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

// Open 5x5 grid; agent 0's goal is (4,4), agent 1's is (0,0), agent 2's is (2,2).
class Deadlock : public ::testing::Test {
 protected:
  std::shared_ptr<const Grid> grid = test::grid_of({".....", ".....", ".....", ".....", "....."});
  Config goals = test::config_of(*grid, {{4, 4}, {0, 0}, {2, 2}});
  Instance ins = make_instance();
  DistTable dist{grid, goals};
  std::mt19937_64 rng{1};
  std::vector<std::unique_ptr<Config>> configs;
  std::vector<std::unique_ptr<HNode>> nodes;

  Instance make_instance() {
    Instance i;
    i.grid = grid;
    i.goals = goals;
    i.starts = test::config_of(*grid, {{1, 1}, {1, 2}, {3, 3}});
    return i;
  }
  HNode* node(const std::vector<Cell>& cells, HNode* parent) {
    configs.push_back(std::make_unique<Config>(test::config_of(*grid, cells)));
    nodes.push_back(std::make_unique<HNode>(*configs.back(), parent, 0, 0, dist, rng));
    return nodes.back().get();
  }
  std::vector<HNode*> reopened;
  int detect(DeadlockDetector& dd, HNode* n) {
    return dd.detect(*n, [this](HNode* a) { reopened.push_back(a); });
  }
};

TEST_F(Deadlock, MarksAgentThatStayedWithSameSurroundings) {
  // Agent 0 stays at (1,1), agent 1 stays beside it at (1,2); agent 2 moves far away.
  HNode* anc = node({{1, 1}, {1, 2}, {3, 3}}, nullptr);
  HNode* q = node({{1, 1}, {1, 2}, {4, 3}}, anc);
  DeadlockDetector dd(*grid, goals, 1);
  EXPECT_EQ(detect(dd, q), 1);
  ASSERT_EQ(anc->unguided.size(), 3u);
  EXPECT_EQ(anc->unguided[0], 1);  // all three conditions
  EXPECT_EQ(anc->unguided[1], 1);  // all three conditions (its neighbour 0 is unchanged)
  EXPECT_EQ(anc->unguided[2], 0);  // moved: condition 2 fails
  ASSERT_EQ(reopened.size(), 1u);
  EXPECT_EQ(reopened[0], anc);
  EXPECT_TRUE(q->unguided.empty());  // the new node itself is not touched
}

TEST_F(Deadlock, Condition1AgentAtGoalIsNotMarked) {
  // Agent 2 rests at its goal (2,2) with the same surroundings: not a deadlock.
  HNode* anc = node({{0, 4}, {4, 0}, {2, 2}}, nullptr);
  HNode* q = node({{1, 4}, {3, 0}, {2, 2}}, anc);
  DeadlockDetector dd(*grid, goals, 1);
  EXPECT_FALSE(dd.deadlocked(2, q->config(), anc->config()));
  EXPECT_EQ(detect(dd, q), 0);
  EXPECT_TRUE(anc->unguided.empty());
  EXPECT_TRUE(reopened.empty());
}

TEST_F(Deadlock, Condition2AgentThatMovedIsNotMarked) {
  HNode* anc = node({{0, 4}, {4, 0}, {3, 3}}, nullptr);
  HNode* q = node({{0, 3}, {4, 1}, {3, 4}}, anc);
  DeadlockDetector dd(*grid, goals, 1);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(dd.deadlocked(i, q->config(), anc->config())) << i;
  EXPECT_EQ(detect(dd, q), 0);
  EXPECT_TRUE(reopened.empty());
}

TEST_F(Deadlock, Condition3ChangedSurroundingsAreNotADeadlock) {
  DeadlockDetector dd(*grid, goals, 1);
  // (a) a neighbour cell that was empty is now occupied.
  HNode* a1 = node({{1, 1}, {3, 2}, {3, 3}}, nullptr);
  HNode* q1 = node({{1, 1}, {2, 1}, {3, 4}}, a1);
  EXPECT_FALSE(dd.deadlocked(0, q1->config(), a1->config()));
  // (b) a neighbour cell that was occupied is now empty.
  HNode* a2 = node({{1, 1}, {2, 1}, {3, 3}}, nullptr);
  HNode* q2 = node({{1, 1}, {3, 1}, {3, 4}}, a2);
  EXPECT_FALSE(dd.deadlocked(0, q2->config(), a2->config()));
  // (c) the same cell is occupied by a different agent.
  HNode* a3 = node({{1, 1}, {2, 1}, {1, 2}}, nullptr);
  HNode* q3 = node({{1, 1}, {1, 2}, {2, 1}}, a3);
  EXPECT_FALSE(dd.deadlocked(0, q3->config(), a3->config()));
  // Agents outside the neighbourhood do not matter: agent 2 far away moves.
  HNode* a4 = node({{1, 1}, {2, 1}, {4, 2}}, nullptr);
  HNode* q4 = node({{1, 1}, {2, 1}, {4, 3}}, a4);
  EXPECT_TRUE(dd.deadlocked(0, q4->config(), a4->config()));
  EXPECT_EQ(detect(dd, q1), 0);
  EXPECT_EQ(detect(dd, q2), 0);
  EXPECT_EQ(detect(dd, q3), 0);
  EXPECT_TRUE(reopened.empty());
}

TEST_F(Deadlock, ReopensOnlyWhenTheUnguidedSetGrows) {
  HNode* anc = node({{1, 1}, {1, 2}, {3, 3}}, nullptr);
  HNode* q = node({{1, 1}, {1, 2}, {4, 3}}, anc);
  HNode* q_again = node({{1, 1}, {1, 2}, {4, 4}}, anc);
  DeadlockDetector dd(*grid, goals, 1);
  EXPECT_EQ(detect(dd, q), 1);
  EXPECT_EQ(detect(dd, q_again), 0);  // agents 0 and 1 are already unguided there
  EXPECT_EQ(reopened.size(), 1u);
  EXPECT_EQ(dd.stats().agents_marked, 2);
  EXPECT_EQ(dd.stats().reopened, 1);
}

TEST_F(Deadlock, SkipsAncestorsExpandedWithoutAModelCall) {
  // The same deadlock as above, but the ancestor was expanded with no guidance (past the
  // guidance share, or --guide-share 0): every agent is on cost-to-go there already, so
  // nothing is released and nothing reopened. Its own parent, guided, still is.
  HNode* guided = node({{1, 1}, {1, 2}, {3, 3}}, nullptr);
  guided->guidance_done = true;
  guided->guidance = std::make_shared<Guidance>();
  HNode* plain = node({{1, 1}, {1, 2}, {3, 4}}, guided);
  plain->guidance_done = true;  // guide() returned nullptr
  HNode* q = node({{1, 1}, {1, 2}, {4, 4}}, plain);
  DeadlockDetector dd(*grid, goals, 2);
  EXPECT_EQ(detect(dd, q), 1);
  EXPECT_TRUE(plain->unguided.empty());
  ASSERT_EQ(reopened.size(), 1u);
  EXPECT_EQ(reopened[0], guided);
  // Not yet expanded (guidance_done false, e.g. a node merged from another search's
  // plan): it will get its model call when expanded, so it is released as before.
  HNode* merged = node({{1, 1}, {1, 2}, {3, 3}}, nullptr);
  HNode* q2 = node({{1, 1}, {1, 2}, {4, 3}}, merged);
  EXPECT_EQ(detect(dd, q2), 1);
  EXPECT_EQ(merged->unguided[0], 1);
}

TEST_F(Deadlock, WalksUpToDepthAncestors) {
  // Agent 0 sits still at (1,1) with an empty neighbourhood for three steps.
  HNode* a2 = node({{1, 1}, {4, 0}, {3, 3}}, nullptr);
  HNode* a1 = node({{1, 1}, {4, 1}, {3, 4}}, a2);
  HNode* q = node({{1, 1}, {4, 2}, {4, 4}}, a1);
  {
    DeadlockDetector dd(*grid, goals, 1);
    EXPECT_EQ(detect(dd, q), 1);
    EXPECT_EQ(reopened.back(), a1);
    EXPECT_TRUE(a2->unguided.empty());
  }
  reopened.clear();
  a1->unguided.clear();
  {
    DeadlockDetector dd(*grid, goals, 2);
    EXPECT_EQ(detect(dd, q), 2);
    ASSERT_EQ(reopened.size(), 2u);
    EXPECT_EQ(reopened[0], a1);  // parent first
    EXPECT_EQ(reopened[1], a2);
    EXPECT_EQ(a2->unguided[0], 1);
    EXPECT_EQ(a2->unguided[1], 0);
  }
  EXPECT_THROW(DeadlockDetector(*grid, goals, 0), Error);
}

TEST_F(Deadlock, HookResetsTheAncestorsConstraintTree) {
  // Through the planner: on_new_node -> Planner::reopen -> reset_constraints.
  SearchConfig cfg = SearchConfig::vanilla();
  Planner planner(ins, dist, cfg, 1);
  HNode* anc = node({{1, 1}, {1, 2}, {3, 3}}, nullptr);
  HNode* q = node({{1, 1}, {1, 2}, {4, 3}}, anc);
  LNode c;
  long long created = 0;
  ASSERT_TRUE(anc->next_constraint(&c, *grid, rng, &created));  // the empty one
  ASSERT_EQ(c.depth(), 0);
  ASSERT_TRUE(anc->next_constraint(&c, *grid, rng, &created));  // a constraint on the first agent
  ASSERT_EQ(c.depth(), 1);
  DeadlockDetector dd(*grid, goals, 1);
  dd.on_new_node(planner, *q);
  EXPECT_EQ(dd.stats().reopened, 1);
  ASSERT_TRUE(anc->next_constraint(&c, *grid, rng, &created));
  EXPECT_EQ(c.depth(), 0) << "after the reset the tree starts again from the empty constraint";
}

// A hook in front of the detector that checks the reinsertion: after the
// detector reopens an ancestor, the planner's very next expansion is that
// ancestor, so the next new node (if any) is generated from it, or it is
// re-expanded with an empty constraint.
class ReinsertionProbe : public NodeHook {
 public:
  explicit ReinsertionProbe(DeadlockDetector* dd) : dd_(dd) {}
  void on_new_node(Planner& planner, HNode& node) override {
    if (expect_parent_ != nullptr) {
      ++checked;
      if (node.parent() == expect_parent_) ++from_reopened;
    }
    expect_parent_ = nullptr;
    HNode* first = nullptr;
    dd_->detect(node, [&](HNode* anc) {
      planner.reopen(anc);
      first = anc;  // the last one reopened is on top of OPEN
    });
    expect_parent_ = first;
  }
  int checked = 0, from_reopened = 0;

 private:
  DeadlockDetector* dd_;
  HNode* expect_parent_ = nullptr;
};

TEST(DeadlockSearch, ReopenedAncestorIsExpandedNext) {
  const Instance ins = test::random_instance(10, 10, 0.15, 30, 3);
  const DistTable dist(ins);
  // Stay-everything guidance without a provider: scores built here.
  class StayPref : public PreferenceProvider {
   public:
    std::shared_ptr<const Guidance> guide(const HNode& n) override {
      auto g = std::make_shared<Guidance>();
      g->scores.assign(n.config().size() * kNumActions, 0.0f);
      for (size_t i = 0; i < n.config().size(); ++i) g->scores[i * kNumActions] = 1.0f;
      return g;
    }
  } pref;
  DeadlockDetector dd(*ins.grid, ins.goals, 2);
  ReinsertionProbe probe(&dd);
  PlannerHooks hooks;
  hooks.preference = &pref;
  hooks.node_hook = &probe;
  SearchConfig cfg = SearchConfig::vanilla();
  Planner planner(ins, dist, cfg, 7, hooks);
  const SearchResult r = planner.solve(Deadline(30000));
  ASSERT_TRUE(r.solved());
  ASSERT_GT(dd.stats().reopened, 0);
  ASSERT_GT(probe.checked, 0);
  // Re-expanding a reopened ancestor with its empty constraint may re-discover a
  // known configuration (no new node); every new node right after a reopen
  // that does come from the ancestor's re-expansion has it as parent.
  EXPECT_GT(probe.from_reopened, 0);
}

}  // namespace
}  // namespace lagat
