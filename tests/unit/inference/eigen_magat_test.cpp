// The Eigen inference engine (common/inference), without libtorch: against the
// equations written out as loops (reference_magat.hpp) on random weights and the
// default and ablation architectures; model.h5 round trip and rejection of bad
// files; Policy on the shipped model. The comparison with libtorch itself is in
// tests/unit/model (it needs torch).
#include "lagat/inference/eigen_magat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

#include "lagat/inference/model_weights.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/obs/observation.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "reference_magat.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

// A real featurised configuration: n agents on distinct random free cells of a
// w x h map with ~15% obstacles (agents at the border included), random goals.
struct Scene {
  int n = 0;
  std::vector<float> obs;
  CommGraph graph;
};

Scene random_scene(int n, uint64_t seed, int w = 20, int h = 20) {
  std::mt19937_64 rng(seed);
  std::vector<bool> free_cells(w * h, true);
  for (int k = 0; k < w * h; ++k) free_cells[k] = rng() % 100 >= 15;
  auto grid = std::make_shared<const Grid>(w, h, free_cells, "random");
  std::vector<VertexId> vs(grid->num_vertices());
  std::iota(vs.begin(), vs.end(), 0);
  std::shuffle(vs.begin(), vs.end(), rng);
  const Config q(vs.begin(), vs.begin() + n);
  std::shuffle(vs.begin(), vs.end(), rng);
  const Config goals(vs.begin(), vs.begin() + n);
  DistTable dist(grid, goals);
  ObservationBuilder builder(grid);
  Scene s;
  s.n = n;
  builder.build(q, dist, &s.obs);
  s.graph = build_comm_graph(*grid, q, builder.spec().comm_radius);
  return s;
}

void expect_close(const std::vector<float>& got, const std::vector<std::vector<double>>& want,
                  double rel, const std::string& what) {
  ASSERT_EQ(got.size(), want.size() * kNumActions) << what;
  for (size_t i = 0; i < want.size(); ++i)
    for (int a = 0; a < kNumActions; ++a) {
      const double w = want[i][a], g = got[i * kNumActions + a];
      EXPECT_NEAR(g, w, rel * std::max(1.0, std::abs(w)))
          << what << " agent " << i << " action " << a;
    }
}

std::vector<float> eigen_logits(const EigenMagat& m, const Scene& s) {
  std::vector<float> logits(static_cast<size_t>(s.n) * kNumActions);
  m.forward(s.n, s.obs.data(), s.graph, logits.data());
  return logits;
}

TEST(EigenMagat, MatchesTheEquationsOnTheDefaultArchitecture) {
  const ModelMetadata m = metadata_for(ModelConfig{}, ObsSpec{});
  EXPECT_EQ(m.parameter_count, 763429);
  const ModelWeights w = random_model_weights(m, 3);
  const test::ReferenceMagat ref(m.architecture, m.observation, w);
  for (bool winograd : {true, false}) {
    const EigenMagat model(m.architecture, m.observation, w, winograd);
    for (int n : {1, 8, 40}) {
      const Scene s = random_scene(n, 10 + n);
      if (n == 40) {
        ASSERT_GT(s.graph.num_edges(), 200u);
      }
      expect_close(eigen_logits(model, s), ref.forward(n, s.obs.data(), s.graph), 1e-4,
                   std::to_string(n) + " agents, winograd " + std::to_string(winograd));
    }
  }
}

