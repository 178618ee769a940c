#include "lagat/gen/index.hpp"

#include <filesystem>
#include <map>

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

}  // namespace lagat::gen
