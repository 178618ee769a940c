#include "lagat/dataset/inspect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "lagat/dataset/store.hpp"

namespace lagat {

namespace {

struct Summary {
  long long episodes = 0, agent_steps = 0, configurations = 0;
  int min_agents = 1 << 30, max_agents = 0;
  double soc = 0, soc_lb = 0;
  void add(const Episode& e) {
    ++episodes;
    agent_steps += static_cast<long long>(e.num_agents()) * e.makespan();
    configurations += e.makespan();
    min_agents = std::min(min_agents, e.num_agents());
    max_agents = std::max(max_agents, e.num_agents());
    soc += e.soc;
    soc_lb += e.soc_lb;
  }
};

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

std::string row(const std::string& name, const Summary& s) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-32s %8lld %10lld %12lld   %4d..%-4d %8s\n", name.c_str(),
                s.episodes, s.configurations, s.agent_steps, s.episodes ? s.min_agents : 0,
                s.max_agents, s.soc_lb > 0 ? fmt("%.3f", s.soc / s.soc_lb).c_str() : "-");
  return buf;
}

std::string header(const char* what) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-32s %8s %10s %12s   %-10s %8s\n", what, "episodes", "configs",
                "agent-steps", "agents", "SoC/LB");
  return buf;
}

}  // namespace

std::string inspect_store(const std::string& path, int max_maps) {
  const StoreInfo info = read_store_info(path);
  const TrajectoryData data = read_store(path);
  std::ostringstream o;
  o << "file            " << path << "\n";
  o << "format_version  " << info.format_version << "\n";
  o << "created_by      " << info.created_by << "\n";
  o << "source_commit   " << info.source_commit << "\n";
  o << "size            " << info.file_bytes << " bytes ("
    << fmt("%.2f", info.file_bytes / 1048576.0) << " MiB)\n";
  o << "content         " << data.content_digest()
    << " (digest of the maps and episodes: equal for stores with the same data)\n";
  o << "maps            " << data.maps.size() << "\n";
  o << "episodes        " << data.episodes.size();
  long long dagger = 0, unknown_timeout = 0;
  std::map<double, long long> timeouts;
  for (const auto& e : data.episodes) {
    if (e.source == EpisodeSource::kDagger) ++dagger;
    if (std::isnan(e.timeout_s))
      ++unknown_timeout;
    else
      ++timeouts[e.timeout_s];
  }
  o << " (" << data.episodes.size() - dagger << " expert, " << dagger << " DAgger)\n";
  o << "configurations  " << data.num_configurations() << " (training samples, t -> t+1)\n";
  o << "agent-steps     " << data.num_agent_steps() << " (agent-observations)\n";
  o << "positions       " << info.committed[kPositions] << " int16\n";
  if (data.num_agent_steps() > 0)
    o << "bytes/agent-step " << fmt("%.3f", double(info.file_bytes) / data.num_agent_steps())
      << "\n";
  o << "expert timeouts ";
  for (const auto& [t, n] : timeouts) o << fmt("%g", t) << "s: " << n << "  ";
  if (unknown_timeout) o << "unknown: " << unknown_timeout;
  o << "\n";
  bool dirty = false;
  for (int k = 0; k < 5; ++k) dirty |= info.allocated[k] > info.committed[k];
  if (dirty)
    o << "note            rows beyond the committed counts (an interrupted append) are ignored\n";
  // per kind
  std::map<std::string, Summary> kinds;
  Summary all;
  for (const auto& e : data.episodes) {
    kinds[e.kind.empty() ? "(none)" : e.kind].add(e);
    all.add(e);
  }
  o << "\nby kind\n" << header("kind");
  for (const auto& [k, s] : kinds) o << row(k, s);
  o << row("all", all);
  // per map
  std::vector<Summary> maps(data.maps.size());
  for (const auto& e : data.episodes) maps[e.map_id].add(e);
  std::vector<size_t> order(maps.size());
  for (size_t m = 0; m < order.size(); ++m) order[m] = m;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return maps[a].agent_steps > maps[b].agent_steps; });
  o << "\nby map (" << data.maps.size() << " maps";
  if (static_cast<int>(order.size()) > max_maps)
    o << ", the " << max_maps << " with most agent-steps";
  o << ")\n" << header("map");
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < max_maps; ++k) {
    const StoredMap& m = data.maps[order[k]];
    o << row(m.name + " " + std::to_string(m.width) + "x" + std::to_string(m.height),
             maps[order[k]]);
  }
  return o.str();
}

}  // namespace lagat
