#include "lagat/inference/eigen_magat.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "lagat/util/counting_sort.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowVec = Eigen::Matrix<float, 1, Eigen::Dynamic>;
using MatMap = Eigen::Map<Mat>;
using ConstMatMap = Eigen::Map<const Mat>;
using ConstVecMap = Eigen::Map<const Eigen::VectorXf>;
using VecMap = Eigen::Map<Eigen::VectorXf>;

// Agents encoded together: small enough that a chunk's im2col stays in L2.
constexpr int kChunk = 16;

// y = relu?(x W + b) with torch's Linear weight [out, in] stored transposed.
struct Dense {
  Mat w;     // [in, out]
  RowVec b;  // [out]; empty: no bias
};

Dense dense_from(const ModelWeights& weights, const std::string& name, int in, int out, bool bias) {
  const WeightTensor& t = weights.get(name + ".weight", {out, in});
  Dense d;
  d.w = ConstMatMap(t.values.data(), out, in).transpose();
  if (bias) d.b = Eigen::Map<const RowVec>(weights.get(name + ".bias", {out}).values.data(), out);
  return d;
}

// out = x W (+ b), then ReLU when asked; x [rows, in], out [rows, out].
void apply(const Dense& d, const float* x, int rows, float* out, bool relu) {
  const ConstMatMap in(x, rows, d.w.rows());
  MatMap o(out, rows, d.w.cols());
  o.noalias() = in * d.w;
  if (d.b.size() > 0) o.rowwise() += d.b;
  if (relu) o = o.cwiseMax(0.f);
}

// A 3x3 convolution over agent-major NHWC activations [agent][y][x][channel].
struct ConvLayer {
  int in_channels = 0, out_channels = 0;
  int in_side = 0;
  int out_side = 0;  // pixels computed per side (only those a following pool reads)
  bool padded = true;
  bool pool_after = false;  // a 2x2 max-pool follows
  Mat w;                    // [9 * in_channels, out_channels], row (ky * 3 + kx) * in + c
  RowVec b;
  // Winograd F(2x2, 3x3) filters U_ξ = G g Gᵀ, ξ = 0..15, each [in_channels,
  // out_channels]; set for a padded convolution followed by the pool (its 2x2
  // output tiles are the pool's windows), empty otherwise.
  std::vector<Mat> winograd;
  int side_after() const { return pool_after ? out_side / 2 : out_side; }
};

// Winograd's minimal filtering F(2x2, 3x3) (Lavin & Gray 2016): a 4x4 input tile d
// gives the 2x2 outputs Aᵀ[(G g Gᵀ) ⊙ (Bᵀ d B)]A with 16 multiplications per
// channel pair instead of 36. Exact in real arithmetic; in float within ~1e-6.
std::vector<Mat> winograd_filters(const WeightTensor& t, int in, int out) {
  static const float G[4][3] = {{1, 0, 0}, {.5f, .5f, .5f}, {.5f, -.5f, .5f}, {0, 0, 1}};
  std::vector<Mat> u(16, Mat(in, out));
  for (int o = 0; o < out; ++o)
    for (int c = 0; c < in; ++c) {
      const float* g = &t.values[(static_cast<size_t>(o) * in + c) * 9];
      float gg[4][3];  // G g
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
          gg[i][j] = G[i][0] * g[j] + G[i][1] * g[3 + j] + G[i][2] * g[6 + j];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          u[i * 4 + j](c, o) = gg[i][0] * G[j][0] + gg[i][1] * G[j][1] + gg[i][2] * G[j][2];
    }
  return u;
}

using ConstArr = Eigen::Map<const Eigen::ArrayXf>;
using Arr = Eigen::Map<Eigen::ArrayXf>;

// Bᵀ d B, vectorised over the `c` channels: d[i * 4 + j] points at input pixel
// (i, j) of the tile (c floats; a zero block for padding); v receives the 16
// transformed blocks of c floats at stride `stride`.
void winograd_input(const float* const d[16], int c, float* t, float* v, size_t stride) {
  const auto D = [&](int i, int j) { return ConstArr(d[i * 4 + j], c); };
  const auto T = [&](int i, int j) { return Arr(t + (i * 4 + j) * c, c); };
  for (int j = 0; j < 4; ++j) {  // t = Bᵀ d
    T(0, j) = D(0, j) - D(2, j);
    T(1, j) = D(1, j) + D(2, j);
    T(2, j) = D(2, j) - D(1, j);
    T(3, j) = D(1, j) - D(3, j);
  }
  const auto V = [&](int k) { return Arr(v + k * stride, c); };
  for (int i = 0; i < 4; ++i) {  // v = t B
    V(i * 4 + 0) = T(i, 0) - T(i, 2);
    V(i * 4 + 1) = T(i, 1) + T(i, 2);
    V(i * 4 + 2) = T(i, 2) - T(i, 1);
    V(i * 4 + 3) = T(i, 1) - T(i, 3);
  }
}

