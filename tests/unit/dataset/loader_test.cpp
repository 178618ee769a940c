#include "lagat/dataset/loader.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>
#include <set>

#include "dataset_fixtures.hpp"
#include "lagat/mapf/action.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

// Random-walk episodes (the loader does not validate, featurisation does not care).
std::shared_ptr<const TrajectoryData> walks(int episodes, int agents, int steps, uint64_t seed) {
  auto d = std::make_shared<TrajectoryData>(test::small_data());
  std::mt19937_64 rng(seed);
  for (int e = 0; e < episodes; ++e) {
    StoredMap m;
    m.name = "w" + std::to_string(e) + ".map";
    m.width = 12 + e % 5;
    m.height = 15 - e % 4;
    m.blocked.resize(m.width * m.height);
    for (auto& c : m.blocked) c = rng() % 5 == 0;
    auto g = m.to_grid();
    Episode ep;
    ep.map_id = static_cast<int>(d->maps.size());
    Config q;
    std::set<VertexId> used;
    while (static_cast<int>(q.size()) < agents) {
      const VertexId v = static_cast<VertexId>(rng() % g->num_vertices());
      if (used.insert(v).second) q.push_back(v);
    }
    for (int i = 0; i < agents; ++i)
      ep.goals.push_back(static_cast<int16_t>(rng() % g->num_vertices()));
    for (int t = 0; t <= steps; ++t) {
      for (VertexId v : q) ep.positions.push_back(static_cast<int16_t>(v));
      for (VertexId& v : q) {
        const auto& nb = g->neighbors(v);
        const size_t k = rng() % (nb.size() + 1);
        if (k < nb.size()) v = nb[k];
      }
    }
    d->maps.push_back(std::move(m));
    d->episodes.push_back(std::move(ep));
  }
  return d;
}

TEST(Loader, EpochVisitsEverySampleOnce) {
  auto data = std::make_shared<const TrajectoryData>(test::small_data());
  LoaderOptions opt;
  opt.batch_size = 3;
  Loader loader(data, opt);
  EXPECT_EQ(loader.num_samples(), 2 + 3 + 2);
  EXPECT_EQ(loader.batches_per_epoch(), 3);
  Batch b;
  std::multiset<int64_t> seen;
  int batches = 0;
  while (loader.next(&b)) {
    ++batches;
    EXPECT_LE(b.num_configs, 3);
    seen.insert(b.samples.begin(), b.samples.end());
  }
  EXPECT_EQ(batches, 3);
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(std::set<int64_t>(seen.begin(), seen.end()).size(), 7u);
  opt.drop_last = true;
  Loader dropping(data, opt);
  batches = 0;
  while (dropping.next(&b)) {
    ++batches;
    EXPECT_EQ(b.num_configs, 3);
  }
  EXPECT_EQ(batches, 2);
}

TEST(Loader, BatchContentsMatchTheBuilders) {
  auto data = walks(6, 9, 7, 11);
  LoaderOptions opt;
  opt.batch_size = 10;
  opt.seed = 5;
  Loader loader(data, opt);
  Batch b;
  ASSERT_TRUE(loader.next(&b));
  const int floats = opt.obs.floats_per_agent();
  EXPECT_EQ(b.node_offsets.size(), 11u);
  EXPECT_EQ(static_cast<int64_t>(b.node_features.size()), b.num_nodes * floats);
  EXPECT_EQ(static_cast<int64_t>(b.labels.size()), b.num_nodes);
  EXPECT_EQ(static_cast<int64_t>(b.edge_src.size()), b.num_edges);
  EXPECT_EQ(static_cast<int64_t>(b.edge_features.size()), 3 * b.num_edges);
  size_t edge = 0;
  for (int64_t k = 0; k < b.num_configs; ++k) {
    const Sample s = loader.sample_of(b.samples[k]);
    const Episode& e = data->episodes[s.episode];
    const auto grid = data->maps[e.map_id].to_grid();
    ObservationBuilder builder(grid, opt.obs);
    DistTable dist(grid, e.goal_config());
    std::vector<float> obs;
    builder.build(e.config(s.t), dist, &obs);
    const int64_t first = b.node_offsets[k];
    ASSERT_EQ(b.node_offsets[k + 1] - first, e.num_agents());
    EXPECT_TRUE(std::equal(obs.begin(), obs.end(), b.node_features.begin() + first * floats)) << k;
    std::vector<int64_t> labels(e.num_agents());
    action_labels(*grid, e.config(s.t), e.config(s.t + 1), labels.data());
    EXPECT_TRUE(std::equal(labels.begin(), labels.end(), b.labels.begin() + first)) << k;
    const CommGraph g = build_comm_graph(*grid, e.config(s.t), opt.obs.comm_radius);
    for (size_t j = 0; j < g.num_edges(); ++j, ++edge) {
      ASSERT_LT(edge, b.edge_src.size());
      EXPECT_EQ(b.edge_src[edge], g.src[j] + first);
      EXPECT_EQ(b.edge_dst[edge], g.dst[j] + first);
      EXPECT_EQ(b.edge_features[3 * edge + 2], g.features[3 * j + 2]);
    }
  }
  EXPECT_EQ(edge, b.edge_src.size());
}

std::vector<Batch> epoch(std::shared_ptr<const TrajectoryData> data, LoaderOptions opt, int e) {
  Loader loader(data, opt);
  loader.start_epoch(e);
  std::vector<Batch> out;
  Batch b;
  while (loader.next(&b)) out.push_back(b);
  return out;
}

bool same(const std::vector<Batch>& a, const std::vector<Batch>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].samples != b[k].samples || a[k].node_features != b[k].node_features ||
        a[k].labels != b[k].labels || a[k].edge_src != b[k].edge_src ||
        a[k].edge_dst != b[k].edge_dst || a[k].edge_features != b[k].edge_features)
      return false;
  return true;
}

TEST(Loader, DeterministicPerSeedAndIndependentOfThreads) {
  auto data = walks(8, 12, 10, 2);
  LoaderOptions opt;
  opt.batch_size = 16;
  opt.seed = 9;
  std::vector<Batch> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = epoch(data, opt, 3);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = epoch(data, opt, 3);
  }
  EXPECT_TRUE(same(one, two));
  EXPECT_FALSE(same(one, epoch(data, opt, 4)));  // another epoch reshuffles
  opt.seed = 10;
  EXPECT_FALSE(same(one, epoch(data, opt, 3)));  // another seed too
  opt.seed = 9;
  opt.dist_cache_mb = 1e-6;  // evict after every episode: same features
  EXPECT_TRUE(same(one, epoch(data, opt, 3)));
  opt.shuffle = false;
  const auto ordered = epoch(data, opt, 3);
  EXPECT_EQ(ordered[0].samples[0], 0);
  EXPECT_EQ(ordered[0].samples[1], 1);
}

TEST(Loader, RejectsBadOptions) {
  auto data = std::make_shared<const TrajectoryData>(test::small_data());
  LoaderOptions opt;
  opt.batch_size = 0;
  EXPECT_THROW(Loader loader(data, opt), Error);
  EXPECT_THROW(Loader loader(nullptr, LoaderOptions{}), Error);
}

}  // namespace
}  // namespace lagat
