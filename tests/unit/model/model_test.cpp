// MAGAT* model tests: the attention layer against docs/model.md's equations written
// out as loops, gradients, overfitting, save/load, spec checks, equivariance; the
// Eigen backend against libtorch (random weights, the shipped model, real
// configurations of a search).
#include <gtest/gtest.h>
#include <torch/cuda.h>
#include <torch/nn.h>
#include <torch/optim.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

#include "lagat/gen/agents.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/inference/eigen_magat.hpp"
#include "lagat/inference/open_policy.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/model/magat.hpp"
#include "lagat/model/model_io.hpp"
#include "lagat/model/torch_backend.hpp"
#include "lagat/obs/observation.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"

namespace lagat {
namespace {

// Random agents on a w x h grid; edges j->i for agents within Euclidean r_comm,
// features (dx, dy, |dx|+|dy|) of j relative to i; random FOV tensors.
GraphBatch random_graph(int n, uint64_t seed, int w = 16, int h = 16, int r_comm = 7) {
  std::mt19937_64 rng(seed);
  std::vector<int> cells(w * h);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), rng);
  std::vector<int64_t> src, dst;
  std::vector<float> feat;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int dx = cells[j] % w - cells[i] % w, dy = cells[j] / w - cells[i] / w;
      if (i == j || dx * dx + dy * dy > r_comm * r_comm) continue;
      src.push_back(j);
      dst.push_back(i);
      feat.insert(feat.end(), {float(dx), float(dy), float(std::abs(dx) + std::abs(dy))});
    }
  const int64_t e = static_cast<int64_t>(src.size());
  GraphBatch b;
  torch::Tensor obs = torch::empty({n, 4, 11, 11});
  auto gen = at::detail::createCPUGenerator(seed);
  obs.uniform_(0, 1, gen);
  b.observations = obs.gt(0.7).to(torch::kFloat);  // sparse 0/1 maps like real channels
  b.edge_index = torch::stack({torch::tensor(src, torch::kLong), torch::tensor(dst, torch::kLong)})
                     .reshape({2, e});
  b.edge_features = torch::tensor(feat).reshape({e, 3});
  return b;
}

Magat make_model(const ModelConfig& config = {}, uint64_t seed = 1) {
  Magat model(config, ObsSpec{});
  init_parameters(*model, seed);
  return model;
}

// A GraphBatch as the observation builder's arrays (what Policy takes).
struct PolicyInput {
  int num_agents = 0;
  std::vector<float> observations;
  CommGraph graph;
};

PolicyInput to_policy_input(const GraphBatch& b) {
  PolicyInput in;
  in.num_agents = static_cast<int>(b.num_agents());
  const torch::Tensor obs = b.observations.contiguous();
  in.observations.assign(obs.data_ptr<float>(), obs.data_ptr<float>() + obs.numel());
  const torch::Tensor ei = b.edge_index.contiguous();
  const int64_t e = ei.size(1);
  in.graph.src.assign(ei.data_ptr<int64_t>(), ei.data_ptr<int64_t>() + e);
  in.graph.dst.assign(ei.data_ptr<int64_t>() + e, ei.data_ptr<int64_t>() + 2 * e);
  const torch::Tensor f = b.edge_features.contiguous();
  in.graph.features.assign(f.data_ptr<float>(), f.data_ptr<float>() + f.numel());
  return in;
}

std::vector<ActionScores> probabilities(const Policy& p, const PolicyInput& in) {
  return p.action_probabilities(in.num_agents, in.observations.data(), in.graph);
}

TEST(ModelConfig, DefaultSizeIsThePapers) {
  Magat model = make_model();
  const int64_t n = count_parameters(*model);
  std::printf("MAGAT* default: %lld parameters (%s)\n", static_cast<long long>(n),
              model->config().describe().c_str());
  for (const auto& p : describe_model(model).parameters) {
    std::string s;
    for (auto d : p.shape) s += std::to_string(d) + " ";
    std::printf("  %-28s %s\n", p.name.c_str(), s.c_str());
  }
  EXPECT_GT(n, 700000);
  EXPECT_LT(n, 820000);
}

