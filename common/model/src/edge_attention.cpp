#include "lagat/model/edge_attention.hpp"

#include <ATen/Parallel.h>
#include <torch/csrc/autograd/custom_function.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lagat/util/counting_sort.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {

using torch::Tensor;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;
using Row = Eigen::Map<Eigen::VectorXf>;
using ConstRow = Eigen::Map<const Eigen::VectorXf>;

const int64_t* ints(const Tensor& t) { return t.data_ptr<int64_t>(); }

// The positions 0..size-1 grouped by key[p] in [0, buckets) (util/counting_sort.hpp):
// start [buckets+1] and the positions in key order (stable).
std::pair<Tensor, Tensor> bucket(const int64_t* key, int64_t size, int64_t buckets) {
  Tensor start = torch::empty({buckets + 1}, torch::kLong),
         order = torch::empty({size}, torch::kLong);
  counting_sort(
      static_cast<size_t>(size), static_cast<size_t>(buckets), [key](size_t p) { return key[p]; },
      start.data_ptr<int64_t>(), order.data_ptr<int64_t>());
  return {start, order};
}

// An edge's position p in destination order gives its source, destination, φ row.
struct EdgeView {
  const int64_t *dst_start, *src_start, *by_src, *code_start, *by_code;
  const int64_t *src, *dst, *code;
  explicit EdgeView(const EdgeGroups& g)
      : dst_start(ints(g.dst_start)),
        src_start(ints(g.src_start)),
        by_src(ints(g.by_src)),
        code_start(ints(g.code_start)),
        by_code(ints(g.by_code)),
        src(ints(g.pos_src)),
        dst(ints(g.pos_dst)),
        code(ints(g.pos_code)) {}
};

// The groups' tensors in declaration order, kept alive in the autograd context.
std::vector<Tensor> tensors_of(const EdgeGroups& g) {
  return {g.dst_start, g.pos_src, g.pos_dst,    g.pos_code,
          g.src_start, g.by_src,  g.code_start, g.by_code};
}
EdgeGroups groups_of(const std::vector<Tensor>& t) {
  return {t.at(0), t.at(1), t.at(2), t.at(3), t.at(4), t.at(5), t.at(6), t.at(7)};
}

constexpr int64_t kGrain = 32;  // destinations (or sources, codes) per parallel task

class EdgeAttentionFunction : public torch::autograd::Function<EdgeAttentionFunction> {
 public:
  static variable_list forward(AutogradContext* ctx, Tensor x, Tensor K, Tensor V, Tensor q,
                               Tensor T, EdgeGroups groups, double slope) {
    x = x.contiguous(), K = K.contiguous(), V = V.contiguous(), q = q.contiguous();
    T = T.contiguous();
    const int64_t n = x.size(0), f = x.size(1), de = q.size(1), e = groups.pos_src.size(0);
    Tensor node = torch::zeros({n, f}), edge = torch::zeros({n, de});
    Tensor alpha = torch::empty({e}), score = torch::empty({e});
    const EdgeView g(groups);
    const float *px = x.data_ptr<float>(), *pk = K.data_ptr<float>(), *pv = V.data_ptr<float>(),
                *pq = q.data_ptr<float>(), *pt = T.data_ptr<float>();
    float *pa = alpha.data_ptr<float>(), *ps = score.data_ptr<float>();
    float *pn = node.data_ptr<float>(), *pe = edge.data_ptr<float>();
    const float leak = static_cast<float>(slope);
    at::parallel_for(0, n, kGrain, [&](int64_t lo, int64_t hi) {
      for (int64_t i = lo; i < hi; ++i) {
        const int64_t p0 = g.dst_start[i], p1 = g.dst_start[i + 1];
        if (p0 == p1) continue;
        const ConstRow xi(px + i * f, f), qi(pq + i * de, de);
        float top = -std::numeric_limits<float>::infinity();
        for (int64_t p = p0; p < p1; ++p) {
          const float s =
              xi.dot(ConstRow(pk + g.src[p] * f, f)) + qi.dot(ConstRow(pt + g.code[p] * de, de));
          ps[p] = s;
          pa[p] = s > 0 ? s : leak * s;
          top = std::max(top, pa[p]);
        }
        float sum = 0;
        for (int64_t p = p0; p < p1; ++p) sum += (pa[p] = std::exp(pa[p] - top));
        Row ni(pn + i * f, f), ei(pe + i * de, de);
        for (int64_t p = p0; p < p1; ++p) {
          pa[p] /= sum;
          ni += pa[p] * ConstRow(pv + g.src[p] * f, f);
          ei += pa[p] * ConstRow(pt + g.code[p] * de, de);
        }
      }
    });
    ctx->save_for_backward({x, K, V, q, T, alpha, score});
    ctx->saved_data["slope"] = slope;
    ctx->saved_data["groups"] = tensors_of(groups);
    return {node, edge};
  }

