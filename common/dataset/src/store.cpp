#include "lagat/dataset/store.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iterator>

#include "lagat/h5/h5_file.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/util/atomic_file.hpp"
#include "lagat/util/error.hpp"

#if __has_include("lagat_source_commit.h")
#include "lagat_source_commit.h"  // generated at build time (common/dataset/cmake/source_commit.cmake)
#endif
#ifndef LAGAT_SOURCE_COMMIT
#define LAGAT_SOURCE_COMMIT "unknown"
#endif
#ifndef LAGAT_VERSION
#define LAGAT_VERSION "0.1.0"
#endif

namespace lagat {

namespace fs = std::filesystem;
using h5::Type;

std::string store_created_by() { return std::string("lagat dataset ") + LAGAT_VERSION; }
std::string source_commit() { return LAGAT_SOURCE_COMMIT; }

namespace {

constexpr hsize_t kSmallChunk = 4096;     // per-map and per-episode columns
constexpr hsize_t kLargeChunk = 1 << 16;  // cells, agent slots, positions
constexpr hsize_t kStringChunk = 1024;    // names (h5::kStringBytes each)

struct Column {
  const char* name;
  Type type;
  hsize_t chunk;
};

constexpr Column kColumns[] = {
    {"maps/name", Type::kString, kStringChunk},
    {"maps/width", Type::kI32, kSmallChunk},
    {"maps/height", Type::kI32, kSmallChunk},
    {"maps/cell_offset", Type::kI64, kSmallChunk},
    {"maps/cells", Type::kU8, kLargeChunk},
    {"episodes/instance_id", Type::kString, kStringChunk},
    {"episodes/kind", Type::kString, kStringChunk},
    {"episodes/map_id", Type::kI32, kSmallChunk},
    {"episodes/num_agents", Type::kI32, kSmallChunk},
    {"episodes/makespan", Type::kI32, kSmallChunk},
    {"episodes/soc", Type::kI32, kSmallChunk},
    {"episodes/soc_lb", Type::kI32, kSmallChunk},
    {"episodes/timeout_s", Type::kF64, kSmallChunk},
    {"episodes/source", Type::kU8, kSmallChunk},
    {"episodes/agent_offset", Type::kI64, kSmallChunk},
    {"episodes/position_offset", Type::kI64, kSmallChunk},
    {"episodes/starts", Type::kI16, kLargeChunk},
    {"episodes/goals", Type::kI16, kLargeChunk},
    {"trajectories/positions", Type::kI16, kLargeChunk},
};

void init_layout(h5::File& f) {
  f.create_group("maps");
  f.create_group("episodes");
  f.create_group("trajectories");
  for (const Column& c : kColumns) f.create_column(c.name, c.type, c.chunk);
  f.write_attr_i64s("format_version", {kStoreFormatVersion});
  f.write_attr_string("created_by", store_created_by());
  f.write_attr_string("source_commit", source_commit());
  f.write_attr_string("vertex_ids", "rank of the free cell in row-major order (y * width + x)");
  f.write_attr_string("action_order",
                      "0 stay, 1 up (y-1), 2 down (y+1), 3 left (x-1), 4 right (x+1)");
  f.write_attr_string("committed_counts", "maps, map_cells, episodes, agent_slots, positions");
  f.write_attr_i64s("committed", {0, 0, 0, 0, 0});
}

StoreCounts read_committed(const h5::File& f) {
  if (!f.has_attr("committed") || !f.has_attr("format_version"))
    throw Error(f.path() + ": not a lagat dataset (no 'committed' attribute; a model.h5?)");
  const auto version = f.read_attr_i64s("format_version");
  if (version.size() != 1) throw Error(f.path() + ": bad format_version attribute");
  if (version[0] != kStoreFormatVersion)
    throw Error(f.path() + ": format_version " + std::to_string(version[0]) +
                " is not supported (this build reads " + std::to_string(kStoreFormatVersion) + ")");
  const auto c = f.read_attr_i64s("committed");
  if (c.size() != 5) throw Error(f.path() + ": bad committed attribute");
  StoreCounts out;
  for (int k = 0; k < 5; ++k) {
    if (c[k] < 0) throw Error(f.path() + ": negative committed count");
    out[k] = c[k];
  }
  return out;
}

template <class T>
std::vector<T> read_column(const h5::File& f, const char* name, Type type, long long count) {
  std::vector<T> v(static_cast<size_t>(count));
  f.read_rows(name, type, 0, count, v.data());
  return v;
}

// Validates one episode against its map: ids in range, and no violation.
void check_episode(const Episode& e, const StoredMap& map, const Grid& grid,
                   const std::string& what) {
  const int n = e.num_agents();
  if (n <= 0) throw Error(what + ": no agents");
  if (e.positions.size() % n != 0 || e.positions.size() < static_cast<size_t>(n))
    throw Error(what + ": positions do not form (T+1) x n rows");
  for (int16_t v : e.positions)
    if (v < 0 || v >= grid.num_vertices())
      throw Error(what + ": vertex id " + std::to_string(v) + " not on map " + map.name);
  for (int16_t v : e.goals)
    if (v < 0 || v >= grid.num_vertices())
      throw Error(what + ": goal vertex " + std::to_string(v) + " not on map " + map.name);
}

void validate_solution(const Episode& e, const std::shared_ptr<const Grid>& grid,
                       const std::string& what) {
  Instance ins;
  ins.grid = grid;
  ins.starts = e.config(0);
  ins.goals = e.goal_config();
  Solution sol(e.makespan() + 1);
  for (int t = 0; t <= e.makespan(); ++t) sol[t] = e.config(t);
  if (auto v = find_violation(ins, sol))
    throw Error(what + ": invalid trajectory: " + v->describe());
}

// The committed maps, each checked against the cell table's bounds.
std::vector<StoredMap> read_maps(const h5::File& f, const StoreCounts& c, const std::string& path) {
  const auto names = f.read_strings("maps/name", 0, c[kMaps]);
  const auto widths = read_column<int32_t>(f, "maps/width", Type::kI32, c[kMaps]);
  const auto heights = read_column<int32_t>(f, "maps/height", Type::kI32, c[kMaps]);
  const auto cell_offsets = read_column<int64_t>(f, "maps/cell_offset", Type::kI64, c[kMaps]);
  const auto cells = read_column<uint8_t>(f, "maps/cells", Type::kU8, c[kMapCells]);
  std::vector<StoredMap> maps(c[kMaps]);
  for (long long m = 0; m < c[kMaps]; ++m) {
    StoredMap& sm = maps[m];
    sm.name = names[m];
    sm.width = widths[m];
    sm.height = heights[m];
    const long long size = static_cast<long long>(sm.width) * sm.height;
    if (sm.width <= 0 || sm.height <= 0 || cell_offsets[m] < 0 ||
        cell_offsets[m] + size > c[kMapCells])
      throw Error(path + ": map " + std::to_string(m) + " has a bad size or cell offset");
    sm.blocked.assign(cells.begin() + cell_offsets[m], cells.begin() + cell_offsets[m] + size);
  }
  return maps;
}

// The committed episodes of `data`'s maps, each validated against its map.
void read_episodes(const h5::File& f, const StoreCounts& c, const std::string& path,
                   TrajectoryData* data) {
  const long long ne = c[kEpisodes];
  const auto ids = f.read_strings("episodes/instance_id", 0, ne);
  const auto kinds = f.read_strings("episodes/kind", 0, ne);
  const auto map_ids = read_column<int32_t>(f, "episodes/map_id", Type::kI32, ne);
  const auto agents = read_column<int32_t>(f, "episodes/num_agents", Type::kI32, ne);
  const auto makespans = read_column<int32_t>(f, "episodes/makespan", Type::kI32, ne);
  const auto socs = read_column<int32_t>(f, "episodes/soc", Type::kI32, ne);
  const auto soc_lbs = read_column<int32_t>(f, "episodes/soc_lb", Type::kI32, ne);
  const auto timeouts = read_column<double>(f, "episodes/timeout_s", Type::kF64, ne);
  const auto sources = read_column<uint8_t>(f, "episodes/source", Type::kU8, ne);
  const auto agent_offsets = read_column<int64_t>(f, "episodes/agent_offset", Type::kI64, ne);
  const auto position_offsets = read_column<int64_t>(f, "episodes/position_offset", Type::kI64, ne);
  const auto starts = read_column<int16_t>(f, "episodes/starts", Type::kI16, c[kAgentSlots]);
  const auto goals = read_column<int16_t>(f, "episodes/goals", Type::kI16, c[kAgentSlots]);
  const auto positions =
      read_column<int16_t>(f, "trajectories/positions", Type::kI16, c[kPositions]);
  std::vector<std::shared_ptr<const Grid>> grids(data->maps.size());
  data->episodes.resize(ne);
  for (long long k = 0; k < ne; ++k) {
    Episode& e = data->episodes[k];
    const std::string what = path + ": episode " + std::to_string(k) + " (" + ids[k] + ")";
    e.instance_id = ids[k];
    e.kind = kinds[k];
    e.map_id = map_ids[k];
    e.soc = socs[k];
    e.soc_lb = soc_lbs[k];
    e.timeout_s = timeouts[k];
    if (sources[k] > 1) throw Error(what + ": unknown source " + std::to_string(sources[k]));
    e.source = static_cast<EpisodeSource>(sources[k]);
    const long long n = agents[k], rows = static_cast<long long>(makespans[k]) + 1;
    if (e.map_id < 0 || e.map_id >= static_cast<int>(data->maps.size()))
      throw Error(what + ": bad map_id");
    if (n <= 0 || rows <= 0 || agent_offsets[k] < 0 || agent_offsets[k] + n > c[kAgentSlots] ||
        position_offsets[k] < 0 || position_offsets[k] + rows * n > c[kPositions])
      throw Error(what + ": offsets or sizes out of range");
    e.goals.assign(goals.begin() + agent_offsets[k], goals.begin() + agent_offsets[k] + n);
    e.positions.assign(positions.begin() + position_offsets[k],
                       positions.begin() + position_offsets[k] + rows * n);
    if (!std::equal(e.positions.begin(), e.positions.begin() + n,
                    starts.begin() + agent_offsets[k]))
      throw Error(what + ": starts differ from the trajectory's first row");
    if (!grids[e.map_id]) grids[e.map_id] = data->maps[e.map_id].to_grid();
    check_episode(e, data->maps[e.map_id], *grids[e.map_id], what);
  }
}

// Every map and episode of `add` checked before the file is touched.
void validate_additions(const std::string& path, const TrajectoryData& add) {
  for (const StoredMap& sm : add.maps)
    if (sm.width <= 0 || sm.height <= 0 ||
        sm.blocked.size() != static_cast<size_t>(sm.width) * sm.height)
      throw Error(path + ": map " + sm.name + " has inconsistent size");
  std::vector<std::shared_ptr<const Grid>> grids(add.maps.size());
  for (size_t k = 0; k < add.episodes.size(); ++k) {
    const Episode& e = add.episodes[k];
    const std::string what =
        path + ": appending episode " + std::to_string(k) + " (" + e.instance_id + ")";
    if (e.map_id < 0 || e.map_id >= static_cast<int>(add.maps.size()))
      throw Error(what + ": bad map_id");
    if (!grids[e.map_id]) {
      auto g = add.maps[e.map_id].to_grid();
      if (g->num_vertices() > kMaxStoredVertices)
        throw Error(what + ": map " + g->name() + " has " + std::to_string(g->num_vertices()) +
                    " free cells; int16 positions hold at most " +
                    std::to_string(kMaxStoredVertices));
      grids[e.map_id] = g;
    }
    check_episode(e, add.maps[e.map_id], *grids[e.map_id], what);
    validate_solution(e, grids[e.map_id], what);
  }
}

// Appends maps[from..] after the committed rows; updates next's map counts.
void write_new_maps(h5::File& f, const StoreCounts& c, const std::vector<StoredMap>& maps,
                    StoreCounts* next) {
  std::vector<std::string> names;
  std::vector<int32_t> widths, heights;
  std::vector<int64_t> offsets;
  std::vector<uint8_t> cells;
  for (size_t m = c[kMaps]; m < maps.size(); ++m) {
    const StoredMap& sm = maps[m];
    names.push_back(sm.name);
    widths.push_back(sm.width);
    heights.push_back(sm.height);
    offsets.push_back(c[kMapCells] + static_cast<long long>(cells.size()));
    cells.insert(cells.end(), sm.blocked.begin(), sm.blocked.end());
  }
  f.write_strings("maps/name", c[kMaps], names);
  f.write_rows("maps/width", Type::kI32, c[kMaps], widths.size(), widths.data());
  f.write_rows("maps/height", Type::kI32, c[kMaps], heights.size(), heights.data());
  f.write_rows("maps/cell_offset", Type::kI64, c[kMaps], offsets.size(), offsets.data());
  f.write_rows("maps/cells", Type::kU8, c[kMapCells], cells.size(), cells.data());
  (*next)[kMaps] = static_cast<long long>(maps.size());
  (*next)[kMapCells] = c[kMapCells] + static_cast<long long>(cells.size());
}

// Appends add's episodes (their maps renumbered by map_of); updates next's counts.
void write_episodes(h5::File& f, const StoreCounts& c, const TrajectoryData& add,
                    const std::vector<int>& map_of, StoreCounts* next) {
  const size_t ne = add.episodes.size();
  std::vector<std::string> ids(ne), kinds(ne);
  std::vector<int32_t> map_ids(ne), agents(ne), makespans(ne), socs(ne), soc_lbs(ne);
  std::vector<double> timeouts(ne);
  std::vector<uint8_t> sources(ne);
  std::vector<int64_t> agent_offsets(ne), position_offsets(ne);
  std::vector<int16_t> starts, goals, positions;
  long long slot = c[kAgentSlots], pos = c[kPositions];
  for (size_t k = 0; k < ne; ++k) {
    const Episode& e = add.episodes[k];
    ids[k] = e.instance_id;
    kinds[k] = e.kind;
    map_ids[k] = map_of[e.map_id];
    agents[k] = e.num_agents();
    makespans[k] = e.makespan();
    socs[k] = e.soc;
    soc_lbs[k] = e.soc_lb;
    timeouts[k] = e.timeout_s;
    sources[k] = static_cast<uint8_t>(e.source);
    agent_offsets[k] = slot;
    position_offsets[k] = pos;
    starts.insert(starts.end(), e.positions.begin(), e.positions.begin() + e.num_agents());
    goals.insert(goals.end(), e.goals.begin(), e.goals.end());
    positions.insert(positions.end(), e.positions.begin(), e.positions.end());
    slot += e.num_agents();
    pos += static_cast<long long>(e.positions.size());
  }
  const hsize_t at = c[kEpisodes];
  f.write_strings("episodes/instance_id", at, ids);
  f.write_strings("episodes/kind", at, kinds);
  f.write_rows("episodes/map_id", Type::kI32, at, ne, map_ids.data());
  f.write_rows("episodes/num_agents", Type::kI32, at, ne, agents.data());
  f.write_rows("episodes/makespan", Type::kI32, at, ne, makespans.data());
  f.write_rows("episodes/soc", Type::kI32, at, ne, socs.data());
  f.write_rows("episodes/soc_lb", Type::kI32, at, ne, soc_lbs.data());
  f.write_rows("episodes/timeout_s", Type::kF64, at, ne, timeouts.data());
  f.write_rows("episodes/source", Type::kU8, at, ne, sources.data());
  f.write_rows("episodes/agent_offset", Type::kI64, at, ne, agent_offsets.data());
  f.write_rows("episodes/position_offset", Type::kI64, at, ne, position_offsets.data());
  f.write_rows("episodes/starts", Type::kI16, c[kAgentSlots], starts.size(), starts.data());
  f.write_rows("episodes/goals", Type::kI16, c[kAgentSlots], goals.size(), goals.data());
  f.write_rows("trajectories/positions", Type::kI16, c[kPositions], positions.size(),
               positions.data());
  (*next)[kEpisodes] = c[kEpisodes] + static_cast<long long>(ne);
  (*next)[kAgentSlots] = slot;
  (*next)[kPositions] = pos;
}

}  // namespace

StoreInfo read_store_info(const std::string& path) {
  const h5::File f = h5::File::open(path, false);
  StoreInfo info;
  info.committed = read_committed(f);
  info.format_version = static_cast<int>(f.read_attr_i64s("format_version")[0]);
  info.created_by = f.read_attr_string("created_by");
  info.source_commit = f.read_attr_string("source_commit");
  info.allocated = {static_cast<long long>(f.extent("maps/name")),
                    static_cast<long long>(f.extent("maps/cells")),
                    static_cast<long long>(f.extent("episodes/instance_id")),
                    static_cast<long long>(f.extent("episodes/goals")),
                    static_cast<long long>(f.extent("trajectories/positions"))};
  std::error_code ec;
  info.file_bytes = static_cast<long long>(fs::file_size(path, ec));
  return info;
}

TrajectoryData read_store(const std::string& path) {
  const h5::File f = h5::File::open(path, false);
  const StoreCounts c = read_committed(f);
  TrajectoryData data;
  data.maps = read_maps(f, c, path);
  read_episodes(f, c, path, &data);
  return data;
}

void create_store_if_absent(const std::string& path) {
  if (fs::exists(path)) return;
  write_store(path, TrajectoryData{});
}

void write_store(const std::string& path, const TrajectoryData& data) {
  const fs::path target(path);
  if (target.has_parent_path()) ensure_directory(target.parent_path().string());
  remove_stale_temporaries(target.has_parent_path() ? target.parent_path().string() : ".");
  write_through_temporary(path, [&](const std::string& tmp) {
    {
      h5::File f = h5::File::create(tmp);
      init_layout(f);
      f.close();
    }
    if (!data.episodes.empty() || !data.maps.empty()) append_store(tmp, data);
  });
}

namespace {

// An in-place append on a file system that fills up cannot be undone: libhdf5
// may already have moved chunks and their index when a write fails. So it is
// refused unless the free space holds twice the additions' raw bytes plus room
// to relocate every column's chunk twice (compression only makes it smaller).
void check_free_space(const std::string& path, const TrajectoryData& add) {
  std::uintmax_t raw = 0;
  for (const StoredMap& m : add.maps) raw += m.blocked.size() + h5::kStringBytes + 32;
  for (const Episode& e : add.episodes)
    raw += 2 * h5::kStringBytes + 64 + 2 * (e.positions.size() + 2 * e.goals.size());
  const std::uintmax_t chunks = std::size(kColumns) * (kStringChunk * h5::kStringBytes);
  const std::uintmax_t need = 2 * raw + 2 * chunks;
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(path), ec).parent_path();
  const fs::space_info space = fs::space(dir, ec);
  if (ec || space.available >= need) return;
  auto mib = [](std::uintmax_t b) { return std::to_string(b / (1024 * 1024)) + " MiB"; };
  throw Error(path + ": not enough free space to append safely (" + mib(space.available) +
              " free, up to " + mib(need) + " needed); the store is untouched");
}

}  // namespace

void append_store(const std::string& path, const TrajectoryData& add,
                  const AppendOptions& options) {
  validate_additions(path, add);
  check_free_space(path, add);
  h5::File f = h5::File::open(path, true);
  const StoreCounts c = read_committed(f);
  // The stored maps, then add's new ones (MapIndex deduplicates by name and cells).
  std::vector<StoredMap> maps = read_maps(f, c, path);
  MapIndex index(&maps);
  std::vector<int> map_of(add.maps.size());
  for (size_t m = 0; m < add.maps.size(); ++m) map_of[m] = index.add(add.maps[m]);
  StoreCounts next = c;
  write_new_maps(f, c, maps, &next);
  write_episodes(f, c, add, map_of, &next);
  f.flush();  // rows on disk before they are committed
  if (options.before_commit) options.before_commit();
  f.write_attr_i64s("committed", std::vector<long long>(next.begin(), next.end()));
  f.flush();
  f.close();
}

void merge_stores(const std::vector<std::string>& inputs, const std::string& out) {
  if (inputs.empty()) throw Error("merge: no input files");
  TrajectoryData all;
  for (const std::string& in : inputs) append_data(&all, read_store(in));
  write_store(out, all);
}

}  // namespace lagat