TEST(ModelConfig, RejectsACnnThatShrinksTheViewToNothing) {
  ModelConfig c;
  c.conv_channels = {8, 8, 8, 8, 8};  // 11 -> 11 -> 11 -> pool 5 -> 3 -> 1 -> -1
  EXPECT_THROW(c.validate(ObsSpec{}), Error);
  c.conv_channels = {8, 0};
  EXPECT_THROW(c.validate(ObsSpec{}), Error);
}

// The layer against a loop over docs/design.md §6's equations.
TEST(GraphAttention, MatchesTheEquations) {
  torch::manual_seed(0);
  const int f = 6, de = 4, n = 5;
  GraphAttention layer(f, de, 0.2f);
  init_parameters(*layer, 3);
  const torch::Tensor x = torch::randn({n, f}), w = torch::randn({4, de});
  // 0->1, 2->1, 3->1, 1->0; agent 4 and agent 2 and 3 receive nothing.
  const torch::Tensor ei = torch::tensor({0, 2, 3, 1, 1, 1, 1, 0}, torch::kLong).reshape({2, 4});
  const torch::Tensor out = layer->forward(x, ei, w);

  auto params = layer->named_parameters();
  const torch::Tensor WR = params["W_R.weight"], bR = params["W_R.bias"], Wn = params["W_n.weight"],
                      We = params["W_e.weight"], Tn = params["theta_n.weight"],
                      Te = params["theta_e.weight"];
  for (int i = 0; i < n; ++i) {
    std::vector<double> a;
    std::vector<torch::Tensor> v;
    for (int k = 0; k < 4; ++k) {
      if (ei[1][k].item<int64_t>() != i) continue;
      const int64_t j = ei[0][k].item<int64_t>();
      const double aij = x[i].dot(Tn.matmul(x[j]) + Te.matmul(w[k])).item<double>();
      a.push_back(aij > 0 ? aij : 0.2 * aij);
      v.push_back(Wn.matmul(x[j]) + We.matmul(w[k]));
    }
    torch::Tensor m = torch::zeros({f});
    double z = 0;
    for (double s : a) z += std::exp(s);
    for (size_t k = 0; k < a.size(); ++k) m += std::exp(a[k]) / z * v[k];
    const torch::Tensor expected = torch::relu(WR.matmul(x[i]) + bR + m);
    EXPECT_TRUE(torch::allclose(out[i], expected, 1e-4, 1e-5)) << "agent " << i;
  }
}

