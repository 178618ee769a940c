#include "lagat/obs/observation.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "lagat/util/error.hpp"

namespace lagat {

namespace {
// round(a / b) for b > 0, halves away from zero, in integers.
int round_div(int a, int b) { return a >= 0 ? (2 * a + b) / (2 * b) : -((-2 * a + b) / (2 * b)); }
}  // namespace

ObservationBuilder::ObservationBuilder(std::shared_ptr<const Grid> grid, ObsSpec spec)
    : grid_(std::move(grid)), spec_(spec) {
  if (!grid_) throw Error("ObservationBuilder: no grid");
  if (spec_.fov_radius < 1) throw Error("ObservationBuilder: fov_radius must be >= 1");
  const int r = spec_.fov_radius;
  padded_width_ = grid_->width() + 2 * r;
  padded_height_ = grid_->height() + 2 * r;
  padded_vertex_.assign(static_cast<size_t>(padded_width_) * padded_height_, kNoVertex);
  for (int y = 0; y < grid_->height(); ++y)
    for (int x = 0; x < grid_->width(); ++x)
      padded_vertex_[padded_index(x, y)] = grid_->vertex(x, y);
  padded_obstacle_.resize(padded_vertex_.size());
  for (size_t k = 0; k < padded_vertex_.size(); ++k)
    padded_obstacle_[k] = padded_vertex_[k] < 0 ? 1.0f : 0.0f;
}

Cell ObservationBuilder::goal_marker(Cell at, Cell goal) const {
  const int r = spec_.fov_radius;
  const int dx = goal.x - at.x, dy = goal.y - at.y;
  const int m = std::max(std::abs(dx), std::abs(dy));
  if (m <= r) return {dx, dy};
  return {round_div(r * dx, m), round_div(r * dy, m)};
}

void ObservationBuilder::build(const Config& q, const DistTable& dist, float* out,
                               ObsWorkspace* ws) const {
  const int n = static_cast<int>(q.size());
  if (dist.num_agents() != n)
    throw Error("ObservationBuilder: DistTable and configuration differ in agents");
  const size_t padded = padded_vertex_.size();
  if (ws->occupant.size() < padded) ws->occupant.assign(padded, -1);
  int32_t* occupant = ws->occupant.data();
  for (int i = 0; i < n; ++i) occupant[padded_index(grid_->x(q[i]), grid_->y(q[i]))] = i;
  for (int i = 0; i < n; ++i)
    build_agent(i, q, dist, occupant, out + static_cast<size_t>(i) * spec_.floats_per_agent());
  for (int i = 0; i < n; ++i) occupant[padded_index(grid_->x(q[i]), grid_->y(q[i]))] = -1;
}

void ObservationBuilder::build(const Config& q, const DistTable& dist,
                               std::vector<float>* out) const {
  ObsWorkspace ws;
  out->resize(q.size() * static_cast<size_t>(spec_.floats_per_agent()));
  build(q, dist, out->data(), &ws);
}

void ObservationBuilder::build_agent(int i, const Config& q, const DistTable& dist,
                                     const int32_t* occupant, float* out) const {
  const int r = spec_.fov_radius, s = spec_.side(), cells = spec_.cells();
  const Cell at = grid_->cell(q[i]);
  const int* d = dist.table(i).data();
  const int d0 = d[q[i]];
  const int reachable = d0 < DistTable::kUnreachable;  // else the whole channel is 0
  const float scale = 1.0f / static_cast<float>(2 * r);
  float* obstacles = out + ObsSpec::kObstacles * cells;
  float* agents = out + ObsSpec::kAgents * cells;
  float* goal = out + ObsSpec::kGoal * cells;
  float* ctg = out + ObsSpec::kCostToGo * cells;
  const float* obstacle_rows = padded_obstacle_.data();
  for (int row = 0; row < s; ++row) {
    // padded index of FOV cell (dx = -R, dy = row - R)
    const int base = (at.y + row) * padded_width_ + at.x;
    const VertexId* pv = padded_vertex_.data() + base;
    const int32_t* po = occupant + base;
    float* o1 = agents + row * s;
    float* o3 = ctg + row * s;
    std::memcpy(obstacles + row * s, obstacle_rows + base, sizeof(float) * s);
    for (int k = 0; k < s; ++k) {
      // branch-free (the patterns change from agent to agent, so branches mispredict):
      // blocked cells read d[0] and are masked out with integer 0/1 factors
      const VertexId v = pv[k];
      const int32_t who = po[k];
      const int other = (who >= 0) & (who != i);
      o1[k] = static_cast<float>(other);
      const int dv = d[v & ~(v >> 31)];
      const int known = (v >= 0) & (dv < DistTable::kUnreachable) & reachable;
      o3[k] = static_cast<float>((dv - d0) * known) * scale;
    }
  }
  std::memset(goal, 0, sizeof(float) * cells);
  const Cell m = goal_marker(at, grid_->cell(dist.goals()[i]));
  goal[(m.y + r) * s + (m.x + r)] = 1.0f;
}

}  // namespace lagat
