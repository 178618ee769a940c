#include "lagat/dataset/trajectory_data.hpp"

#include "lagat/util/error.hpp"

namespace lagat {

StoredMap StoredMap::from_grid(const Grid& g, const std::string& name) {
  StoredMap m;
  m.name = name;
  m.width = g.width();
  m.height = g.height();
  m.blocked.resize(static_cast<size_t>(g.num_cells()));
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) m.blocked[y * g.width() + x] = g.is_free(x, y) ? 0 : 1;
  return m;
}

std::shared_ptr<Grid> StoredMap::to_grid() const {
  std::vector<bool> free_cells(blocked.size());
  for (size_t k = 0; k < blocked.size(); ++k) free_cells[k] = blocked[k] == 0;
  return std::make_shared<Grid>(width, height, free_cells, name);
}

Episode Episode::from_solution(const Solution& sol, const Config& goals) {
  Episode e;
  e.goals.reserve(goals.size());
  for (VertexId v : goals) {
    if (v < 0 || v > kMaxStoredVertices)
      throw Error("vertex id " + std::to_string(v) + " does not fit int16");
    e.goals.push_back(static_cast<int16_t>(v));
  }
  e.positions.reserve(sol.size() * goals.size());
  for (const Config& q : sol) {
    if (q.size() != goals.size())
      throw Error("configuration size differs from the number of goals");
    for (VertexId v : q) {
      if (v < 0 || v > kMaxStoredVertices)
        throw Error("vertex id " + std::to_string(v) + " does not fit int16");
      e.positions.push_back(static_cast<int16_t>(v));
    }
  }
  return e;
}

long long TrajectoryData::num_agent_steps() const {
  long long s = 0;
  for (const auto& e : episodes) s += static_cast<long long>(e.num_agents()) * e.makespan();
  return s;
}

long long TrajectoryData::num_configurations() const {
  long long s = 0;
  for (const auto& e : episodes) s += e.makespan();
  return s;
}

MapIndex::MapIndex(std::vector<StoredMap>* maps) : maps_(maps) {
  for (size_t k = 0; k < maps_->size(); ++k) ids_.emplace(key((*maps_)[k]), static_cast<int>(k));
}

std::string MapIndex::key(const StoredMap& m) {
  std::string k = m.name + '\n' + std::to_string(m.width) + 'x' + std::to_string(m.height) + '\n';
  k.append(m.blocked.begin(), m.blocked.end());
  return k;
}

int MapIndex::add(StoredMap m) {
  auto [it, fresh] = ids_.emplace(key(m), static_cast<int>(maps_->size()));
  if (fresh) maps_->push_back(std::move(m));
  return it->second;
}

void append_data(TrajectoryData* into, TrajectoryData from) {
  MapIndex index(&into->maps);
  std::vector<int> map_of(from.maps.size());
  for (size_t m = 0; m < from.maps.size(); ++m) map_of[m] = index.add(std::move(from.maps[m]));
  for (Episode& e : from.episodes) {
    e.map_id = map_of.at(e.map_id);
    into->episodes.push_back(std::move(e));
  }
}

}  // namespace lagat