TEST(GraphAttention, SoftmaxSumsToOnePerDestinationAndIsStable) {
  const torch::Tensor scores = torch::tensor({1000.f, 999.f, -5.f, 3.f});
  const torch::Tensor dst = torch::tensor({2, 2, 0, 2}, torch::kLong);
  const torch::Tensor a = edge_softmax(scores, dst, 4);
  EXPECT_FALSE(a.isnan().any().item<bool>());
  EXPECT_NEAR(a[2].item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR((a[0] + a[1] + a[3]).item<float>(), 1.0f, 1e-6);
  EXPECT_NEAR(a[0].item<float>() / a[1].item<float>(), std::exp(1.0f), 1e-3);
}

TEST(Magat, GradientsReachEveryParameter) {
  Magat model = make_model();
  const GraphBatch b = random_graph(24, 5);
  ASSERT_GT(b.edge_index.size(1), 0);
  const torch::Tensor labels = torch::randint(0, kNumActions, {24}, torch::kLong);
  torch::nn::functional::cross_entropy(model->forward(b), labels).backward();
  for (const auto& p : model->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
  }
}

TEST(Magat, OverfitsATinyDatasetQuickly) {
  // 4 configurations x 16 agents with random labels: memorisation needs every part to train.
  Magat model = make_model();
  std::vector<GraphBatch> configs;
  for (int c = 0; c < 4; ++c) configs.push_back(random_graph(16, 100 + c));
  GraphBatch b;  // one batch: agents concatenated, edge indices offset
  std::vector<torch::Tensor> obs, ei, ef;
  for (int c = 0; c < 4; ++c) {
    obs.push_back(configs[c].observations);
    ei.push_back(configs[c].edge_index + 16 * c);
    ef.push_back(configs[c].edge_features);
  }
  b.observations = torch::cat(obs);
  b.edge_index = torch::cat(ei, 1);
  b.edge_features = torch::cat(ef);
  std::mt19937_64 rng(7);
  std::vector<int64_t> y(64);
  for (auto& v : y) v = static_cast<int64_t>(rng() % kNumActions);
  const torch::Tensor labels = torch::tensor(y, torch::kLong);

  torch::optim::AdamW opt(model->parameters(), torch::optim::AdamWOptions(1e-3));
  double accuracy = 0;
  int step = 0;
  for (; step < 300 && accuracy <= 0.95; ++step) {
    opt.zero_grad();
    const torch::Tensor logits = model->forward(b);
    torch::nn::functional::cross_entropy(logits, labels).backward();
    opt.step();
    accuracy = logits.argmax(1).eq(labels).to(torch::kFloat).mean().item<double>();
  }
  std::printf("tiny dataset: %.1f%% accuracy after %d steps\n", 100 * accuracy, step);
  EXPECT_GT(accuracy, 0.95);
}

TEST(Magat, BatchingConfigurationsEqualsSeparatePasses) {
  Magat model = make_model();
  model->eval();
  const GraphBatch a = random_graph(10, 11), c = random_graph(7, 12);
  GraphBatch both{torch::cat({a.observations, c.observations}),
                  torch::cat({a.edge_index, c.edge_index + 10}, 1),
                  torch::cat({a.edge_features, c.edge_features})};
  torch::NoGradGuard no_grad;
  const torch::Tensor joint = model->forward(both);
  EXPECT_TRUE(torch::allclose(joint.slice(0, 0, 10), model->forward(a), 1e-4, 1e-5));
  EXPECT_TRUE(torch::allclose(joint.slice(0, 10, 17), model->forward(c), 1e-4, 1e-5));
}

TEST(Magat, RelabellingAgentsPermutesTheOutputs) {
  Magat model = make_model();
  const int n = 20;
  const GraphBatch b = random_graph(n, 21);
  std::vector<int64_t> perm(n);  // new label of old agent i = perm[i]
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(3));
  const torch::Tensor p = torch::tensor(perm, torch::kLong);
  const torch::Tensor inverse = torch::argsort(p);  // old agent at new position k
  GraphBatch q{b.observations.index_select(0, inverse), p.index({b.edge_index}), b.edge_features};
  torch::NoGradGuard no_grad;
  const torch::Tensor out = model->forward(b), out_q = model->forward(q);
  EXPECT_TRUE(torch::allclose(out_q, out.index_select(0, inverse), 1e-4, 1e-5));
}

TEST(Magat, AgentWithoutNeighboursIgnoresTheOthers) {
  Magat model = make_model();
  model->eval();
  // Agent 0 has no incoming edges; agents 1 and 2 talk to each other.
  GraphBatch b = random_graph(3, 8);
  b.edge_index = torch::tensor({1, 2, 2, 1}, torch::kLong).reshape({2, 2});
  b.edge_features = torch::tensor({1.f, 0.f, 1.f, -1.f, 0.f, 1.f}).reshape({2, 3});
  GraphBatch changed = b;
  changed.observations = b.observations.clone();
  changed.observations[2] = 1.0f - changed.observations[2];
  torch::NoGradGuard no_grad;
  const torch::Tensor out = model->forward(b), out_changed = model->forward(changed);
  EXPECT_TRUE(torch::equal(out[0], out_changed[0]));
  EXPECT_FALSE(torch::allclose(out[1], out_changed[1]));  // 1 hears from 2
  EXPECT_FALSE(out.isnan().any().item<bool>());
}

