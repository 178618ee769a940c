#include "lagat/gen/index.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "lagat/util/atomic_file.hpp"
#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/strings.hpp"

namespace fs = std::filesystem;

namespace lagat::gen {

namespace {
const std::vector<std::string> kHeader = {"id", "map", "scen", "agents", "seed", "kind"};

// "index.shard-<i>-of-<N>.csv" -> (i, N); false for other names.
bool parse_shard_file_name(const std::string& name, int* i, int* n) {
  const std::string prefix = "index.shard-", suffix = ".csv";
  if (!starts_with(name, prefix) || name.size() <= prefix.size() + suffix.size() ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const auto parts = split(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()), '-');
  if (parts.size() != 3 || parts[1] != "of") return false;
  const auto a = parse_int(parts[0]), b = parse_int(parts[2]);
  if (!a || !b || *a < 0 || *b < 1 || *a >= *b || *b > 1000000) return false;
  *i = static_cast<int>(*a), *n = static_cast<int>(*b);
  return true;
}

std::string rebase(const std::string& rel, const fs::path& from_dir, const fs::path& to_dir) {
  if (fs::path(rel).is_absolute()) return rel;
  const fs::path abs = (from_dir / rel).lexically_normal();
  return abs.lexically_relative(to_dir).generic_string();
}
}  // namespace

std::string index_file_name(const Shard& shard) {
  if (shard.count == 1) return "index.csv";
  return "index.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

void write_index(const std::string& path, std::vector<IndexRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const IndexRow& a, const IndexRow& b) { return a.id < b.id; });
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].id == rows[i - 1].id) throw Error(path + ": duplicate instance id '" + rows[i].id + "'");
  write_file_atomically(path, [&](std::ostream& out) {
    out << csv_line(kHeader) << '\n';
    for (const auto& r : rows)
      out << csv_line({r.id, r.map, r.scen, std::to_string(r.agents), std::to_string(r.seed), r.kind}) << '\n';
  });
}

std::vector<IndexRow> read_index(const std::string& path) {
  const CsvTable t = read_csv(path);
  std::vector<IndexRow> rows;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    IndexRow r;
    r.id = t.at(i, "id");
    r.map = t.at(i, "map");
    r.scen = t.at(i, "scen");
    r.agents = static_cast<int>(t.int_at(i, "agents"));
    const long long seed = t.int_at(i, "seed");
    if (seed < 0) throw ParseError(path, t.row_lines[i], "negative seed");
    r.seed = static_cast<uint64_t>(seed);
    r.kind = t.at(i, "kind");
    rows.push_back(std::move(r));
  }
  return rows;
}

size_t merge_index(const std::vector<std::string>& inputs, const std::string& out_path) {
  if (inputs.empty()) throw Error("merge-index: no input index files");
  const fs::path out_dir = fs::absolute(fs::path(out_path)).parent_path().lexically_normal();
  std::vector<IndexRow> all;
  std::map<std::string, std::string> origin;  // id -> file
  for (const auto& in : inputs) {
    const fs::path in_dir = fs::absolute(fs::path(in)).parent_path().lexically_normal();
    for (auto& r : read_index(in)) {
      if (auto [it, ok] = origin.emplace(r.id, in); !ok)
        throw Error("merge-index: id '" + r.id + "' is in both " + it->second + " and " + in);
      r.map = rebase(r.map, in_dir, out_dir);
      r.scen = rebase(r.scen, in_dir, out_dir);
      all.push_back(std::move(r));
    }
  }
  const size_t n = all.size();
  write_index(out_path, std::move(all));
  return n;
}

std::vector<std::string> shard_index_files(const std::string& dir) {
  std::map<int, std::set<int>> found;  // N -> shard indices
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    int i = 0, n = 0;
    if (parse_shard_file_name(e.path().filename().string(), &i, &n)) found[n].insert(i);
  }
  if (ec) throw Error(dir + ": cannot list directory: " + ec.message());
  if (found.empty()) throw Error(dir + ": no index.shard-<i>-of-<N>.csv files to merge");
  if (found.size() > 1) throw Error(dir + ": shard indexes of different shard counts N; remove the stale ones");
  const int n = found.begin()->first;
  std::string missing;
  for (int i = 0; i < n; ++i)
    if (!found.begin()->second.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw Error(dir + ": shards " + missing + " of " + std::to_string(n) + " have no index yet (not run or not finished)");
  std::vector<std::string> files;
  for (int i = 0; i < n; ++i) files.push_back((fs::path(dir) / index_file_name(Shard{i, n})).string());
  return files;
}

}  // namespace lagat::gen
