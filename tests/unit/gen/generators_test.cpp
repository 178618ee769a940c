// Map generators: POGEMA maze structure, random-map obstacle counts, determinism.
#include <gtest/gtest.h>

#include <set>

#include "lagat/gen/maze.hpp"
#include "lagat/gen/random.hpp"
#include "lagat/gen/random_map.hpp"
#include "lagat/util/error.hpp"

namespace lagat::gen {
namespace {

int obstacles(const Grid& g) { return g.num_cells() - g.num_vertices(); }

TEST(Random, UniformIntStaysInRangeAndHitsEveryValue) {
  Rng rng(1);
  std::set<int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const int64_t v = uniform_int(rng, -3, 4);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 4);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 8u);
  EXPECT_EQ(uniform_int(rng, 7, 7), 7);
}

TEST(Random, UniformRealInHalfOpenRange) {
  Rng rng(2);
  double lo = 1, hi = 0;
  for (int i = 0; i < 5000; ++i) {
    const double u = uniform_real(rng, 0.75, 0.85);
    ASSERT_GE(u, 0.75);
    ASSERT_LT(u, 0.85);
    lo = std::min(lo, u), hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 0.751);
  EXPECT_GT(hi, 0.849);
}

TEST(Random, ShuffleIsAPermutationAndSeeded) {
  std::vector<int> a(50), b;
  for (int i = 0; i < 50; ++i) a[i] = i;
  b = a;
  Rng r1(9), r2(9);
  shuffle(a, r1);
  shuffle(b, r2);
  EXPECT_EQ(a, b);
  std::set<int> s(a.begin(), a.end());
  EXPECT_EQ(s.size(), 50u);
  EXPECT_NE(a[0] * 1000 + a[1], 1);  // not the identity start
}

TEST(Random, WeightedChoiceFollowsWeights) {
  Rng rng(3);
  std::vector<int> hits(3, 0);
  for (int i = 0; i < 10000; ++i) ++hits[weighted_choice(rng, {0.8, 0.2, 0.0})];
  EXPECT_EQ(hits[2], 0);
  EXPECT_NEAR(hits[0] / 10000.0, 0.8, 0.03);
}

TEST(Random, InstanceSeedDependsOnRunSeedAndId) {
  EXPECT_EQ(instance_seed(0, "pretrain-000001"), instance_seed(0, "pretrain-000001"));
  EXPECT_NE(instance_seed(0, "pretrain-000001"), instance_seed(1, "pretrain-000001"));
  EXPECT_NE(instance_seed(0, "pretrain-000001"), instance_seed(0, "pretrain-000002"));
  EXPECT_LT(instance_seed(123, "x"), 1ULL << 31);
  // equal index seeds with different ids still give different generators
  EXPECT_NE(instance_rng(77, "a")(), instance_rng(77, "b")());
  EXPECT_EQ(instance_rng(77, "a")(), instance_rng(77, "a")());
}

TEST(Maze, SidesAreOddAndPogemaSized) {
  Rng rng(4);
  for (int w = 17; w <= 21; ++w) {
    MazeParams p;
    p.width = w;
    p.height = 38 - w;
    const Grid g = generate_maze(p, rng);
    EXPECT_EQ(g.width(), (w / 2) * 2 + 1);
    EXPECT_EQ(g.height(), ((38 - w) / 2) * 2 + 1);
  }
}

TEST(Maze, WallsGrowOnTheEvenLatticeOfTheWorkingGrid) {
  // Seeds sit on even working-grid cells and grow in 2-cell steps, so a cell whose
  // working coordinates are both odd (both even after cropping) is never a wall.
  Rng rng(5);
  for (int t = 0; t < 50; ++t) {
    MazeParams p = sample_maze_params(MazeRange{}, rng);
    const Grid g = generate_maze(p, rng);
    for (int y = 0; y < g.height(); y += 2)
      for (int x = 0; x < g.width(); x += 2) ASSERT_TRUE(g.is_free(x, y)) << x << "," << y;
  }
}

TEST(Maze, ZeroDensityIsEmptyAndDensityAddsWalls) {
  Rng rng(6);
  MazeParams p;
  p.obstacle_density = 0.0;
  EXPECT_EQ(obstacles(generate_maze(p, rng)), 0);
  p.obstacle_density = 0.2;
  const int some = obstacles(generate_maze(p, rng));
  p.obstacle_density = 0.8;
  const int more = obstacles(generate_maze(p, rng));
  EXPECT_GT(some, 0);
  EXPECT_GT(more, some);
}

TEST(Maze, OneComponentPerSeedWithUnitWallsIsBounded) {
  // wall_components = 1: each seed fills at most 3 cells (seed, midpoint, next).
  Rng rng(7);
  MazeParams p;
  p.width = p.height = 21;
  p.wall_components = 1;
  p.obstacle_density = 0.05;
  const Grid g = generate_maze(p, rng);
  const int seeds = static_cast<int>(23 * 23 * 0.05 / 1);
  EXPECT_LE(obstacles(g), 3 * seeds);
}

TEST(Maze, SameSeedSameMap) {
  MazeParams p;
  Rng a(42), b(42), c(43);
  const auto ga = generate_maze(p, a).rows(), gb = generate_maze(p, b).rows(),
             gc = generate_maze(p, c).rows();
  EXPECT_EQ(ga, gb);
  EXPECT_NE(ga, gc);
}

TEST(Maze, RejectsBadParameters) {
  Rng rng(1);
  MazeParams p;
  p.wall_components = 0;
  EXPECT_THROW(generate_maze(p, rng), Error);
  p = MazeParams{};
  p.go_straight = 1.5;
  EXPECT_THROW(generate_maze(p, rng), Error);
}

TEST(Maze, SampledParametersStayInRange) {
  Rng rng(8);
  const MazeRange r;
  for (int i = 0; i < 500; ++i) {
    const MazeParams p = sample_maze_params(r, rng);
    ASSERT_GE(p.width, 17);
    ASSERT_LE(p.width, 21);
    ASSERT_GE(p.height, 17);
    ASSERT_LE(p.height, 21);
    ASSERT_GE(p.wall_components, 4);
    ASSERT_LE(p.wall_components, 8);
    ASSERT_GE(p.go_straight, 0.75);
    ASSERT_LT(p.go_straight, 0.85);
    ASSERT_GE(p.obstacle_density, r.density_min);
    ASSERT_LT(p.obstacle_density, r.density_max);
  }
}

TEST(RandomMap, ExactlyIntWHRatioObstacles) {
  Rng rng(10);
  for (int w = 17; w <= 21; ++w)
    for (double ratio : {0.0, 0.1, 0.17, 0.3, 0.5}) {
      const Grid g = generate_random_map({w, 40 - w, ratio}, rng);
      EXPECT_EQ(g.width(), w);
      EXPECT_EQ(g.height(), 40 - w);
      EXPECT_EQ(obstacles(g), static_cast<int>(w * (40 - w) * ratio)) << w << " " << ratio;
    }
}

TEST(RandomMap, SameSeedSameMapAndRejectsBadRatio) {
  Rng a(5), b(5);
  EXPECT_EQ(generate_random_map({19, 18, 0.25}, a).rows(),
            generate_random_map({19, 18, 0.25}, b).rows());
  EXPECT_THROW(generate_random_map({19, 18, 1.0}, a), Error);
  EXPECT_THROW(generate_random_map({0, 18, 0.2}, a), Error);
}

}  // namespace
}  // namespace lagat::gen