TEST(ModelIo, SaveLoadGivesIdenticalLogits) {
  test::ScratchDir dir;
  Magat model = make_model({}, 42);
  model->eval();
  ModelMetadata info;
  info.created_by = "model_test";
  info.metrics = {{"accuracy", 0.5}};
  info.training_data = {{"files", {"data.h5"}}};
  const std::string path = dir.path() + "/sub/model.pt";
  save_model(model, path, info);
  ASSERT_TRUE(std::filesystem::exists(dir.path() + "/sub/model.json"));

  const GraphBatch b = random_graph(32, 9);
  torch::Tensor before;
  {
    torch::NoGradGuard no_grad;
    before = model->forward(b);
  }
  LoadedModel loaded = load_model(path, ModelExpectation{});
  EXPECT_EQ(loaded.metadata.created_by, "model_test");
  EXPECT_EQ(loaded.metadata.metrics["accuracy"], 0.5);
  EXPECT_EQ(loaded.metadata.parameter_count, count_parameters(*model));
  torch::NoGradGuard no_grad;
  EXPECT_TRUE(torch::equal(loaded.model->forward(b), before));

  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/sub/model.h5"));
  const Policy policy = load_torch_policy(path, ModelExpectation{});
  const PolicyInput in = to_policy_input(b);
  const auto logits = policy.logits(in.num_agents, in.observations.data(), in.graph);
  const auto probs = probabilities(policy, in);
  ASSERT_EQ(logits.size(), 32u);
  const torch::Tensor soft = torch::softmax(before, 1);
  for (int i = 0; i < 32; ++i)
    for (int a = 0; a < kNumActions; ++a) {
      EXPECT_EQ(logits[i][a], before[i][a].item<float>());
      EXPECT_NEAR(probs[i][a], soft[i][a].item<float>(), 1e-6);
    }
  PolicyOptions nhwc;
  nhwc.channels_last = true;
  const Policy fast = load_torch_policy(path, ModelExpectation{}, nhwc);
  const auto logits_nhwc = fast.logits(in.num_agents, in.observations.data(), in.graph);
  const Policy eigen(path, ModelExpectation{});
  const auto logits_eigen = eigen.logits(in.num_agents, in.observations.data(), in.graph);
  for (int i = 0; i < 32; ++i)
    for (int a = 0; a < kNumActions; ++a) {
      EXPECT_NEAR(logits_nhwc[i][a], logits[i][a], 1e-4);
      EXPECT_NEAR(logits_eigen[i][a], logits[i][a], 1e-4 * std::max(1.f, std::abs(logits[i][a])));
    }
}

TEST(ModelIo, MismatchedModelFilesAreRejected) {
  test::ScratchDir dir;
  Magat model = make_model();
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  const std::string json_path = dir.path() + "/model.json";

  auto expect_error = [&](const ModelExpectation& e, const std::string& needle) {
    try {
      load_model(path, e);
      ADD_FAILURE() << "accepted; expected an error mentioning " << needle;
    } catch (const Error& err) {
      EXPECT_NE(std::string(err.what()).find(needle), std::string::npos) << err.what();
    }
  };
  ModelExpectation other_obs;
  other_obs.observation.fov_radius = 4;
  expect_error(other_obs, "R_obs=5");
  ModelExpectation other_arch;
  other_arch.check_architecture = true;
  other_arch.architecture.node_features = 128;
  expect_error(other_arch, "architecture");
  EXPECT_THROW(Policy(path, other_obs), Error);
  EXPECT_THROW(load_torch_policy(path, other_obs), Error);

  // model.json whose architecture does not describe model.pt.
  nlohmann::json j = nlohmann::json::parse(read_file(json_path));
  j["architecture"]["edge_features"] = 32;
  Magat smaller = make_model([] {
    ModelConfig c;
    c.edge_features = 32;
    return c;
  }());
  j["parameter_count"] = count_parameters(*smaller);
  write_file_atomically(json_path, j.dump());
  expect_error(ModelExpectation{}, "shape");
  j["parameter_count"] = 5;
  write_file_atomically(json_path, j.dump());
  expect_error(ModelExpectation{}, "parameter_count");
  j.erase("observation");
  write_file_atomically(json_path, j.dump());
  expect_error(ModelExpectation{}, "observation");
  write_file_atomically(json_path, "{not json");
  expect_error(ModelExpectation{}, "JSON");

  save_model(model, path, {});
  write_file_atomically(path, "garbage");
  expect_error(ModelExpectation{}, "torch archive");
  std::filesystem::remove(json_path);
  expect_error(ModelExpectation{}, "model.json");
}

