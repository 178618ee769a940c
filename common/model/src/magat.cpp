#include "lagat/model/magat.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <c10/util/Exception.h>

#include <cmath>
#include <limits>
#include <string>

#include "lagat/util/error.hpp"

namespace lagat {

namespace nn = torch::nn;

GraphBatch GraphBatch::to(const torch::Device& device) const {
  return {observations.defined() ? observations.to(device) : observations, edge_index.to(device),
          edge_features.to(device)};
}

void GraphBatch::check(const ObsSpec& obs) const {
  auto shape = [](const torch::Tensor& t) {
    std::string s = "[";
    for (int64_t k = 0; k < t.dim(); ++k) s += (k ? "," : "") + std::to_string(t.size(k));
    return s + "]";
  };
  if (!observations.defined() || observations.dim() != 4 ||
      observations.size(1) != ObsSpec::kChannels || observations.size(2) != obs.side() ||
      observations.size(3) != obs.side())
    throw Error("model input: observations must be float [N," + std::to_string(ObsSpec::kChannels) +
                "," + std::to_string(obs.side()) + "," + std::to_string(obs.side()) + "], got " +
                (observations.defined() ? shape(observations) : "undefined"));
  if (!edge_index.defined() || edge_index.dim() != 2 || edge_index.size(0) != 2 ||
      edge_index.scalar_type() != torch::kLong)
    throw Error("model input: edge_index must be int64 [2,E]");
  if (!edge_features.defined() || edge_features.dim() != 2 ||
      edge_features.size(0) != edge_index.size(1) || edge_features.size(1) != kEdgeFeatures)
    throw Error("model input: edge_features must be float [E," + std::to_string(kEdgeFeatures) +
                "] with E = edge_index.size(1)");
  if (observations.scalar_type() != torch::kFloat || edge_features.scalar_type() != torch::kFloat)
    throw Error("model input: observations and edge features must be float32");
  if (edge_index.numel() > 0) {
    const int64_t lo = edge_index.min().item<int64_t>();
    const int64_t hi = edge_index.max().item<int64_t>();
    if (lo < 0 || hi >= num_agents())
      throw Error("model input: edge endpoint out of range 0.." + std::to_string(num_agents() - 1));
  }
}

GraphBatch graph_batch_of(int n, const float* obs, const CommGraph& g, const ObsSpec& spec,
                          const torch::Device& device, bool channels_last) {
  if (n < 0 || (n > 0 && obs == nullptr))
    throw Error("model input: no observations for " + std::to_string(n) + " agents");
  GraphBatch b = graph_only_batch_of(n, g, torch::kCPU);
  b.observations =
      torch::from_blob(const_cast<float*>(obs), {n, ObsSpec::kChannels, spec.side(), spec.side()},
                       torch::TensorOptions().dtype(torch::kFloat));
  b = b.to(device);
  if (channels_last) b.observations = b.observations.contiguous(at::MemoryFormat::ChannelsLast);
  return b;
}

GraphBatch graph_only_batch_of(int n, const CommGraph& g, const torch::Device& device) {
  const int64_t e = static_cast<int64_t>(g.src.size());
  if (g.dst.size() != g.src.size() || g.features.size() != static_cast<size_t>(e * kEdgeFeatures))
    throw Error("model input: the communication graph's src, dst and features disagree");
  for (size_t k = 0; k < g.src.size(); ++k)
    if (g.src[k] < 0 || g.src[k] >= n || g.dst[k] < 0 || g.dst[k] >= n)
      throw Error("model input: edge " + std::to_string(k) + " names an agent outside 0.." +
                  std::to_string(n - 1));
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat);
  const auto i64 = torch::TensorOptions().dtype(torch::kLong);
  GraphBatch b;
  b.edge_index = torch::stack({torch::from_blob(const_cast<int64_t*>(g.src.data()), {e}, i64),
                               torch::from_blob(const_cast<int64_t*>(g.dst.data()), {e}, i64)});
  b.edge_features =
      torch::from_blob(const_cast<float*>(g.features.data()), {e, kEdgeFeatures}, f32);
  if (device != torch::kCPU) {
    b.edge_index = b.edge_index.to(device);
    b.edge_features = b.edge_features.to(device);
  }
  return b;
}