// Ablation shapes: no pool (every conv padded), the pool after the last conv, one
// GAT layer, no hidden decoder layer, other widths.
TEST(EigenMagat, MatchesTheEquationsOnOtherArchitectures) {
  ModelConfig no_pool;
  no_pool.conv_channels = {8, 16};
  no_pool.pool_after = 0;
  no_pool.node_features = 24;
  no_pool.gat_layers = 1;
  no_pool.decoder_hidden = {};
  ModelConfig pool_last;
  pool_last.conv_channels = {8, 12};
  pool_last.pool_after = 2;
  pool_last.node_features = 16;
  pool_last.edge_hidden = 8;
  pool_last.edge_features = 12;
  pool_last.decoder_hidden = {10, 7};
  for (const ModelConfig& c : {no_pool, pool_last}) {
    const ModelMetadata m = metadata_for(c, ObsSpec{});
    const ModelWeights w = random_model_weights(m, 5);
    const EigenMagat model(c, ObsSpec{}, w);
    const test::ReferenceMagat ref(c, ObsSpec{}, w);
    const Scene s = random_scene(24, 4);
    expect_close(eigen_logits(model, s), ref.forward(s.n, s.obs.data(), s.graph), 1e-4,
                 c.describe());
  }
}

// Edge features the table does not hold (non-integer, beyond R_comm) are
// evaluated directly; edges in any order; agents without neighbours.
TEST(EigenMagat, AnyGraphInAnyOrder) {
  const ModelMetadata m = metadata_for(ModelConfig{}, ObsSpec{});
  const ModelWeights w = random_model_weights(m, 8);
  const EigenMagat model(m.architecture, m.observation, w);
  const test::ReferenceMagat ref(m.architecture, m.observation, w);
  Scene s = random_scene(12, 2);
  s.graph.clear();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(-9, 9);
  for (int e = 0; e < 30; ++e) {
    const int i = static_cast<int>(rng() % 6),
              j = static_cast<int>(rng() % 12);  // 6..11: no in-edges
    const float dx = e % 3 == 0 ? u(rng) : std::round(u(rng)), dy = std::round(u(rng));
    s.graph.src.push_back(j);
    s.graph.dst.push_back(i);
    s.graph.features.insert(s.graph.features.end(), {dx, dy, std::abs(dx) + std::abs(dy)});
  }
  expect_close(eigen_logits(model, s), ref.forward(s.n, s.obs.data(), s.graph), 1e-4, "graph");
  // One agent alone equals that agent in a graph without its edges.
  Scene one = random_scene(1, 3);
  ASSERT_EQ(one.graph.num_edges(), 0u);
  expect_close(eigen_logits(model, one), ref.forward(1, one.obs.data(), one.graph), 1e-4, "alone");
}

TEST(EigenMagat, ThreadsAndChunksGiveTheSameLogits) {
  const ModelMetadata m = metadata_for(ModelConfig{}, ObsSpec{});
  const ModelWeights w = random_model_weights(m, 9);
  EigenMagat model(m.architecture, m.observation, w);
  const Scene s = random_scene(70, 6, 24, 24);  // several chunks and a partial one
  const std::vector<float> one = eigen_logits(model, s);
  model.set_threads(2);
  EXPECT_EQ(eigen_logits(model, s), one);
  // Encoding agents one at a time gives the batch's features (up to the GEMM's
  // summation order, which depends on the batch size).
  std::vector<float> batch(static_cast<size_t>(s.n) * model.node_features()), single(batch.size());
  model.encode(s.n, s.obs.data(), batch.data());
  const size_t per = static_cast<size_t>(ObsSpec{}.floats_per_agent());
  for (int i = 0; i < s.n; ++i)
    model.encode(1, s.obs.data() + i * per, single.data() + i * model.node_features());
  for (size_t k = 0; k < batch.size(); ++k) EXPECT_NEAR(single[k], batch[k], 1e-6) << k;
}

TEST(EigenMagat, RejectsMalformedGraphsAndWeights) {
  const ModelMetadata m = metadata_for(ModelConfig{}, ObsSpec{});
  ModelWeights w = random_model_weights(m, 1);
  const EigenMagat model(m.architecture, m.observation, w);
  Scene s = random_scene(6, 1, 8, 8);
  ASSERT_GT(s.graph.num_edges(), 0u);
  std::vector<float> logits(6 * kNumActions);
  Scene bad = s;
  bad.graph.src[0] = 6;
  EXPECT_THROW(model.forward(6, bad.obs.data(), bad.graph, logits.data()), Error);
  bad = s;
  bad.graph.features.pop_back();
  EXPECT_THROW(model.forward(6, bad.obs.data(), bad.graph, logits.data()), Error);
  ModelConfig wider;
  wider.node_features = 128;
  try {
    EigenMagat other(wider, ObsSpec{}, w);
    ADD_FAILURE() << "accepted weights of another architecture";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("shape"), std::string::npos) << e.what();
  }
}

