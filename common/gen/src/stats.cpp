#include "lagat/gen/stats.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <unordered_map>

#include "lagat/gen/index.hpp"
#include "lagat/mapf/instance.hpp"

namespace fs = std::filesystem;

namespace lagat::gen {

namespace {

constexpr size_t kMaxProblems = 10;

void add_ratio(InstanceStats& s, const std::string& kind, double r) {
  auto& hist = s.ratio_hist[kind];
  const size_t bins = static_cast<size_t>(1.0 / InstanceStats::kBin + 0.5);
  if (hist.empty()) hist.assign(bins, 0);
  const size_t b = std::min(bins - 1, static_cast<size_t>(r / InstanceStats::kBin + 1e-9));
  ++hist[b];
  if (!s.ratio_min.count(kind) || r < s.ratio_min[kind]) s.ratio_min[kind] = r;
  if (!s.ratio_max.count(kind) || r > s.ratio_max[kind]) s.ratio_max[kind] = r;
  s.ratio_sum[kind] += r;
}

std::string pct(long long n, long long total) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%5.1f%%", total > 0 ? 100.0 * n / total : 0.0);
  return buf;
}

}  // namespace

InstanceStats compute_stats(const std::string& dir_or_index) {
  const fs::path index = fs::is_directory(dir_or_index) ? fs::path(dir_or_index) / "index.csv"
                                                        : fs::path(dir_or_index);
  const fs::path dir = index.parent_path();
  InstanceStats s;
  std::unordered_map<std::string, std::shared_ptr<const Grid>> grids;
  for (const auto& row : read_index(index.string()).rows) {
    ++s.instances;
    try {
      const std::string map_path = (dir / row.map).string();
      auto& grid = grids[map_path];
      if (!grid) grid = std::make_shared<const Grid>(load_grid(map_path));
      const Instance ins = load_instance(grid, (dir / row.scen).string(), row.agents);
      check_instance(ins, row.id);
      ++s.by_kind[row.kind];
      ++s.by_size[{grid->width(), grid->height()}];
      ++s.by_agents[row.agents];
      add_ratio(s, row.kind, grid->obstacle_ratio());
    } catch (const std::exception& e) {
      ++s.invalid;
      if (s.problems.size() < kMaxProblems) s.problems.push_back(row.id + ": " + e.what());
    }
  }
  return s;
}

std::string format_stats(const InstanceStats& s) {
  std::ostringstream out;
  const long long ok = s.instances - s.invalid;
  out << "instances: " << s.instances << " (valid: " << ok << ", invalid: " << s.invalid << ")\n";
  for (const auto& p : s.problems) out << "  invalid: " << p << "\n";
  out << "\nby kind:\n";
  for (const auto& [k, n] : s.by_kind) out << "  " << k << "\t" << n << "\t" << pct(n, ok) << "\n";
  out << "\nby agents:\n";
  for (const auto& [a, n] : s.by_agents)
    out << "  " << a << "\t" << n << "\t" << pct(n, ok) << "\n";
  out << "\nby size (width x height):\n";
  for (const auto& [wh, n] : s.by_size)
    out << "  " << wh.first << "x" << wh.second << "\t" << n << "\t" << pct(n, ok) << "\n";
  out << "\nobstacle ratio by kind:\n";
  char buf[160];
  for (const auto& [k, n] : s.by_kind) {
    std::snprintf(buf, sizeof buf, "  %-8s min %.3f  mean %.3f  max %.3f\n", k.c_str(),
                  s.ratio_min.at(k), s.ratio_sum.at(k) / n, s.ratio_max.at(k));
    out << buf;
  }
  out << "\nobstacle-ratio histogram (bin " << InstanceStats::kBin << "):\n";
  std::snprintf(buf, sizeof buf, "  %-11s", "ratio");
  out << buf;
  for (const auto& [k, n] : s.by_kind) {
    std::snprintf(buf, sizeof buf, " %10s", k.c_str());
    out << buf;
  }
  out << "\n";
  const size_t bins = static_cast<size_t>(1.0 / InstanceStats::kBin + 0.5);
  for (size_t b = 0; b < bins; ++b) {
    bool any = false;
    for (const auto& [k, h] : s.ratio_hist) any = any || h[b] > 0;
    if (!any) continue;
    std::snprintf(buf, sizeof buf, "  %.2f-%.2f  ", b * InstanceStats::kBin,
                  (b + 1) * InstanceStats::kBin);
    out << buf;
    for (const auto& [k, n] : s.by_kind) {
      std::snprintf(buf, sizeof buf, " %10lld", s.ratio_hist.at(k)[b]);
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace lagat::gen
