#include "lagat/refine/seed_features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lagat {

const std::array<std::string_view, kSeedFeatureCount>& seed_feature_names() {
  static const std::array<std::string_view, kSeedFeatureCount> names = {
      "log_delay",         // log(1 + delay)
      "delay_ratio",       // delay / (1 + distance start-goal)
      "log_distance",      // log(1 + distance start-goal)
      "wait_share",        // share of the path's steps spent waiting off the goal
      "log_path_heat",     // log(1 + mean visits by others of the path's cells)
      "mean_degree",       // mean free-neighbour count of the path's cells / 4
      "corridor_share",    // share of the path's cells with at most two free neighbours
      "delay_rank",        // place in the candidates' delay order / candidates (0 = most)
      "log_goal_traffic",  // log(1 + visits by others of the goal cell)
      "model_nll",         // MAGAT*'s mean -log p of the agent's moves (ModelSignals)
      "model_wants_move"   // share of its waits where MAGAT*'s likeliest action moves
  };
  return names;
}

SeedFeatures seed_features(int agent, const Paths& paths, const std::vector<int>& delay,
                           const DistTable& dist, const CollisionTable& ct, int rank,
                           int candidates) {
  const Path& p = paths[agent];
  const Grid& grid = dist.grid();
  const int length = static_cast<int>(p.size());
  const int lower_bound = dist.get(agent, p.front());
  const int d = std::max(delay[agent], 0);
  double heat = 0, degree = 0;
  int corridor = 0, waits = 0;
  for (int t = 0; t < length; ++t) {
    const VertexId v = p[t];
    heat += ct.visits(v);
    const int deg = static_cast<int>(grid.neighbors(v).size());
    degree += deg;
    corridor += deg <= 2;
    if (t + 1 < length && p[t + 1] == v) ++waits;
  }
  // The table's counts include this path: a cell it is at c times counts c of its own
  // visits at each of those c times.
  thread_local std::vector<VertexId> cells;
  cells.assign(p.begin(), p.end());
  std::sort(cells.begin(), cells.end());
  const VertexId goal = p.back();
  int own_at_goal = 0;
  for (size_t i = 0; i < cells.size();) {
    size_t j = i;
    while (j < cells.size() && cells[j] == cells[i]) ++j;
    const double c = static_cast<double>(j - i);
    heat -= c * c;
    if (cells[i] == goal) own_at_goal = static_cast<int>(c);
    i = j;
  }
  SeedFeatures f;
  f[0] = static_cast<float>(std::log1p(d));
  f[1] = static_cast<float>(d / (1.0 + lower_bound));
  f[2] = static_cast<float>(std::log1p(lower_bound));
  f[3] = static_cast<float>(length > 1 ? waits / (length - 1.0) : 0.0);
  f[4] = static_cast<float>(std::log1p(std::max(0.0, heat / length)));
  f[5] = static_cast<float>(degree / length / 4.0);
  f[6] = static_cast<float>(static_cast<double>(corridor) / length);
  f[kDelayRankFeature] = delay_rank_feature(rank, candidates);
  f[8] = static_cast<float>(std::log1p(std::max(0, ct.visits(goal) - own_at_goal)));
  set_model_features(agent, nullptr, &f);
  return f;
}

void set_model_features(int agent, const ModelSignals* signals, SeedFeatures* f) {
  const bool known = signals && agent < static_cast<int>(signals->nll.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  (*f)[kModelNllFeature] = known ? signals->nll[agent] : nan;
  (*f)[kModelWantsMoveFeature] = known ? signals->wants_move[agent] : nan;
}

}  // namespace lagat
