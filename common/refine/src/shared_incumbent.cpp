#include "lagat/refine/shared_incumbent.hpp"

#include <algorithm>

namespace lagat {

namespace {
VertexId at(const Path& p, size_t t) { return t < p.size() ? p[t] : p.back(); }
}  // namespace

bool paths_compatible(const Path& p, const Path& q) {
  const size_t horizon = std::max(p.size(), q.size());
  for (size_t t = 0; t <= horizon; ++t) {
    if (at(p, t) == at(q, t)) return false;
    if (t + 1 <= horizon && at(p, t) == at(q, t + 1) && at(p, t + 1) == at(q, t)) return false;
  }
  return true;
}

SharedIncumbent::SharedIncumbent(const Solution& plan, Objective objective)
    : objective_(objective), paths_(to_paths(plan)), changed_at_(paths_.size(), 0) {
  for (const Path& p : paths_) cost_ += path_cost(p, objective_);
}

void SharedIncumbent::sync(LnsSession* session, uint64_t* seen) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (*seen == version_) return;
  // changed_ lists agents in commit order with repeats; the newest entries come last.
  std::vector<int> stale;
  for (auto it = changed_.rbegin(); it != changed_.rend(); ++it) {
    if (changed_at_[*it] <= *seen) break;  // older commits were synced before
    if (session->paths()[*it] != paths_[*it] &&
        std::find(stale.begin(), stale.end(), *it) == stale.end())
      stale.push_back(*it);
  }
  session->assign(stale, paths_);
  *seen = version_;
}

bool SharedIncumbent::fits(const Path& p, int agent, uint64_t seen) const {
  for (auto it = changed_.rbegin(); it != changed_.rend(); ++it) {
    const int b = *it;
    if (changed_at_[b] <= seen) break;
    if (b != agent && !paths_compatible(p, paths_[b])) return false;
  }
  return true;
}

bool SharedIncumbent::commit(LnsSession* session, uint64_t seen) {
  const std::vector<int>& group = session->last_group();
  std::lock_guard<std::mutex> lock(mu_);
  bool ok = true;
  for (int a : group) ok = ok && changed_at_[a] <= seen;
  for (int a : group) ok = ok && fits(session->paths()[a], a, seen);
  if (!ok) {
    ++conflicts_;
    session->undo_last_step();
    return false;
  }
  ++version_;
  for (int a : group) {
    cost_ += path_cost(session->paths()[a], objective_) - path_cost(paths_[a], objective_);
    paths_[a] = session->paths()[a];
    changed_at_[a] = version_;
    changed_.push_back(a);
  }
  // Keep the commit list short: drop entries superseded by a newer commit of the agent.
  if (changed_.size() > 4 * paths_.size()) {
    std::vector<int> keep;
    std::vector<char> seen_agent(paths_.size(), 0);
    for (auto it = changed_.rbegin(); it != changed_.rend(); ++it)
      if (!seen_agent[*it]) {
        seen_agent[*it] = 1;
        keep.push_back(*it);
      }
    std::reverse(keep.begin(), keep.end());
    // Commit order by version: sort by changed_at_ (stable for equal versions).
    std::stable_sort(keep.begin(), keep.end(),
                     [this](int x, int y) { return changed_at_[x] < changed_at_[y]; });
    changed_.swap(keep);
  }
  ++commits_;
  return true;
}

int SharedIncumbent::cost() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cost_;
}

Solution SharedIncumbent::snapshot(uint64_t* version) const {
  std::lock_guard<std::mutex> lock(mu_);
  *version = version_;
  return to_solution(paths_);
}

Solution SharedIncumbent::solution() const {
  std::lock_guard<std::mutex> lock(mu_);
  return to_solution(paths_);
}

long long SharedIncumbent::commits() const {
  std::lock_guard<std::mutex> lock(mu_);
  return commits_;
}

long long SharedIncumbent::conflicts() const {
  std::lock_guard<std::mutex> lock(mu_);
  return conflicts_;
}

}  // namespace lagat
