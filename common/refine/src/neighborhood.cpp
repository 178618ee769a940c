#include "lagat/refine/neighborhood.hpp"

#include <algorithm>
#include <numeric>

namespace lagat {

namespace {
constexpr double kReaction = 0.1;    // adaptive weights: share of the newest outcome
constexpr double kMinWeight = 1e-3;  // no strategy is ever ruled out
constexpr int kWalkTournament = 8;   // agents sampled to find a delayed one to start from
constexpr int kWalkTriesPerMember = 4;

int uniform(std::mt19937_64& rng, int lo, int hi) {  // inclusive
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
}  // namespace

const char* to_string(Neighborhood n) {
  switch (n) {
    case Neighborhood::kAdaptive:
      return "adaptive";
    case Neighborhood::kRandom:
      return "random";
    case Neighborhood::kAgentWalk:
      return "agent-walk";
    case Neighborhood::kMapArea:
      return "map-area";
  }
  return "?";
}

GroupSelector::GroupSelector(const DistTable& dist, int num_agents)
    : dist_(dist),
      grid_(dist.grid()),
      num_agents_(num_agents),
      member_stamp_(num_agents, 0),
      vertex_stamp_(dist.grid().num_vertices(), 0),
      order_(num_agents) {
  std::iota(order_.begin(), order_.end(), 0);
}

bool GroupSelector::add(int agent, std::vector<int>* group) {
  if (member_stamp_[agent] == stamp_) return false;
  member_stamp_[agent] = stamp_;
  group->push_back(agent);
  return true;
}

Neighborhood GroupSelector::pick(Neighborhood mode, int size, const Paths& paths,
                                 const std::vector<int>& delay, const CollisionTable& ct,
                                 std::mt19937_64& rng, std::vector<int>* group) {
  group->clear();
  ++stamp_;
  size = std::clamp(size, 1, num_agents_);
  if (mode == Neighborhood::kAdaptive) {
    std::discrete_distribution<int> draw(weights_.begin(), weights_.end());
    mode = static_cast<Neighborhood>(draw(rng) + 1);
  }
  switch (mode) {
    case Neighborhood::kAgentWalk:
      pick_agent_walk(size, paths, delay, ct, rng, group);
      break;
    case Neighborhood::kMapArea:
      pick_map_area(size, paths, ct, rng, group);
      break;
    default:
      mode = Neighborhood::kRandom;
      break;
  }
  // Too few agents found (e.g. nobody delayed): top up with random ones.
  if (static_cast<int>(group->size()) < size) pick_random(size, rng, group);
  return mode;
}

void GroupSelector::report(Neighborhood used, int improvement, int group_size) {
  if (used == Neighborhood::kAdaptive) return;
  double& w = weights_[index(used)];
  const double gain = static_cast<double>(std::max(improvement, 0)) / std::max(group_size, 1);
  w = std::max(kMinWeight, (1 - kReaction) * w + kReaction * gain);
}

void GroupSelector::pick_random(int size, std::mt19937_64& rng, std::vector<int>* group) {
  // Partial Fisher-Yates over a persistent permutation; skips current members.
  for (int k = 0; k < num_agents_ && static_cast<int>(group->size()) < size; ++k) {
    std::swap(order_[k], order_[uniform(rng, k, num_agents_ - 1)]);
    add(order_[k], group);
  }
}

// MAPF-LNS's agent-based neighbourhood: walk through space-time from a point of
// a delayed agent's path, moving only where that agent could still beat its
// current loss, and collect whoever occupies the cells walked into.
void GroupSelector::pick_agent_walk(int size, const Paths& paths, const std::vector<int>& delay,
                                    const CollisionTable& ct, std::mt19937_64& rng,
                                    std::vector<int>* group) {
  int seed = -1;
  for (int k = 0; k < kWalkTournament; ++k) {
    const int a = uniform(rng, 0, num_agents_ - 1);
    if (delay[a] > 0 && (seed < 0 || delay[a] > delay[seed])) seed = a;
  }
  if (seed < 0) return;
  add(seed, group);
  const int tries = kWalkTriesPerMember * size;
  for (int attempt = 0; attempt < tries && static_cast<int>(group->size()) < size; ++attempt) {
    const int a = (*group)[uniform(rng, 0, static_cast<int>(group->size()) - 1)];
    const Path& p = paths[a];
    const int loss = static_cast<int>(p.size()) - 1;
    const std::vector<int>& h = dist_.table(a);
    int t = uniform(rng, 0, loss);
    VertexId v = p[t];
    for (int step = 0; step < size * 2 && static_cast<int>(group->size()) < size; ++step) {
      const auto& nb = grid_.neighbors(v);
      const int choice = uniform(rng, 0, static_cast<int>(nb.size()));  // == size: stay
      const VertexId u = choice == static_cast<int>(nb.size()) ? v : nb[choice];
      if (t + 1 + h[u] >= loss) break;  // no shorter path for a through (u, t + 1)
      ++t;
      v = u;
      const int occupant = ct.agent_at(v, t);
      if (occupant >= 0) add(occupant, group);
    }
  }
}

// Agents whose paths cross a small area grown breadth-first from a random
// junction (a vertex with three or more neighbours, when one is found).
void GroupSelector::pick_map_area(int size, const Paths& paths, const CollisionTable& ct,
                                  std::mt19937_64& rng, std::vector<int>* group) {
  (void)paths;
  const int nv = grid_.num_vertices();
  VertexId root = uniform(rng, 0, nv - 1);
  for (int k = 0; k < 10 && grid_.neighbors(root).size() < 3; ++k) root = uniform(rng, 0, nv - 1);
  queue_.clear();
  queue_.push_back(root);
  vertex_stamp_[root] = stamp_;
  const int horizon = ct.horizon();
  for (size_t head = 0; head < queue_.size() && static_cast<int>(group->size()) < size; ++head) {
    const VertexId v = queue_[head];
    const int32_t* row = ct.row(v);
    const int rest = ct.rest_from(v);
    const int limit = rest == CollisionTable::kNever ? horizon : std::min(horizon, rest + 1);
    for (int t = 0; t < limit && static_cast<int>(group->size()) < size; ++t)
      if (row[t] >= 0) add(row[t], group);
    for (VertexId u : grid_.neighbors(v))
      if (vertex_stamp_[u] != stamp_) {
        vertex_stamp_[u] = stamp_;
        queue_.push_back(u);
      }
  }
}

}  // namespace lagat
