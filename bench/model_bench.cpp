// model_bench: MAGAT* inference time per step (one batched forward pass over all
// agents of a configuration), as LaGAT's PIBT preference provider pays it, for
// the libtorch backend (NCHW and channels-last) and the Eigen backend side by
// side. Scenario: a random 32x32 map with 10% obstacles (or --width/--height)
// or --map; agents placed as gen_instances places them and, with --map, the
// configuration halfway along LaCAM (PIBT with swap)'s solution (what a search meets);
// the real ObservationBuilder and communication graph (R_comm 7). Columns: the
// whole call, the CNN encoder alone, the graph layers + decoder alone.
// The paper's figure: <= 5 ms per step for 128 agents on a GPU.
// --train [--train-data FILE.h5...]: training throughput instead (agent-samples/s
// of train's loader + step) for the path before the 2026-12-16 training-speed
// work (fp32, graph layers in torch ops, glibc's mmap for big blocks) and after
// (fused attention; fp32 and bf16 products), side by side on the same batches.
#include <malloc.h>
#include <torch/nn.h>
#include <torch/optim/adamw.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "lagat/dataset/loader.hpp"
#include "lagat/dataset/store.hpp"
#include "lagat/dataset/synthetic.hpp"
#include "lagat/gen/agents.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/inference/eigen_magat.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/model/magat.hpp"
#include "lagat/model/model_io.hpp"
#include "lagat/model/torch_backend.hpp"
#include "lagat/obs/comm_graph.hpp"
#include "lagat/obs/observation.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/training/train_step.hpp"
#include "lagat/util/error.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace lagat;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Stats {
  double median = 0, p90 = 0;
};

Stats summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 9 / 10)]};
}

std::shared_ptr<const Grid> random_map(int w, int h, double ratio, std::mt19937_64& rng) {
  std::vector<bool> free_cells(w * h, true);
  std::vector<int> cells(w * h);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int k = 0; k < static_cast<int>(w * h * ratio); ++k) free_cells[cells[k]] = false;
  return std::make_shared<const Grid>(w, h, free_cells, "bench-random");
}

Config random_config(const Grid& g, int n, std::mt19937_64& rng) {
  std::vector<VertexId> vs(g.num_vertices());
  std::iota(vs.begin(), vs.end(), 0);
  std::shuffle(vs.begin(), vs.end(), rng);
  return Config(vs.begin(), vs.begin() + n);
}

struct Scenario {
  int agents = 0;
  Config q;
  std::vector<float> obs;
  CommGraph graph;
  double featurise_ms = 0;
};

// LaCAM with lacam3's PIBT swap, first solution only: quick on dense maps.
SearchConfig first_solution_search() {
  SearchConfig c = SearchConfig::vanilla();
  c.swap = true;
  return c;
}

// With `from_search`, the configuration halfway along LaCAM (PIBT with swap)'s solution
// of a random instance (starts and goals as gen_instances places them).
Scenario make_scenario(const std::shared_ptr<const Grid>& grid, int n, int reps,
                       std::mt19937_64& rng, bool from_search = false) {
  Scenario s;
  s.agents = n;
  s.q = random_config(*grid, n, rng);
  Config goals = random_config(*grid, n, rng);
  if (from_search) {
    const Instance ins = gen::place_agents(grid, n, gen::Placement::kDistinct, rng);
    const SearchResult r = solve_lacam(ins, first_solution_search(), rng(), Deadline(30000));
    if (!r.solved()) throw Error("LaCAM (PIBT with swap) found no solution for the scenario");
    s.q = r.solution[r.solution.size() / 2];
    goals = ins.goals;
  }
  DistTable dist(grid, goals);
  for (int i = 0; i < n; ++i) dist.table(i);  // BFS once per agent (search caches them too)
  ObservationBuilder builder(grid);
  ObsWorkspace ws;
  s.obs.resize(static_cast<size_t>(n) * builder.spec().floats_per_agent());
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    builder.build(s.q, dist, s.obs.data(), &ws);
    s.graph.clear();
    append_comm_graph(*grid, s.q, builder.spec().comm_radius, 0, &s.graph);
    t.push_back(ms_since(t0));
  }
  s.featurise_ms = summarise(t).median;
  return s;
}

