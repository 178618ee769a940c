#include "lagat/refine/lns.hpp"

#include <algorithm>
#include <cassert>

namespace lagat {

LnsSession::LnsSession(const Instance& ins, const DistTable& dist, const Solution& sol,
                       const RefinerConfig& cfg)
    : ins_(ins),
      dist_(dist),
      cfg_(cfg),
      ct_(ins.grid->num_vertices()),
      sipp_(*ins.grid),
      selector_(dist, ins.num_agents(),
                GroupRules{cfg.min_group_size, cfg.max_group_size, cfg.group_size_rule,
                           cfg.seed_rule, cfg.seed_top_k}) {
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

// Undoes a failed or worse replan: the first `replanned` members got new paths.
void LnsSession::restore(int replanned) {
  for (int k = 0; k < replanned; ++k) ct_.clear(group_[k], new_paths_[k]);
  for (int agent : group_) ct_.enroll(agent, paths_[agent]);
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
  res.neighborhood = selector_.pick(cfg_.neighborhood, paths_, delay_, ct_, rng, &group_);
  std::shuffle(group_.begin(), group_.end(), rng);
  const int m = static_cast<int>(group_.size());
  res.group_size = m;

  int old_cost = 0, lower_bound_rest = 0;
  for (int agent : group_) {
    old_cost += cost_[agent];
    lower_bound_rest += dist_.get(agent, ins_.starts[agent]);
    ct_.clear(agent, paths_[agent]);
  }
  if (static_cast<int>(new_paths_.size()) < m) new_paths_.resize(m);
  int new_cost = 0, replanned = 0;
  for (; replanned < m; ++replanned) {
    const int agent = group_[replanned];
    lower_bound_rest -= dist_.get(agent, ins_.starts[agent]);
    SippRequest req;
    req.start = ins_.starts[agent];
    req.goal = ins_.goals[agent];
    req.cost_to_go = &dist_.table(agent);
    req.max_cost = old_cost - new_cost - lower_bound_rest;  // keeps the group non-worse
    req.minimise_time = cfg_.objective == Objective::kSoc;
    req.max_nodes = cfg_.sipp_max_nodes;
    new_paths_[replanned] = sipp_.plan(req, ct_, stop);
    if (new_paths_[replanned].empty()) break;
    new_cost += agent_cost(new_paths_[replanned]);
    ct_.enroll(agent, new_paths_[replanned]);
  }
  if (replanned < m || new_cost > old_cost) {
    restore(replanned);
    selector_.report(0, work());
    return res;
  }
  for (int k = 0; k < m; ++k) {
    const int agent = group_[k];
    paths_[agent].swap(new_paths_[k]);
    cost_[agent] = agent_cost(paths_[agent]);
    delay_[agent] = cost_[agent] - dist_.get(agent, ins_.starts[agent]);
  }
  total_cost_ += new_cost - old_cost;
  selector_.report(old_cost - new_cost, work());
  res.accepted = true;
  last_accepted_ = true;
  res.cost_after = total_cost_;
  return res;
}

}  // namespace lagat