// The pooled output of one tile: relu(max(Aᵀ m A) + b), vectorised over the
// `c` output channels; m[ξ] points at the tile's row of GEMM ξ.
void winograd_output_pool(const float* const m[16], int c, const float* bias, float* scratch,
                          float* out) {
  const auto M = [&](int k) { return ConstArr(m[k], c); };
  Arr a0[4] = {Arr(scratch, c), Arr(scratch + c, c), Arr(scratch + 2 * c, c),
               Arr(scratch + 3 * c, c)};
  Arr a1[4] = {Arr(scratch + 4 * c, c), Arr(scratch + 5 * c, c), Arr(scratch + 6 * c, c),
               Arr(scratch + 7 * c, c)};
  for (int j = 0; j < 4; ++j) {  // Aᵀ m
    a0[j] = M(j) + M(4 + j) + M(8 + j);
    a1[j] = M(4 + j) - M(8 + j) - M(12 + j);
  }
  Arr(out, c) = ((a0[0] + a0[1] + a0[2])
                     .max(a0[1] - a0[2] - a0[3])
                     .max((a1[0] + a1[1] + a1[2]).max(a1[1] - a1[2] - a1[3])) +
                 ConstArr(bias, c))
                    .max(0.f);
}

struct Workspace {
  std::vector<float> a, b, cols;
  std::vector<float> x, proj, next, agg, scores;
  std::vector<int> start, order;
  std::vector<const float*> edge_rows;
  std::vector<float> edge_extra;
  std::vector<float> winograd;      // transform scratch
  const int64_t* src_of = nullptr;  // the graph being decoded
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

float* sized(std::vector<float>& v, size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}

// im2col of `in` ([agents][side][side][C]) for layer l: rows [agent][oy][ox],
// columns [ky][kx][c], zero outside the input (padded layers).
void im2col(const ConvLayer& l, int agents, const float* in, float* cols) {
  const int c = l.in_channels, s = l.in_side, o = l.out_side, shift = l.padded ? 1 : 0;
  const size_t row = 9 * static_cast<size_t>(c);
  for (int a = 0; a < agents; ++a) {
    const float* img = in + static_cast<size_t>(a) * s * s * c;
    for (int oy = 0; oy < o; ++oy)
      for (int ox = 0; ox < o; ++ox) {
        float* dst = cols + ((static_cast<size_t>(a) * o + oy) * o + ox) * row;
        for (int ky = 0; ky < 3; ++ky) {
          const int iy = oy + ky - shift;
          for (int kx = 0; kx < 3; ++kx, dst += c) {
            const int ix = ox + kx - shift;
            if (iy < 0 || iy >= s || ix < 0 || ix >= s)
              std::fill(dst, dst + c, 0.f);
            else
              std::copy_n(img + (static_cast<size_t>(iy) * s + ix) * c, c, dst);
          }
        }
      }
  }
}

// 2x2 max-pool, stride 2, of [agents][side][side][C] (side even).
void max_pool(int agents, int side, int channels, const float* in, float* out) {
  const int o = side / 2;
  for (int a = 0; a < agents; ++a)
    for (int y = 0; y < o; ++y)
      for (int x = 0; x < o; ++x) {
        const auto at = [&](int yy, int xx) {
          return ConstVecMap(in + ((static_cast<size_t>(a) * side + yy) * side + xx) * channels,
                             channels);
        };
        VecMap(out + ((static_cast<size_t>(a) * o + y) * o + x) * channels, channels) =
            at(2 * y, 2 * x)
                .cwiseMax(at(2 * y, 2 * x + 1))
                .cwiseMax(at(2 * y + 1, 2 * x))
                .cwiseMax(at(2 * y + 1, 2 * x + 1));
      }
}

struct GatLayer {
  Mat fused;  // [F, 3F + De]: columns Θ_nᵀ | W_nᵀ | W_Rᵀ | Θ_e  (key, value, root, edge query)
  RowVec fused_b;  // [3F + De]: W_R's bias in the root block, 0 elsewhere
  Mat w_e;         // [De, F]: W_eᵀ
};

}  // namespace

