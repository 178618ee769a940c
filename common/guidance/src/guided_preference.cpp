#include "lagat/guidance/guided_preference.hpp"

#include <algorithm>
#include <chrono>

#include "lagat/search/hnode.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

ConfigScorer::ConfigScorer(const ActionModel& model, const Instance& ins, const DistTable& dist,
                           size_t encoder_cache)
    : model_(model),
      ins_(ins),
      dist_(dist),
      builder_(ins.grid, model.observation_spec()),
      cache_(encoder_cache) {}

void ConfigScorer::score(const Config& q, Guidance* out) {
  const int n = static_cast<int>(q.size());
  const ObsSpec& spec = builder_.spec();
  auto t0 = std::chrono::steady_clock::now();
  obs_.resize(static_cast<size_t>(n) * spec.floats_per_agent());
  builder_.build(q, dist_, obs_.data(), &ws_);
  const CommGraph graph = build_comm_graph(*ins_.grid, q, spec.comm_radius);
  stats_.featurise_ms += ms_since(t0);
  t0 = std::chrono::steady_clock::now();
  const long long hits = cache_.hits(), misses = cache_.misses();
  const std::vector<ActionScores> p =
      cache_.capacity() > 0 ? model_.action_probabilities_cached(n, obs_.data(), graph, cache_)
                            : model_.action_probabilities(n, obs_.data(), graph);
  stats_.inference_ms += ms_since(t0);
  // A model without an encoder leaves the cache untouched: count its agents as encoded.
  const long long h = cache_.hits() - hits, m = cache_.misses() - misses;
  stats_.encoder_hits += h;
  stats_.encoder_misses += (h + m == n) ? m : n;
  ++stats_.calls;
  if (static_cast<int>(p.size()) != n)
    throw Error("guidance: the model returned " + std::to_string(p.size()) + " rows for " +
                std::to_string(n) + " agents");
  out->scores.resize(static_cast<size_t>(n) * kNumActions);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < kNumActions; ++a) out->scores[i * kNumActions + a] = p[i][a];
}

GuidedPreference::GuidedPreference(const ActionModel& model, const Instance& ins,
                                   const DistTable& dist, size_t encoder_cache)
    : scorer_(model, ins, dist, encoder_cache) {}

std::shared_ptr<const Guidance> GuidedPreference::guide(const HNode& node) {
  if (deadline_ != nullptr && deadline_->elapsed_ms() >= guided_ms_) {
    ++unguided_nodes_;
    return nullptr;
  }
  auto g = std::make_shared<Guidance>();
  scorer_.score(node.config(), g.get());
  if (gate_ > 0) {
    const int n = static_cast<int>(node.config().size());
    g->deferred.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      const float* p = g->scores.data() + static_cast<size_t>(i) * kNumActions;
      if (*std::max_element(p, p + kNumActions) < gate_) g->deferred[i] = 1, ++deferred_;
    }
  }
  if (trace_) trace_->on_guided(node, *g);
  return g;
}

GuidanceStats GuidedPreference::stats() const {
  GuidanceStats s = scorer_.stats();
  s.agents_deferred = deferred_;
  s.nodes_unguided = unguided_nodes_;
  return s;
}

}  // namespace lagat
