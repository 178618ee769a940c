#include "lagat/search/shortcut.hpp"

#include <algorithm>

namespace lagat {

bool is_one_step(const Grid& g, const Config& a, const Config& b, std::vector<int>* occ) {
  const int n = static_cast<int>(a.size());
  for (int i = 0; i < n; ++i)
    if (a[i] != b[i] && !g.adjacent(a[i], b[i])) return false;
  occ->resize(g.num_vertices(), -1);
  for (int i = 0; i < n; ++i) (*occ)[a[i]] = i;
  bool ok = true;
  for (int i = 0; i < n && ok; ++i) {
    if (a[i] == b[i]) continue;
    const int j = (*occ)[b[i]];
    ok = !(j >= 0 && b[j] == a[i]);
  }
  for (int i = 0; i < n; ++i) (*occ)[a[i]] = -1;
  return ok;
}

Solution shortcut(const Grid& g, const Solution& plan, int window) {
  if (plan.size() < 3) return plan;
  std::vector<int> occ;
  Solution out{plan.front()};
  const size_t last = plan.size() - 1;
  size_t t = 0;
  while (t < last) {
    size_t next = t + 1;
    for (size_t k = std::min(last, t + static_cast<size_t>(window)); k > t + 1; --k)
      if (is_one_step(g, plan[t], plan[k], &occ)) {
        next = k;
        break;
      }
    out.push_back(plan[next]);
    t = next;
  }
  return out;
}

}  // namespace lagat