namespace {
// A linear layer in `type` arithmetic (a no-op cast for float32): x W^T + b.
torch::Tensor linear_in(const torch::Tensor& x, const nn::LinearImpl& l, torch::Dtype type) {
  return torch::linear(x.to(type), l.weight.to(type),
                       l.bias.defined() ? l.bias.to(type) : torch::Tensor());
}
}  // namespace

// ---- CNN encoder ----

CnnEncoderImpl::CnnEncoderImpl(const ModelConfig& config, const ObsSpec& obs)
    : pool_after_(config.pool_after) {
  config.validate(obs);
  convs_ = register_module("convs", nn::ModuleList());
  int in = ObsSpec::kChannels;
  for (size_t k = 0; k < config.conv_channels.size(); ++k) {
    const bool padded = pool_after_ == 0 || static_cast<int>(k) < pool_after_;
    convs_->push_back(
        nn::Conv2d(nn::Conv2dOptions(in, config.conv_channels[k], 3).padding(padded ? 1 : 0)));
    padding_.push_back(padded ? 1 : 0);
    in = config.conv_channels[k];
  }
  const int side = config.encoder_output_side(obs.side());
  project_ = register_module("project", nn::Linear(in * side * side, config.node_features));
}

torch::Tensor CnnEncoderImpl::forward(torch::Tensor x, torch::Dtype type) {
  if (type != torch::kFloat) x = x.to(type).contiguous(at::MemoryFormat::ChannelsLast);
  auto pool = [&] { x = torch::max_pool2d(x, 2); };
  for (size_t k = 0; k < convs_->size(); ++k) {
    if (pool_after_ > 0 && static_cast<int>(k) == pool_after_) pool();
    const nn::Conv2dImpl& conv = *convs_[k]->as<nn::Conv2d>();
    x = torch::relu(torch::conv2d(x, conv.weight.to(type), conv.bias.to(type), 1, padding_[k]));
  }
  if (pool_after_ > 0 && pool_after_ == static_cast<int>(convs_->size())) pool();
  return torch::relu(linear_in(x.flatten(1), *project_, type)).to(torch::kFloat);
}

// ---- edge MLP φ ----

EdgeEncoderImpl::EdgeEncoderImpl(const ModelConfig& config) {
  hidden_ = register_module("hidden", nn::Linear(kEdgeFeatures, config.edge_hidden));
  out_ = register_module("out", nn::Linear(config.edge_hidden, config.edge_features));
}

torch::Tensor EdgeEncoderImpl::forward(torch::Tensor e) {
  return torch::relu(out_(torch::relu(hidden_(e))));
}

// ---- graph attention ----

namespace {
// scatter_reduce is flagged "beta" in libtorch 1.13 and warns once; the op
// itself is stable, so the notice is muted while it runs.
class SilentWarnings : public c10::WarningHandler {
 public:
  void process(const c10::SourceLocation&, const std::string&, const bool) override {}
};
}  // namespace

torch::Tensor edge_softmax(const torch::Tensor& scores, const torch::Tensor& dst,
                           int64_t num_nodes) {
  torch::Tensor max_per_node;
  {
    // The shift only keeps exp() in range; softmax's value and gradient do not depend on it.
    torch::NoGradGuard no_grad;
    SilentWarnings silent;
    c10::Warning::WarningHandlerGuard guard(&silent);
    max_per_node =
        torch::full({num_nodes}, -std::numeric_limits<float>::infinity(), scores.options())
            .scatter_reduce(0, dst, scores.detach(), "amax", /*include_self=*/true);
  }
  const torch::Tensor e = (scores - max_per_node.index_select(0, dst)).exp();
  const torch::Tensor sum = torch::zeros({num_nodes}, scores.options()).index_add(0, dst, e);
  return e / sum.index_select(0, dst);
}

GraphAttentionImpl::GraphAttentionImpl(int f, int de, float slope) : slope_(slope) {
  W_R = register_module("W_R", nn::Linear(nn::LinearOptions(f, f)));
  W_n = register_module("W_n", nn::Linear(nn::LinearOptions(f, f).bias(false)));
  W_e = register_module("W_e", nn::Linear(nn::LinearOptions(de, f).bias(false)));
  theta_n = register_module("theta_n", nn::Linear(nn::LinearOptions(f, f).bias(false)));
  theta_e = register_module("theta_e", nn::Linear(nn::LinearOptions(de, f).bias(false)));
}

