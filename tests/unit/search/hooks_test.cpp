// The extension points LaGAT uses: a preference provider queried once per
// high-level node, per-node unguided agents, and a hook on every new node that
// may reopen ancestors.
#include <gtest/gtest.h>

#include <atomic>
#include <set>

#include "lagat/mapf/solution.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/search/unguided_rival.hpp"
#include "search_cases.hpp"

namespace lagat {
namespace {

SearchConfig single() {
  SearchConfig c;
  c.star = false;
  c.refiner = false;
  c.multi_thread = false;
  c.pibt_num = 1;
  c.scatter = false;
  return c;
}

// Scores every agent's "stay" highest: the search must still solve through its
// constraints (completeness does not rest on the preference).
class StayProvider : public PreferenceProvider {
 public:
  std::shared_ptr<const Guidance> guide(const HNode& node) override {
    EXPECT_TRUE(seen.insert(node.id()).second) << "guidance asked twice for node " << node.id();
    auto g = std::make_shared<Guidance>();
    const int n = static_cast<int>(node.config().size());
    g->scores.assign(n * kNumActions, 0.0f);
    for (int i = 0; i < n; ++i) g->scores[i * kNumActions] = 1.0f;
    return g;
  }
  std::set<long long> seen;
};

TEST(Hooks, PreferenceIsComputedOncePerNode) {
  const Instance ins = test::random_instance(10, 10, 0.1, 6, 5);
  StayProvider provider;
  PlannerHooks hooks;
  hooks.preference = &provider;
  const DistTable dist(ins);
  Planner planner(ins, dist, single(), 1, hooks);
  const auto r = planner.solve(Deadline(20000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_GT(provider.seen.size(), 0u);
  EXPECT_LE(static_cast<long long>(provider.seen.size()), r.high_level_nodes);
}

// Marks every agent unguided at every new node: the search then behaves like
// the default-preference search (which solves this instance quickly).
class UnguideAll : public NodeHook {
 public:
  void on_new_node(Planner&, HNode& node) override {
    ++calls;
    node.unguided.assign(node.config().size(), 1);
  }
  int calls = 0;
};

TEST(Hooks, NodeHookSeesEveryNewNodeAndUnguidedAgentsUseTheDefault) {
  const Instance ins = test::random_instance(12, 12, 0.1, 20, 6);
  StayProvider provider;
  UnguideAll hook;
  PlannerHooks hooks;
  hooks.preference = &provider;
  hooks.node_hook = &hook;
  const DistTable dist(ins);
  Planner planner(ins, dist, single(), 1, hooks);
  const auto r = planner.solve(Deadline(20000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_EQ(hook.calls, r.high_level_nodes - 1);  // every node but the root
  // Default preference reaches the goal in a few steps per agent, staying would not.
  EXPECT_LT(static_cast<int>(r.solution.size()), 60);
}

// Walks up to d ancestors (as deadlock detection does), flags agents that did
// not move and reopens the ancestor once per growth of its unguided set.
class ReopenAncestors : public NodeHook {
 public:
  void on_new_node(Planner& planner, HNode& node) override {
    HNode* anc = node.parent();
    for (int d = 0; d < 2 && anc != nullptr; ++d, anc = anc->parent()) {
      const int n = static_cast<int>(node.config().size());
      if (anc->unguided.empty()) anc->unguided.assign(n, 0);
      bool grew = false;
      for (int i = 0; i < n; ++i)
        if (node.config()[i] == anc->config()[i] &&
            node.config()[i] != planner.instance().goals[i] && !anc->unguided[i])
          anc->unguided[i] = 1, grew = true;
      if (grew) {
        planner.reopen(anc);
        ++reopened;
      }
    }
  }
  int reopened = 0;
};

TEST(Hooks, ReopeningAncestorsKeepsTheSearchComplete) {
  const Instance ins = test::random_instance(12, 12, 0.2, 25, 7);
  StayProvider provider;
  ReopenAncestors hook;
  PlannerHooks hooks;
  hooks.preference = &provider;
  hooks.node_hook = &hook;
  const DistTable dist(ins);
  Planner planner(ins, dist, single(), 3, hooks);
  const auto r = planner.solve(Deadline(30000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_GT(hook.reopened, 0);
}

TEST(Hooks, CancelFlagStopsTheSearch) {
  const Instance ins = test::random_instance(16, 16, 0.2, 40, 1);
  std::atomic<bool> cancel{true};
  PlannerHooks hooks;
  hooks.cancel = &cancel;
  SearchConfig cfg;
  const auto r = solve_lacam(ins, cfg, 1, Deadline(60000), hooks);
  EXPECT_FALSE(r.solved());
  EXPECT_FALSE(r.exhausted);
}

TEST(Hooks, ProgressCountsIterations) {
  const Instance ins = test::random_instance(10, 10, 0.1, 6, 5);
  std::atomic<long long> progress{0};
  PlannerHooks hooks;
  hooks.progress = &progress;
  const auto r = solve_lacam(ins, SearchConfig::vanilla(), 1, Deadline(20000), hooks);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(progress.load(), r.iterations);
}

// The unguided rival: with the always-stay preference the guided search cannot
// win the race, so its first solution is the rival's, added to its graph, after
// at most the rival's iterations + 1 preference calls; the anytime search then
// goes on from it and keeps it valid.
TEST(UnguidedRival, MergesVanillaLacamsSolutionAsTheFirstOne) {
  const Instance ins = test::random_instance(16, 16, 0.0, 30, 3);
  const auto vanilla = solve_lacam(ins, UnguidedRival::config(), 4, Deadline());
  ASSERT_TRUE(vanilla.solved());
  for (bool star : {false, true}) {
    StayProvider provider;
    PlannerHooks hooks;
    hooks.preference = &provider;
    SearchConfig cfg = single();
    cfg.star = star;
    cfg.unguided_rival = true;
    const DistTable dist(ins);
    Planner planner(ins, dist, cfg, 4, hooks);
    const auto r = planner.solve(star ? Deadline(300) : Deadline());
    ASSERT_TRUE(r.solved()) << "star " << star;
    EXPECT_FALSE(find_violation(ins, r.solution));
    EXPECT_LE(r.guided_nodes_initial, vanilla.iterations + 1);
    EXPECT_EQ(static_cast<long long>(provider.seen.size()), r.guided_nodes);
    if (r.first_from == FirstSolutionFrom::kRival) {
      EXPECT_EQ(r.rival_iterations, vanilla.iterations);
      EXPECT_EQ(r.rival_nodes, vanilla.high_level_nodes);
      EXPECT_GT(r.rival_nodes_merged, 0);
      EXPECT_LE(r.cost_initial, vanilla.cost);  // rewiring can only shorten it
    }
    if (!star) {
      EXPECT_EQ(r.first_from, FirstSolutionFrom::kRival);
    }
  }
}

// With scatter on both sides the rival plans with its guided planner's space-utilisation
// paths, not its own: here the guided planner's are built with margin 0 and the rival's
// own would have UnguidedRival::config's margin, so its search is that of vanilla LaCAM
// with margin-0 hints (and not that with its own margin).
TEST(UnguidedRival, SharesTheGuidedPlannersScatter) {
  const Instance ins = test::random_instance(16, 16, 0.2, 60, 2);
  SearchConfig shared_margin = UnguidedRival::config(true);
  shared_margin.scatter_margin = 0;
  const auto with_shared = solve_lacam(ins, shared_margin, 4, Deadline());
  const auto with_own = solve_lacam(ins, UnguidedRival::config(true), 4, Deadline());
  ASSERT_TRUE(with_shared.solved() && with_own.solved());
  ASSERT_NE(with_shared.iterations, with_own.iterations);  // the margin matters here

  StayProvider provider;
  PlannerHooks hooks;
  hooks.preference = &provider;
  SearchConfig cfg = single();
  cfg.scatter = cfg.rival_scatter = cfg.unguided_rival = true;
  cfg.scatter_margin = 0;
  const DistTable dist(ins);
  Planner planner(ins, dist, cfg, 4, hooks);
  const auto r = planner.solve(Deadline());
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.first_from, FirstSolutionFrom::kRival);
  EXPECT_EQ(r.rival_iterations, with_shared.iterations);
  EXPECT_EQ(r.rival_nodes, with_shared.high_level_nodes);
}

TEST(UnguidedRival, NeedsAPreferenceAndTheSwitch) {
  const Instance ins = test::random_instance(10, 10, 0.1, 6, 5);
  SearchConfig cfg = single();
  cfg.unguided_rival = true;  // no preference: nothing to race
  const auto r = solve_lacam(ins, cfg, 1, Deadline(20000));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.first_from, FirstSolutionFrom::kSearch);
  EXPECT_EQ(r.rival_iterations, 0);
  EXPECT_EQ(r.guided_nodes, 0);
}

// A recursive call's guide: a cost-to-go preference (scores = minus cost-to-go)
// that counts the guides made and the nodes they guided, across helper threads.
struct CountingGuides {
  std::atomic<int> made{0}, alive{0};
  std::atomic<long long> guided{0};
  class Guide : public SearchGuide, public PreferenceProvider {
   public:
    Guide(CountingGuides& c, const Instance& sub, const DistTable& dist)
        : c_(c), sub_(sub), dist_(dist) {
      ++c_.made;
      ++c_.alive;
      preference = this;
    }
    ~Guide() override { --c_.alive; }
    std::shared_ptr<const Guidance> guide(const HNode& node) override {
      ++c_.guided;
      auto g = std::make_shared<Guidance>();
      const Config& q = node.config();
      const int n = static_cast<int>(q.size());
      g->scores.assign(n * kNumActions, -1e9f);
      for (int i = 0; i < n; ++i) {
        g->scores[i * kNumActions] = -static_cast<float>(dist_.get(i, q[i]));
        for (VertexId u : sub_.grid->neighbors(q[i])) {
          const int a = static_cast<int>(action_between(*sub_.grid, q[i], u));
          g->scores[i * kNumActions + a] = -static_cast<float>(dist_.get(i, u));
        }
      }
      return g;
    }

   private:
    CountingGuides& c_;
    const Instance& sub_;
    const DistTable& dist_;
  };
  RecursiveGuideFactory factory() {
    return [this](const Instance& sub, const DistTable& dist) -> std::unique_ptr<SearchGuide> {
      EXPECT_EQ(sub.goals, goals);  // the same goals, another start
      return std::make_unique<Guide>(*this, sub, dist);
    };
  }
  Config goals;
};

TEST(Hooks, RecursiveCallsGetTheirOwnGuide) {
  const Instance ins = test::random_instance(12, 12, 0.1, 60, 4);  // crowded
  SearchConfig cfg;
  cfg.anytime = AnytimeMode::kSearch;  // recursive calls: the search mode's loss phase
  cfg.refiner_num = 1;
  cfg.recursive_rate = 1;  // helper time goes to recursive calls only
  cfg.recursive_time_limit_ms = 100;
  CountingGuides guides;
  guides.goals = ins.goals;
  PlannerHooks hooks;
  hooks.recursive_guide = guides.factory();  // the top search itself stays unguided
  const DistTable dist(ins);
  Planner planner(ins, dist, cfg, 3, hooks);
  const SearchResult r = planner.solve(Deadline(1000));
  ASSERT_TRUE(r.solved());
  EXPECT_FALSE(find_violation(ins, r.solution));
  EXPECT_EQ(r.guided_nodes, 0);  // no preference at the top
  if (!r.exhausted) {
    ASSERT_GT(r.recursive_calls, 0);
    EXPECT_EQ(guides.made.load(), r.recursive_calls);  // one guide per call
    EXPECT_GT(guides.guided.load(), 0);
  }
  EXPECT_EQ(guides.alive.load(), 0);  // each freed when its call ended
}

// Leaves every agent to the default ordering, but keeps scores with every node.
class DeferAllProvider : public PreferenceProvider {
 public:
  std::shared_ptr<const Guidance> guide(const HNode& node) override {
    auto g = std::make_shared<Guidance>();
    const int n = static_cast<int>(node.config().size());
    g->scores.assign(n * kNumActions, 0.0f);
    g->deferred.assign(n, 1);
    return g;
  }
};

// The guidance kept with the graph counts toward its memory budget (graph_memory_mb):
// a recursive call whose nodes carry scores stops at fewer nodes than one whose do not.
TEST(Hooks, GuidanceCountsTowardTheGraphMemoryBudget) {
  const Instance ins = test::random_instance(16, 16, 0.2, 40, 2);
  SearchConfig cfg = single();
  cfg.star = true;
  cfg.objective = Objective::kLoss;
  cfg.depth = 1;  // a recursive call: it stops at the budget
  cfg.graph_memory_mb = 3000 * graph_node_bytes(ins.num_agents()) / 1e6;
  const DistTable dist(ins);
  Planner plain(ins, dist, cfg, 7);
  const auto a = plain.solve(Deadline(20000));
  DeferAllProvider provider;
  PlannerHooks hooks;
  hooks.preference = &provider;
  Planner guided(ins, dist, cfg, 7, hooks);
  const auto b = guided.solve(Deadline(20000));
  ASSERT_TRUE(a.solved());
  ASSERT_TRUE(b.solved());
  EXPECT_FALSE(find_violation(ins, b.solution));
  ASSERT_LT(a.high_level_nodes_initial, 1500);  // the budget binds after the first solution
  EXPECT_GE(a.high_level_nodes, 3000);
  EXPECT_LT(b.high_level_nodes, a.high_level_nodes - 100);
}

}  // namespace
}  // namespace lagat
