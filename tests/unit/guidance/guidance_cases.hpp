#pragma once
// Small instances and fake models for the guidance tests.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "lagat/guidance/action_model.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/grid.hpp"
#include "lagat/mapf/instance.hpp"

namespace lagat::test {

inline std::shared_ptr<const Grid> grid_of(const std::vector<std::string>& rows) {
  std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth " +
                     std::to_string(rows[0].size()) + "\nmap\n";
  for (const auto& r : rows) text += r + "\n";
  return std::make_shared<const Grid>(parse_movingai_map(text, "test.map"));
}

inline Config config_of(const Grid& g, const std::vector<Cell>& cells) {
  Config q;
  for (const Cell& c : cells) q.push_back(g.vertex(c));
  return q;
}

// A seeded w x h map with `ratio` obstacles and n agents with distinct starts and
// goals in the largest component.
inline Instance random_instance(int w, int h, double ratio, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> rows(h, std::string(w, '.'));
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& r : rows)
    for (auto& c : r)
      if (u(rng) < ratio) c = '@';
  auto g = grid_of(rows);
  std::vector<int> count(g->num_components(), 0);
  for (VertexId v = 0; v < g->num_vertices(); ++v) ++count[g->components()[v]];
  const int big = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<VertexId> cells;
  for (VertexId v = 0; v < g->num_vertices(); ++v)
    if (g->components()[v] == big) cells.push_back(v);
  Instance ins;
  ins.grid = g;
  std::vector<VertexId> a = cells, b = cells;
  std::shuffle(a.begin(), a.end(), rng);
  std::shuffle(b.begin(), b.end(), rng);
  ins.starts.assign(a.begin(), a.begin() + n);
  ins.goals.assign(b.begin(), b.begin() + n);
  return ins;
}

// A model that always says "stay" with probability 0.96 (the adversarial case of
// the completeness requirement). Counts its calls and checks its input sizes.
class StayModel : public ActionModel {
 public:
  const ObsSpec& observation_spec() const override { return spec_; }
  std::vector<ActionScores> action_probabilities(int n, const float* obs,
                                                 const CommGraph& g) const override {
    ++calls;
    last_agents = n;
    last_edges = static_cast<long long>(g.num_edges());
    last_obs = obs;
    return std::vector<ActionScores>(n, ActionScores{0.96f, 0.01f, 0.01f, 0.01f, 0.01f});
  }
  mutable long long calls = 0;
  mutable int last_agents = 0;
  mutable long long last_edges = 0;
  mutable const float* last_obs = nullptr;

 private:
  ObsSpec spec_;
};

// A model that gives every agent the same probabilities; counts its calls.
class FixedModel : public ActionModel {
 public:
  explicit FixedModel(ActionScores p) : p_(p) {}
  const ObsSpec& observation_spec() const override { return spec_; }
  std::vector<ActionScores> action_probabilities(int n, const float*,
                                                 const CommGraph&) const override {
    ++calls;
    return std::vector<ActionScores>(n, p_);
  }
  mutable long long calls = 0;

 private:
  ActionScores p_;
  ObsSpec spec_;
};

// A model that reads each agent's cost-to-go channel: it prefers the move to the
// neighbouring FOV cell with the lowest value (a perfect single-agent policy).
class CostToGoModel : public ActionModel {
 public:
  const ObsSpec& observation_spec() const override { return spec_; }
  std::vector<ActionScores> action_probabilities(int n, const float* obs,
                                                 const CommGraph&) const override {
    std::vector<ActionScores> out(n);
    const int s = spec_.side(), r = spec_.fov_radius;
    for (int i = 0; i < n; ++i) {
      const float* base = obs + static_cast<size_t>(i) * spec_.floats_per_agent();
      const float* ctg = base + ObsSpec::kCostToGo * spec_.cells();
      const float* blocked = base + ObsSpec::kObstacles * spec_.cells();
      for (int a = 0; a < kNumActions; ++a) {
        const int cell = (r + kActionDy[a]) * s + (r + kActionDx[a]);
        out[i][a] =
            blocked[cell] > 0.5f ? 0.0f : 1.0f - 0.1f * ctg[cell] + (a == 0 ? -0.005f : 0.0f);
      }
    }
    return out;
  }

 private:
  ObsSpec spec_;
};

}  // namespace lagat::test
