#include "lagat/refine/neighborhood.hpp"

#include <algorithm>
#include <numeric>

#include "lagat/util/enum_names.hpp"

namespace lagat {

namespace {
constexpr double kReaction = 0.1;    // adaptive weights: share of the newest outcome
constexpr double kMinWeight = 1e-3;  // no strategy is ever ruled out
constexpr int kWalkTournament = 8;   // agents sampled to find a delayed one to start from
constexpr int kWalkTriesPerMember = 4;
constexpr int kSeedWalks = 10;  // WalkRule::kSeed: walks from random points after the first
constexpr long long kPriorRefresh = 16;  // kLearned: picks a candidate's features stay valid

int uniform(std::mt19937_64& rng, int lo, int hi) {  // inclusive
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
}  // namespace

namespace {
constexpr EnumName<Neighborhood> kNeighborhoodNames[] = {{Neighborhood::kAdaptive, "adaptive"},
                                                         {Neighborhood::kBandit, "bandit"},
                                                         {Neighborhood::kRandom, "random"},
                                                         {Neighborhood::kAgentWalk, "agent-walk"},
                                                         {Neighborhood::kMapArea, "map-area"}};
constexpr EnumName<GroupSizeRule> kGroupSizeRuleNames[] = {{GroupSizeRule::kUniform, "uniform"},
                                                           {GroupSizeRule::kBandit, "bandit"}};
constexpr EnumName<SeedRule> kSeedRuleNames[] = {{SeedRule::kTournament, "tournament"},
                                                 {SeedRule::kThompson, "thompson"},
                                                 {SeedRule::kLearned, "learned"},
                                                 {SeedRule::kTabu, "tabu"}};
constexpr EnumName<WalkRule> kWalkRuleNames[] = {{WalkRule::kMembers, "members"},
                                                 {WalkRule::kSeed, "seed"}};
constexpr EnumName<ReplanOrder> kReplanOrderNames[] = {{ReplanOrder::kRandom, "random"},
                                                       {ReplanOrder::kSeedFirst, "seed-first"}};
}  // namespace

const char* to_string(Neighborhood n) { return enum_name(n, kNeighborhoodNames); }
const char* to_string(WalkRule r) { return enum_name(r, kWalkRuleNames); }
const char* to_string(ReplanOrder r) { return enum_name(r, kReplanOrderNames); }
const char* to_string(GroupSizeRule r) { return enum_name(r, kGroupSizeRuleNames); }
const char* to_string(SeedRule r) { return enum_name(r, kSeedRuleNames); }

Neighborhood parse_neighborhood(const std::string& name) {
  return parse_enum_name(name, kNeighborhoodNames, "neighbourhood");
}

GroupSizeRule parse_group_size_rule(const std::string& name) {
  return parse_enum_name(name, kGroupSizeRuleNames, "group size rule");
}

SeedRule parse_seed_rule(const std::string& name) {
  return parse_enum_name(name, kSeedRuleNames, "seed rule");
}

WalkRule parse_walk_rule(const std::string& name) {
  return parse_enum_name(name, kWalkRuleNames, "walk rule");
}

ReplanOrder parse_replan_order(const std::string& name) {
  return parse_enum_name(name, kReplanOrderNames, "replan order");
}

GroupSelector::GroupSelector(const DistTable& dist, int num_agents, const GroupRules& rules)
    : dist_(dist),
      grid_(dist.grid()),
      num_agents_(num_agents),
      rules_(rules),
      seed_posterior_(num_agents),
      prior_features_(rules.seed_rule == SeedRule::kLearned && rules.prior ? num_agents : 0),
      prior_pick_(prior_features_.size(), -1),
      tabu_(rules.seed_rule == SeedRule::kTabu ? num_agents : 0, 0),
      member_stamp_(num_agents, 0),
      vertex_stamp_(dist.grid().num_vertices(), 0),
      order_(num_agents) {
  std::iota(order_.begin(), order_.end(), 0);
  rules_.max_size = std::clamp(rules_.max_size, 1, std::max(num_agents, 1));
  rules_.min_size = std::clamp(rules_.min_size, 1, rules_.max_size);
  // Size arms: the powers of two in [min, max], and max itself.
  for (int s = 1; s < rules_.max_size; s *= 2)
    if (s >= rules_.min_size) sizes_.push_back(s);
  sizes_.push_back(rules_.max_size);
  for (ThompsonBandit& b : size_bandits_) b.reset(static_cast<int>(sizes_.size()));
}

bool GroupSelector::add(int agent, std::vector<int>* group) {
  if (member_stamp_[agent] == stamp_) return false;
  member_stamp_[agent] = stamp_;
  group->push_back(agent);
  return true;
}

Neighborhood GroupSelector::draw_heuristic(Neighborhood mode, std::mt19937_64& rng) {
  if (mode == Neighborhood::kAdaptive) {
    std::discrete_distribution<int> draw(weights_.begin(), weights_.end());
    return static_cast<Neighborhood>(draw(rng) + 1);
  }
  if (mode == Neighborhood::kBandit)
    return static_cast<Neighborhood>(heuristic_bandit_.pick(rng) + 1);
  return mode;
}

int GroupSelector::draw_size(Neighborhood used, std::mt19937_64& rng) {
  last_size_arm_ = -1;
  if (wide_max_ > rules_.max_size) return uniform(rng, rules_.max_size, wide_max_);
  if (rules_.size_rule == GroupSizeRule::kUniform)
    return uniform(rng, rules_.min_size, rules_.max_size);
  last_size_arm_ = size_bandits_[index(used)].pick(rng);
  return sizes_[last_size_arm_];
}

Neighborhood GroupSelector::pick(Neighborhood mode, const Paths& paths,
                                 const std::vector<int>& delay, const CollisionTable& ct,
                                 std::mt19937_64& rng, std::vector<int>* group) {
  group->clear();
  ++stamp_;
  ++picks_;
  last_mode_ = mode;
  mode = draw_heuristic(mode, rng);
  if (mode != Neighborhood::kAgentWalk && mode != Neighborhood::kMapArea)
    mode = Neighborhood::kRandom;
  last_used_ = mode;
  last_seed_ = -1;
  last_seed_source_ = -1;
  const int size = draw_size(mode, rng);
  last_size_ = size;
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

void GroupSelector::report(int improvement, double work) {
  improvement = std::max(improvement, 0);
  double& w = weights_[index(last_used_)];
  const double gain = static_cast<double>(improvement) / std::max(last_size_, 1);
  w = std::max(kMinWeight, (1 - kReaction) * w + kReaction * gain);
  // The bandits' reward: cost removed per unit of work, on the scale of the best so far.
  const double rate = improvement / std::max(work, 1.0);
  if (last_mode_ == Neighborhood::kBandit)
    heuristic_bandit_.update(index(last_used_), heuristic_scale_(rate));
  if (last_size_arm_ >= 0)
    size_bandits_[index(last_used_)].update(last_size_arm_, size_scale_(rate));
  if (last_seed_ >= 0) seed_posterior_.update(last_seed_, improvement > 0 ? 1.0 : 0.0);
  if (last_seed_source_ >= 0)
    seed_source_bandit_.update(last_seed_source_, improvement > 0 ? 1.0 : 0.0);
  // Members' paths may have changed: their prior features are stale.
  if (!prior_pick_.empty())
    for (int a = 0; a < num_agents_; ++a)
      if (member_stamp_[a] == stamp_) prior_pick_[a] = -1;
}

void most_delayed(const std::vector<int>& delay, int k, std::vector<int>* out) {
  out->clear();
  for (int a = 0; a < static_cast<int>(delay.size()); ++a)
    if (delay[a] > 0) out->push_back(a);
  k = std::min(static_cast<int>(out->size()), std::max(k, 0));
  auto more_delayed = [&delay](int a, int b) {
    return delay[a] != delay[b] ? delay[a] > delay[b] : a < b;
  };
  if (k < static_cast<int>(out->size()))
    std::nth_element(out->begin(), out->begin() + k, out->end(), more_delayed);
  out->resize(k);
  std::sort(out->begin(), out->end(), more_delayed);  // a fixed order: draws repeat
}

double GroupSelector::prior_probability(int agent, int rank, const Paths& paths,
                                        const std::vector<int>& delay, const CollisionTable& ct) {
  const int k = static_cast<int>(top_.size());
  if (prior_pick_[agent] < 0 || picks_ - prior_pick_[agent] >= kPriorRefresh) {
    prior_features_[agent] = seed_features(agent, paths, delay, dist_, ct, rank, k);
    prior_pick_[agent] = picks_;
  }
  SeedFeatures& f = prior_features_[agent];
  f[kDelayRankFeature] = delay_rank_feature(rank, k);  // the rank is this pick's
  set_model_features(agent, signals_.get(), &f);
  return rules_.prior->probability(f);
}

// The agent a delay-based group starts from: the most delayed of a few sampled agents,
// or (kThompson, kLearned) the highest posterior draw among the top-K most delayed,
// kLearned's posteriors lent the prior's pseudo-counts when its bandit says so. -1:
// nobody is delayed.
int GroupSelector::pick_seed(const Paths& paths, const std::vector<int>& delay,
                             const CollisionTable& ct, std::mt19937_64& rng) {
  int seed = -1;
  if (rules_.seed_rule == SeedRule::kTournament) {
    for (int k = 0; k < kWalkTournament; ++k) {
      const int a = uniform(rng, 0, num_agents_ - 1);
      if (delay[a] > 0 && (seed < 0 || delay[a] > delay[seed])) seed = a;
    }
    return seed;
  }
  if (rules_.seed_rule == SeedRule::kTabu) return pick_tabu_seed(delay);
  most_delayed(delay, std::max(rules_.seed_top_k, 1), &top_);
  const bool learned = rules_.seed_rule == SeedRule::kLearned && rules_.prior && !top_.empty();
  if (learned) last_seed_source_ = seed_source_bandit_.pick(rng);
  const bool with_prior = learned && last_seed_source_ == 1;
  if (with_prior && rules_.signals) {
    rules_.signals->offer(paths);
    signals_ = rules_.signals->latest();
  }
  double best = -1;
  for (int i = 0; i < static_cast<int>(top_.size()); ++i) {
    const int a = top_[i];
    double extra_alpha = 0, extra_beta = 0;
    if (with_prior) {
      const double p = prior_probability(a, i, paths, delay, ct);
      extra_alpha = rules_.prior->strength * p;
      extra_beta = rules_.prior->strength * (1 - p);
    }
    const double d = seed_posterior_.draw(a, rng, extra_alpha, extra_beta);
    if (d > best) {
      best = d;
      seed = a;
    }
  }
  return seed;
}

// MAPF-LNS's seed: the most delayed agent not yet a seed in this sweep (ties: the lower
// index); the sweep starts again when everybody was a seed or nobody left is delayed.
int GroupSelector::pick_tabu_seed(const std::vector<int>& delay) {
  int seed = -1;
  for (int a = 0; a < num_agents_; ++a)
    if (!tabu_[a] && delay[a] > 0 && (seed < 0 || delay[a] > delay[seed])) seed = a;
  if (seed >= 0) {
    tabu_[seed] = 1;
    ++tabu_count_;
  }
  if (seed < 0 || tabu_count_ == num_agents_) {
    std::fill(tabu_.begin(), tabu_.end(), 0);
    tabu_count_ = 0;
  }
  return seed;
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
  const int seed = pick_seed(paths, delay, ct, rng);
  if (seed < 0) return;
  last_seed_ = seed;
  walk_from(seed, size, paths, ct, rng, group);
}

void GroupSelector::pick_agent_walk_from(int seed, int size, const Paths& paths,
                                         const CollisionTable& ct, std::mt19937_64& rng,
                                         std::vector<int>* group) {
  group->clear();
  ++stamp_;
  size = std::clamp(size, 1, std::max(num_agents_, 1));
  walk_from(seed, size, paths, ct, rng, group);
  // The top-up from a fresh permutation: the same random state gives the same group,
  // whatever was picked before.
  std::iota(order_.begin(), order_.end(), 0);
  if (static_cast<int>(group->size()) < size) pick_random(size, rng, group);
}

void GroupSelector::walk_from(int seed, int size, const Paths& paths, const CollisionTable& ct,
                              std::mt19937_64& rng, std::vector<int>* group) {
  if (rules_.walk_rule == WalkRule::kSeed) return walk_from_seed(seed, size, paths, ct, rng, group);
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

// MAPF-LNS's walks: through space-time along moves after which the seed could still
// arrive earlier than it does, adding whoever the move would meet (at the cell, or
// coming the other way); first from the seed's start, then from random points of its path.
void GroupSelector::walk_from_seed(int seed, int size, const Paths& paths, const CollisionTable& ct,
                                   std::mt19937_64& rng, std::vector<int>* group) {
  add(seed, group);
  const Path& p = paths[seed];
  const int loss = static_cast<int>(p.size()) - 1;
  const std::vector<int>& h = dist_.table(seed);
  for (int walk = 0; walk <= kSeedWalks && static_cast<int>(group->size()) < size; ++walk) {
    int t = walk == 0 ? 0 : uniform(rng, 0, loss);
    VertexId v = p[t];
    for (; t < loss && static_cast<int>(group->size()) < size; ++t) {
      moves_.assign(grid_.neighbors(v).begin(), grid_.neighbors(v).end());
      moves_.push_back(v);
      VertexId next = -1;
      while (!moves_.empty()) {
        const int k = uniform(rng, 0, static_cast<int>(moves_.size()) - 1);
        if (t + 1 + h[moves_[k]] < loss) {
          next = moves_[k];
          break;
        }
        moves_[k] = moves_.back();
        moves_.pop_back();
      }
      if (next < 0) break;
      const int occupant = ct.agent_at(next, t + 1);
      if (occupant >= 0) add(occupant, group);
      if (next != v && static_cast<int>(group->size()) < size && ct.swap_conflict(v, next, t))
        add(ct.agent_at(next, t), group);
      v = next;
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
