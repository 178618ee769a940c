// Start/goal placement and the pre-training / target / eval plans.
#include "lagat/gen/agents.hpp"

#include <gtest/gtest.h>

#include <set>

#include "lagat/gen/layouts.hpp"
#include "lagat/gen/plan.hpp"
#include "lagat/util/error.hpp"

namespace lagat::gen {
namespace {

std::shared_ptr<const Grid> grid_of(const std::vector<std::string>& rows) {
  std::vector<bool> free_cells;
  for (const auto& r : rows)
    for (char c : r) free_cells.push_back(c == '.');
  return std::make_shared<const Grid>(static_cast<int>(rows[0].size()),
                                      static_cast<int>(rows.size()), free_cells, "test.map");
}

void expect_valid(const Instance& ins, Placement p) {
  EXPECT_NO_THROW(check_instance(ins, "test"));
  std::set<VertexId> starts(ins.starts.begin(), ins.starts.end());
  for (int i = 0; i < ins.num_agents(); ++i) {
    EXPECT_NE(ins.starts[i], ins.goals[i]) << "agent " << i << " starts at its goal";
    if (p == Placement::kDisjoint) {
      EXPECT_FALSE(starts.count(ins.goals[i])) << "goal on a start";
    }
  }
}

TEST(Placement, ValidOnMazesRandomMapsAndLayouts) {
  Rng rng(1);
  const PretrainOptions o;
  for (int t = 0; t < 200; ++t) {
    std::shared_ptr<const Grid> g;
    if (t % 3 == 0)
      g = std::make_shared<const Grid>(generate_maze(sample_maze_params(o.maze, rng), rng));
    else if (t % 3 == 1)
      g = std::make_shared<const Grid>(
          generate_random_map(sample_random_map_params(o.random, rng), rng));
    else
      g = resolve_map(t % 2 ? "dense-warehouse" : "dense-room").grid;
    for (Placement p : {Placement::kDisjoint, Placement::kDistinct}) {
      const int n = std::min(32, agent_capacity(*g, p));
      expect_valid(place_agents(g, n, p, rng), p);
    }
  }
}

TEST(Placement, FullCapacityWorks) {
  // Two components: 5 cells and 2 cells, one isolated cell that can hold nobody.
  const auto g = grid_of({".....@.", "@@@@@@.", "..@.@@@"});
  EXPECT_EQ(agent_capacity(*g, Placement::kDisjoint), 2 + 1 + 1);
  EXPECT_EQ(agent_capacity(*g, Placement::kDistinct), 5 + 2 + 2);
  for (int seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    expect_valid(place_agents(g, 4, Placement::kDisjoint, rng), Placement::kDisjoint);
    expect_valid(place_agents(g, 9, Placement::kDistinct, rng), Placement::kDistinct);
  }
}

TEST(Placement, DenseWarehouseHolds128AgentsOnlyWithDistinctPlacement) {
  const auto g = resolve_map("dense-warehouse").grid;  // 188 free cells
  Rng rng(2);
  expect_valid(place_agents(g, 128, Placement::kDistinct, rng), Placement::kDistinct);
  try {
    place_agents(g, 128, Placement::kDisjoint, rng);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot hold 128 agents"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 94"), std::string::npos) << m;
  }
  EXPECT_THROW(place_agents(g, 189, Placement::kDistinct, rng), Error);
}

TEST(Placement, SameSeedSamePlacement) {
  const auto g = resolve_map("sparse-warehouse").grid;
  Rng a(7), b(7);
  const Instance x = place_agents(g, 50, Placement::kDistinct, a),
                 y = place_agents(g, 50, Placement::kDistinct, b);
  EXPECT_EQ(x.starts, y.starts);
  EXPECT_EQ(x.goals, y.goals);
}

TEST(Plan, MazeShareIsExactInEveryPrefix) {
  long long mazes = 0;
  for (long long k = 0; k < 21000; ++k) {
    mazes += pretrain_is_maze(k, 0.8);
    ASSERT_EQ(mazes, (k + 1) * 4 / 5) << k;
  }
  EXPECT_FALSE(pretrain_is_maze(5, 0.0));
  EXPECT_TRUE(pretrain_is_maze(5, 1.0));
}

TEST(Plan, PretrainIdsAgentsAndSeedsAreStable) {
  PretrainOptions o;
  o.count = 30;
  const auto a = pretrain_plan(o);
  o.count = 12;
  const auto b = pretrain_plan(o);
  ASSERT_EQ(a.size(), 30u);
  EXPECT_EQ(a[7].id, "pretrain-000007");
  EXPECT_EQ(a[7].map, "maps/pretrain-000007.map");
  EXPECT_EQ(a[7].scen, "scens/pretrain-000007.scen");
  for (size_t k = 0; k < b.size(); ++k) {  // a prefix does not depend on --count
    EXPECT_EQ(a[k].id, b[k].id);
    EXPECT_EQ(a[k].seed, b[k].seed);
    EXPECT_EQ(a[k].kind, b[k].kind);
    EXPECT_EQ(a[k].agents, (std::vector<int>{16, 24, 32})[k % 3]);
  }
}

TEST(Plan, PretrainInstancesLandInTheRanges) {
  PretrainOptions o;
  o.count = 60;
  for (const auto& s : pretrain_plan(o)) {
    const Instance ins = make_pretrain_instance(s, o);
    expect_valid(ins, o.placement);
    EXPECT_EQ(ins.num_agents(), s.agents);
    const Grid& g = *ins.grid;
    if (s.kind == "maze") {
      EXPECT_GE(g.obstacle_ratio(), 0.24);
      EXPECT_LE(g.obstacle_ratio(), 0.41);
      EXPECT_EQ(g.width() % 2, 1);
    } else {
      EXPECT_EQ(g.num_cells() - g.num_vertices(),
                static_cast<int>(g.num_cells() * g.obstacle_ratio() + 1e-9));
    }
    EXPECT_GE(g.width(), 17);
    EXPECT_LE(g.width(), 21);
    // the same spec gives the same instance
    const Instance again = make_pretrain_instance(s, o);
    EXPECT_EQ(again.grid->rows(), g.rows());
    EXPECT_EQ(again.starts, ins.starts);
    EXPECT_EQ(again.goals, ins.goals);
  }
}

TEST(Plan, TargetAndEvalIds) {
  FixedMapOptions o;
  o.map_name = "dense-warehouse";
  o.agents = {32, 48, 64, 80};
  o.count = 10;
  const auto t = target_plan(o);
  ASSERT_EQ(t.size(), 10u);
  EXPECT_EQ(t[5].id, "target-000005");
  EXPECT_EQ(t[5].agents, 48);
  EXPECT_EQ(t[5].map, "maps/dense-warehouse.map");
  o.agents = {32, 64, 96, 128};
  o.per = 32;
  const auto e = eval_plan(o);
  ASSERT_EQ(e.size(), 128u);
  EXPECT_EQ(e[32 + 7].id, "eval-dense-warehouse-064-007");
  EXPECT_EQ(e[32 + 7].k, 39);
  EXPECT_EQ(e[32 + 7].scen, "scens/eval-dense-warehouse-064-007.scen");
  o.agents = {5};
  o.per = 1001;  // ids widen so that they still sort numerically
  EXPECT_EQ(eval_plan(o).back().id, "eval-dense-warehouse-005-1000");
  o.agents.clear();
  EXPECT_THROW(eval_plan(o), Error);
}

}  // namespace
}  // namespace lagat::gen
