#include "lagat/gen/index.hpp"

#include <filesystem>
#include <map>
#include <set>

#include "lagat/util/error.hpp"

namespace fs = std::filesystem;

namespace lagat::gen {

namespace {
std::string rebase(const std::string& rel, const fs::path& from_dir, const fs::path& to_dir) {
  if (fs::path(rel).is_absolute()) return rel;
  const fs::path abs = (from_dir / rel).lexically_normal();
  return abs.lexically_relative(to_dir).generic_string();
}
}  // namespace

size_t merge_index(const std::vector<std::string>& inputs, const std::string& out_path) {
  if (inputs.empty()) throw Error("merge-index: no input index files");
  const fs::path out_dir = fs::absolute(fs::path(out_path)).parent_path().lexically_normal();
  std::vector<IndexRow> all;
  std::map<std::string, std::string> origin;  // id -> file
  for (const auto& in : inputs) {
    const fs::path in_dir = fs::absolute(fs::path(in)).parent_path().lexically_normal();
    for (auto& r : read_index(in).rows) {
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
    Shard s;
    if (parse_shard_file_name(e.path().filename().string(), "index", &s))
      found[s.count].insert(s.index);
  }
  if (ec) throw Error(dir + ": cannot list directory: " + ec.message());
  if (found.empty()) throw Error(dir + ": no index.shard-<i>-of-<N>.csv files to merge");
  if (found.size() > 1)
    throw Error(dir + ": shard indexes of different shard counts N; remove the stale ones");
  const int n = found.begin()->first;
  std::string missing;
  for (int i = 0; i < n; ++i)
    if (!found.begin()->second.count(i))
      missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw Error(dir + ": shards " + missing + " of " + std::to_string(n) +
                " have no index yet (not run or not finished)");
  std::vector<std::string> files;
  for (int i = 0; i < n; ++i)
    files.push_back((fs::path(dir) / shard_file_name("index", Shard{i, n})).string());
  return files;
}

}  // namespace lagat::gen
