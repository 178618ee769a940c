// Golden tests of MAGAT*'s observation on hand-made configurations, plus a
// cross-check against a direct (slow) transcription of docs/design.md §6.
#include "lagat/obs/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lagat {
namespace {

std::shared_ptr<const Grid> grid_from_rows(const std::vector<std::string>& rows) {
  std::vector<bool> free_cells;
  for (const auto& r : rows)
    for (char c : r) free_cells.push_back(c == '.');
  return std::make_shared<Grid>(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()),
                                free_cells);
}

std::shared_ptr<const Grid> empty_grid(int w, int h) {
  return std::make_shared<Grid>(w, h, std::vector<bool>(w * h, true));
}

// Value of channel c at FOV offset (dx, dy) of agent i.
float at(const std::vector<float>& obs, const ObsSpec& spec, int i, int c, int dx, int dy) {
  const int r = spec.fov_radius, s = spec.side();
  return obs[((static_cast<size_t>(i) * ObsSpec::kChannels + c) * s + (dy + r)) * s + (dx + r)];
}

// The single marked cell of the goal channel of agent i.
Cell goal_cell(const std::vector<float>& obs, const ObsSpec& spec, int i) {
  const int r = spec.fov_radius;
  Cell found{-100, -100};
  int count = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const float v = at(obs, spec, i, ObsSpec::kGoal, dx, dy);
      if (v != 0.0f) {
        EXPECT_EQ(v, 1.0f);
        found = {dx, dy};
        ++count;
      }
    }
  EXPECT_EQ(count, 1) << "goal channel must hold exactly one 1";
  return found;
}

Cell goal_marker_for(Cell start, Cell goal, int fov_radius = 5) {
  auto g = empty_grid(41, 41);
  ObsSpec spec;
  spec.fov_radius = fov_radius;
  ObservationBuilder builder(g, spec);
  DistTable dist(g, {g->vertex(goal)});
  std::vector<float> obs;
  builder.build({g->vertex(start)}, dist, &obs);
  return goal_cell(obs, spec, 0);
}

TEST(Observation, ShapeAndLayout) {
  ObsSpec spec;
  EXPECT_EQ(spec.side(), 11);
  EXPECT_EQ(spec.floats_per_agent(), 4 * 11 * 11);
  auto g = empty_grid(20, 20);
  ObservationBuilder builder(g, spec);
  DistTable dist(g, {g->vertex(1, 1), g->vertex(2, 2), g->vertex(3, 3)});
  std::vector<float> obs;
  builder.build({g->vertex(5, 5), g->vertex(10, 10), g->vertex(15, 15)}, dist, &obs);
  EXPECT_EQ(obs.size(), 3u * 484u);
}

TEST(Observation, GoalInsideFov) {
  EXPECT_EQ(goal_marker_for({20, 20}, {20, 20}), (Cell{0, 0}));
  EXPECT_EQ(goal_marker_for({20, 20}, {23, 18}), (Cell{3, -2}));
  EXPECT_EQ(goal_marker_for({20, 20}, {15, 25}), (Cell{-5, 5}));  // corner, still inside
  EXPECT_EQ(goal_marker_for({20, 20}, {25, 20}), (Cell{5, 0}));   // on the border
}

TEST(Observation, GoalOutsideFovEachOctant) {
  const Cell a{20, 20};
  // (dx, dy) = (+-10, +-3) and (+-3, +-10): one goal per octant.
  EXPECT_EQ(goal_marker_for(a, {30, 23}), (Cell{5, 2}));    // E, below the diagonal (1.5 -> 2)
  EXPECT_EQ(goal_marker_for(a, {23, 30}), (Cell{2, 5}));    // S, right
  EXPECT_EQ(goal_marker_for(a, {17, 30}), (Cell{-2, 5}));   // S, left
  EXPECT_EQ(goal_marker_for(a, {10, 23}), (Cell{-5, 2}));   // W, below
  EXPECT_EQ(goal_marker_for(a, {10, 17}), (Cell{-5, -2}));  // W, above
  EXPECT_EQ(goal_marker_for(a, {17, 10}), (Cell{-2, -5}));  // N, left
  EXPECT_EQ(goal_marker_for(a, {23, 10}), (Cell{2, -5}));   // N, right
  EXPECT_EQ(goal_marker_for(a, {30, 17}), (Cell{5, -2}));   // E, above
  // axes and diagonals
  EXPECT_EQ(goal_marker_for(a, {40, 20}), (Cell{5, 0}));
  EXPECT_EQ(goal_marker_for(a, {20, 0}), (Cell{0, -5}));
  EXPECT_EQ(goal_marker_for(a, {0, 40}), (Cell{-5, 5}));
  EXPECT_EQ(goal_marker_for(a, {35, 35}), (Cell{5, 5}));
  // non-half rounding: 5 * 7 / 12 = 2.92 -> 3
  EXPECT_EQ(goal_marker_for(a, {32, 27}), (Cell{5, 3}));
  EXPECT_EQ(goal_marker_for(a, {8, 13}), (Cell{-5, -3}));
  // other radius: R = 2, (dx, dy) = (9, -4): 2 * 4 / 9 = 0.89 -> 1
  EXPECT_EQ(goal_marker_for(a, {29, 16}, 2), (Cell{2, -1}));
}

