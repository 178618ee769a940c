#pragma once
// LaGAT's deadlock detection (Algorithm 2, docs/design.md §7), run after every new
// high-level node Q_new. Walking up to `depth` ancestors Q_anc (parent first),
// an agent i is deadlocked w.r.t. Q_anc when
//   (1) Q_new[i] != g_i                      (not at its goal),
//   (2) Q_new[i] == Q_anc[i]                 (it has not moved), and
//   (3) surrounding(Q_new, i) == surrounding(Q_anc, i), where
//       surrounding(Q, i) = {(v, j) : v in neigh(Q[i]), Q[j] = v}
//       (the same agents on the same neighbouring cells).
// Such agents join Q_anc's `unguided` set (PIBT then uses cost-to-go for them
// there). If that set grew, Q_anc's low-level constraint tree is reset and
// Q_anc is pushed back on OPEN, so it is re-expanded with the new preferences.
// LaCAM's completeness is kept: nodes are only re-expanded, never dropped.
#include <functional>
#include <vector>

#include "lagat/guidance/search_trace.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/search/planner.hpp"

namespace lagat {

struct DeadlockStats {
  long long checks = 0;         // new nodes examined
  long long agents_marked = 0;  // additions to unguided sets
  long long reopened = 0;       // ancestors reset and pushed back on OPEN
};

class DeadlockDetector : public NodeHook {
 public:
  // depth >= 1: how many ancestors to look at (the paper uses small d, < 3).
  DeadlockDetector(const Grid& grid, const Config& goals, int depth);

  void on_new_node(Planner& planner, HNode& node) override;

  // The algorithm itself; `reopen` is called for every ancestor whose unguided
  // set grew (Planner::reopen in the search). Returns the number reopened.
  int detect(HNode& node, const std::function<void(HNode*)>& reopen);

  // Whether agent i satisfies conditions (1)-(3) between q_new and q_anc.
  bool deadlocked(int i, const Config& q_new, const Config& q_anc);

  int depth() const { return depth_; }
  const DeadlockStats& stats() const { return stats_; }
  // Records every release there (nullptr: none); the trace must outlive the search.
  void set_trace(SearchTrace* trace) { trace_ = trace; }

 private:
  void occupy(const Config& q, std::vector<int>* occ) const;
  void release(const Config& q, std::vector<int>* occ) const;
  bool same_surrounding(VertexId v) const;

  const Grid& grid_;
  const Config& goals_;
  int depth_;
  std::vector<int> occ_new_, occ_anc_;  // vertex -> agent or -1 (all -1 between calls)
  DeadlockStats stats_;
  SearchTrace* trace_ = nullptr;
  std::vector<int> released_;  // the agents one release adds
};

}  // namespace lagat