  static variable_list backward(AutogradContext* ctx, variable_list grads) {
    const variable_list saved = ctx->get_saved_variables();
    const Tensor &x = saved[0], &K = saved[1], &V = saved[2], &q = saved[3], &T = saved[4];
    const Tensor &alpha = saved[5], &score = saved[6];
    const EdgeGroups groups = groups_of(ctx->saved_data["groups"].toTensorVector());
    const float leak = static_cast<float>(ctx->saved_data["slope"].toDouble());
    const int64_t n = x.size(0), f = x.size(1), de = q.size(1), c = T.size(0), e = alpha.size(0);
    const Tensor gn = grads[0].defined() ? grads[0].contiguous() : torch::zeros({n, f});
    const Tensor ge = grads[1].defined() ? grads[1].contiguous() : torch::zeros({n, de});
    Tensor dx = torch::zeros({n, f}), dK = torch::zeros({n, f}), dV = torch::zeros({n, f});
    Tensor dq = torch::zeros({n, de}), dT = torch::zeros({c, de}), dz = torch::empty({e});
    const EdgeView g(groups);
    const float *px = x.data_ptr<float>(), *pk = K.data_ptr<float>(), *pv = V.data_ptr<float>(),
                *pq = q.data_ptr<float>(), *pt = T.data_ptr<float>();
    const float *pa = alpha.data_ptr<float>(), *ps = score.data_ptr<float>();
    const float *pgn = gn.data_ptr<float>(), *pge = ge.data_ptr<float>();
    float* pz = dz.data_ptr<float>();
    // Per destination: dα, softmax and LeakyReLU backward -> dz per edge; dx_i, dq_i.
    float *pdx = dx.data_ptr<float>(), *pdq = dq.data_ptr<float>();
    at::parallel_for(0, n, kGrain, [&](int64_t lo, int64_t hi) {
      for (int64_t i = lo; i < hi; ++i) {
        const int64_t p0 = g.dst_start[i], p1 = g.dst_start[i + 1];
        if (p0 == p1) continue;
        const ConstRow gni(pgn + i * f, f), gei(pge + i * de, de);
        float mean = 0;
        for (int64_t p = p0; p < p1; ++p) {
          pz[p] =
              gni.dot(ConstRow(pv + g.src[p] * f, f)) + gei.dot(ConstRow(pt + g.code[p] * de, de));
          mean += pa[p] * pz[p];
        }
        Row dxi(pdx + i * f, f), dqi(pdq + i * de, de);
        for (int64_t p = p0; p < p1; ++p) {
          pz[p] = pa[p] * (pz[p] - mean) * (ps[p] > 0 ? 1.0f : leak);
          dxi += pz[p] * ConstRow(pk + g.src[p] * f, f);
          dqi += pz[p] * ConstRow(pt + g.code[p] * de, de);
        }
      }
    });
    // Per source j: dK_j = Σ dz x_i, dV_j = Σ α gn_i over j's out-edges.
    float *pdk = dK.data_ptr<float>(), *pdv = dV.data_ptr<float>();
    at::parallel_for(0, n, kGrain, [&](int64_t lo, int64_t hi) {
      for (int64_t j = lo; j < hi; ++j) {
        Row dkj(pdk + j * f, f), dvj(pdv + j * f, f);
        for (int64_t k = g.src_start[j]; k < g.src_start[j + 1]; ++k) {
          const int64_t p = g.by_src[k], i = g.dst[p];
          dkj += pz[p] * ConstRow(px + i * f, f);
          dvj += pa[p] * ConstRow(pgn + i * f, f);
        }
      }
    });
    // Per φ row: dT_c = Σ (α ge_i + dz q_i) over the edges that read it.
    float* pdt = dT.data_ptr<float>();
    at::parallel_for(0, c, 1, [&](int64_t lo, int64_t hi) {
      for (int64_t r = lo; r < hi; ++r) {
        Row dtr(pdt + r * de, de);
        for (int64_t k = g.code_start[r]; k < g.code_start[r + 1]; ++k) {
          const int64_t p = g.by_code[k], i = g.dst[p];
          dtr += pa[p] * ConstRow(pge + i * de, de) + pz[p] * ConstRow(pq + i * de, de);
        }
      }
    });
    return {dx, dK, dV, dq, dT, Tensor(), Tensor()};
  }
};

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("edge_attention: " + what);
}

}  // namespace

