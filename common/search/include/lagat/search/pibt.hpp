#pragma once
// PIBT (Okumura 2022) as LaCAM's successor generator: agents, in priority
// order, pick their next vertex; an agent that wants an occupied vertex pushes
// its occupant (priority inheritance), which backtracks when stuck. lacam3's
// swap operation lets two agents exchange places in corridors. Candidate order
// comes from the node's Guidance (when given) or cost-to-go + random ties.
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/search/preference.hpp"
#include "lagat/search/scatter.hpp"

namespace lagat {

// What orders the candidates at one high-level node.
struct StepPreference {
  const Guidance* guidance = nullptr;           // nullptr: default for everyone
  const std::vector<char>* unguided = nullptr;  // agents that ignore `guidance`
  bool guided(int i) const {
    return guidance != nullptr && !guidance->defers(i) &&
           !(unguided != nullptr && !unguided->empty() && (*unguided)[i]);
  }
};

class Pibt {
 public:
  // `scatter` may be nullptr (no space-utilisation hints). Not thread-safe: one
  // Pibt per thread; its random stream is its own.
  Pibt(const Instance& ins, const DistTable& dist, uint64_t seed, bool swap,
       const Scatter* scatter);

  // Fills `to` (kNoVertex = undecided; other entries are constraints to honour)
  // with a collision-free successor of `from`, planning agents in `order`.
  // Returns false when the constraints conflict or PIBT fails.
  bool step(const Config& from, Config& to, const std::vector<int>& order,
            const StepPreference& pref);

  // Monte-Carlo successors from the model: with temperature T > 0 a guided agent's
  // candidate order is drawn from softmax(log p / T) (Gumbel-top-k: a sample
  // without replacement, most probable first in expectation) instead of sorted by p.
  // 0 (the default): sorted, deterministic.
  void set_sample_temperature(double t) { temperature_ = t; }

 private:
  bool plan(int i, const Config& from, Config& to);
  int sort_candidates(int i, const Config& from);
  float sampled_key(float probability);  // log p / T + Gumbel noise
  int swap_partner(int i, const Config& from, const Config& to) const;
  bool swap_required(int pusher, int puller, VertexId v_pusher, VertexId v_puller) const;
  bool swap_possible(VertexId v_pusher, VertexId v_puller) const;
  bool is_fixed_goal(VertexId u) const;  // a dead end occupied by an agent resting at its goal

  const Grid& grid_;
  const Config& goals_;
  std::vector<const int*> dist_;  // per agent, cost-to-go row
  std::mt19937_64 rng_;
  bool swap_;
  const Scatter* scatter_;
  double temperature_ = 0;
  StepPreference pref_;
  std::vector<int> occ_now_, occ_next_;                  // vertex -> agent or -1
  std::vector<std::array<VertexId, kNumActions>> cand_;  // per agent, sorted candidates
};

}  // namespace lagat