Stats time_policy(const Policy& policy, const Scenario& s, int warmup, int reps) {
  std::vector<double> t;
  for (int r = 0; r < warmup + reps; ++r) {
    const auto t0 = Clock::now();
    const auto probs = policy.action_probabilities(s.agents, s.obs.data(), s.graph);
    if (r >= warmup) t.push_back(ms_since(t0));
    if (probs.size() != static_cast<size_t>(s.agents)) throw Error("wrong output size");
  }
  return summarise(t);
}

double time_encoder(Magat& model, const Scenario& s, int warmup, int reps) {
  const int side = ObsSpec{}.side();
  torch::Tensor obs = torch::from_blob(const_cast<float*>(s.obs.data()),
                                       {s.agents, ObsSpec::kChannels, side, side});
  auto encoder = model->named_children()["encoder"];
  std::vector<double> t;
  torch::InferenceMode guard;
  for (int r = 0; r < warmup + reps; ++r) {
    const auto t0 = Clock::now();
    torch::Tensor x = encoder->as<CnnEncoder>()->forward(obs);
    if (r >= warmup) t.push_back(ms_since(t0));
  }
  return summarise(t).median;
}

// The graph layers + decoder alone (the encoder output precomputed), as the
// model runs them, and in the textbook order of docs/model.md's equations that the
// model used before the edge terms were regrouped (an [E,De]x[De,F] product per
// edge term, per layer): the side-by-side figure for docs/model.md.
struct GraphTimes {
  double regrouped = 0, textbook = 0;
};

GraphTimes time_graph_layers(Magat& model, const Scenario& s, int warmup, int reps) {
  const int side = ObsSpec{}.side();
  torch::InferenceMode guard;
  const GraphBatch b = graph_batch_of(s.agents, s.obs.data(), s.graph, ObsSpec{}, torch::kCPU);
  const torch::Tensor x0 = model->encode(torch::from_blob(
      const_cast<float*>(s.obs.data()), {s.agents, ObsSpec::kChannels, side, side}));
  auto children = model->named_children();
  auto edge_mlp = children["edge_mlp"]->as<EdgeEncoder>();
  auto gat = children["gat"]->as<torch::nn::ModuleList>();
  auto decoder = children["decoder"]->as<ActionDecoder>();
  auto textbook = [&] {
    const torch::Tensor w = edge_mlp->forward(b.edge_features);
    const torch::Tensor src = b.edge_index[0], dst = b.edge_index[1];
    torch::Tensor x = x0;
    for (size_t k = 0; k < gat->size(); ++k) {
      auto p = (*gat)[k]->named_parameters();
      const auto lin = [&](const char* name, const torch::Tensor& in) {
        return torch::matmul(in, p[std::string(name) + ".weight"].t());
      };
      const torch::Tensor key = lin("theta_n", x).index_select(0, src) + lin("theta_e", w);
      const torch::Tensor a = (x.index_select(0, dst) * key).sum(1);
      const torch::Tensor alpha =
          edge_softmax(torch::leaky_relu(a, model->config().leaky_relu_slope), dst, x.size(0));
      const torch::Tensor value = lin("W_n", x).index_select(0, src) + lin("W_e", w);
      const torch::Tensor m = torch::zeros_like(x).index_add(0, dst, alpha.unsqueeze(1) * value);
      x = torch::relu(lin("W_R", x) + p["W_R.bias"] + m);
    }
    return decoder->forward(x);
  };
  const torch::Tensor reference = textbook(), ours = model->forward_encoded(x0, b);
  if (!torch::allclose(reference, ours, 1e-3, 1e-4))
    throw Error("the regrouped graph layers disagree with the textbook order");
  std::vector<double> t_ours, t_textbook;
  for (int r = 0; r < warmup + reps; ++r) {
    auto t0 = Clock::now();
    model->forward_encoded(x0, b);
    if (r >= warmup) t_ours.push_back(ms_since(t0));
    t0 = Clock::now();
    textbook();
    if (r >= warmup) t_textbook.push_back(ms_since(t0));
  }
  return {summarise(t_ours).median, summarise(t_textbook).median};
}