TEST(Observation, MapEdgesAreObstacles) {
  auto g = grid_from_rows({"....", ".@..", "...."});
  ObsSpec spec;
  spec.fov_radius = 2;
  ObservationBuilder builder(g, spec);
  DistTable dist(g, {g->vertex(3, 2)});
  std::vector<float> obs;
  builder.build({g->vertex(0, 0)}, dist, &obs);
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = dx, y = dy;
      const bool blocked = !g->is_free(x, y);
      EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, dx, dy), blocked ? 1.0f : 0.0f)
          << dx << "," << dy;
      if (blocked) {
        EXPECT_EQ(at(obs, spec, 0, ObsSpec::kCostToGo, dx, dy), 0.0f);
      }
    }
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 1, 1), 1.0f);   // the '@'
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, -1, 0), 1.0f);  // left of the map
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 0, -1), 1.0f);  // above the map
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 2, 2), 0.0f);
  // bottom-right corner agent: the far side is outside
  builder.build({g->vertex(3, 2)}, dist, &obs);
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 1, 0), 1.0f);
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 0, 1), 1.0f);
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, -2, -1), 1.0f);  // (1,1) is '@'
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, -1, -1), 0.0f);
}

TEST(Observation, OtherAgents) {
  auto g = empty_grid(20, 20);
  ObservationBuilder builder(g);
  const Config q = {g->vertex(10, 10), g->vertex(12, 9), g->vertex(5, 15), g->vertex(16, 10)};
  DistTable dist(g, {g->vertex(0, 0), g->vertex(1, 0), g->vertex(2, 0), g->vertex(3, 0)});
  std::vector<float> obs;
  builder.build(q, dist, &obs);
  const ObsSpec& spec = builder.spec();
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kAgents, 0, 0), 0.0f);  // not itself
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kAgents, 2, -1), 1.0f);
  EXPECT_EQ(at(obs, spec, 0, ObsSpec::kAgents, -5, 5), 1.0f);
  float total = 0;
  for (int dy = -5; dy <= 5; ++dy)
    for (int dx = -5; dx <= 5; ++dx) total += at(obs, spec, 0, ObsSpec::kAgents, dx, dy);
  EXPECT_EQ(total, 2.0f);  // (16,10) is 6 columns away: outside
  EXPECT_EQ(at(obs, spec, 1, ObsSpec::kAgents, -2, 1), 1.0f);
  EXPECT_EQ(at(obs, spec, 1, ObsSpec::kAgents, 4, 1), 1.0f);
  EXPECT_EQ(at(obs, spec, 3, ObsSpec::kAgents, -4, -1), 1.0f);
  EXPECT_EQ(at(obs, spec, 3, ObsSpec::kAgents, -6 + 1, 0), 0.0f);
  // the workspace is left clean: a single agent sees nobody
  ObsWorkspace ws;
  std::vector<float> big(q.size() * spec.floats_per_agent());
  builder.build(q, dist, big.data(), &ws);
  DistTable one(g, {g->vertex(0, 0)});
  std::vector<float> single(spec.floats_per_agent());
  builder.build({g->vertex(10, 10)}, one, single.data(), &ws);
  for (int k = 0; k < spec.cells(); ++k)
    EXPECT_EQ(single[ObsSpec::kAgents * spec.cells() + k], 0.0f);
}

