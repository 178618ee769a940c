#include "lagat/dataset/trajectory_data.hpp"

#include <cmath>
#include <string_view>

#include "lagat/util/error.hpp"
#include "lagat/util/hash.hpp"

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

namespace {

template <typename T>
uint64_t hash_pod(const T& v, uint64_t h) {
  return fnv1a(std::string_view(reinterpret_cast<const char*>(&v), sizeof v), h);
}

template <typename T>
uint64_t hash_vector(const std::vector<T>& v, uint64_t h) {
  h = hash_pod(static_cast<uint64_t>(v.size()), h);
  return fnv1a(std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)), h);
}

uint64_t hash_string(const std::string& s, uint64_t h) {
  return fnv1a(s, hash_pod(static_cast<uint64_t>(s.size()), h));
}

}  // namespace

std::string TrajectoryData::content_digest() const {
  uint64_t h = kFnv1aBasis;
  for (const StoredMap& m : maps) {
    h = hash_string(m.name, h);
    h = hash_pod(m.width, hash_pod(m.height, h));
    h = hash_vector(m.blocked, h);
  }
  for (const Episode& e : episodes) {
    h = hash_string(e.instance_id, hash_string(e.kind, h));
    h = hash_pod(e.map_id, hash_pod(e.soc, hash_pod(e.soc_lb, h)));
    const double t = std::isnan(e.timeout_s) ? -1.0 : e.timeout_s;  // one NaN bit pattern
    h = hash_pod(t, hash_pod(static_cast<uint8_t>(e.source), h));
    h = hash_vector(e.goals, hash_vector(e.positions, h));
  }
  return hex16(h);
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
