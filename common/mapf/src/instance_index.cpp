#include "lagat/mapf/instance_index.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_set>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/hash.hpp"
#include "lagat/util/strings.hpp"

namespace fs = std::filesystem;

namespace lagat {

namespace {

const std::vector<std::string> kHeader = {"id", "map", "scen", "agents", "seed", "kind"};

std::string resolve(const std::string& dir, const std::string& rel) {
  if (fs::path(rel).is_absolute()) return rel;
  return (fs::path(dir) / rel).string();
}

IndexRow read_row(const CsvTable& t, size_t i, std::unordered_set<std::string>* ids) {
  const int line = t.row_lines[i];
  IndexRow r;
  r.line = line;
  r.id = t.at(i, "id");
  if (r.id.empty()) throw ParseError(t.path, line, "empty instance id");
  if (r.id.find_first_of("/\\") != std::string::npos)
    throw ParseError(t.path, line, "instance id '" + r.id + "' contains a path separator");
  if (!ids->insert(r.id).second)
    throw ParseError(t.path, line, "duplicate instance id '" + r.id + "'");
  r.map = t.at(i, "map");
  r.scen = t.at(i, "scen");
  if (r.map.empty() || r.scen.empty()) throw ParseError(t.path, line, "empty map or scen path");
  const long long agents = t.int_at(i, "agents");
  if (agents < 1 || agents > 1'000'000)
    throw ParseError(t.path, line,
                     "agents must be a positive number, not " + std::to_string(agents));
  r.agents = static_cast<int>(agents);
  if (t.has_column("seed")) {
    const long long seed = t.int_at(i, "seed");
    if (seed < 0) throw ParseError(t.path, line, "negative seed " + std::to_string(seed));
    r.seed = static_cast<uint64_t>(seed);
  }
  if (t.has_column("kind")) r.kind = t.at(i, "kind");
  return r;
}

}  // namespace

std::string InstanceIndex::map_path(const IndexRow& r) const { return resolve(dir, r.map); }
std::string InstanceIndex::scen_path(const IndexRow& r) const { return resolve(dir, r.scen); }

InstanceIndex read_index(const std::string& path) { return index_from_table(read_csv(path)); }

InstanceIndex index_from_table(const CsvTable& t) {
  const std::string& path = t.path;
  for (const char* c : {"id", "map", "scen", "agents"}) t.column(c);  // throws when absent
  InstanceIndex index;
  index.path = path;
  index.dir = fs::path(path).parent_path().string();
  if (index.dir.empty()) index.dir = ".";
  std::unordered_set<std::string> ids;
  for (size_t i = 0; i < t.rows.size(); ++i) index.rows.push_back(read_row(t, i, &ids));
  return index;
}

void write_index(const std::string& path, std::vector<IndexRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const IndexRow& a, const IndexRow& b) { return a.id < b.id; });
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].id == rows[i - 1].id)
      throw Error(path + ": duplicate instance id '" + rows[i].id + "'");
  write_file_atomically(path, [&](std::ostream& out) {
    out << csv_line(kHeader) << '\n';
    for (const auto& r : rows)
      out << csv_line(
                 {r.id, r.map, r.scen, std::to_string(r.agents), std::to_string(r.seed), r.kind})
          << '\n';
  });
}

std::string shard_file_name(const std::string& stem, const Shard& shard) {
  if (shard.count <= 1) return stem + ".csv";
  return stem + ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
         ".csv";
}

bool parse_shard_file_name(const std::string& name, const std::string& stem, Shard* shard) {
  const std::string prefix = stem + ".shard-", suffix = ".csv";
  if (!starts_with(name, prefix) || name.size() <= prefix.size() + suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const auto parts =
      split(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()), '-');
  if (parts.size() != 3 || parts[1] != "of") return false;
  const auto i = parse_int(parts[0]), n = parse_int(parts[2]);
  if (!i || !n || *i < 0 || *n < 2 || *i >= *n || *n > 1'000'000) return false;
  *shard = Shard{static_cast<int>(*i), static_cast<int>(*n)};
  return true;
}

std::vector<std::string> shard_file_set(const std::string& dir, const std::string& stem) {
  namespace fs = std::filesystem;
  std::map<int, std::set<int>> found;  // N -> shard indices
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    Shard s;
    if (parse_shard_file_name(e.path().filename().string(), stem, &s))
      found[s.count].insert(s.index);
  }
  if (ec) throw Error(dir + ": cannot list the folder: " + ec.message());
  const std::string pattern = stem + ".shard-<i>-of-<N>.csv";
  if (found.empty()) throw Error(dir + ": no " + pattern + " files to merge");
  if (found.size() > 1) {
    std::string counts;
    for (const auto& [n, shards] : found)
      counts += (counts.empty() ? "" : ", ") + std::to_string(n);
    throw Error(dir + ": " + pattern + " files of several shard counts N (" + counts +
                "): remove the stale ones");
  }
  const auto& [n, have] = *found.begin();
  std::string missing;
  for (int i = 0; i < n; ++i)
    if (!have.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw Error(dir + ": shards " + missing + " of " + std::to_string(n) + " have no " + stem +
                " file (not run yet, still queued or not finished)");
  std::vector<std::string> files;
  for (int i = 0; i < n; ++i)
    files.push_back((fs::path(dir) / shard_file_name(stem, Shard{i, n})).string());
  return files;
}

std::string index_fingerprint(const InstanceIndex& index) {
  uint64_t h = kFnv1aBasis;
  for (const IndexRow& r : index.rows)
    h = fnv1a(r.id + ',' + r.map + ',' + r.scen + ',' + std::to_string(r.agents) + ',' +
                  std::to_string(r.seed) + '\n',
              h);
  return hex16(h);
}

std::shared_ptr<const Grid> single_grid(const InstanceIndex& index) {
  std::shared_ptr<const Grid> grid;
  std::string print, path;
  for (const auto& r : index.rows) {
    if (r.map == path) continue;
    path = r.map;
    auto g = std::make_shared<const Grid>(load_grid(index.map_path(r)));
    const std::string p = map_fingerprint(*g);
    if (grid != nullptr && p != print) return nullptr;
    grid = std::move(g);
    print = p;
  }
  return grid;
}

}  // namespace lagat