struct EigenMagat::Impl {
  ModelConfig config;
  ObsSpec obs;
  std::vector<ConvLayer> convs;
  Dense project;  // rows reordered from torch's [c][y][x] flatten to our [y][x][c]
  Dense edge_hidden, edge_out;
  // φ(dx, dy, |dx| + |dy|) for every offset within R: [(2R + 1)^2, De], row (dy + R)(2R + 1) + dx +
  // R.
  Mat edge_table;
  std::vector<GatLayer> gat;
  std::vector<Dense> decoder;
  int threads = 1;
  bool winograd_enabled = true;
  std::unique_ptr<tbb::task_arena> arena;

  void load_encoder(const ModelWeights& w);
  void load_graph(const ModelWeights& w);
  void edge_embedding(const float* feature, float* out) const;
  void encode_chunk(int agents, const float* obs, float* features) const;
  void winograd_conv_pool(const ConvLayer& l, int agents, const float* in, Workspace& ws) const;
  void graph_layer(const GatLayer& l, int n, Workspace& ws) const;
  void group_edges(int n, const CommGraph& g, Workspace& ws) const;
};

void EigenMagat::Impl::load_encoder(const ModelWeights& w) {
  int side = obs.side(), in = ObsSpec::kChannels;
  const int count = static_cast<int>(config.conv_channels.size());
  for (int k = 0; k < count; ++k) {
    ConvLayer l;
    l.in_channels = in;
    l.out_channels = config.conv_channels[k];
    l.in_side = side;
    l.padded = config.pool_after == 0 || k < config.pool_after;
    l.pool_after = config.pool_after == k + 1;
    const int full = l.padded ? side : side - 2;
    l.out_side = l.pool_after ? 2 * (full / 2) : full;
    const std::string name = "encoder.convs." + std::to_string(k);
    const WeightTensor& t = w.get(name + ".weight", {l.out_channels, in, 3, 3});
    l.w.resize(9 * in, l.out_channels);
    for (int o = 0; o < l.out_channels; ++o)
      for (int c = 0; c < in; ++c)
        for (int ky = 0; ky < 3; ++ky)
          for (int kx = 0; kx < 3; ++kx)
            l.w((ky * 3 + kx) * in + c, o) = t.values[((o * in + c) * 3 + ky) * 3 + kx];
    l.b = Eigen::Map<const RowVec>(w.get(name + ".bias", {l.out_channels}).values.data(),
                                   l.out_channels);
    if (l.padded && l.pool_after && winograd_enabled)
      l.winograd = winograd_filters(t, in, l.out_channels);
    side = l.side_after();
    in = l.out_channels;
    convs.push_back(std::move(l));
  }
  if (side != config.encoder_output_side(obs.side()))
    throw Error("eigen model: the CNN's output side disagrees with the architecture");
  const int cells = side * side, f = config.node_features;
  const Dense torch_order = dense_from(w, "encoder.project", in * cells, f, true);
  project.b = torch_order.b;
  project.w.resize(in * cells, f);
  for (int c = 0; c < in; ++c)
    for (int p = 0; p < cells; ++p) project.w.row(p * in + c) = torch_order.w.row(c * cells + p);
}

