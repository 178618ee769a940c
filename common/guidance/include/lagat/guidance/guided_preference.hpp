#pragma once
// LaGAT's PIBT preferences (docs/design.md §7): at every new high-level node, the
// observations and communication graph of ALL agents are built once and scored
// in one batched model call; PIBT then sorts each guided agent's candidates by
// the model's probability (ties by cost-to-go: deterministic). Agents in the
// node's `unguided` set keep the default cost-to-go preference (pibt.hpp).
// Nothing is cached across nodes: each node's guidance is computed from its own
// configuration and lives with the node.
#include <atomic>
#include <memory>
#include <vector>

#include "lagat/guidance/action_model.hpp"
#include "lagat/guidance/search_trace.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/obs/encoder_cache.hpp"
#include "lagat/obs/observation.hpp"
#include "lagat/search/preference.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

struct GuidanceStats {
  long long calls = 0;            // model calls (= guided high-level nodes)
  double featurise_ms = 0;        // observations + graph
  double inference_ms = 0;        // model forward passes
  long long encoder_hits = 0;     // agents whose encoding came from the EncoderCache
  long long encoder_misses = 0;   // agents the CNN encoded (all of them without a cache)
  long long agents_deferred = 0;  // guided agents left to cost-to-go by the confidence gate
  long long nodes_unguided = 0;   // nodes past the guidance share: no model call
};

// Scores of every agent at configuration q: one observation build, one graph,
// one model call. Shared by GuidedPreference and the CS-PIBT rollout.
// `encoder_cache`: capacity of the search's EncoderCache (0: none; exact, so
// only a speed switch).
class ConfigScorer {
 public:
  ConfigScorer(const ActionModel& model, const Instance& ins, const DistTable& dist,
               size_t encoder_cache = EncoderCache::kDefaultCapacity);
  // Fills out->scores (num_agents * kNumActions).
  void score(const Config& q, Guidance* out);
  const GuidanceStats& stats() const { return stats_; }

 private:
  const ActionModel& model_;
  const Instance& ins_;
  const DistTable& dist_;
  ObservationBuilder builder_;
  ObsWorkspace ws_;
  std::vector<float> obs_;
  EncoderCache cache_;  // capacity 0: not used
  GuidanceStats stats_;
};

class GuidedPreference : public PreferenceProvider {
 public:
  // `model`, `ins` and `dist` must outlive the provider. Not thread-safe (the
  // planner calls it from its search thread only).
  GuidedPreference(const ActionModel& model, const Instance& ins, const DistTable& dist,
                   size_t encoder_cache = EncoderCache::kDefaultCapacity);
  std::shared_ptr<const Guidance> guide(const HNode& node) override;
  GuidanceStats stats() const;
  // Records every guided node there (nullptr: none); the trace must outlive the search.
  void set_trace(SearchTrace* trace) { trace_ = trace; }
  // Confidence gating: an agent whose most probable move has probability below
  // `min_top_probability` is left to cost-to-go at that node (0: never).
  void set_confidence_gate(double min_top_probability) { gate_ = min_top_probability; }
  // The deadline split: nodes created once `deadline` has run `guided_ms` get no
  // model call and are expanded with cost-to-go for every agent (the default: no
  // split). `deadline` must outlive the provider.
  void set_guided_until(const Deadline* deadline, double guided_ms) {
    deadline_ = deadline;
    guided_ms_ = guided_ms;
  }

 private:
  ConfigScorer scorer_;
  SearchTrace* trace_ = nullptr;
  double gate_ = 0;
  const Deadline* deadline_ = nullptr;
  double guided_ms_ = 0;
  long long deferred_ = 0, unguided_nodes_ = 0;
};

}  // namespace lagat
