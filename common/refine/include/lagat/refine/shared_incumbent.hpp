#pragma once
// One plan refined by several LNS workers at once (optimistic concurrency): each
// worker keeps its own LnsSession, steps it, and commits the group it replanned.
// A commit succeeds when no other worker changed those agents since the worker's
// last sync and the new paths are collision-free against every path committed since
// (vertex, swap and goal-resting conflicts); otherwise the worker undoes its step.
// Each worker then syncs: the agents others changed get their committed paths.
// Thread-safe; what one worker achieves is never lost to another's, as it is when
// workers race on private copies and adopt the best.
#include <cstdint>
#include <mutex>
#include <vector>

#include "lagat/refine/lns.hpp"
#include "lagat/refine/paths.hpp"

namespace lagat {

class SharedIncumbent {
 public:
  SharedIncumbent(const Solution& plan, Objective objective);

  // Brings `session` up to date (the agents changed since `*seen`) and sets *seen to
  // the current version. Call before each step.
  void sync(LnsSession* session, uint64_t* seen) const;
  // Commits the session's last accepted step, made on the plan as of version `seen`;
  // false (the session's step undone) when it conflicts with a commit made since.
  bool commit(LnsSession* session, uint64_t seen);

  int cost() const;  // in the objective
  Solution solution() const;
  Solution snapshot(uint64_t* version) const;  // the plan and its version
  long long commits() const;
  long long conflicts() const;

 private:
  bool fits(const Path& p, int agent, uint64_t seen) const;  // with mu_ held

  Objective objective_;
  mutable std::mutex mu_;
  Paths paths_;
  std::vector<uint64_t> changed_at_;  // per agent: the version of its last commit
  std::vector<int> changed_;          // agents in commit order (sync's scan)
  uint64_t version_ = 0;
  int cost_ = 0;
  long long commits_ = 0, conflicts_ = 0;
};

// True when agents on paths p and q (each resting at its end) never meet on a vertex
// nor swap along an edge.
bool paths_compatible(const Path& p, const Path& q);

}  // namespace lagat