// The torch backend as open_policy takes it (the plugin solve loads hands over this
// loader): load_policy with "torch", and with a device other than the CPU by default.
TEST(TorchPolicyLoader, IsTheTorchBackendOfLoadPolicy) {
  test::ScratchDir dir;
  Magat model = make_model({}, 42);
  const std::string path = dir.path() + "/m/model.pt";
  save_model(model, path, {});
  register_policy_backend("torch", torch_policy_loader());
  PolicyOptions o;
  o.threads = 1;
  const auto policy = load_policy(path, "torch", o);
  ASSERT_NE(policy, nullptr);
  EXPECT_EQ(policy->backend(), "torch-cpu");
  EXPECT_EQ(torch_threads(), 1);
  if (!torch::cuda::is_available()) {
    o.device = "cuda";
    EXPECT_THROW(load_policy(path, "", o), Error);  // a GPU means torch; this one has none
  }
}

TEST(Policy, ChecksItsInputAndHandlesEdgeCases) {
  test::ScratchDir dir;
  Magat model = make_model();
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  const Policy torch_policy = load_torch_policy(path, ModelExpectation{});
  EXPECT_EQ(torch_policy.backend(), "torch-cpu");
  const Policy eigen_policy(path, ModelExpectation{});
  EXPECT_EQ(eigen_policy.backend(), "eigen");
  for (const Policy* policy : {&torch_policy, &eigen_policy}) {
    EXPECT_TRUE(probabilities(*policy, PolicyInput{}).empty());
    PolicyInput in = to_policy_input(random_graph(6, 4));
    ASSERT_FALSE(in.graph.src.empty());
    const auto probs = probabilities(*policy, in);
    for (const auto& row : probs)
      EXPECT_NEAR(row[0] + row[1] + row[2] + row[3] + row[4], 1.0, 1e-5);
    PolicyInput bad = in;
    bad.graph.features.pop_back();
    EXPECT_THROW(probabilities(*policy, bad), Error);
    bad = in;
    bad.graph.src[0] = 6;
    EXPECT_THROW(probabilities(*policy, bad), Error);
  }
  PolicyOptions cuda;
  cuda.device = "cuda";
  if (!torch::cuda::is_available()) {
    EXPECT_THROW(load_torch_policy(path, ModelExpectation{}, cuda), Error);
  }
  cuda.device = "tpu9";
  EXPECT_THROW(load_torch_policy(path, ModelExpectation{}, cuda), Error);
}

