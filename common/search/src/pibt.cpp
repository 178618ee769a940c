#include "lagat/search/pibt.hpp"

#include <algorithm>
#include <cmath>

namespace lagat {

Pibt::Pibt(const Instance& ins, const DistTable& dist, uint64_t seed, bool swap,
           const Scatter* scatter)
    : grid_(*ins.grid),
      goals_(ins.goals),
      dist_(ins.num_agents()),
      rng_(seed),
      swap_(swap),
      scatter_(scatter),
      occ_now_(ins.grid->num_vertices(), -1),
      occ_next_(ins.grid->num_vertices(), -1),
      cand_(ins.num_agents()) {
  for (int i = 0; i < ins.num_agents(); ++i) dist_[i] = dist.table(i).data();
}

bool Pibt::step(const Config& from, Config& to, const std::vector<int>& order,
                const StepPreference& pref) {
  pref_ = pref;
  const int n = static_cast<int>(from.size());
  bool ok = true;
  for (int i = 0; i < n; ++i) occ_now_[from[i]] = i;
  for (int i = 0; i < n && ok; ++i) {  // constraints must be collision-free among themselves
    if (to[i] == kNoVertex) continue;
    if (occ_next_[to[i]] != -1) ok = false;
    const int j = occ_now_[to[i]];
    if (j != -1 && j != i && to[j] == from[i]) ok = false;
    if (ok) occ_next_[to[i]] = i;
  }
  for (size_t k = 0; k < order.size() && ok; ++k) {
    const int i = order[k];
    if (to[i] == kNoVertex && !plan(i, from, to)) ok = false;
  }
  for (int i = 0; i < n; ++i) {
    occ_now_[from[i]] = -1;
    if (to[i] != kNoVertex) occ_next_[to[i]] = -1;
  }
  return ok;
}

int Pibt::sort_candidates(int i, const Config& from) {
  const VertexId v = from[i];
  const auto& nbrs = grid_.neighbors(v);
  const int k = static_cast<int>(nbrs.size()) + 1;
  auto& c = cand_[i];
  std::array<std::pair<float, float>, kNumActions> key;  // compared lexicographically
  const int* d = dist_[i];
  if (pref_.guided(i)) {
    // Model preference: higher score first; ties by the space-utilisation hint (when
    // there is one), then cost-to-go (deterministic). Sampled: log p / T plus
    // Gumbel noise, ties the same way.
    const VertexId hint = scatter_ != nullptr ? scatter_->next(i, v) : kNoVertex;
    for (int m = 0; m < k; ++m) {
      c[m] = m + 1 < k ? nbrs[m] : v;
      float s = pref_.guidance->score(i, action_between(grid_, v, c[m]));
      if (temperature_ > 0) s = sampled_key(s);
      key[m] = {-s, static_cast<float>(d[c[m]]) - (c[m] == hint ? 0.5f : 0.0f)};
    }
  } else {
    // Cost-to-go plus a random tie-breaker in [0, 1): one 64-bit draw gives
    // an 8-bit tie-breaker to each candidate.
    const VertexId hint = scatter_ != nullptr ? scatter_->next(i, v) : kNoVertex;
    uint64_t bits = rng_();
    for (int m = 0; m < k; ++m, bits >>= 8) {
      c[m] = m + 1 < k ? nbrs[m] : v;
      const float tie = static_cast<float>(bits & 0xff) * (1.0f / 256.0f);
      key[m] = {c[m] == hint ? -1.0f : static_cast<float>(d[c[m]]) + tie, 0.0f};
    }
  }
  // Insertion sort of at most five entries.
  for (int a = 1; a < k; ++a)
    for (int b = a; b > 0 && key[b] < key[b - 1]; --b) {
      std::swap(key[b], key[b - 1]);
      std::swap(c[b], c[b - 1]);
    }
  return k;
}

float Pibt::sampled_key(float p) {
  // Gumbel(0, 1) noise from a uniform draw in (0, 1).
  const double u = (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double logp = std::log(std::max(static_cast<double>(p), 1e-12));
  return static_cast<float>(logp / temperature_ - std::log(-std::log(u)));
}

bool Pibt::plan(int i, const Config& from, Config& to) {
  const int k = sort_candidates(i, from);
  auto& c = cand_[i];
  int partner = -1;
  if (swap_) {
    partner = swap_partner(i, from, to);
    if (partner != -1) std::reverse(c.begin(), c.begin() + k);
  }
  for (int m = 0; m < k; ++m) {
    const VertexId u = c[m];
    if (occ_next_[u] != -1) continue;
    const int j = occ_now_[u];
    if (j != -1 && to[j] == from[i]) continue;  // would swap with j
    occ_next_[u] = i;
    to[i] = u;
    if (j != -1 && u != from[i] && to[j] == kNoVertex && !plan(j, from, to)) continue;
    // Swap: pull the partner into the vertex we leave.
    if (m == 0 && partner != -1 && to[partner] == kNoVertex && occ_next_[from[i]] == -1) {
      occ_next_[from[i]] = partner;
      to[partner] = from[i];
    }
    return true;
  }
  occ_next_[from[i]] = i;
  to[i] = from[i];
  return false;
}

bool Pibt::is_fixed_goal(VertexId u) const {
  const int a = occ_now_[u];
  return grid_.neighbors(u).size() == 1 && a != -1 && goals_[a] == u;
}

int Pibt::swap_partner(int i, const Config& from, const Config& to) const {
  const VertexId best = cand_[i][0];
  const int j = occ_now_[best];
  if (j != -1 && j != i && to[j] == kNoVertex && swap_required(i, j, from[i], from[j]) &&
      swap_possible(from[j], from[i]))
    return j;
  // "Clear" operation (cf. push and swap): an agent behind us that must pass.
  if (best != from[i])
    for (VertexId u : grid_.neighbors(from[i])) {
      const int a = occ_now_[u];
      if (a != -1 && best != from[a] && swap_required(a, i, from[i], best) &&
          swap_possible(best, from[i]))
        return a;
    }
  return -1;
}

bool Pibt::swap_required(int pusher, int puller, VertexId v_pusher, VertexId v_puller) const {
  const int* dp = dist_[pusher];
  while (dp[v_puller] < dp[v_pusher]) {
    // Count the exits of v_puller other than the way back and dead ends held by agents at goal.
    int exits = 0;
    VertexId exit = kNoVertex;
    for (VertexId u : grid_.neighbors(v_puller))
      if (u != v_pusher && !is_fixed_goal(u)) ++exits, exit = u;
    if (exits >= 2) return false;  // the puller can step aside there
    if (exits == 0) break;
    v_pusher = v_puller;
    v_puller = exit;
  }
  const int* dl = dist_[puller];
  return dl[v_pusher] < dl[v_puller] && (dp[v_pusher] == 0 || dp[v_puller] < dp[v_pusher]);
}

bool Pibt::swap_possible(VertexId v_pusher, VertexId v_puller) const {
  const VertexId origin = v_pusher;
  while (v_puller != origin) {
    int exits = 0;
    VertexId exit = kNoVertex;
    for (VertexId u : grid_.neighbors(v_puller))
      if (u != v_pusher && !is_fixed_goal(u)) ++exits, exit = u;
    if (exits >= 2) return true;  // a branch to rotate into
    if (exits == 0) return false;
    v_pusher = v_puller;
    v_puller = exit;
  }
  return false;
}

}  // namespace lagat