void EigenMagat::Impl::load_graph(const ModelWeights& w) {
  const int f = config.node_features, de = config.edge_features;
  edge_hidden = dense_from(w, "edge_mlp.hidden", kEdgeFeatures, config.edge_hidden, true);
  edge_out = dense_from(w, "edge_mlp.out", config.edge_hidden, de, true);
  const std::vector<float> inputs = edge_table_features(obs.comm_radius);
  edge_table.resize(edge_table_rows(obs.comm_radius), de);
  for (int row = 0; row < edge_table.rows(); ++row)
    edge_embedding(&inputs[static_cast<size_t>(row) * kEdgeFeatures], edge_table.row(row).data());
  for (int k = 0; k < config.gat_layers; ++k) {
    const std::string name = "gat." + std::to_string(k);
    const Dense theta_n = dense_from(w, name + ".theta_n", f, f, false);
    const Dense w_n = dense_from(w, name + ".W_n", f, f, false);
    const Dense w_r = dense_from(w, name + ".W_R", f, f, true);
    const Dense w_e = dense_from(w, name + ".W_e", de, f, false);
    // Θ_e's torch weight is [F, De]: x_iᵀ Θ_e w = (x_i Θ_e.weight) · w.
    const WeightTensor& theta_e = w.get(name + ".theta_e.weight", {f, de});
    GatLayer l;
    l.fused.resize(f, 3 * f + de);
    l.fused << theta_n.w, w_n.w, w_r.w, ConstMatMap(theta_e.values.data(), f, de);
    l.fused_b = RowVec::Zero(3 * f + de);
    l.fused_b.segment(2 * f, f) = w_r.b;
    l.w_e = w_e.w;
    gat.push_back(std::move(l));
  }
  int in = f;
  const int layers = static_cast<int>(config.decoder_hidden.size()) + 1;
  for (int k = 0; k < layers; ++k) {
    const int out = k + 1 < layers ? config.decoder_hidden[k] : kNumActions;
    decoder.push_back(dense_from(w, "decoder.layers." + std::to_string(k), in, out, true));
    in = out;
  }
}

void EigenMagat::Impl::edge_embedding(const float* feature, float* out) const {
  RowVec hidden(edge_hidden.w.cols());
  apply(edge_hidden, feature, 1, hidden.data(), /*relu=*/true);
  apply(edge_out, hidden.data(), 1, out, /*relu=*/true);
}

void EigenMagat::Impl::encode_chunk(int agents, const float* observations, float* features) const {
  Workspace& ws = workspace();
  const int cells = obs.cells();
  // [agent][channel][y][x] -> [agent][y][x][channel]
  float* act = sized(ws.a, static_cast<size_t>(agents) * cells * ObsSpec::kChannels);
  for (int a = 0; a < agents; ++a)
    for (int c = 0; c < ObsSpec::kChannels; ++c)
      for (int p = 0; p < cells; ++p)
        act[(static_cast<size_t>(a) * cells + p) * ObsSpec::kChannels + c] =
            observations[(static_cast<size_t>(a) * ObsSpec::kChannels + c) * cells + p];
  for (const ConvLayer& l : convs) {
    if (!l.winograd.empty()) {
      winograd_conv_pool(l, agents, act, ws);
      act = ws.a.data();
      continue;
    }
    const size_t rows = static_cast<size_t>(agents) * l.out_side * l.out_side;
    float* cols = sized(ws.cols, rows * 9 * l.in_channels);
    im2col(l, agents, act, cols);
    float* out = sized(ws.b, rows * l.out_channels);
    const ConstMatMap in(cols, rows, 9 * l.in_channels);
    MatMap o(out, rows, l.out_channels);
    o.noalias() = in * l.w;
    o = (o.rowwise() + l.b).cwiseMax(0.f);
    if (l.pool_after) {
      float* pooled = sized(ws.a, rows / 4 * l.out_channels);
      max_pool(agents, l.out_side, l.out_channels, out, pooled);
    } else {
      std::swap(ws.a, ws.b);
    }
    act = ws.a.data();
  }
  apply(project, act, agents, features, /*relu=*/true);
}