// The real featuriser's output goes straight in: ObservationBuilder + CommGraph.
TEST(Policy, TakesTheObservationBuildersOutput) {
  test::ScratchDir dir;
  Magat model = make_model();
  model->eval();
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  const Policy policy = load_torch_policy(path, ModelExpectation{});
  const Policy eigen(path, ModelExpectation{});

  auto grid = std::make_shared<const Grid>(parse_movingai_map(
      "type octile\nheight 4\nwidth 6\nmap\n......\n.@@...\n......\n...@..\n", "t.map"));
  const Config q = {grid->vertex(0, 0), grid->vertex(5, 0), grid->vertex(2, 2), grid->vertex(5, 3)};
  const Config goals = {grid->vertex(5, 3), grid->vertex(0, 0), grid->vertex(0, 3),
                        grid->vertex(4, 0)};
  DistTable dist(grid, goals);
  ObservationBuilder builder(grid);
  std::vector<float> obs;
  builder.build(q, dist, &obs);
  const CommGraph g = build_comm_graph(*grid, q, builder.spec().comm_radius);
  ASSERT_GT(g.num_edges(), 0u);
  const auto probs = policy.action_probabilities(4, obs.data(), g);
  const auto probs_eigen = eigen.action_probabilities(4, obs.data(), g);

  const int64_t e = static_cast<int64_t>(g.num_edges());
  GraphBatch b{
      torch::tensor(obs).reshape({4, 4, 11, 11}),
      torch::stack({torch::tensor(g.src, torch::kLong), torch::tensor(g.dst, torch::kLong)}),
      torch::tensor(g.features).reshape({e, 3})};
  torch::NoGradGuard no_grad;
  const torch::Tensor expected = torch::softmax(model->forward(b), 1);
  for (int i = 0; i < 4; ++i)
    for (int a = 0; a < kNumActions; ++a) {
      EXPECT_NEAR(probs[i][a], expected[i][a].item<float>(), 1e-6);
      EXPECT_NEAR(probs_eigen[i][a], expected[i][a].item<float>(), 1e-5);
    }
}

// The encoder cache is exact: a search's sequence of configurations scored with
// and without it gives the same probabilities, and agents that did not move
// while nobody near them did come from the cache.
TEST(Policy, EncoderCacheGivesTheSameProbabilities) {
  test::ScratchDir dir;
  Magat model = make_model();
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  for (const char* backend : {"torch", "torch-nhwc", "eigen"}) {
    PolicyOptions options;
    options.channels_last = std::string(backend) == "torch-nhwc";
    const Policy policy = std::string(backend) == "eigen"
                              ? Policy(path, ModelExpectation{}, options)
                              : load_torch_policy(path, ModelExpectation{}, options);
    auto grid = std::make_shared<const Grid>(parse_movingai_map(
        "type octile\nheight 4\nwidth 30\nmap\n" + std::string(30, '.') + "\n" +
            std::string(30, '.') + "\n" + std::string(30, '.') + "\n" + std::string(30, '.') + "\n",
        "t.map"));
    // Agent 0 walks right; agent 1 is far away (outside its FOV) and waits, agent 2
    // waits next to agent 0's path, so its view changes.
    const Config goals = {grid->vertex(9, 0), grid->vertex(29, 3), grid->vertex(3, 1)};
    DistTable dist(grid, goals);
    ObservationBuilder builder(grid);
    EncoderCache cache(64);
    std::vector<float> obs;
    for (int step = 0; step < 4; ++step) {
      const Config q = {grid->vertex(step, 0), grid->vertex(28, 3), grid->vertex(3, 1)};
      builder.build(q, dist, &obs);
      const CommGraph g = build_comm_graph(*grid, q, builder.spec().comm_radius);
      const auto plain = policy.action_probabilities(3, obs.data(), g);
      const auto cached = policy.action_probabilities(3, obs.data(), g, &cache);
      ASSERT_EQ(cached.size(), plain.size());
      for (size_t i = 0; i < plain.size(); ++i)
        for (int a = 0; a < kNumActions; ++a)
          EXPECT_NEAR(cached[i][a], plain[i][a], 1e-6)
              << backend << " step " << step << " agent " << i;
    }
    // Step 0 encodes all 3; later steps re-encode agents 0 and 2 (agent 0 moves,
    // agent 2 sees it move) but take agent 1 from the cache.
    EXPECT_EQ(cache.misses(), 3 + 3 * 2);
    EXPECT_EQ(cache.hits(), 3);
    // Scoring a configuration again hits every agent.
    const auto again = policy.action_probabilities(
        3, obs.data(),
        build_comm_graph(*grid, Config{grid->vertex(3, 0), grid->vertex(28, 3), grid->vertex(3, 1)},
                         7),
        &cache);
    EXPECT_EQ(cache.hits(), 6);
    EXPECT_EQ(again.size(), 3u);
  }
}

// ---- the Eigen backend against libtorch ----