// The edge terms are regrouped so that no [E,De]x[De,F] product is formed (in a
// dense configuration E is ~100x N; the layer was dominated by those two
// matmuls). Θ_e and W_e have no bias, so, exactly:
//   x_iᵀ Θ_e w_ji = (Θ_eᵀ x_i)ᵀ w_ji                (a [N,De] projection of x)
//   Σ_j α_ij W_e w_ji = W_e (Σ_j α_ij w_ji)          (aggregate, then one [N,De] matmul)
// The loop test in tests/unit/model checks the result against the equations.
torch::Tensor GraphAttentionImpl::attention(torch::Tensor x, torch::Tensor edge_index,
                                            torch::Tensor w) {
  const torch::Tensor src = edge_index[0], dst = edge_index[1];
  const torch::Tensor node_key = theta_n(x);                   // Θ_n x_j, [N,F]
  const torch::Tensor edge_query = x.matmul(theta_e->weight);  // Θ_eᵀ x_i, [N,De]
  const torch::Tensor a = (x.index_select(0, dst) * node_key.index_select(0, src)).sum(1) +
                          (edge_query.index_select(0, dst) * w).sum(1);  // a_ij, [E]
  return edge_softmax(torch::leaky_relu(a, slope_), dst, x.size(0));
}

torch::Tensor GraphAttentionImpl::forward(torch::Tensor x, torch::Tensor edge_index,
                                          torch::Tensor w) {
  const torch::Tensor alpha = attention(x, edge_index, w).unsqueeze(1);  // [E,1]
  const torch::Tensor src = edge_index[0], dst = edge_index[1];
  const torch::Tensor node_part =
      torch::zeros_like(x).index_add(0, dst, alpha * W_n(x).index_select(0, src));  // [N,F]
  const torch::Tensor edge_part =
      torch::zeros({x.size(0), w.size(1)}, w.options()).index_add(0, dst, alpha * w);  // [N,De]
  return torch::relu(W_R(x) + node_part + W_e(edge_part));
}

torch::Tensor GraphAttentionImpl::forward(torch::Tensor x, const torch::Tensor& table,
                                          const EdgeGroups& groups, torch::Dtype type) {
  // The four products of x as one GEMM: [W_R | W_n | Θ_n | Θ_eᵀ] x.
  const int64_t f = x.size(1), de = table.size(1);
  const torch::Tensor w =
      torch::cat({W_R->weight, W_n->weight, theta_n->weight, theta_e->weight.t()}).to(type);
  const torch::Tensor p = torch::linear(x.to(type), w).to(torch::kFloat);
  const auto [node_part, edge_part] = edge_attention(x, p.narrow(1, 2 * f, f), p.narrow(1, f, f),
                                                     p.narrow(1, 3 * f, de), table, groups, slope_);
  return torch::relu(p.narrow(1, 0, f) + W_R->bias + node_part +
                     linear_in(edge_part, *W_e, type).to(torch::kFloat));
}

// ---- decoder ----

ActionDecoderImpl::ActionDecoderImpl(const ModelConfig& config) {
  layers_ = register_module("layers", nn::ModuleList());
  int in = config.node_features;
  for (int width : config.decoder_hidden) {
    layers_->push_back(nn::Linear(in, width));
    in = width;
  }
  layers_->push_back(nn::Linear(in, kNumActions));
}

torch::Tensor ActionDecoderImpl::forward(torch::Tensor x, torch::Dtype type) {
  for (size_t k = 0; k < layers_->size(); ++k) {
    x = linear_in(x, *layers_[k]->as<nn::Linear>(), type);
    if (k + 1 < layers_->size()) x = torch::relu(x);
  }
  return x.to(torch::kFloat);
}

// ---- MAGAT* ----

MagatImpl::MagatImpl(const ModelConfig& config, const ObsSpec& obs) : config_(config), obs_(obs) {
  config.validate(obs);
  encoder_ = register_module("encoder", CnnEncoder(config, obs));
  edge_encoder_ = register_module("edge_mlp", EdgeEncoder(config));
  gat_ = register_module("gat", nn::ModuleList());
  for (int k = 0; k < config.gat_layers; ++k)
    gat_->push_back(
        GraphAttention(config.node_features, config.edge_features, config.leaky_relu_slope));
  decoder_ = register_module("decoder", ActionDecoder(config));
}

