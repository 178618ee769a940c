#pragma once
// The contents of a dataset file in memory: maps and expert episodes, stored as
// compactly as the file (docs/design.md §5). Features are never stored; the loader
// computes them with the shared ObservationBuilder.
//
// Positions are vertex ids (int16): the rank of the free cell in row-major order
// (y * width + x scanned from the top-left), the numbering lagat::Grid and
// lacam3 use. Maps with more than 32767 free cells cannot be stored.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/grid.hpp"

namespace lagat {

constexpr int kMaxStoredVertices = std::numeric_limits<int16_t>::max();

struct StoredMap {
  std::string name;  // the map file's name, e.g. "pretrain-000123.map"
  int width = 0, height = 0;
  std::vector<uint8_t> blocked;  // height x width, row-major (y * width + x); 1 = obstacle

  static StoredMap from_grid(const Grid& g, const std::string& name);
  std::shared_ptr<Grid> to_grid() const;
  bool operator==(const StoredMap& o) const {
    return name == o.name && width == o.width && height == o.height && blocked == o.blocked;
  }
};

// Where an episode came from.
enum class EpisodeSource : uint8_t { kExpert = 0, kDagger = 1 };

// One expert trajectory: configurations t = 0..T of n agents.
struct Episode {
  std::string instance_id;  // index.csv id (DAgger episodes keep their instance's id)
  std::string kind;         // index.csv kind (maze, random, target, ...)
  int32_t map_id = 0;       // index into TrajectoryData::maps
  int32_t soc = 0, soc_lb = 0;
  double timeout_s =
      std::numeric_limits<double>::quiet_NaN();  // staged expert limit used; NaN unknown
  EpisodeSource source = EpisodeSource::kExpert;
  std::vector<int16_t> goals;      // n vertex ids
  std::vector<int16_t> positions;  // (T+1) x n vertex ids; row t = the configuration at t

  int num_agents() const { return static_cast<int>(goals.size()); }
  int makespan() const {  // T
    return goals.empty() ? 0 : static_cast<int>(positions.size() / goals.size()) - 1;
  }
  const int16_t* row(int t) const {
    return positions.data() + static_cast<size_t>(t) * goals.size();
  }
  Config config(int t) const { return Config(row(t), row(t) + goals.size()); }
  Config goal_config() const { return Config(goals.begin(), goals.end()); }
  // Builds an episode from a validated solution (throws Error when a vertex id
  // does not fit int16).
  static Episode from_solution(const Solution& sol, const Config& goals);
};

struct TrajectoryData {
  std::vector<StoredMap> maps;
  std::vector<Episode> episodes;

  long long num_agent_steps() const;  // sum of n * T: training samples (agent-observations)
  // 16 hex digits of FNV-1a 64 over every map and episode field, in order: equal
  // for two stores that hold the same data (whatever their HDF5 layout or size).
  std::string content_digest() const;
  long long num_configurations() const;  // sum of T: (configuration, next configuration) pairs
};

// Deduplicates maps by content (name and cells) while building a TrajectoryData.
class MapIndex {
 public:
  explicit MapIndex(std::vector<StoredMap>* maps);
  // Id of an identical map in *maps, adding it when absent.
  int add(StoredMap m);

 private:
  static std::string key(const StoredMap& m);
  std::vector<StoredMap>* maps_;
  std::unordered_map<std::string, int> ids_;
};

// Appends `from`'s maps and episodes to *into, remapping episodes' map ids (maps
// with the same name and cells are shared). Used by merge and DAgger.
void append_data(TrajectoryData* into, TrajectoryData from);

}  // namespace lagat