TEST(ModelSpec, ParameterShapesAreTheTorchModules) {
  ModelConfig small;
  small.conv_channels = {8, 16};
  small.pool_after = 0;
  small.gat_layers = 1;
  small.decoder_hidden = {};
  for (const ModelConfig& c : {ModelConfig{}, small}) {
    Magat model = make_model(c);
    const ModelMetadata torch_side = describe_model(model);
    const std::vector<ParameterShape> spec = magat_parameter_shapes(c, ObsSpec{});
    ASSERT_EQ(spec.size(), torch_side.parameters.size()) << c.describe();
    for (size_t k = 0; k < spec.size(); ++k) {
      EXPECT_EQ(spec[k].name, torch_side.parameters[k].name);
      EXPECT_EQ(spec[k].shape, torch_side.parameters[k].shape) << spec[k].name;
    }
    EXPECT_EQ(parameter_count(spec), count_parameters(*model));
  }
}

// Configurations a real search visits: LaCAM (PIBT with swap) on dense-warehouse (the
// built-in layout), n agents, the configurations at 5 times along its solution.
// LaCAM with lacam3's PIBT swap, first solution only: quick on dense maps.
SearchConfig first_solution_search() {
  SearchConfig c = SearchConfig::vanilla();
  c.swap = true;
  return c;
}

struct SearchConfigs {
  std::shared_ptr<const Grid> grid;
  std::vector<PolicyInput> inputs;
};

SearchConfigs search_configurations(int n, uint64_t seed) {
  SearchConfigs out;
  out.grid = gen::resolve_map("dense-warehouse").grid;
  gen::Rng rng(seed);
  const Instance ins = gen::place_agents(out.grid, n, gen::Placement::kDistinct, rng);
  const SearchResult r = solve_lacam(ins, first_solution_search(), seed, Deadline(20000));
  EXPECT_TRUE(r.solved()) << n << " agents";
  DistTable dist(out.grid, ins.goals);
  ObservationBuilder builder(out.grid);
  const size_t steps = r.solution.empty() ? 1 : r.solution.size();
  for (size_t k = 0; k < 5; ++k) {
    const Config& q = r.solution.empty() ? ins.starts : r.solution[k * (steps - 1) / 4];
    PolicyInput in;
    in.num_agents = n;
    builder.build(q, dist, &in.observations);
    in.graph = build_comm_graph(*out.grid, q, builder.spec().comm_radius);
    out.inputs.push_back(std::move(in));
  }
  return out;
}

struct Agreement {
  int rows = 0, same_argmax = 0;
  double worst = 0;  // max |eigen - torch| / max(1, |torch|)
};

void compare(const Policy& torch_policy, const Policy& eigen, const PolicyInput& in, Agreement* a) {
  const auto t = torch_policy.logits(in.num_agents, in.observations.data(), in.graph);
  const auto e = eigen.logits(in.num_agents, in.observations.data(), in.graph);
  ASSERT_EQ(t.size(), e.size());
  for (size_t i = 0; i < t.size(); ++i) {
    for (int k = 0; k < kNumActions; ++k)
      a->worst = std::max(
          a->worst, std::abs(double(e[i][k]) - t[i][k]) / std::max(1.0, std::abs(double(t[i][k]))));
    ++a->rows;
    a->same_argmax += std::max_element(t[i].begin(), t[i].end()) - t[i].begin() ==
                      std::max_element(e[i].begin(), e[i].end()) - e[i].begin();
  }
}

void expect_agreement(const std::string& model_path) {
  const Policy torch_policy = load_torch_policy(model_path, ModelExpectation{});
  const Policy eigen(model_path, ModelExpectation{});
  Agreement a;
  for (int n : {1, 8, 64, 128})
    for (const PolicyInput& in : search_configurations(n, 100 + n).inputs)
      compare(torch_policy, eigen, in, &a);
  // Random placements on an open map: border agents, agents without neighbours.
  for (uint64_t seed : {1, 2, 3})
    compare(torch_policy, eigen, to_policy_input(random_graph(40, seed, 40, 40)), &a);
  std::printf(
      "eigen vs torch: %d agent rows, worst relative logit difference %.2g, same argmax on %d\n",
      a.rows, a.worst, a.same_argmax);
  EXPECT_LE(a.worst, 1e-4) << model_path;
  EXPECT_GE(a.same_argmax, a.rows * 0.999) << a.same_argmax << " of " << a.rows;
  EXPECT_GT(a.rows, 1000);
}

