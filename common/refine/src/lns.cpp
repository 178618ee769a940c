#include "lagat/refine/lns.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <random>

namespace lagat {

LnsSession::LnsSession(const Instance& ins, const DistTable& dist, const Solution& sol,
                       const RefinerConfig& cfg)
    : ins_(ins),
      dist_(dist),
      cfg_(cfg),
      ct_(ins.grid->num_vertices()),
      sipp_(*ins.grid),
      selector_(
          dist, ins.num_agents(),
          GroupRules{cfg.min_group_size, cfg.max_group_size, cfg.group_size_rule, cfg.seed_rule,
                     cfg.seed_top_k, cfg.seed_prior, cfg.walk_rule, cfg.seed_signals}) {
  reset(sol);
}

void LnsSession::reset(const Solution& sol) {
  last_accepted_ = false;
  for (size_t i = 0; i < paths_.size(); ++i) ct_.clear(static_cast<int>(i), paths_[i]);
  paths_ = to_paths(sol);
  const int n = ins_.num_agents();
  assert(static_cast<int>(paths_.size()) == n);
  cost_.assign(n, 0);
  delay_.assign(n, 0);
  total_cost_ = 0;
  for (int i = 0; i < n; ++i) {
    ct_.enroll(i, paths_[i]);
    cost_[i] = agent_cost(paths_[i]);
    delay_[i] = cost_[i] - dist_.get(i, ins_.starts[i]);
    total_cost_ += cost_[i];
  }
}

void LnsSession::assign(const std::vector<int>& agents, const Paths& source) {
  // The table holds one agent per (vertex, time): clear every old path before the new
  // ones go in, as a new path may cross another agent's old one.
  for (int agent : agents) ct_.clear(agent, paths_[agent]);
  for (int agent : agents) {
    paths_[agent] = source[agent];
    ct_.enroll(agent, paths_[agent]);
    total_cost_ -= cost_[agent];
    cost_[agent] = agent_cost(paths_[agent]);
    delay_[agent] = cost_[agent] - dist_.get(agent, ins_.starts[agent]);
    total_cost_ += cost_[agent];
  }
  last_accepted_ = false;
}

void LnsSession::undo_last_step() {
  if (!last_accepted_) return;
  last_accepted_ = false;
  const int m = static_cast<int>(group_.size());
  for (int k = 0; k < m; ++k) ct_.clear(group_[k], paths_[group_[k]]);
  for (int k = 0; k < m; ++k) {
    const int agent = group_[k];
    paths_[agent].swap(new_paths_[k]);
    ct_.enroll(agent, paths_[agent]);
    total_cost_ -= cost_[agent];
    cost_[agent] = agent_cost(paths_[agent]);
    delay_[agent] = cost_[agent] - dist_.get(agent, ins_.starts[agent]);
    total_cost_ += cost_[agent];
  }
}

// Takes group_'s paths out of the table (they stay in paths_) and returns their cost;
// *lower_bound = the sum of the members' distances.
int LnsSession::take_out_group(int* lower_bound) {
  int cost = 0;
  *lower_bound = 0;
  for (int agent : group_) {
    cost += cost_[agent];
    *lower_bound += dist_.get(agent, ins_.starts[agent]);
    ct_.clear(agent, paths_[agent]);
  }
  if (new_paths_.size() < group_.size()) new_paths_.resize(group_.size());
  return cost;
}

// Replans group_ in its current order against the others within `budget` (the
// group's cost at most; lower_bound the sum of its members' distances). On success
// the new paths are in new_paths_ and the table, and their cost is returned; on
// failure the table holds neither old nor new paths and -1 is returned.
int LnsSession::replan_group(int budget, int lower_bound, const StopCondition& stop) {
  const int m = static_cast<int>(group_.size());
  int new_cost = 0, replanned = 0;
  for (; replanned < m; ++replanned) {
    const int agent = group_[replanned];
    lower_bound -= dist_.get(agent, ins_.starts[agent]);
    SippRequest req;
    req.start = ins_.starts[agent];
    req.goal = ins_.goals[agent];
    req.cost_to_go = &dist_.table(agent);
    req.max_cost = budget - new_cost - lower_bound;  // keeps the group within budget
    req.minimise_time = cfg_.objective == Objective::kSoc;
    req.max_nodes = cfg_.sipp_max_nodes;
    new_paths_[replanned] = sipp_.plan(req, ct_, stop);
    if (new_paths_[replanned].empty()) break;
    new_cost += agent_cost(new_paths_[replanned]);
    ct_.enroll(agent, new_paths_[replanned]);
  }
  if (replanned == m && new_cost <= budget) return new_cost;
  for (int k = 0; k < replanned; ++k) ct_.clear(group_[k], new_paths_[k]);
  return -1;
}

// With cfg_.perturb_share, in that share of steps (once cfg_.perturb_after steps of this
// session in a row lowered nothing): takes one point of a random member's
// old path out of reach (blocked_), one of its waits off the start where it has any,
// else any point before its arrival, so that the group cannot come back unchanged.
// No point is blocked when the member arrives within one step or the point is past
// the others' horizon.
void LnsSession::block_a_point(std::mt19937_64& rng) {
  blocked_ = Blocked{};
  if (cfg_.perturb_share <= 0 || steps_since_gain_ < cfg_.perturb_after ||
      std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= cfg_.perturb_share)
    return;
  const int member = group_[std::uniform_int_distribution<size_t>(0, group_.size() - 1)(rng)];
  const Path& p = paths_[member];
  const int arrival = static_cast<int>(p.size()) - 1;
  if (arrival < 2) return;
  std::vector<int>& waits = scratch_times_;
  waits.clear();
  for (int t = 1; t < arrival; ++t)
    if (p[t] == p[t - 1] && p[t] != ins_.starts[member]) waits.push_back(t);
  const int t = waits.empty()
                    ? std::uniform_int_distribution<int>(1, arrival - 1)(rng)
                    : waits[std::uniform_int_distribution<size_t>(0, waits.size() - 1)(rng)];
  if (ct_.block(p[t], t)) blocked_ = {p[t], t};
}

LnsStepResult LnsSession::step(std::mt19937_64& rng, const StopCondition& stop) {
  ++steps_;
  last_accepted_ = false;
  LnsStepResult res;
  res.cost_before = res.cost_after = total_cost_;
  if (ins_.num_agents() == 0) return res;
  // The step's work for the bandits: SIPP expansions (deterministic, unlike time).
  const long long expansions_before = sipp_.expansions();
  auto work = [&] { return static_cast<double>(sipp_.expansions() - expansions_before + 1); };
  if (cfg_.stall_group_size > 0)
    selector_.widen(steps_since_gain_ >= cfg_.stall_steps ? cfg_.stall_group_size : 0);
  res.neighborhood = selector_.pick(cfg_.neighborhood, paths_, delay_, ct_, rng, &group_);
  std::shuffle(group_.begin(), group_.end(), rng);
  if (cfg_.replan_order == ReplanOrder::kSeedFirst && selector_.last_seed() >= 0) {
    auto seed = std::find(group_.begin(), group_.end(), selector_.last_seed());
    if (seed != group_.end()) std::iter_swap(group_.begin(), seed);
  }
  const int m = static_cast<int>(group_.size());
  res.group_size = m;

  int lower_bound_rest = 0;
  const int old_cost = take_out_group(&lower_bound_rest);
  int slack = 0;
  if (temperature_ > 0) {
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    slack = static_cast<int>(std::min(1e6, -temperature_ * std::log1p(-u)));
  }
  // The group's budget: its old cost plus the step's slack. With replan_orders > 1,
  // each further order must beat the best so far.
  const int budget = old_cost + slack;
  block_a_point(rng);
  ++steps_since_gain_;  // set back below when the step lowers the cost
  const int orders = std::max(1, cfg_.replan_orders);
  int new_cost = -1;
  bool enrolled = false;  // the best replan's paths are in the table
  for (int attempt = 0; attempt < orders; ++attempt) {
    if (attempt > 0) std::shuffle(group_.begin(), group_.end(), rng);
    const int c = replan_group(new_cost < 0 ? budget : new_cost - 1, lower_bound_rest, stop);
    if (c < 0) continue;
    new_cost = c;
    if (attempt + 1 == orders) {
      enrolled = true;
      break;
    }
    saved_group_ = group_;  // set aside; try another order
    saved_paths_.assign(new_paths_.begin(), new_paths_.begin() + m);
    for (int k = 0; k < m; ++k) ct_.clear(group_[k], new_paths_[k]);
  }
  if (blocked_.v != kNoVertex) ct_.unblock(blocked_.v, blocked_.t);
  if (new_cost < 0) {
    for (int agent : group_) ct_.enroll(agent, paths_[agent]);
    selector_.report(0, work());
    return res;
  }
  if (!enrolled) {
    group_ = saved_group_;
    for (int k = 0; k < m; ++k) {
      new_paths_[k].swap(saved_paths_[k]);
      ct_.enroll(group_[k], new_paths_[k]);
    }
  }
  for (int k = 0; k < m; ++k) {
    const int agent = group_[k];
    paths_[agent].swap(new_paths_[k]);
    cost_[agent] = agent_cost(paths_[agent]);
    delay_[agent] = cost_[agent] - dist_.get(agent, ins_.starts[agent]);
  }
  total_cost_ += new_cost - old_cost;
  selector_.report(std::max(0, old_cost - new_cost), work());
  res.accepted = true;
  res.perturbed = blocked_.v != kNoVertex;
  last_accepted_ = true;
  res.cost_after = total_cost_;
  if (new_cost < old_cost) steps_since_gain_ = 0;
  return res;
}

std::vector<SeedTrial> LnsSession::try_seeds(const std::vector<int>& seeds, int size,
                                             std::mt19937_64& rng, const StopCondition& stop) {
  last_accepted_ = false;
  std::vector<SeedTrial> trials;
  const std::mt19937_64 start = rng;
  for (int seed : seeds) {
    rng = start;
    SeedTrial trial;
    trial.seed = seed;
    selector_.pick_agent_walk_from(seed, size, paths_, ct_, rng, &group_);
    std::shuffle(group_.begin(), group_.end(), rng);
    const int m = static_cast<int>(group_.size());
    trial.group_size = m;
    int lower_bound = 0;
    const int old_cost = take_out_group(&lower_bound);
    const int new_cost = replan_group(old_cost, lower_bound, stop);
    if (new_cost >= 0) {
      trial.replanned = true;
      trial.gain = old_cost - new_cost;
      for (int k = 0; k < m; ++k) ct_.clear(group_[k], new_paths_[k]);
    }
    for (int agent : group_) ct_.enroll(agent, paths_[agent]);
    trials.push_back(trial);
  }
  return trials;
}

}  // namespace lagat