TEST(ModelWeights, RoundTripAndBadFiles) {
  test::ScratchDir dir;
  ModelMetadata m = metadata_for(ModelConfig{}, ObsSpec{});
  m.metrics = {{"val_accuracy", 0.5}};
  const ModelWeights w = random_model_weights(m, 2);
  const std::string path = dir.path() + "/m/model.h5";
  write_model_weights(path, m, w);
  EXPECT_EQ(weights_path_for(dir.path() + "/m/model.pt"), path);
  EXPECT_EQ(weights_path_for(dir.path() + "/m"), path);
  const ModelWeights back = read_model_weights(path, m);
  ASSERT_EQ(back.tensors().size(), m.parameters.size());
  for (const auto& [name, t] : w.tensors()) {
    EXPECT_EQ(back.tensors().at(name).shape, t.shape) << name;
    EXPECT_EQ(back.tensors().at(name).values, t.values) << name;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() + "/m"))
    EXPECT_EQ(entry.path().filename(), "model.h5");  // no temporary left

  auto expect_error = [&](const std::string& file, const ModelMetadata& meta,
                          const std::string& needle) {
    try {
      read_model_weights(file, meta);
      ADD_FAILURE() << "accepted " << file << "; expected " << needle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  };
  ModelMetadata retrained = m;
  retrained.metrics = {{"val_accuracy", 0.9}};
  expect_error(path, retrained, "metrics");
  ModelMetadata other = metadata_for(
      [] {
        ModelConfig c;
        c.edge_features = 32;
        return c;
      }(),
      ObsSpec{});
  expect_error(path, other, "architecture");
  expect_error(dir.path() + "/none.h5", m, "not found");
  expect_error(dir.file("junk.h5", "not hdf5"), m, "not an HDF5 file");
  // A writer that lacks a tensor refuses and leaves the old file.
  ModelWeights partial;
  partial.add("encoder.convs.0.weight", {32, 4, 3, 3}, std::vector<float>(32 * 36));
  EXPECT_THROW(write_model_weights(path, m, partial), Error);
  EXPECT_NO_THROW(read_model_weights(path, m));
}

// The shipped model through the default (Eigen) backend: loads, gives
// probabilities, and the encoder cache changes nothing.
TEST(Policy, ShippedModelThroughTheEigenBackend) {
  const std::string model =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  // The shipped model is model.pt + model.h5 + model.json: a missing model.h5 fails here.
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "no shipped model";
  const Policy policy(model, ModelExpectation{});
  EXPECT_EQ(policy.backend(), "eigen");
  const Scene s = random_scene(30, 7);
  const auto plain = policy.action_probabilities(s.n, s.obs.data(), s.graph);
  EncoderCache cache(64);
  for (int round = 0; round < 2; ++round) {
    const auto cached = policy.action_probabilities(s.n, s.obs.data(), s.graph, &cache);
    ASSERT_EQ(cached.size(), plain.size());
    for (size_t i = 0; i < plain.size(); ++i) {
      float sum = 0;
      for (int a = 0; a < kNumActions; ++a) {
        EXPECT_FLOAT_EQ(cached[i][a], plain[i][a]);
        sum += plain[i][a];
      }
      EXPECT_NEAR(sum, 1.f, 1e-5);
    }
  }
  EXPECT_EQ(cache.misses(), 30);
  EXPECT_EQ(cache.hits(), 30);
  EXPECT_TRUE(policy.action_probabilities(0, nullptr, CommGraph{}).empty());
}

}  // namespace
}  // namespace lagat
