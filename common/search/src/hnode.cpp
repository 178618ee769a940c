#include "lagat/search/hnode.hpp"

#include <algorithm>
#include <numeric>

namespace lagat {

HNode::HNode(const Config& config, HNode* parent, int g, int h, const DistTable& dist,
             std::mt19937_64& rng)
    : config_(&config), parent_(parent), g_(g), h_(h) {
  const int n = static_cast<int>(config.size());
  priorities_.resize(n);
  if (parent == nullptr) {
    // Initial tie-breakers in [0, 1): by distance to go, then at random.
    int max_d = 0;
    for (int i = 0; i < n; ++i) max_d = std::max(max_d, dist.get(i, config[i]));
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < n; ++i)
      priorities_[i] = (dist.get(i, config[i]) + 0.5f * unit(rng)) / (max_d + 1.0f);
  } else {
    add_neighbor(parent);
    parent->add_neighbor(this);
    const auto& pp = parent->priorities_;
    for (int i = 0; i < n; ++i)
      priorities_[i] = dist.get(i, config[i]) != 0 ? pp[i] + 1 : pp[i] - static_cast<int>(pp[i]);
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return priorities_[a] > priorities_[b]; });
  tree_.emplace_back();
}

void HNode::add_neighbor(HNode* n) {
  if (std::find(neighbors_.begin(), neighbors_.end(), n) == neighbors_.end()) neighbors_.push_back(n);
}

void HNode::reset_constraints() {
  tree_.clear();
  tree_.emplace_back();
}

bool HNode::next_constraint(LNode* out, const Grid& g, std::mt19937_64& rng, long long* created) {
  if (tree_.empty()) return false;
  *out = std::move(tree_.front());
  tree_.pop_front();
  const int d = out->depth();
  if (d < static_cast<int>(order_.size())) {
    const int i = order_[d];
    const VertexId v = (*config_)[i];
    std::vector<VertexId> cands = g.neighbors(v);
    cands.push_back(v);
    std::shuffle(cands.begin(), cands.end(), rng);
    for (VertexId u : cands) {
      LNode child = *out;
      child.who.push_back(i);
      child.where.push_back(u);
      tree_.push_back(std::move(child));
    }
    *created += static_cast<long long>(cands.size());
  }
  return true;
}

}  // namespace lagat