TEST(Observation, CostToGoValues) {
  // distances to the goal (4,2):
  //   6 5 4 3 2
  //   5 @ @ @ 1
  //   4 3 2 1 0
  auto g = grid_from_rows({".....", ".@@@.", "....."});
  ObsSpec spec;
  spec.fov_radius = 2;
  ObservationBuilder builder(g, spec);
  DistTable dist(g, {g->vertex(4, 2)});
  std::vector<float> obs;
  builder.build({g->vertex(0, 0)}, dist, &obs);
  auto ctg = [&](int dx, int dy) { return at(obs, spec, 0, ObsSpec::kCostToGo, dx, dy); };
  EXPECT_FLOAT_EQ(ctg(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(ctg(1, 0), -0.25f);  // (5-6)/4
  EXPECT_FLOAT_EQ(ctg(0, 1), -0.25f);
  EXPECT_FLOAT_EQ(ctg(2, 0), -0.5f);
  EXPECT_FLOAT_EQ(ctg(0, 2), -0.5f);
  EXPECT_FLOAT_EQ(ctg(1, 2), -0.75f);
  EXPECT_FLOAT_EQ(ctg(2, 2), -1.0f);
  EXPECT_FLOAT_EQ(ctg(1, 1), 0.0f);   // obstacle
  EXPECT_FLOAT_EQ(ctg(-1, 0), 0.0f);  // outside
  // agent at (2,2): d0 = 2
  builder.build({g->vertex(2, 2)}, dist, &obs);
  EXPECT_FLOAT_EQ(ctg(2, 0), -0.5f);   // the goal
  EXPECT_FLOAT_EQ(ctg(-2, 0), 0.5f);   // (0,2): 4
  EXPECT_FLOAT_EQ(ctg(-2, -2), 1.0f);  // (0,0): 6
  EXPECT_FLOAT_EQ(ctg(2, -2), 0.0f);   // (4,0): 2, same as here
  EXPECT_EQ(goal_cell(obs, spec, 0), (Cell{2, 0}));
}

TEST(Observation, UnreachableCellsHaveZeroCostToGo) {
  auto g = grid_from_rows({"..@.", "..@."});
  ObsSpec spec;
  spec.fov_radius = 3;
  ObservationBuilder builder(g, spec);
  DistTable dist(g, {g->vertex(1, 1)});
  std::vector<float> obs;
  builder.build({g->vertex(0, 0)}, dist, &obs);
  EXPECT_FLOAT_EQ(at(obs, spec, 0, ObsSpec::kCostToGo, 1, 1), -1.0f / 3.0f);  // (0-2)/6
  EXPECT_FLOAT_EQ(at(obs, spec, 0, ObsSpec::kCostToGo, 3, 0), 0.0f);          // other component
  EXPECT_FLOAT_EQ(at(obs, spec, 0, ObsSpec::kObstacles, 3, 0), 0.0f);         // but free
}

// Direct transcription of docs/design.md §6, cell by cell, with floating-point projection.
std::vector<float> reference_observation(const Grid& g, const Config& q, const Config& goals,
                                         int r) {
  const int s = 2 * r + 1;
  std::vector<float> out(q.size() * 4 * s * s, 0.0f);
  for (size_t i = 0; i < q.size(); ++i) {
    const auto dist = bfs_distances(g, goals[i]);
    const Cell a = g.cell(q[i]), gc = g.cell(goals[i]);
    auto put = [&](int c, int dx, int dy, float v) {
      out[((i * 4 + c) * s + dy + r) * s + dx + r] = v;
    };
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int x = a.x + dx, y = a.y + dy;
        if (!g.is_free(x, y)) {
          put(0, dx, dy, 1);
          continue;
        }
        for (size_t j = 0; j < q.size(); ++j)
          if (j != i && g.cell(q[j]) == Cell{x, y}) put(1, dx, dy, 1);
        const int dv = dist[g.vertex(x, y)];
        if (dv != DistTable::kUnreachable && dist[q[i]] != DistTable::kUnreachable)
          put(3, dx, dy, (dv - dist[q[i]]) / float(2 * r));
      }
    const double gx = gc.x - a.x, gy = gc.y - a.y;
    const double m = std::max(std::abs(gx), std::abs(gy));
    if (m <= r)
      put(2, int(gx), int(gy), 1);
    else
      put(2, int(std::round(r * gx / m)), int(std::round(r * gy / m)), 1);
  }
  return out;
}

TEST(Observation, MatchesReferenceOnRandomConfigurations) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const int w = 17 + trial, h = 23 - trial;
    std::vector<bool> free_cells(w * h);
    for (size_t k = 0; k < free_cells.size(); ++k) free_cells[k] = rng() % 100 >= 25;
    auto g = std::make_shared<Grid>(w, h, free_cells);
    std::vector<VertexId> vs(g->num_vertices());
    for (int v = 0; v < g->num_vertices(); ++v) vs[v] = v;
    std::shuffle(vs.begin(), vs.end(), rng);
    const int n = 30;
    Config q(vs.begin(), vs.begin() + n);
    std::shuffle(vs.begin(), vs.end(), rng);
    Config goals(vs.begin(), vs.begin() + n);
    ObservationBuilder builder(g);
    DistTable dist(g, goals);
    std::vector<float> obs;
    builder.build(q, dist, &obs);
    const auto ref = reference_observation(*g, q, goals, 5);
    ASSERT_EQ(obs.size(), ref.size());
    for (size_t k = 0; k < obs.size(); ++k)
      ASSERT_FLOAT_EQ(obs[k], ref[k]) << "trial " << trial << " float " << k;
  }
}

}  // namespace
}  // namespace lagat