// The Eigen engine's halves: the encoder alone and the graph layers + decoder alone.
struct EigenTimes {
  double encoder = 0, graph = 0;
};

EigenTimes time_eigen(const EigenMagat& m, const Scenario& s, int warmup, int reps) {
  std::vector<float> x(static_cast<size_t>(s.agents) * m.node_features()),
      logits(static_cast<size_t>(s.agents) * kNumActions);
  std::vector<double> te, tg;
  for (int r = 0; r < warmup + reps; ++r) {
    auto t0 = Clock::now();
    m.encode(s.agents, s.obs.data(), x.data());
    if (r >= warmup) te.push_back(ms_since(t0));
    t0 = Clock::now();
    m.decode(s.agents, x.data(), s.graph, logits.data());
    if (r >= warmup) tg.push_back(ms_since(t0));
  }
  return {summarise(te).median, summarise(tg).median};
}

// --train: agent-samples/s of training as `train` runs it (a loader batch, then
// training_step: forward, backward, AdamW), on the same batches for each path.
struct TrainPath {
  const char* name;
  bool fused;
  torch::Dtype type;
  bool mmap;  // glibc may mmap blocks above 32 MB (the allocator before 2026-12-16)
};

const TrainPath kTrainPaths[] = {
    {"before: fp32, torch-ops attention, mmap", false, torch::kFloat, true},
    {"fp32, fused attention", true, torch::kFloat, false},
    {"bf16 products, fused attention", true, torch::kBFloat16, false},
};

struct TrainTimes {
  double samples_per_s = 0, loader_ms = 0, forward_ms = 0, backward_ms = 0, optimizer_ms = 0;
  double edges_per_agent = 0;
};

TrainTimes time_training(std::shared_ptr<const TrajectoryData> data, const TrainPath& path,
                         int warmup, int steps, uint64_t seed) {
  // after: tune_allocator_for_torch() as train runs it; before: its 2026-12-15
  // version (mmap above 32 MB; 65536 is glibc's default M_MMAP_MAX).
  tune_allocator_for_torch();
#ifdef __GLIBC__
  if (path.mmap) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_MMAP_MAX, 65536);
  }
#endif
  LoaderOptions lo;
  lo.seed = seed;
  Loader loader(std::move(data), lo);
  Magat model(ModelConfig{}, ObsSpec{});
  init_parameters(*model, seed);
  model->set_fused_attention(path.fused);
  model->set_compute_type(path.type);
  torch::optim::AdamW opt(model->parameters(), torch::optim::AdamWOptions(1e-3));
  loader.start_epoch(1);
  Batch batch;
  TrainTimes t;
  long long samples = 0, edges = 0;
  Clock::time_point start;
  for (int k = 0; k < warmup + steps; ++k) {
    if (k == warmup) start = Clock::now();
    auto t0 = Clock::now();
    if (!loader.next(&batch)) {
      loader.start_epoch(2 + k);
      loader.next(&batch);
    }
    const double load = ms_since(t0);
    const StepResult r = training_step(model, opt, batch, ObsSpec{}, torch::kCPU);
    if (k < warmup) continue;
    t.loader_ms += load / steps;
    t.forward_ms += r.forward_ms / steps;
    t.backward_ms += r.backward_ms / steps;
    t.optimizer_ms += r.optimizer_ms / steps;
    samples += batch.num_nodes;
    edges += batch.num_edges;
  }
  t.samples_per_s = samples / (ms_since(start) / 1000.0);
  t.edges_per_agent = static_cast<double>(edges) / samples;
  tune_allocator_for_torch();
  return t;
}

// The last two components of a path ("p2000/data.h5"), at most 34 characters.
std::string short_name(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string two = p.has_parent_path() && p.parent_path().has_filename()
                              ? (p.parent_path().filename() / p.filename()).string()
                              : path;
  return two.substr(0, 34);
}