EdgeGroups group_edges(const Tensor& src_in, const Tensor& dst_in, const Tensor& codes_in,
                       int64_t num_nodes, int64_t num_codes) {
  const Tensor src = src_in.to(torch::kCPU, torch::kLong).contiguous();
  const Tensor dst = dst_in.to(torch::kCPU, torch::kLong).contiguous();
  const Tensor codes = codes_in.to(torch::kCPU, torch::kLong).contiguous();
  const int64_t e = src.numel();
  require(dst.numel() == e && codes.numel() == e, "src, dst and codes differ in length");
  const int64_t *s = ints(src), *d = ints(dst), *c = ints(codes);
  for (int64_t k = 0; k < e; ++k) {
    require(
        s[k] >= 0 && s[k] < num_nodes && d[k] >= 0 && d[k] < num_nodes,
        "edge " + std::to_string(k) + " names a node outside 0.." + std::to_string(num_nodes - 1));
    require(c[k] >= 0 && c[k] < num_codes, "edge " + std::to_string(k) + " reads φ row " +
                                               std::to_string(c[k]) + " of " +
                                               std::to_string(num_codes));
  }
  EdgeGroups g;
  Tensor by_dst;
  std::tie(g.dst_start, by_dst) = bucket(d, e, num_nodes);
  g.pos_src = src.index_select(0, by_dst);
  g.pos_dst = dst.index_select(0, by_dst);
  g.pos_code = codes.index_select(0, by_dst);
  std::tie(g.src_start, g.by_src) = bucket(ints(g.pos_src), e, num_nodes);
  std::tie(g.code_start, g.by_code) = bucket(ints(g.pos_code), e, num_codes);
  return g;
}

std::pair<Tensor, Tensor> edge_attention(const Tensor& x, const Tensor& K, const Tensor& V,
                                         const Tensor& q, const Tensor& T, const EdgeGroups& groups,
                                         double leaky_relu_slope) {
  require(x.dim() == 2 && K.sizes() == x.sizes() && V.sizes() == x.sizes(),
          "x, K and V must be [N, F] alike");
  const int64_t n = x.size(0);
  require(q.dim() == 2 && q.size(0) == n && T.dim() == 2 && T.size(1) == q.size(1),
          "q must be [N, De] and T [C, De]");
  require(groups.dst_start.numel() == n + 1 && groups.code_start.numel() == T.size(0) + 1,
          "the edge groups were made for another N or C");
  for (const Tensor* t : {&x, &K, &V, &q, &T})
    require(t->device().is_cpu() && t->scalar_type() == torch::kFloat,
            "inputs must be float32 on the CPU");
  variable_list out = EdgeAttentionFunction::apply(x, K, V, q, T, groups, leaky_relu_slope);
  return {out[0], out[1]};
}

}  // namespace lagat
