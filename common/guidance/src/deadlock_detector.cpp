#include "lagat/guidance/deadlock_detector.hpp"

#include "lagat/search/hnode.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

DeadlockDetector::DeadlockDetector(const Grid& grid, const Config& goals, int depth)
    : grid_(grid),
      goals_(goals),
      depth_(depth),
      occ_new_(grid.num_vertices(), -1),
      occ_anc_(grid.num_vertices(), -1) {
  if (depth < 1)
    throw Error("deadlock detection: depth must be >= 1 (got " + std::to_string(depth) + ")");
}

void DeadlockDetector::occupy(const Config& q, std::vector<int>* occ) const {
  for (int j = 0; j < static_cast<int>(q.size()); ++j) (*occ)[q[j]] = j;
}

void DeadlockDetector::release(const Config& q, std::vector<int>* occ) const {
  for (VertexId v : q) (*occ)[v] = -1;
}

bool DeadlockDetector::same_surrounding(VertexId v) const {
  for (VertexId u : grid_.neighbors(v))
    if (occ_new_[u] != occ_anc_[u]) return false;
  return true;
}

bool DeadlockDetector::deadlocked(int i, const Config& q_new, const Config& q_anc) {
  if (q_new[i] == goals_[i] || q_new[i] != q_anc[i]) return false;
  occupy(q_new, &occ_new_);
  occupy(q_anc, &occ_anc_);
  const bool same = same_surrounding(q_new[i]);
  release(q_new, &occ_new_);
  release(q_anc, &occ_anc_);
  return same;
}

int DeadlockDetector::detect(HNode& node, const std::function<void(HNode*)>& reopen) {
  ++stats_.checks;
  const Config& q_new = node.config();
  const int n = static_cast<int>(q_new.size());
  occupy(q_new, &occ_new_);
  int reopened = 0;
  HNode* anc = node.parent();
  for (int d = 0; d < depth_ && anc != nullptr; ++d, anc = anc->parent()) {
    // An ancestor expanded without a model call (past the guidance share, or the
    // --guide-share 0 control) already leaves every agent to cost-to-go: releasing
    // agents there changes nothing but would reopen it (docs/solve.md).
    if (anc->guidance_done && anc->guidance == nullptr) continue;
    const Config& q_anc = anc->config();
    occupy(q_anc, &occ_anc_);
    released_.clear();
    for (int i = 0; i < n; ++i) {
      if (q_new[i] == goals_[i] || q_new[i] != q_anc[i] || !same_surrounding(q_new[i])) continue;
      if (anc->unguided.empty()) anc->unguided.assign(n, 0);
      if (anc->unguided[i]) continue;
      anc->unguided[i] = 1;
      released_.push_back(i);
      ++stats_.agents_marked;
    }
    release(q_anc, &occ_anc_);
    if (!released_.empty()) {
      if (trace_) trace_->on_released(*anc, released_);
      reopen(anc);
      ++reopened;
      ++stats_.reopened;
    }
  }
  release(q_new, &occ_new_);
  return reopened;
}

void DeadlockDetector::on_new_node(Planner& planner, HNode& node) {
  detect(node, [&planner](HNode* anc) { planner.reopen(anc); });
}

}  // namespace lagat