// A padded 3x3 convolution and the 2x2 max-pool after it, by Winograd F(2x2, 3x3):
// one output tile per pool window; `in` [agents][side][side][C_in] -> ws.a
// [agents][side/2][side/2][C_out]. max(relu(y + b)) = relu(max(y) + b).
void EigenMagat::Impl::winograd_conv_pool(const ConvLayer& l, int agents, const float* in,
                                          Workspace& ws) const {
  const int c = l.in_channels, oc = l.out_channels, s = l.in_side, t_side = l.out_side / 2;
  const size_t tiles = static_cast<size_t>(agents) * t_side * t_side;
  float* v = sized(ws.cols, 16 * tiles * c);
  float* scratch = sized(ws.winograd, 17 * static_cast<size_t>(c));  // Bᵀ d, then zeros
  float* zeros = scratch + 16 * c;
  std::fill(zeros, zeros + c, 0.f);
  const float* d[16];
  for (int a = 0; a < agents; ++a)
    for (int ty = 0; ty < t_side; ++ty)
      for (int tx = 0; tx < t_side; ++tx) {
        // Input rows 2ty-1 .. 2ty+2 and columns 2tx-1 .. 2tx+2 (padding 1).
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            const int y = 2 * ty - 1 + i, x = 2 * tx - 1 + j;
            d[i * 4 + j] = y < 0 || y >= s || x < 0 || x >= s
                               ? zeros
                               : in + ((static_cast<size_t>(a) * s + y) * s + x) * c;
          }
        const size_t t = (static_cast<size_t>(a) * t_side + ty) * t_side + tx;
        winograd_input(d, c, scratch, v + t * c, tiles * c);
      }
  float* m = sized(ws.b, 16 * tiles * oc);
  for (int xi = 0; xi < 16; ++xi)
    MatMap(m + xi * tiles * oc, tiles, oc).noalias() =
        ConstMatMap(v + xi * tiles * c, tiles, c) * l.winograd[xi];
  float* out = sized(ws.a, tiles * oc);
  float* acc = sized(ws.winograd, 8 * static_cast<size_t>(oc));  // the input scratch is done
  const float* rows[16];
  for (size_t t = 0; t < tiles; ++t) {
    for (int xi = 0; xi < 16; ++xi) rows[xi] = m + (xi * tiles + t) * oc;
    winograd_output_pool(rows, oc, l.b.data(), acc, out + t * oc);
  }
}

void EigenMagat::Impl::group_edges(int n, const CommGraph& g, Workspace& ws) const {
  const size_t e = g.src.size();
  if (g.dst.size() != e || g.features.size() != e * kEdgeFeatures)
    throw Error("model input: the communication graph's src, dst and features disagree");
  for (size_t k = 0; k < e; ++k)
    if (g.src[k] < 0 || g.src[k] >= n || g.dst[k] < 0 || g.dst[k] >= n)
      throw Error("model input: edge " + std::to_string(k) + " names an agent outside 0.." +
                  std::to_string(n - 1));
  ws.start.resize(static_cast<size_t>(n) + 1);
  ws.order.resize(e);
  counting_sort(
      e, static_cast<size_t>(n), [&g](size_t k) { return g.dst[k]; }, ws.start.data(),
      ws.order.data());
  // Each edge's φ row: from the table for integer offsets within R_comm, else computed.
  const int de = config.edge_features;
  ws.edge_rows.resize(e);
  std::vector<size_t> extra;
  for (size_t k = 0; k < e; ++k) {
    const int row = edge_table_row(&g.features[k * kEdgeFeatures], obs.comm_radius);
    if (row >= 0)
      ws.edge_rows[k] = edge_table.row(row).data();
    else
      extra.push_back(k);
  }
  float* rows = sized(ws.edge_extra, extra.size() * de);
  for (size_t m = 0; m < extra.size(); ++m) {
    edge_embedding(&g.features[extra[m] * kEdgeFeatures], rows + m * de);
    ws.edge_rows[extra[m]] = rows + m * de;
  }
}

// x_i' = ReLU(W_R x_i + Σ_j α_ij (W_n x_j) + W_e Σ_j α_ij w_ji),
// α_ij = softmax_j LeakyReLU(x_i · Θ_n x_j + (Θ_eᵀ x_i) · w_ji); ws.x [n, F] in and out.
void EigenMagat::Impl::graph_layer(const GatLayer& l, int n, Workspace& ws) const {
  const int f = config.node_features, de = config.edge_features, width = 3 * f + de;
  const float slope = config.leaky_relu_slope;
  float* p = sized(ws.proj, static_cast<size_t>(n) * width);
  MatMap proj(p, n, width);
  proj.noalias() = ConstMatMap(ws.x.data(), n, f) * l.fused;
  proj.rowwise() += l.fused_b;
  MatMap agg(sized(ws.agg, static_cast<size_t>(n) * de), n, de);
  agg.setZero();
  MatMap next(sized(ws.next, static_cast<size_t>(n) * f), n, f);
  for (int i = 0; i < n; ++i) {
    const int begin = ws.start[i], end = ws.start[i + 1];
    VecMap out(next.row(i).data(), f);
    out = ConstVecMap(p + static_cast<size_t>(i) * width + 2 * f, f);  // W_R x_i + b
    if (begin == end) continue;
    const ConstVecMap xi(ws.x.data() + static_cast<size_t>(i) * f, f);
    const ConstVecMap query(p + static_cast<size_t>(i) * width + 3 * f, de);
    float* score = sized(ws.scores, static_cast<size_t>(end - begin));
    float top = -std::numeric_limits<float>::infinity();
    for (int k = begin; k < end; ++k) {
      const int e = ws.order[k];
      const int64_t j = ws.src_of[e];
      float a = xi.dot(ConstVecMap(p + static_cast<size_t>(j) * width, f)) +
                query.dot(ConstVecMap(ws.edge_rows[e], de));
      a = a > 0 ? a : slope * a;
      score[k - begin] = a;
      top = std::max(top, a);
    }
    float sum = 0;
    for (int k = 0; k < end - begin; ++k) sum += (score[k] = std::exp(score[k] - top));
    VecMap edge_sum(agg.row(i).data(), de);
    for (int k = begin; k < end; ++k) {
      const int e = ws.order[k];
      const float alpha = score[k - begin] / sum;
      out += alpha * ConstVecMap(p + static_cast<size_t>(ws.src_of[e]) * width + f, f);
      edge_sum += alpha * ConstVecMap(ws.edge_rows[e], de);
    }
  }
  next.noalias() += agg * l.w_e;
  next = next.cwiseMax(0.f);
  std::swap(ws.x, ws.next);
}