TEST(EigenBackend, EqualsTorchOnRandomWeights) {
  test::ScratchDir dir;
  Magat model = make_model({}, 11);
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  expect_agreement(path);
}

TEST(EigenBackend, EqualsTorchOnTheShippedModel) {
  const std::string model =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  // The shipped model is model.pt + model.h5 + model.json: a missing model.h5 fails here.
  if (!std::filesystem::exists(model)) GTEST_SKIP() << "no shipped model";
  expect_agreement(model);
}

// Training's bf16 products (MagatImpl::set_compute_type) against float32 on the
// shipped model and real search configurations: the tolerance docs/model.md
// states (the weights and the attention stay float32; each product rounds its
// inputs to 8 significant bits).
TEST(Magat, Bf16ProductsStayCloseToFloat32) {
  try {
    parse_precision("bf16", torch::kCPU);
  } catch (const Error& e) {
    GTEST_SKIP() << e.what();
  }
  const std::string path =
      (std::filesystem::path(__FILE__).parent_path() / "../../../models/magat-quick/model.pt")
          .string();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shipped model";
  LoadedModel m = load_model(path, ModelExpectation{});
  torch::InferenceMode guard;
  m.model->eval();
  int rows = 0, same = 0;
  double worst = 0, mean = 0;
  for (int n : {8, 64, 128})
    for (const PolicyInput& in : search_configurations(n, 200 + n).inputs) {
      const GraphBatch b = graph_batch_of(in.num_agents, in.observations.data(), in.graph,
                                          m.metadata.observation, torch::kCPU);
      m.model->set_compute_type(torch::kFloat);
      const torch::Tensor fp32 = m.model->forward(b);
      m.model->set_compute_type(torch::kBFloat16);
      const torch::Tensor bf16 = m.model->forward(b);
      ASSERT_EQ(bf16.scalar_type(), torch::kFloat);
      const torch::Tensor diff = (bf16 - fp32).abs() / fp32.abs().clamp_min(1.0);
      worst = std::max(worst, diff.max().item<double>());
      mean += diff.sum().item<double>();
      rows += static_cast<int>(fp32.size(0));
      same += fp32.argmax(1).eq(bf16.argmax(1)).sum().item<int>();
    }
  mean /= rows * kNumActions;
  std::printf(
      "bf16 vs fp32: %d agent rows, relative logit difference mean %.2g worst %.2g, "
      "same argmax on %d\n",
      rows, mean, worst, same);
  EXPECT_LE(worst, 0.1);
  EXPECT_LE(mean, 0.01);
  EXPECT_GE(same, rows * 0.97) << same << " of " << rows;
}

// export_model_weights (train export-h5) writes the model.h5 save_model would.
TEST(EigenBackend, ExportWritesTheSameWeights) {
  test::ScratchDir dir;
  Magat model = make_model({}, 5);
  const std::string path = dir.path() + "/model.pt";
  save_model(model, path, {});
  const ModelMetadata m = read_model_metadata(dir.path() + "/model.json");
  const ModelWeights saved = read_model_weights(dir.path() + "/model.h5", m);
  std::filesystem::remove(dir.path() + "/model.h5");
  EXPECT_THROW(Policy(path, ModelExpectation{}), Error);
  EXPECT_EQ(export_model_weights(path), dir.path() + "/model.h5");
  const ModelWeights exported = read_model_weights(dir.path() + "/model.h5", m);
  for (const auto& [name, t] : saved.tensors())
    EXPECT_EQ(exported.tensors().at(name).values, t.values) << name;
}

}  // namespace
}  // namespace lagat