torch::Tensor MagatImpl::forward(const GraphBatch& batch) {
  return forward_encoded(encode(batch.observations), batch);
}

torch::Tensor MagatImpl::encode(const torch::Tensor& observations) {
  return encoder_->forward(observations, compute_type_);
}

void MagatImpl::set_compute_type(torch::Dtype type) {
  if (type != torch::kFloat && type != torch::kBFloat16)
    throw Error("MAGAT*: the compute type must be float32 or bfloat16");
  compute_type_ = type;
}

namespace {

// φ's rows for a CPU batch: the (2 R_comm + 1)^2 offsets of the table, then one
// row per edge whose features are not such an offset; codes[e] is edge e's row.
struct EdgeRows {
  torch::Tensor inputs;  // float [C, 3]
  torch::Tensor codes;   // int64 [E]
};

EdgeRows edge_rows(const torch::Tensor& edge_features, int comm_radius) {
  const torch::Tensor f = edge_features.contiguous();
  const int64_t e = f.size(0);
  std::vector<float> inputs = edge_table_features(comm_radius);
  torch::Tensor codes = torch::empty({e}, torch::kLong);
  int64_t* c = codes.data_ptr<int64_t>();
  const float* p = f.data_ptr<float>();
  for (int64_t k = 0; k < e; ++k) {
    c[k] = edge_table_row(p + k * kEdgeFeatures, comm_radius);
    if (c[k] >= 0) continue;
    c[k] = static_cast<int64_t>(inputs.size() / kEdgeFeatures);
    inputs.insert(inputs.end(), p + k * kEdgeFeatures, p + (k + 1) * kEdgeFeatures);
  }
  const int64_t rows = static_cast<int64_t>(inputs.size() / kEdgeFeatures);
  return {torch::from_blob(inputs.data(), {rows, kEdgeFeatures}, torch::kFloat).clone(), codes};
}

}  // namespace

torch::Tensor MagatImpl::forward_encoded(torch::Tensor x, const GraphBatch& batch) {
  if (x.device().is_cpu() && fused_attention_) {
    // φ once per distinct offset and the fused attention (edge_attention.hpp).
    const EdgeRows rows = edge_rows(batch.edge_features, obs_.comm_radius);
    const torch::Tensor table = edge_encoder_(rows.inputs);
    const EdgeGroups groups =
        group_edges(batch.edge_index[0], batch.edge_index[1], rows.codes, x.size(0), table.size(0));
    for (size_t k = 0; k < gat_->size(); ++k)
      x = gat_[k]->as<GraphAttention>()->forward(x, table, groups, compute_type_);
    return decoder_->forward(x, compute_type_);
  }
  const torch::Tensor w = edge_encoder_(batch.edge_features);
  for (size_t k = 0; k < gat_->size(); ++k)
    x = gat_[k]->as<GraphAttention>()->forward(x, batch.edge_index, w);
  return decoder_(x);
}

std::vector<std::array<float, kNumActions>> action_rows(const torch::Tensor& logits, bool softmax) {
  torch::InferenceMode guard;
  const torch::Tensor t = logits.to(torch::kCPU, torch::kFloat).contiguous();
  return action_rows(t.data_ptr<float>(), static_cast<int>(t.size(0)), softmax);
}

int64_t count_parameters(const torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

void init_parameters(torch::nn::Module& module, uint64_t seed) {
  torch::NoGradGuard no_grad;
  at::Generator gen = at::detail::createCPUGenerator(seed);
  for (auto& sub : module.modules(/*include_self=*/true)) {
    // fan_in = weight.numel() / out_features (Linear: in; Conv: in * k * k).
    auto* weight = sub->named_parameters(/*recurse=*/false).find("weight");
    if (!weight) continue;
    const double bound = 1.0 / std::sqrt(static_cast<double>(weight->numel() / weight->size(0)));
    for (auto& p : sub->parameters(/*recurse=*/false)) {
      torch::Tensor cpu = torch::empty(p.sizes(), torch::kFloat);
      cpu.uniform_(-bound, bound, gen);
      p.copy_(cpu);
    }
  }
}

}  // namespace lagat