void train_table(const std::vector<std::string>& files, const std::vector<int>& threads, int steps,
                 uint64_t seed) {
  std::vector<std::pair<std::string, std::shared_ptr<const TrajectoryData>>> sets;
  for (const std::string& f : files)
    sets.emplace_back(f, std::make_shared<TrajectoryData>(read_store(f)));
  if (files.empty())  // pre-training-like: 19x19 maps, 24 agents
    sets.emplace_back(
        "synthetic 19x19, 24 agents",
        std::make_shared<TrajectoryData>(synthetic_trajectories(100, 24, 19, 40, seed)));
  std::printf(
      "training, as `train` runs it: loader batch (64 configurations) + forward + backward + "
      "AdamW;\n%d timed steps after 2 warm-up, the same batches for every path; ms per step\n\n",
      steps);
  std::printf("%-34s %6s %-40s %7s %12s | %7s %8s %8s %7s\n", "data", "edges", "path", "threads",
              "samples/s", "loader", "forward", "backward", "adamw");
  for (const auto& [name, data] : sets)
    for (int th : threads) {
      set_torch_threads(th);
      for (const TrainPath& p : kTrainPaths) {
        if (p.type == torch::kBFloat16) try {
            parse_precision("bf16", torch::kCPU);
          } catch (const Error& e) {
            std::printf("%-34s %6s %-40s (skipped: %s)\n", "", "", p.name, e.what());
            continue;
          }
        const TrainTimes t = time_training(data, p, 2, steps, seed);
        std::printf("%-34s %6.1f %-40s %7d %12.0f | %7.1f %8.1f %8.1f %7.1f\n",
                    short_name(name).c_str(), t.edges_per_agent, p.name, th, t.samples_per_s,
                    t.loader_ms, t.forward_ms, t.backward_ms, t.optimizer_ms);
      }
    }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"model_bench: MAGAT* inference ms per step (all agents, one forward pass)"};
  std::vector<int> agents = {32, 64, 128}, threads = {1, 2};
  int width = 32, height = 32, warmup = 5, reps = 30;
  double obstacles = 0.1;
  uint64_t seed = 0;
  std::string model_path, device = "cpu";
  bool train = false, random_configs = false;
  std::vector<std::string> train_data;
  int train_steps = 20;
  app.add_option("--agents", agents, "agent counts")->delimiter(',');
  app.add_option("--threads", threads, "thread counts (torch intra-op; Eigen agent chunks)")
      ->delimiter(',');
  app.add_option("--width", width, "map width")->check(CLI::Range(8, 512));
  app.add_option("--height", height, "map height")->check(CLI::Range(8, 512));
  app.add_option("--obstacles", obstacles, "obstacle ratio")->check(CLI::Range(0.0, 0.6));
  std::string map_path;
  app.add_option("--map", map_path,
                 "a MovingAI .map or built-in layout instead of the random map (e.g. "
                 "dense-warehouse)");
  app.add_flag("--random-configs", random_configs,
               "with --map: agents on random cells instead of a configuration from a search");
  app.add_option("--warmup", warmup, "untimed passes per row")->check(CLI::NonNegativeNumber);
  app.add_option("--reps", reps, "timed passes per row")->check(CLI::PositiveNumber);
  app.add_option("--model", model_path,
                 "model.pt to time (default: a fresh 763K-parameter MAGAT*)");
  app.add_option("--device", device, "cpu or cuda[:k]");
  app.add_option("--seed", seed, "scenario seed");
  bool default_malloc = false;
  app.add_flag("--default-malloc", default_malloc,
               "leave glibc's malloc as it is (no tune_allocator_for_torch): the before figure");
  app.add_flag("--train", train,
               "time training instead of inference: agent-samples/s of train's steps, before the "
               "training-speed work and after");
  app.add_option("--train-data", train_data,
                 "with --train: HDF5 datasets (dataset pack) to take batches from (default: "
                 "synthetic pre-training-like episodes)")
      ->check(CLI::ExistingFile);
  app.add_option("--train-steps", train_steps, "with --train: timed steps per row")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    if (!default_malloc) tune_allocator_for_torch();
    if (train) {
      train_table(train_data, threads, train_steps, seed);
      return 0;
    }
    std::mt19937_64 rng(seed);
    const auto grid = map_path.empty() ? random_map(width, height, obstacles, rng)
                                       : gen::resolve_map(map_path).grid;
    const bool from_search = !map_path.empty() && !random_configs;
    const std::string tmp = (std::filesystem::temp_directory_path() /
                             ("lagat_model_bench_" + std::to_string(::getpid())))
                                .string();
    if (model_path.empty()) {
      Magat fresh(ModelConfig{}, ObsSpec{});
      init_parameters(*fresh, seed);
      model_path = tmp + "/model.pt";
      save_model(fresh, model_path, {});
    }
    LoadedModel raw = load_model(model_path, ModelExpectation{});
    PolicyOptions nchw, nhwc;
    nchw.device = nhwc.device = device;
    nhwc.channels_last = true;
    const Policy policy = load_torch_policy(model_path, ModelExpectation{}, nchw);
    const Policy policy_nhwc = load_torch_policy(model_path, ModelExpectation{}, nhwc);
    const ModelMetadata meta = read_checked_metadata(model_path, ModelExpectation{});
    const ModelWeights weights = read_model_weights(weights_path_for(model_path), meta);
    std::filesystem::remove_all(tmp);

    std::printf(
        "MAGAT* %lld parameters (%s), map %s (%d free cells), %s configurations, R_obs=5 "
        "R_comm=7, torch device %s\n",
        static_cast<long long>(raw.metadata.parameter_count),
        raw.metadata.architecture.describe().c_str(),
        map_path.empty() ? (std::to_string(width) + "x" + std::to_string(height) + " " +
                            std::to_string(static_cast<int>(100 * obstacles)) + "% obstacles")
                               .c_str()
                         : map_path.c_str(),
        grid->num_vertices(), from_search ? "search" : "random", policy.backend().c_str());
    std::printf("malloc: %s\n", default_malloc ? "glibc defaults (--default-malloc)"
                                               : "tune_allocator_for_torch()");
    std::printf(
        "ms per step: median (p90) of %d passes after %d warm-up. whole = Policy's call;\n"
        "encoder = the CNN alone (eigen: Winograd conv2 + pool, and all im2col); graph = GAT\n"
        "layers + decoder alone (torch: regrouped edge terms, checked against the textbook "
        "order)\n\n",
        reps, warmup);
    std::printf("%6s %6s %7s %9s | %14s %14s %14s | %8s %8s %8s | %8s %8s\n", "agents", "edges",
                "threads", "featurise", "torch NCHW", "torch NHWC", "eigen", "enc tch", "enc eig",
                "(im2col)", "gph tch", "gph eig");
    for (int n : agents) {
      if (n > grid->num_vertices()) throw Error("more agents than free cells");
      const Scenario s = make_scenario(grid, n, reps, rng, from_search);
      for (int th : threads) {
        set_torch_threads(th);
        const Policy eigen(make_eigen_backend(meta, weights, th), meta);
        EigenMagat engine(meta.architecture, meta.observation, weights);
        engine.set_threads(th);
        const Stats a = time_policy(policy, s, warmup, reps);
        const Stats b = time_policy(policy_nhwc, s, warmup, reps);
        const Stats c = time_policy(eigen, s, warmup, reps);
        const double enc = device == "cpu" ? time_encoder(raw.model, s, warmup, reps) : 0.0;
        const GraphTimes gt =
            device == "cpu" ? time_graph_layers(raw.model, s, warmup, reps) : GraphTimes{};
        const EigenTimes et = time_eigen(engine, s, warmup, reps);
        EigenMagat plain(meta.architecture, meta.observation, weights, /*winograd=*/false);
        plain.set_threads(th);
        const EigenTimes et_im2col = time_eigen(plain, s, warmup, reps);
        std::printf(
            "%6d %6zu %7d %7.3fms | %6.2f (%5.2f) %6.2f (%5.2f) %6.2f (%5.2f) | %8.2f %8.2f %8.2f "
            "| %8.2f %8.2f\n",
            n, s.graph.num_edges(), th, s.featurise_ms, a.median, a.p90, b.median, b.p90, c.median,
            c.p90, enc, et.encoder, et_im2col.encoder, gt.regrouped, et.graph);
      }
    }
    std::printf("\npaper (GPU): <= 5 ms per step for 128 agents\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
