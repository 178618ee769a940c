#include "lagat/refine/collision_table.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>

namespace lagat {

namespace {
uint64_t next_table_id() {
  static std::atomic<uint64_t> counter{0};  // only tells live tables apart
  return ++counter;
}
}  // namespace

CollisionTable::CollisionTable(int num_vertices)
    : id_(next_table_id()),
      num_vertices_(num_vertices),
      rest_from_(num_vertices, kNever),
      rest_agent_(num_vertices, -1),
      version_(num_vertices, 0),
      visits_(num_vertices, 0) {
  reserve_times(64);
}

void CollisionTable::reserve_times(int length) {
  if (length <= capacity_) return;
  const int capacity = std::max(length, capacity_ * 2);
  std::vector<int32_t> cells(static_cast<size_t>(num_vertices_) * capacity, -1);
  for (int v = 0; v < num_vertices_; ++v)
    std::copy_n(cells_.begin() + static_cast<size_t>(v) * capacity_, capacity_,
                cells.begin() + static_cast<size_t>(v) * capacity);
  cells_.swap(cells);
  capacity_ = capacity;
}

void CollisionTable::enroll(int agent, const Path& path) {
  assert(!path.empty());
  const int length = static_cast<int>(path.size());
  reserve_times(length);
  for (int t = 0; t < length; ++t) {
    int32_t& cell = cells_[static_cast<size_t>(path[t]) * capacity_ + t];
    assert(agent_at(path[t], t) < 0 || agent_at(path[t], t) == agent);
    cell = agent;
    ++version_[path[t]];
    ++visits_[path[t]];
  }
  const VertexId goal = path.back();
  assert(rest_from_[goal] == kNever);
  rest_from_[goal] = length - 1;
  rest_agent_[goal] = agent;
  if (static_cast<int>(paths_of_length_.size()) <= length) paths_of_length_.resize(length + 1, 0);
  ++paths_of_length_[length];
  horizon_ = std::max(horizon_, length);
}

bool CollisionTable::block(VertexId v, int t) {
  if (t < 0 || t >= horizon_ || t >= rest_from_[v]) return false;
  int32_t& cell = cells_[static_cast<size_t>(v) * capacity_ + t];
  if (cell != -1) return false;
  cell = kBlocked;
  ++version_[v];
  return true;
}

void CollisionTable::unblock(VertexId v, int t) {
  int32_t& cell = cells_[static_cast<size_t>(v) * capacity_ + t];
  assert(cell == kBlocked);
  cell = -1;
  ++version_[v];
}

void CollisionTable::clear(int agent, const Path& path) {
  assert(!path.empty());
  const int length = static_cast<int>(path.size());
  for (int t = 0; t < length; ++t) {
    int32_t& cell = cells_[static_cast<size_t>(path[t]) * capacity_ + t];
    assert(cell == agent);
    (void)agent;
    cell = -1;
    ++version_[path[t]];
    --visits_[path[t]];
  }
  const VertexId goal = path.back();
  rest_from_[goal] = kNever;
  rest_agent_[goal] = -1;
  --paths_of_length_[length];
  while (horizon_ > 0 && paths_of_length_[horizon_] == 0) --horizon_;
}

}  // namespace lagat