EigenMagat::EigenMagat(const ModelConfig& config, const ObsSpec& obs, const ModelWeights& weights,
                       bool winograd)
    : impl_(std::make_unique<Impl>()) {
  config.validate(obs);
  impl_->config = config;
  impl_->obs = obs;
  impl_->winograd_enabled = winograd;
  impl_->load_encoder(weights);
  impl_->load_graph(weights);
}

EigenMagat::~EigenMagat() = default;
EigenMagat::EigenMagat(EigenMagat&&) noexcept = default;
EigenMagat& EigenMagat::operator=(EigenMagat&&) noexcept = default;

const ModelConfig& EigenMagat::config() const { return impl_->config; }
const ObsSpec& EigenMagat::observation_spec() const { return impl_->obs; }
int EigenMagat::node_features() const { return impl_->config.node_features; }
int EigenMagat::threads() const { return impl_->threads; }

void EigenMagat::set_threads(int threads) {
  impl_->threads = std::max(1, threads);
  impl_->arena = impl_->threads > 1 ? std::make_unique<tbb::task_arena>(impl_->threads) : nullptr;
}

void EigenMagat::encode(int n, const float* observations, float* features) const {
  if (n <= 0) return;
  const size_t in = static_cast<size_t>(impl_->obs.floats_per_agent());
  const size_t out = static_cast<size_t>(impl_->config.node_features);
  const int chunks = (n + kChunk - 1) / kChunk;
  auto run = [&](int c) {
    const int first = c * kChunk, count = std::min(kChunk, n - first);
    impl_->encode_chunk(count, observations + first * in, features + first * out);
  };
  if (!impl_->arena || chunks == 1) {
    for (int c = 0; c < chunks; ++c) run(c);
    return;
  }
  impl_->arena->execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, chunks, 1), [&](const tbb::blocked_range<int>& r) {
      for (int c = r.begin(); c < r.end(); ++c) run(c);
    });
  });
}

void EigenMagat::decode(int n, const float* features, const CommGraph& graph, float* logits) const {
  if (n <= 0) return;
  Workspace& ws = workspace();
  impl_->group_edges(n, graph, ws);
  ws.src_of = graph.src.data();
  const size_t f = static_cast<size_t>(impl_->config.node_features);
  std::copy_n(features, n * f, sized(ws.x, n * f));
  for (const GatLayer& l : impl_->gat) impl_->graph_layer(l, n, ws);
  const float* x = ws.x.data();
  for (size_t k = 0; k < impl_->decoder.size(); ++k) {
    const Dense& d = impl_->decoder[k];
    const bool last = k + 1 == impl_->decoder.size();
    float* out = last ? logits : sized(ws.next, static_cast<size_t>(n) * d.w.cols());
    apply(d, x, n, out, /*relu=*/!last);
    if (!last) {
      std::swap(ws.x, ws.next);
      x = ws.x.data();
    }
  }
}

void EigenMagat::forward(int n, const float* observations, const CommGraph& graph,
                         float* logits) const {
  if (n <= 0) return;
  thread_local std::vector<float> features;
  features.resize(static_cast<size_t>(n) * impl_->config.node_features);
  encode(n, observations, features.data());
  decode(n, features.data(), graph, logits);
}

}  // namespace lagat
